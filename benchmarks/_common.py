"""Shared helpers of the benchmark scripts: timing, peak memory, Markdown output."""

from __future__ import annotations

import platform
import resource
import time
import tracemalloc

import numpy as np

import vbi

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
