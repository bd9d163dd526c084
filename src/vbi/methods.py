"""One entry point per method name of SPEC.md: ``run_method(case, method) -> xarray.Dataset``.

Shared by the CLI (``vbi run``) and the workflow scripts, so both write the same Dataset.
"""

from __future__ import annotations

import time as _time
from collections.abc import Mapping

import numpy as np
import xarray as xr

from vbi.io import make_dataset
from vbi.model import build_model
from vbi.uq import mcsm, rvfmm

METHODS = ("deterministic", "mcsm", "rvfmm", "rvfmm2", "iam", "vertex", "lhnpso",
           "mcsm_interval", "rimm", "ripm", "hsm")
IMPLEMENTED = ("deterministic", "mcsm", "rvfmm", "rvfmm2")


def random_std(case: Mapping, model) -> dict[str, float]:
    """``{name: sigma}`` from the case's ``random: {name: {cov}}`` (mean = nominal)."""
    spec = case.get("random") or {}
    return {k: float(v["cov"]) * abs(model.nominal[k]) for k, v in spec.items()}


def run_method(case: Mapping, method: str, *, case_id: str = "case", progress: bool = False,
               solver: str | None = None) -> xr.Dataset:
    """Run ``method`` on one validated case and return its Dataset (SPEC.md "Outputs").

    ``solver`` overrides the case's solver (the workflow uses it for the coupled-vs-decoupled
    comparison). The wall time of the computation is stored in the ``wall_time_s`` attribute.
    """
    if method not in METHODS:
        raise ValueError(f"method: unknown method {method!r}; allowed: {', '.join(METHODS)}")
    if method not in IMPLEMENTED:
        raise NotImplementedError(f"method {method!r} is not implemented in this vbi version")
    case = dict(case)
    if solver is not None:
        case["solver"] = solver
    seed = int(case.get("seed", 0))
    t0 = _time.perf_counter()
    model = build_model(case)
    attrs = {"solver": model.solver, "n_modes": model.beam.n_modes, "dt": model.dt,
             "speed": model.speed, "x": model.x}
    coords = None
    if method == "deterministic":
        F = model.contact_forces()[0]
        data = {"deflection": model.response()[0],
                "contact_force": (("axle", "time"), F)}
        coords = {"axle": np.arange(F.shape[0])}
    else:
        sig = random_std(case, model)
        if not sig:
            raise ValueError(f"random: method {method!r} needs at least one random parameter")
        attrs["random"] = ", ".join(f"{k}:cov={case['random'][k]['cov']}" for k in sig)
        if method == "mcsm":
            n = int((case.get("samples") or {}).get("mc", 10_000))
            r = mcsm(model, sig, n=n, seed=seed, sampler=case.get("sampler", "mc"),
                     progress=progress)
            data = {"mean": r.mean, "std": r.std, "mean_se": r.mean_se, "std_se": r.std_se}
            attrs.update(samples_mc=n, sampler=case.get("sampler", "mc"))
        else:
            r = rvfmm(model, sig, order=2 if method == "rvfmm2" else 1)
            data = {"mean": r.mean, "std": r.std,
                    "sensitivity": (("parameter", "time"), r.gradient)}
            coords = {"parameter": list(r.names)}
    attrs["wall_time_s"] = _time.perf_counter() - t0
    return make_dataset(model.time, data, method=method, case=case_id, case_config=case,
                        seed=seed, extra_attrs=attrs, coords=coords)
