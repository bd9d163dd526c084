#!/usr/bin/env python
"""Chapter 5 performance benchmark: coupled FE half car, DDM sensitivities, RIPM and HSM.

Case (Chapter 5, Tables 5.1-5.2): half car (m1 1000 kg, m2 1500 kg, m_v 17800 kg,
I_v 1.5e5 kg m^2, k_s1 2.5e6, k_s2 4.2e6, k_t1 5.2e6, k_t2 7.2e6 N/m, c_s1 9000, c_s2 9600,
c_t1 920, c_t2 960 N s/m, a1 0.52, a2 0.48, S 4.27 m) on the Hermite FE bridge (L 40 m,
E 3.3e10 Pa, I 0.16 m^4, rho 7800 kg/m, zeta 0.05, 50 elements, 10 modes), fully coupled
Newmark (average acceleration), x = 20 m, v = 5 m/s (8.85 s crossing of both axles).

* 10,000 coupled runs for MCSM (``vbi.uq.mcsm``, rho, E, I random at COV 0.05, batches of
  5,000 over 2 threads), dt = 0.01 s. Target <= 30 s.
* One run with the DDM sensitivities: first order in rho, E, I, m1, m2, m_v and the mixed
  second order (rho, E, I) x (m1, m2, m_v) that RIPM needs (also: the full 6 x 6 block,
  ``Model.hessian``), dt = 0.01 s and 0.001 s; about a second expected at dt = 0.001 s.
* RIPM (``vbi.uq.hybrid.rimm`` on the coupled FE model: COV(rho, E, I) = 0.05,
  ICR(m1, m2, m_v) = 0.2, dt = 0.01 s). Target <= 2 s.
* HSM (``vbi.uq.hybrid.hsm``, ``fast=False``: the nested loop itself) with (8 vertices + 200
  interior) outer x 2,000 inner samples, dt = 0.01 s: one shard of 4 is timed and the total
  extrapolated (``--full``: all four shards, merged). Target <= 10 min.
* Peak memory: tracemalloc (Python heap, numpy buffers included) of the runs above, and the
  process's max RSS at the end. Target <= 2 GiB.

The thesis states no run times for Chapter 5. Times are the best of ``--repeats`` runs after
one warm-up for the short runs, a single run for MCSM and HSM (the machine may be shared).

Usage::

    python benchmarks/bench_chapter5.py [--quick] [--full] [--repeats N] [--out FILE]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from vbi import build_model
from vbi.uq import mcsm
from vbi.uq.hybrid import hsm, merge_hsm, rimm
from vbi.uq.interval import half_widths

sys.path.insert(0, str(Path(__file__).parent))
from _common import (  # noqa: E402
    BRIDGE_3,
    CPU,
    HALF_CAR,
    best_time,
    environment,
    fmt_s,
    markdown,
    max_rss_bytes,
    peak_bytes,
    status,
)

BRIDGE = dict(BRIDGE_3, n_elements=50)
RANDOM = ("rho", "E", "I")
INTERVAL = ("m1", "m2", "m_v")
COV, ICR = 0.05, 0.2
SEED = 20140101

TARGET_MC_S = 30.0
TARGET_DDM_S = 1.0  # "about a second" (the issue), dt = 0.001 s, first + mixed second order
TARGET_RIPM_S = 2.0
TARGET_HSM_S = 600.0
GIB2 = 2 * 2**30


def build(dt: float):
    return build_model(dict(vehicle=dict(HALF_CAR), bridge=dict(BRIDGE), speed=5.0, x=20.0,
                            dt=dt, solver="coupled"))


def sigmas(model) -> dict[str, float]:
    return {k: COV * abs(model.nominal[k]) for k in RANDOM}


def ddm(model, second_order, kernel="auto"):
    """One coupled run with the six first-order sensitivities and ``second_order``."""
    return model._simulate(model.nominal, sensitivities=RANDOM + INTERVAL,
                           second_order=second_order, histories=False, kernel=kernel)


def run(args):
    rows = []
    rep = args.repeats
    m1, m3 = build(0.01), build(0.001)
    mixed = [(a, b) for a in RANDOM for b in INTERVAL]
    peaks = {}

    # 1. MCSM, 10,000 coupled runs
    n_mc = 2_000 if args.quick else 10_000
    sig = sigmas(m1)
    t0, c0 = time.perf_counter(), time.process_time()
    mcsm(m1, sig, n=n_mc, seed=SEED, batch_size=5_000)
    t_mc, c_mc = time.perf_counter() - t0, time.process_time() - c0
    f = 10_000 / n_mc
    label = "" if n_mc == 10_000 else f" (from {n_mc:,}, x{f:.0f})"
    rows.append((f"MCSM, 10,000 coupled FE half-car runs, dt 0.01 s ({m1.time.size} steps)"
                 f"{label}", f"{fmt_s(t_mc * f)} (CPU {fmt_s(c_mc * f)})",
                 f"<= {TARGET_MC_S:.0f} s", "not stated", status(t_mc * f, TARGET_MC_S)))
    peaks["MCSM"] = peak_bytes(lambda: mcsm(m1, sig, n=n_mc, seed=SEED, batch_size=5_000))

    # 2. one run with DDM sensitivities
    for m, dt in ((m1, 0.01), (m3, 0.001)):
        nt = m.time.size
        for what, so in (("response only", None), ("first order (6)", False),
                         ("first order + mixed second order (9 pairs)", mixed),
                         ("first order + full second order (21 pairs)", True)):
            if so is None:
                t = best_time(lambda m=m: m.response(), rep)
            else:
                t = best_time(lambda m=m, so=so: ddm(m, so), rep)
            target, st = "-", "-"
            if dt == 0.001 and so is mixed:
                target = f"about {TARGET_DDM_S:.0f} s"
                st = "ok" if t <= 1.5 * TARGET_DDM_S else "SLOW"
            rows.append((f"one coupled run, dt {dt} s ({nt} steps): {what}",
                         f"{fmt_s(t)} (CPU {fmt_s(CPU[0])})", target, "not stated", st))
        if dt == 0.001 and not args.quick:
            t0 = time.perf_counter()
            ddm(m, mixed, kernel="block")
            t = time.perf_counter() - t0
            rows.append(("  the same, first + mixed second order, block-elimination kernel",
                         fmt_s(t), "-", "-", "(reference)"))
    peaks["DDM dt 0.001, full"] = peak_bytes(lambda: ddm(m3, True))

    # 3. RIPM
    dy = half_widths(m1, {k: ICR for k in INTERVAL})
    t = best_time(lambda: rimm(m1, sig, dy), rep)
    rows.append(("RIPM (rimm, coupled FE), dt 0.01 s", f"{fmt_s(t)} (CPU {fmt_s(CPU[0])})",
                 f"<= {TARGET_RIPM_S:.0f} s", "not stated", status(t, TARGET_RIPM_S)))
    peaks["RIPM"] = peak_bytes(lambda: rimm(m1, sig, dy))

    # 4. HSM, (8 + 200) x 2,000, brute force, sharded
    n_outer, n_inner, n_sh = 208, 2_000, 4
    kw = dict(n_outer=n_outer, n_inner=n_inner, seed=SEED, fast=False, batch_size=4_000)
    if args.full:
        t0, c0 = time.perf_counter(), time.process_time()
        parts = [hsm(m1, sig, dy, shard=(i, n_sh), **kw) for i in range(n_sh)]
        merge_hsm(parts)
        t_tot, c_tot = time.perf_counter() - t0, time.process_time() - c0
        how = f"all {n_sh} shards, merged"
    else:
        sh = (0, 16) if args.quick else (0, n_sh)
        t0, c0 = time.perf_counter(), time.process_time()
        hsm(m1, sig, dy, shard=sh, **kw)
        scale = sh[1]
        t_tot = (time.perf_counter() - t0) * scale
        c_tot = (time.process_time() - c0) * scale
        how = f"shard 1/{sh[1]} timed, x{scale}"
    runs = n_outer * (n_inner + 1)
    rows.append((f"HSM fast=False, (8 + 200) x {n_inner:,} = {runs:,} coupled runs ({how})",
                 f"{fmt_s(t_tot)} (CPU {fmt_s(c_tot)}; {t_tot / runs * 1e6:.0f} us/run)",
                 f"<= {TARGET_HSM_S / 60:.0f} min", "10,000 x 10,000, time not stated",
                 status(t_tot, TARGET_HSM_S)))
    # memory does not grow with the outer samples beyond the (n_outer, nt) results: one group
    peaks["HSM (8 outer x 2,000 inner)"] = peak_bytes(
        lambda: hsm(m1, sig, dy, shard=(0, 26), **kw))

    for k, pk in peaks.items():
        rows.append((f"peak heap (tracemalloc): {k}", f"{pk / 2**20:.0f} MiB", "<= 2 GiB", "-",
                     status(pk, GIB2)))
    rss = max_rss_bytes()
    rows.append(("process max RSS after all runs", f"{rss / 2**20:.0f} MiB", "<= 2 GiB", "-",
                 status(rss, GIB2)))
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="2,000 MCSM runs (x5), HSM shard 1/16 (x16), no block-kernel row")
    ap.add_argument("--full", action="store_true", help="run all four HSM shards")
    ap.add_argument("--repeats", type=int, default=3, help="timed repeats (best is shown)")
    ap.add_argument("--out", help="also write the Markdown table to this file")
    args = ap.parse_args(argv)
    env = environment(args.quick)
    table = markdown(run(args))
    print(env + table)
    if args.out:
        with open(args.out, "w") as f:
            f.write("# Chapter 5 benchmark\n\n" + env + table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
