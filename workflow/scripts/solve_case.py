"""Solve one case: each method it lists, plus the deterministic reference solutions.

Snakemake (rule ``solve_<chapter>_<case>``): reads ``params.case`` (the case section),
``params.case_id``, ``params.tasks`` ([[output name, method, solver override], ...]) and the
named ``output`` files; writes one NetCDF per task with :func:`vbi.io.write_dataset` (atomic).

Outside Snakemake (debugging)::

    python workflow/scripts/solve_case.py config/quick.yaml chapter2 table2_6 /tmp/out
"""

import argparse
import sys
import time
from pathlib import Path

from wfutil import run_logged, setup_logging


def solve_case(case: dict, case_id: str, tasks, outputs: dict, logger) -> None:
    """Run every task and write its Dataset to ``outputs[name]``."""
    from vbi.io import write_dataset
    from vbi.methods import run_method

    done = {}  # (method, effective solver) -> Dataset: e.g. a coupled case's own deterministic
    for name, method, solver in tasks:
        key = (method, solver or case.get("solver", "decoupled"))
        t0 = time.perf_counter()
        if key in done:
            ds = done[key]
        else:
            ds = run_method(case, method, case_id=case_id, solver=solver)
            done[key] = ds
        write_dataset(ds, outputs[name])
        logger.info("%s: %s (solver %s) -> %s, wall time %.3f s (computed %.3f s)", case_id,
                    method, key[1], outputs[name], time.perf_counter() - t0,
                    float(ds.attrs.get("wall_time_s", float("nan"))))


def _snakemake_main(smk) -> None:
    import vbi

    logger = setup_logging(smk.log[0] if smk.log else None, "solve_case")
    logger.info("vbi %s, case %s", vbi.__version__, smk.params.case_id)
    outputs = {name: smk.output[name] for name, _, _ in smk.params.tasks}
    run_logged(logger, solve_case, dict(smk.params.case), smk.params.case_id,
               smk.params.tasks, outputs, logger)


def _cli(argv) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config", help="workflow config YAML (e.g. config/quick.yaml)")
    ap.add_argument("chapter")
    ap.add_argument("case_id")
    ap.add_argument("outdir", type=Path)
    a = ap.parse_args(argv)
    from vbi.config import iter_cases, load_config

    cases = {(ch, cid): c for ch, cid, c in iter_cases(load_config(a.config))}
    case = cases[(a.chapter, a.case_id)]
    tasks = [[m, m, None] for m in case["methods"]] + [
        ["deterministic_coupled", "deterministic", "coupled"]]
    outputs = {name: a.outdir / f"{name}.nc" for name, _, _ in tasks}
    solve_case(case, a.case_id, tasks, outputs, setup_logging(None, "solve_case"))


if "snakemake" in globals():
    _snakemake_main(snakemake)  # noqa: F821
elif __name__ == "__main__":
    _cli(sys.argv[1:])
