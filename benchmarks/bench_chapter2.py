#!/usr/bin/env python
"""Chapter 2 performance benchmark: measured figures next to targets and the thesis's times.

Case (Table 2.9): quarter car (Table 2.3, k_s = 1.8e5) on the Table 2.2 bridge (L 40 m,
E 3.2e10 Pa, I 0.15 m^4, rho 5200 kg/m, zeta 0.05, 10 modes), v = 5 m/s, x = 20 m,
dt = 0.01 s (801 time points), COV 0.05 on m_s, m_u, rho, E, I.

Measured: wall time of 10,000-sample MCSM (decoupled), RVFMM (first order), RVFMM2, the
Python-heap peak (tracemalloc, numpy buffers included) of MCSM against the sample count, and,
if ``vbi.solvers.coupled`` exists, 10,000 coupled quarter-car runs. Times are the best of
``--repeats`` runs after one warm-up (the machine may be shared).

Usage::

    python benchmarks/bench_chapter2.py [--quick] [--repeats N] [--out FILE] [--profile]
"""

from __future__ import annotations

import argparse
import cProfile
import csv
import importlib.util
import io
import pstats
import sys
import time
from importlib import resources

from vbi.model import Model
from vbi.uq import mcsm, rvfmm
from vbi.vehicles import get_vehicle

sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
from _common import CPU, best_time, environment, fmt_s, markdown, peak_bytes  # noqa: E402

BRIDGE = dict(L=40.0, E=3.2e10, I=0.15, rho=5200.0, zeta=0.05)
QUARTER_CAR = dict(m_s=1600.0, m_u=160.0, k_s=1.8e5, c_s=960.0, k_t=7.2e7, c_t=960.0)
RANDOM = ("m_s", "m_u", "rho", "E", "I")
COV = 0.05
SEED = 20140101

TARGET_MCSM_S = 0.5
TARGET_RVFMM_S = 0.020
TARGET_COUPLED_S = 30.0


def build(solver: str = "decoupled") -> Model:
    return Model(get_vehicle("quarter_car"), QUARTER_CAR, BRIDGE, n_modes=10, speed=5.0,
                 x=20.0, dt=0.01, solver=solver)


def sigmas(model: Model) -> dict[str, float]:
    return {k: COV * abs(model.nominal[k]) for k in RANDOM}


def thesis_times() -> dict[str, tuple[float, float, float]]:
    """(Table 2.9 value, min, max over Tables 2.4-2.10): RVFMM in s, MCSM in h."""
    out: dict[str, list[float]] = {"RVFMM": [], "MCSM": []}
    t29: dict[str, float] = {}
    for t in ("2_4", "2_5", "2_6", "2_7", "2_8", "2_9", "2_10"):
        with resources.files("vbi").joinpath(f"data/thesis/table_{t}.csv").open() as f:
            for r in csv.DictReader(f):
                if r["quantity"] == "compute_time":
                    out[r["method"]].append(float(r["value"]))
                    if t == "2_9":
                        t29[r["method"]] = float(r["value"])
    return {k: (t29[k], min(v), max(v)) for k, v in out.items()}


