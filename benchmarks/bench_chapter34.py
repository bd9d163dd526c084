#!/usr/bin/env python
"""Chapters 3-4 performance benchmark: interval (LHNPSO) and hybrid (RIMM, HSM) methods.

Case: the half car of Tables 3.2/4.1 on the Chapter 3-4 bridge (L 40 m, E 3.3e10 Pa,
I 0.16 m^4, rho 7800 kg/m, zeta 0.05, 10 modes), x = 20 m, decoupled solver.

* LHNPSO (Chapter 3, v = 10 m/s, dt = 0.01 s, all six parameters m1, m2, m_v, rho, E, I
  interval at ICR 0.1, two axles): one bound of the peak deflection over the whole time
  history, 50 particles x 200 iterations = 10,050 full-history model runs. Target <= 2 s.
* RIMM (Chapter 4, Table 4.2 case: COV(rho, E, I) = 0.05, ICR(m1, m2, m_v) = 0.2, v = 5 m/s,
  dt = 0.005 s, single-point contact): target <= 50 ms.
* HSM (same case), 10,000 outer x 10,000 inner (the thesis's size), superposition path:
  target <= 10 s on 2 cores; its peak memory (tracemalloc, and the process's max RSS):
  target <= 2 GiB.

The thesis states no run times for Chapters 3-4 (its HSM is described as 10,000 x 10,000
MATLAB simulations).

Usage::

    python benchmarks/bench_chapter34.py [--quick] [--repeats N] [--out FILE]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from vbi import build_model
from vbi.uq.hybrid import hsm, rimm
from vbi.uq.interval import half_widths, lhnpso_bounds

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

BRIDGE = dict(BRIDGE_3)


def case(speed, dt, contact):
    return dict(vehicle=dict(HALF_CAR, contact=contact), bridge=dict(BRIDGE), speed=speed,
                x=20.0, dt=dt)


def run(args):
    rows = []
    rep = args.repeats
    m3 = build_model(case(10.0, 0.01, "axles"))
    dy3 = half_widths(m3, {k: 0.1 for k in ("m1", "m2", "m_v", "rho", "E", "I")})
    t = best_time(lambda: lhnpso_bounds(m3, dy3, peak=True, seed=1), rep) / 2  # two bounds
    rows.append(("LHNPSO, one bound of the peak (6 interval parameters, 10,050 runs)",
                 f"{fmt_s(t)} (CPU {fmt_s(CPU[0] / 2)})", "<= 2 s", "not stated",
                 status(t, 2.0)))

    m4 = build_model(case(5.0, 0.005, "single_point"))
    sig = {k: 0.05 * m4.nominal[k] for k in ("rho", "E", "I")}
    dy4 = half_widths(m4, {k: 0.2 for k in ("m1", "m2", "m_v")})
    t = best_time(lambda: rimm(m4, sig, dy4), max(rep, 5))
    rows.append(("RIMM, Table 4.2 case (1,601 time points)", f"{fmt_s(t)} (CPU {fmt_s(CPU[0])})",
                 "<= 50 ms", "not stated", status(t, 0.05)))

    n = 1_000 if args.quick else 10_000
    t = best_time(lambda: hsm(m4, sig, dy4, n_outer=n, n_inner=n, seed=1), rep)
    label = f"{n:,} x {n:,}"
    rows.append((f"HSM, {label} (superposition, common random numbers)",
                 f"{fmt_s(t)} (CPU {fmt_s(CPU[0])})", "<= 10 s" if n == 10_000 else "-",
                 "10,000 x 10,000 MATLAB runs, time not stated",
                 status(t, 10.0) if n == 10_000 else "-"))
    pk = peak_bytes(lambda: hsm(m4, sig, dy4, n_outer=n, n_inner=n, seed=1))
    rows.append((f"HSM {label} peak heap (tracemalloc)", f"{pk / 2**20:.0f} MiB", "<= 2 GiB",
                 "-", status(pk, 2**31)))
    rss = max_rss_bytes()
    rows.append(("process max RSS after all runs", f"{rss / 2**20:.0f} MiB", "<= 2 GiB", "-",
                 status(rss, 2**31)))
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="HSM at 1,000 x 1,000")
    ap.add_argument("--repeats", type=int, default=3, help="timed repeats (best is shown)")
    ap.add_argument("--out", help="also write the Markdown table to this file")
    args = ap.parse_args(argv)
    env = environment(args.quick)
    table = markdown(run(args))
    print(env + table)
    if args.out:
        with open(args.out, "w") as f:
            f.write("# Chapters 3-4 benchmark\n\n" + env + table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
