"""Solve one Chapter 5 case (rule ``solve_chapter5_<case>``): every method it lists except HSM,
the second-order RIPM2, and the deterministic response of an analytic-beam copy of the case.

``params.tasks`` is ``[[output name, kind, what], ...]``:

* ``kind = "method"``: :func:`vbi.methods.run_method` (``what`` the method, e.g. ``ripm``: the
  first-order random-interval perturbation method of Eq 5.48 on the coupled FE model);
  the latter includes ``ripm2``, added for every case that lists ``ripm``: our second-order
  extension (:func:`vbi.uq.hybrid.optimised_bounds` with ``optimiser='vertex', order=2``),
  the extremes over the ``2^m`` interval vertices of the *second-order* perturbation mean and
  std of the random parameters: at each vertex ``mu = W + 1/2 sum_i sigma_i^2 d2W/dx_i^2``
  and ``sigma^2 = sum_i sigma_i^2 (dW/dx_i)^2 + 1/2 sum_ij sigma_i^2 sigma_j^2
  (d2W/dx_i dx_j)^2`` (exact second-order DDM of the Newmark recursion). It differs from RIPM
  in two ways: the interval variables enter exactly (vertices, not the linearised mixed terms
  of Eq 5.48) and the random ones to second order;
* ``kind = "analytic"``: the case with the analytic (sine-mode) beam instead of the FE beam
  (``n_elements`` and ``damping`` removed, same modes, contact and time grid) solved with
  ``what`` = ``decoupled`` (the Chapters 2-4 moving-load model) or ``coupled``.

Outside Snakemake (debugging)::

    python workflow/scripts/chapter5_solve.py config/quick.yaml table5_3 /tmp/out
"""

import argparse
import sys
import time
from pathlib import Path

from wfutil import run_logged, setup_logging


def analytic_copy(case: dict) -> dict:
    """The case on the analytic beam (sine modes, modal damping): no ``n_elements``."""
    out = dict(case)
    bridge = {k: v for k, v in case["bridge"].items() if k not in ("n_elements", "damping")}
    out["bridge"] = bridge
    return out


def solve(case: dict, case_id: str, tasks, outputs: dict, logger) -> None:
    """Run every task and write its Dataset to ``outputs[name]`` (atomic writes)."""
    from vbi.io import write_dataset
    from vbi.methods import run_method

    for name, kind, what in tasks:
        t0 = time.perf_counter()
        if kind == "method":
            ds = run_method(case, what, case_id=case_id)
        elif kind == "analytic":
            ds = run_method(analytic_copy(case), "deterministic", case_id=case_id, solver=what)
            ds.attrs["beam"] = "analytic (sine modes); the case's n_elements removed"
        else:
            raise ValueError(f"unknown task kind {kind!r}")
        write_dataset(ds, outputs[name])
        logger.info("%s: %s (%s %s) -> %s, %.2f s", case_id, name, kind, what, outputs[name],
                    time.perf_counter() - t0)


def _snakemake_main(smk) -> None:
    import vbi

    logger = setup_logging(smk.log[0] if smk.log else None, "chapter5_solve")
    logger.info("vbi %s, case %s", vbi.__version__, smk.params.case_id)
    outputs = {name: smk.output[name] for name, _, _ in smk.params.tasks}
    run_logged(logger, solve, dict(smk.params.case), smk.params.case_id, smk.params.tasks,
               outputs, logger)


def _cli(argv) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config", help="workflow config YAML (e.g. config/quick.yaml)")
    ap.add_argument("case_id")
    ap.add_argument("outdir", type=Path)
    a = ap.parse_args(argv)
    from vbi.config import iter_cases, load_config

    case = next(c for ch, cid, c in iter_cases(load_config(a.config))
                if ch == "chapter5" and cid == a.case_id)
    tasks = [[m, "method", m] for m in case["methods"] if m not in ("hsm", "ripm2")] + [
        ["ripm2", "method", "ripm2"], ["deterministic_decoupled", "analytic", "decoupled"],
        ["deterministic_analytic_coupled", "analytic", "coupled"]]
    outputs = {name: a.outdir / f"{name}.nc" for name, _, _ in tasks}
    solve(case, a.case_id, tasks, outputs, setup_logging(None, "chapter5_solve"))


if "snakemake" in globals():
    _snakemake_main(snakemake)  # noqa: F821
elif __name__ == "__main__":
    _cli(sys.argv[1:])
