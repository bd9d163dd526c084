"""Solve a group of Chapter 3 interval cases in one job (rule ``solve_chapter3_<group>``).

The thesis does not say at which time Tables 3.3-3.10 are evaluated (ERRATA.md), so every
case is bounded at two evaluation times derived from its own nominal (midpoint) response
``W^c(t)`` at ``x``:

* rule (a), ``rule_a_time_s``: the time of the peak of ``W^c`` (LHNPSO also bounds the peak
  deflection ``max_t W`` itself, ``peak=True``: attributes ``peak_lower`` / ``peak_upper``);
* rule (b), ``rule_b_time_s``: the grid time nearest to the first time at which ``W^c`` equals
  the thesis's printed midpoint 6.03800e-3 m (``rule_b_target_m``; the linearly interpolated
  crossing is ``rule_b_crossing_time_s``). The nearest grid time, not the interpolated one,
  so that IAM, the vertex method, LHNPSO and MC are all evaluated at the same instant.

LHNPSO runs one swarm per evaluation time and bound (``times`` = the two rule times, plus any
``times`` the case lists). IAM output also carries the signed log-sensitivities
``elasticity_rule_{a,b}_<name> = (y / W) dW/dy`` of every interval parameter at the two times.

Snakemake: ``params.cases`` ({case id: case section}), ``params.tasks`` ([[case id, method],
...] in the order of ``output``), ``params.rule_b_target``. Outside Snakemake (debugging)::

    python workflow/scripts/chapter3_solve.py config/quick.yaml table3_4 /tmp/out
"""

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np
from wfutil import run_logged, setup_logging, workflow_case


def rule_times(model, target: float) -> dict:
    """Evaluation times of rules (a) and (b) from the nominal response (module docstring)."""
    W = model.response()[0].real
    t = model.time
    k = int(np.argmax(W))
    out = {"rule_a_time_s": float(t[k]), "rule_a_deflection_m": float(W[k]),
           "rule_b_target_m": float(target), "rule_b_time_s": math.nan,
           "rule_b_crossing_time_s": math.nan, "rule_b_deflection_m": math.nan}
    above = np.nonzero(W >= target)[0]
    if above.size:
        i = int(above[0])
        if i == 0:
            tc, j = float(t[0]), 0
        else:
            tc = float(t[i - 1] + (target - W[i - 1]) / (W[i] - W[i - 1]) * (t[i] - t[i - 1]))
            j = i - 1 if abs(t[i - 1] - tc) <= abs(t[i] - tc) else i
        out.update(rule_b_time_s=float(t[j]), rule_b_crossing_time_s=tc,
                   rule_b_deflection_m=float(W[j]))
    return out


def elasticities(model, names, times: dict) -> dict:
    """``(y / W) dW/dy`` at the rule times, exact (the model's complex-step Jacobian)."""
    W = model.response()[0].real
    J = model.jacobian(list(names))[0]
    out = {}
    for rule in ("a", "b"):
        tt = times[f"rule_{rule}_time_s"]
        if not math.isfinite(tt):
            continue
        i = int(np.argmin(np.abs(model.time - tt)))
        for j, n in enumerate(names):
            out[f"elasticity_rule_{rule}_{n}"] = float(J[j, i] * model.nominal[n] / W[i])
    return out


def solve_group(cases: dict, tasks, outputs, target: float, logger) -> None:
    """Run every (case, method) task; ``outputs[i]`` is the path of ``tasks[i]``."""
    from vbi.io import write_dataset
    from vbi.methods import run_method
    from vbi.model import build_model

    info = {}
    for case_id, case in cases.items():
        model = build_model(case)
        rt = rule_times(model, target)
        rt.update(elasticities(model, list(case["interval"]), rt))
        info[case_id] = rt
        logger.info("%s: rule (a) t = %.4g s (W = %.5g m), rule (b) t = %.4g s (crossing "
                    "%.5g s, W = %.5g m)", case_id, rt["rule_a_time_s"],
                    rt["rule_a_deflection_m"], rt["rule_b_time_s"],
                    rt["rule_b_crossing_time_s"], rt["rule_b_deflection_m"])
    for (case_id, method), path in zip(tasks, outputs, strict=True):
        case = dict(cases[case_id])
        rt = info[case_id]
        times = [rt["rule_a_time_s"], rt["rule_b_time_s"]] + list(case.get("times") or [])
        case["times"] = sorted({float(x) for x in times if math.isfinite(x)})
        t0 = time.perf_counter()
        ds = run_method(case, method, case_id=case_id)
        ds.attrs.update({k: v for k, v in rt.items()
                         if method == "iam" or not k.startswith("elasticity_")})
        ds.attrs["evaluation_rules"] = (
            "(a) peak of the nominal response; (b) grid time nearest the first time the "
            "nominal response equals rule_b_target_m (the thesis's printed midpoint)")
        write_dataset(ds, path)
        logger.info("%s: %s -> %s, wall time %.3f s", case_id, method, path,
                    time.perf_counter() - t0)


def _snakemake_main(smk) -> None:
    import vbi

    logger = setup_logging(smk.log[0] if smk.log else None, "chapter3_solve")
    logger.info("vbi %s, cases %s", vbi.__version__, ", ".join(smk.params.cases))
    run_logged(logger, solve_group, {k: dict(v) for k, v in smk.params.cases.items()},
               smk.params.tasks, list(smk.output), float(smk.params.rule_b_target), logger)


def _cli(argv) -> None:
    import re

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config", help="workflow config YAML (e.g. config/quick.yaml)")
    ap.add_argument("group", help="case id without its '_icr<value>' part, e.g. table3_4")
    ap.add_argument("outdir", type=Path)
    ap.add_argument("--target", type=float, default=6.038e-3)
    a = ap.parse_args(argv)
    from vbi.config import iter_cases, load_config

    cases = {cid: workflow_case(c) for ch, cid, c in iter_cases(load_config(a.config))
             if ch == "chapter3" and re.sub(r"_icr[0-9.]+", "", cid, count=1) == a.group}
    tasks = [[c, m] for c in cases for m in cases[c]["methods"]]
    outputs = [a.outdir / c / f"{m}.nc" for c, m in tasks]
    solve_group(cases, tasks, outputs, a.target, setup_logging(None, "chapter3_solve"))


if "snakemake" in globals():
    _snakemake_main(snakemake)  # noqa: F821
elif __name__ == "__main__":
    _cli(sys.argv[1:])
