"""Shared helpers of the benchmark scripts: timing, peak memory, Markdown output."""

from __future__ import annotations

import platform
import resource
import time
import tracemalloc

import numpy as np

import vbi

#: half car of thesis Tables 3.2/4.1 (Table 5.1 with Table 3.2's I_v, a1, a2, S) and the
#: Chapters 3-5 bridge (FE cases add n_elements)
HALF_CAR = dict(model="half_car", m1=1000.0, m2=1500.0, m_v=17800.0, I_v=1.5e5, k_s1=2.5e6,
                k_s2=4.2e6, k_t1=5.2e6, k_t2=7.2e6, c_s1=9000.0, c_s2=9600.0, c_t1=920.0,
                c_t2=960.0, a1=0.52, a2=0.48, S=4.27)
BRIDGE_3 = dict(L=40.0, E=3.3e10, I=0.16, rho=7800.0, zeta=0.05, n_modes=10)

CPU = [0.0]  # CPU time of the best timed run of the last best_time() call


def best_time(fn, repeats: int) -> float:
    """Best wall time of ``repeats`` runs after a warm-up; the CPU time of the best run is
    left in ``CPU[0]`` (a loaded machine inflates wall time more than CPU time)."""
    fn()  # warm-up (imports, caches, BLAS threads)
    best = np.inf
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        if wall < best:
            best = wall
            CPU[0] = cpu
    return best


def peak_bytes(fn) -> int:
    """Peak Python-heap allocation of ``fn()`` (tracemalloc; numpy buffers included)."""
    tracemalloc.start()
    try:
        fn()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def max_rss_bytes() -> int:
    """Peak resident set size of this process so far (Linux reports KiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def fmt_s(s: float) -> str:
    return f"{s * 1e3:.1f} ms" if s < 1 else f"{s:.2f} s"


def status(value: float, target: float) -> str:
    return "ok" if value <= target else "MISSED"


def environment(quick: bool) -> str:
    return (f"vbi {vbi.__version__}, numpy {np.__version__}, Python "
            f"{platform.python_version()}, {platform.machine()}; "
            f"{'quick' if quick else 'full'} run\n\n")


def markdown(rows) -> str:
    head = ("| quantity | measured | target | thesis | status |\n"
            "|---|---|---|---|---|\n")
    return head + "".join(f"| {' | '.join(r)} |\n" for r in rows)
