"""LHNPSO-optimised bounds of the first-order inner moments at the table times of one Chapter 4
case (rule ``chapter4_optimised``), to show that an optimiser agrees with the vertex
enumeration of ``rimm_opt``.

:func:`vbi.uq.hybrid.optimised_bounds` with ``optimiser='lhnpso'`` runs one swarm per time and
bound (mean / std, lower / upper) over the interval box; each particle costs a full response
history and its Jacobian in the random parameters. On a smooth road the decoupled closed form
is exact at every time point whatever ``dt`` (:mod:`vbi.solvers.decoupled`), so the swarms
run on the coarsest grid that contains the table times (``coarse_dt`` attribute) instead of
the case's ``dt``: the same numbers at those times for a fraction of the cost. The job checks
that: the vertex bounds on the coarse grid must equal the case's ``rimm_opt.nc`` at the
table times to 1e-9 (relative); ``check_max_rel_dev`` records the deviation.

Outside Snakemake::

    python workflow/scripts/chapter4_optimised.py config/quick.yaml table4_2 RIMM_OPT.nc OUT.nc
"""

import sys
import time

import numpy as np
from wfutil import run_logged, setup_logging, workflow_case

VARS = ("mean_lower", "mean_upper", "std_lower", "std_upper")
CANDIDATES = (1.0, 0.5, 0.25, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001)


def coarse_dt(case: dict) -> float:
    """Largest step >= the case's dt whose grid holds every table time (smooth road only)."""
    dt = float(case["dt"])
    if case.get("road"):
        return dt
    crossing = case["bridge"]["L"] / case["speed"]
    for c in CANDIDATES:
        if dt <= c < crossing and all(abs(t / c - round(t / c)) < 1e-9 for t in case["times"]):
            return c
    return dt


def _idx(time, times):
    idx = np.array([int(np.argmin(np.abs(time - t))) for t in times])
    if np.max(np.abs(time[idx] - np.asarray(times))) > 1e-9:
        raise ValueError(f"times {times} are not on the grid")
    return idx


def optimise(case: dict, case_id: str, rimm_opt_path, out_path, logger) -> None:
    from vbi.io import make_dataset, read_dataset, write_dataset
    from vbi.methods import interval_halfwidths, random_std
    from vbi.model import build_model
    from vbi.uq.hybrid import optimised_bounds

    t0 = time.perf_counter()
    times = [float(t) for t in case["times"]]
    dt_c = coarse_dt(case)
    coarse = dict(case, dt=dt_c)
    model = build_model(coarse)
    sig, dy = random_std(coarse, model), interval_halfwidths(coarse, model)
    idx = _idx(model.time, times)
    fine = read_dataset(rimm_opt_path)
    fidx = _idx(fine["time"].values, times)
    check = optimised_bounds(model, sig, dy, optimiser="vertex")
    dev = max(float(np.max(np.abs(getattr(check, v)[idx] - fine[v].values[fidx])
                           / np.maximum(np.abs(fine[v].values[fidx]), 1e-300))) for v in VARS)
    logger.info("%s: coarse dt %g s (case dt %g s), vertex check max rel. deviation %.2e",
                case_id, dt_c, case["dt"], dev)
    if not dev <= 1e-9:
        raise RuntimeError(f"{case_id}: the coarse grid (dt = {dt_c}) does not reproduce "
                           f"rimm_opt at the table times (max rel. deviation {dev:.2e})")
    npart = int(case["samples"].get("pso_particles", 50))
    nit = int(case["samples"].get("pso_iterations", 200))
    seed = int(case.get("seed", 0))
    r = optimised_bounds(model, sig, dy, optimiser="lhnpso", times=times, n_particles=npart,
                         n_iter=nit, seed=seed)
    attrs = {"solver": model.solver, "n_modes": model.beam.n_modes, "dt": float(case["dt"]),
             "speed": model.speed, "x": model.x, "optimiser": "lhnpso",
             "coarse_dt": dt_c, "check_max_rel_dev": dev, "pso_particles": npart,
             "pso_iterations": nit, "order": 1,
             "random": ", ".join(f"{k}:cov={case['random'][k]['cov']}" for k in sig),
             "interval": ", ".join(f"{k}:icr={case['interval'][k]['icr']}" for k in dy),
             "n_evaluations": int(4 * len(times) * npart * (nit + 1)),
             "wall_time_s": time.perf_counter() - t0}
    ds = make_dataset(model.time[idx], {v: getattr(r, v) for v in VARS}, method="rimm_opt",
                      case=case_id, case_config=case, seed=seed, extra_attrs=attrs)
    write_dataset(ds, out_path)
    logger.info("%s: LHNPSO %d x %d at %d times -> %s, %.2f s", case_id, npart, nit,
                len(times), out_path, attrs["wall_time_s"])


def _snakemake_main(smk) -> None:
    logger = setup_logging(smk.log[0] if smk.log else None, "chapter4_optimised")
    run_logged(logger, optimise, dict(smk.params.case), smk.params.case_id,
               smk.input.rimm_opt, smk.output[0], logger)


def _cli(argv) -> None:
    from vbi.config import iter_cases, load_config

    config, case_id, rimm_opt, out = argv
    case = next(workflow_case(c) for ch, cid, c in iter_cases(load_config(config))
                if ch == "chapter4" and cid == case_id)
    optimise(case, case_id, rimm_opt, out, setup_logging(None, "chapter4_optimised"))


if "snakemake" in globals():
    _snakemake_main(snakemake)  # noqa: F821
elif __name__ == "__main__":
    _cli(sys.argv[1:])