def run(args) -> tuple[list[tuple[str, str, str, str, str]], str]:
    rows: list[tuple[str, str, str, str, str]] = []
    th = thesis_times()
    model = build()
    sig = sigmas(model)
    n_mc = 10_000
    rep = args.repeats

    t_mc = best_time(lambda: mcsm(model, sig, n=n_mc, seed=SEED), rep)
    rows.append((f"MCSM, {n_mc:,} samples (decoupled)",
                 f"{fmt_s(t_mc)} (CPU {fmt_s(CPU[0])})", f"<= {TARGET_MCSM_S} s",
                 f"{th['MCSM'][0]} h (Table 2.9; {th['MCSM'][1]}-{th['MCSM'][2]} h)",
                 "ok" if t_mc <= TARGET_MCSM_S else "MISSED"))
    t_rv = best_time(lambda: rvfmm(model, sig), max(rep, 5))
    rows.append(("RVFMM, first order", f"{fmt_s(t_rv)} (CPU {fmt_s(CPU[0])})",
                 f"<= {TARGET_RVFMM_S * 1e3:.0f} ms",
                 f"{th['RVFMM'][0]} s (Table 2.9; {th['RVFMM'][1]}-{th['RVFMM'][2]} s)",
                 "ok" if t_rv <= TARGET_RVFMM_S else "MISSED"))
    t_rv2 = best_time(lambda: rvfmm(model, sig, order=2), max(rep, 3))
    rows.append(("RVFMM2, second order", f"{fmt_s(t_rv2)} (CPU {fmt_s(CPU[0])})", "-",
                 "not computed in the thesis", "-"))
    rows.append(("speed-up MCSM vs thesis (Table 2.9)", f"{th['MCSM'][0] * 3600 / t_mc:,.0f} x",
                 "-", "2008 desktop, MATLAB", "-"))

    counts = (1_000, 10_000) if args.quick else (1_000, 10_000, 100_000)
    peaks = [peak_bytes(lambda n=n: mcsm(model, sig, n=n, seed=SEED)) for n in counts]
    for n, pk in zip(counts, peaks, strict=True):
        rows.append((f"MCSM peak heap, {n:,} samples", f"{pk / 2**20:.1f} MiB",
                     "flat in n", "-", ""))
    growth = (peaks[-1] - peaks[0]) / (counts[-1] - counts[0])
    # the only O(n) storage allowed: the (n, d) sample matrix, 8 d bytes per sample (x2 for
    # the transient copy into per-parameter arrays)
    allowed = 2 * 8 * len(RANDOM)
    rows.append(("MCSM peak-heap growth", f"{growth:.0f} B/sample "
                 f"({peaks[-1] / peaks[0]:.2f} x over {counts[-1] // counts[0]} x samples)",
                 f"<= {allowed} B/sample (samples only)", "-",
                 "ok" if growth <= allowed else "GROWS"))

    if importlib.util.find_spec("vbi.solvers.coupled") is not None:
        n_c = 1_000 if args.quick else 10_000
        try:
            cm = build("coupled")
            t0, c0 = time.perf_counter(), time.process_time()
            mcsm(cm, sigmas(cm), n=n_c, seed=SEED)
            t_c, c_c = time.perf_counter() - t0, time.process_time() - c0
            est, f = t_c * 10_000 / n_c, 10_000 / n_c
            label = "" if n_c == 10_000 else f" (from {n_c:,}, x{10_000 // n_c})"
            rows.append((f"coupled quarter car, 10,000 runs{label}",
                         f"{fmt_s(est)} (CPU {fmt_s(c_c * f)})",
                         f"<= {TARGET_COUPLED_S:.0f} s", "-",
                         "ok" if est <= TARGET_COUPLED_S else "MISSED"))
        except Exception as exc:  # report, do not hide
            rows.append(("coupled quarter car, 10,000 runs", f"error: {exc}", "<= 30 s", "-",
                         "ERROR"))
    else:
        rows.append(("coupled quarter car, 10,000 runs", "n/a (no vbi.solvers.coupled)",
                     "<= 30 s", "-", "-"))

    prof = ""
    if args.profile:
        pr = cProfile.Profile()
        pr.enable()
        mcsm(model, sig, n=n_mc, seed=SEED)
        pr.disable()
        buf = io.StringIO()
        pstats.Stats(pr, stream=buf).sort_stats("tottime").print_stats(12)
        prof = buf.getvalue()
    return rows, prof


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="memory at 1k/10k samples only (not 100k), 1,000 coupled runs (x10)")
    ap.add_argument("--repeats", type=int, default=3, help="timed repeats (best is shown)")
    ap.add_argument("--out", help="also write the Markdown table to this file")
    ap.add_argument("--profile", action="store_true", help="cProfile the 10,000-sample MCSM")
    args = ap.parse_args(argv)
    rows, prof = run(args)
    env = environment(args.quick)
    table = markdown(rows)
    print(env + table)
    if prof:
        print(prof)
    if args.out:
        with open(args.out, "w") as f:
            f.write("# Chapter 2 benchmark\n\n" + env + table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
