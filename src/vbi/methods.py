"""The METHODS registry: every uncertainty method by name, and ``run_method`` for all of them.

Each :class:`Method` records what the rest of vbi derives from it: the config sections it
needs (``needs``: none, random, interval or both), the sample-size keys it reads, the NetCDF
variables it writes (``outputs``; their units and long names are in :data:`vbi.io.VARIABLES`),
whether its outer loop may be split over workflow jobs (``shardable``: shards are merged
exactly by :func:`merge_shards`), and the function that runs it. The config checks
(:func:`vbi.config.check_method`), ``vbi run --method`` and its help, ``vbi methods`` (the
table in the docs) and the tests read this one table.

``run_method(case, name)`` runs an output name of :mod:`vbi.tasks` (a method, or a method
variant such as ``deterministic_coupled``) on one validated case and returns the Dataset the
CLI and the workflow write.
"""

from __future__ import annotations

import dataclasses
import time as _time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Method", "METHODS", "run_method", "random_std", "interval_halfwidths",
           "merge_shards", "methods_table"]


@dataclass
class Run:
    """What a method's function receives: the case (variants applied), its model, seed,
    shard, options (e.g. ``optimiser``) and the attributes it adds to."""

    case: dict
    model: object
    seed: int
    shard: tuple[int, int]
    progress: bool
    options: dict
    attrs: dict
    raw_model: object = None  #: the model before a case's ``qoi`` wrapped it


@dataclass
class Output:
    """A method's result: variables ``{name: array over time | (dims, array)}``, extra
    coordinates, and the time coordinate when it is not the model's."""

    data: dict
    coords: dict | None = None
    time: np.ndarray | None = None


@dataclass(frozen=True)
class Method:
    name: str
    needs: str  #: "none" | "random" | "interval" | "both"
    outputs: tuple[str, ...]
    run: Callable[[Run], Output] = field(repr=False)
    summary: str = ""
    samples: tuple[str, ...] = ()
    shardable: bool = False
    qoi: str = "optional"  #: "optional" (history or a case's qoi), "required", "ignored"
    limit: bool = False  #: needs the case's ``limit``
    gradients: bool = False  #: needs exact gradients (refused for a piecewise-constant QoI)
    random_road: bool = False  #: samples a random road (``road.random: true``) per sample


def random_std(case: Mapping, model) -> dict[str, float]:
    """``{name: sigma}`` from the case's ``random: {name: {cov}}`` (mean = nominal)."""
    spec = case.get("random") or {}  # sorted: the random streams follow the name order
    return {k: float(spec[k]["cov"]) * abs(model.nominal[k]) for k in sorted(spec)}


def interval_halfwidths(case: Mapping, model) -> dict[str, float]:
    """``{name: icr * |midpoint|}`` from the case's ``interval: {name: {icr}}``."""
    spec = case.get("interval") or {}  # sorted, as random_std
    return {k: float(spec[k]["icr"]) * abs(model.nominal[k]) for k in sorted(spec)}


def _samples(case: Mapping, key: str, default: int) -> int:
    return int((case.get("samples") or {}).get(key, default))


def _describe(r: Run, sig=None, dy=None) -> None:
    if sig is not None:
        r.attrs["random"] = ", ".join(f"{k}:cov={r.case['random'][k]['cov']}" for k in sig)
    if dy is not None:
        r.attrs["interval"] = ", ".join(f"{k}:icr={r.case['interval'][k]['icr']}" for k in dy)


# -- deterministic, random ------------------------------------------------------------------
def static_deflection(model) -> np.ndarray:
    """Quasi-static deflection at the response point under the static axle loads at their
    positions ``v t - offset`` (the reference of the dynamic amplification factor): the
    model's own ``static_response`` where it has one, else the simply supported influence line
    (:func:`vbi.uq.qoi.static_deflection`)."""
    if hasattr(model, "static_response"):
        return np.asarray(model.static_response())[0]
    from vbi.uq.qoi import static_deflection as influence_line

    return np.asarray(influence_line(model))[0]


def _deterministic(r: Run) -> Output:
    """The response (named after the model's quantity; ``deflection`` at one point as the
    thesis), the axle forces on the deck, and the quasi-static response."""
    coords = None
    if getattr(r.model, "quantity", "deflection") != "contact_force":
        if hasattr(r.model, "response_and_contact_forces"):
            W, F = r.model.response_and_contact_forces()
        else:  # a quantity of interest
            W, F = r.model.response(), r.model.contact_forces()
        data = {"deflection": W[0]}
        F = F[0]
        data["contact_force"] = (("axle", "time"), F)
        coords = {"axle": np.arange(F.shape[0])}
    else:
        data = {"deflection": r.model.response()[0]}
    data["static_deflection"] = static_deflection(r.model)
    return Output(data, coords)


def _mcsm(r: Run) -> Output:
    from vbi.uq import mcsm

    sig = random_std(r.case, r.model)
    _describe(r, sig)
    n = _samples(r.case, "mc", 10_000)
    sampler = r.case.get("sampler", "mc")
    res = mcsm(r.model, sig, n=n, seed=r.seed, sampler=sampler, progress=r.progress)
    r.attrs.update(samples_mc=n, sampler=sampler)
    return Output({"mean": res.mean, "std": res.std, "mean_se": res.mean_se,
                   "std_se": res.std_se})


def _rvfmm(order: int):
    def run(r: Run) -> Output:
        from vbi.uq import rvfmm

        sig = random_std(r.case, r.model)
        _describe(r, sig)
        res = rvfmm(r.model, sig, order=order)
        contrib = res.gradient * np.array([sig[k] for k in res.names])[:, None]
        return Output({"mean": res.mean, "std": res.std,
                       "std_contribution": (("parameter", "time"), contrib)},
                      {"parameter": list(res.names)})
    return run


# -- interval -------------------------------------------------------------------------------
def evaluation_times(case: Mapping, model) -> tuple[list[float], dict]:
    """The case's ``times`` resolved on the model's grid: numbers as given; ``peak`` -> the
    time of the nominal response's maximum; ``{reaching: v}`` -> the grid time nearest to the
    first (linearly interpolated) time the nominal response reaches ``v`` (the thesis's
    Tables 3.3-3.10 state no evaluation time: these are the two readings shown). Returns the
    sorted distinct finite times and the attributes recording each rule's result
    (``peak_time_s``, ``peak_value``; ``reaching_target``, ``reaching_time_s``,
    ``reaching_crossing_time_s``, ``reaching_value``)."""
    spec = case.get("times") or []
    rules = [t for t in spec if not isinstance(t, int | float)]
    attrs: dict = {}
    times = [float(t) for t in spec if isinstance(t, int | float)]
    if rules:
        W = model.response()[0].real
        t = model.time
        for rule in rules:
            if rule == "peak":
                k = int(np.argmax(W))
                times.append(float(t[k]))
                attrs.update(peak_time_s=float(t[k]), peak_value=float(W[k]))
                continue
            target = float(rule["reaching"])
            attrs.update(reaching_target=target, reaching_time_s=np.nan,
                         reaching_crossing_time_s=np.nan, reaching_value=np.nan)
            above = np.nonzero(W >= target)[0]
            if above.size:
                i = int(above[0])
                if i == 0:
                    tc, j = float(t[0]), 0
                else:
                    tc = float(t[i - 1] + (target - W[i - 1]) / (W[i] - W[i - 1])
                               * (t[i] - t[i - 1]))
                    j = i - 1 if abs(t[i - 1] - tc) <= abs(t[i] - tc) else i
                times.append(float(t[j]))
                attrs.update(reaching_time_s=float(t[j]), reaching_crossing_time_s=tc,
                             reaching_value=float(W[j]))
        attrs["evaluation_rules"] = (
            "peak: time of the nominal response's maximum; reaching: grid time nearest the "
            "first time the nominal response equals reaching_target (interpolated: "
            "reaching_crossing_time_s)")
    return sorted({x for x in times if np.isfinite(x)}), attrs


def _interval_setup(r: Run):
    dy = interval_halfwidths(r.case, r.model)
    _describe(r, None, dy)
    if r.case.get("times") and any(not isinstance(t, int | float) for t in r.case["times"]):
        times, rule_attrs = evaluation_times(r.case, r.model)
        r.attrs.update(rule_attrs)
        r.case = dict(r.case, times=times)
    return dy


def _iam(r: Run) -> Output:
    from vbi.uq import interval

    dy = _interval_setup(r)
    res = interval.iam(r.model, dy)
    names = sorted(dy)
    J = r.model.jacobian(names)[0].real
    contrib = J * np.array([dy[k] for k in names])[:, None]
    return Output({"midpoint": res.midpoint, "lower": res.lower, "upper": res.upper,
                   "interval_contribution": (("parameter", "time"), contrib)},
                  {"parameter": names})


def _vertex(r: Run) -> Output:
    from vbi.uq import interval

    dy = _interval_setup(r)
    res = interval.vertex(r.model, dy)
    r.attrs["monotone_fraction"] = float(np.mean(res.info["monotone"]))
    return Output({"midpoint": res.midpoint, "lower": res.lower, "upper": res.upper})


def _mcsm_interval(r: Run) -> Output:
    from vbi.uq import interval

    dy = _interval_setup(r)
    n = _samples(r.case, "mc", 10_000)
    res = interval.mcsm_interval(r.model, dy, n=n, seed=r.seed)
    r.attrs["samples_mc"] = n
    return Output({"lower": res.lower, "upper": res.upper})


def _lhnpso(r: Run) -> Output:
    from vbi.uq import interval

    dy = _interval_setup(r)
    model = r.model
    npart, nit = _samples(r.case, "pso_particles", 50), _samples(r.case, "pso_iterations", 200)
    times = r.case.get("times") or list(np.arange(1.0, float(model.time[-1]), 1.0))
    res = interval.lhnpso_bounds(model, dy, times=times, n_particles=npart, n_iter=nit,
                                 seed=r.seed)
    pk = interval.lhnpso_bounds(model, dy, peak=True, n_particles=npart, n_iter=nit,
                                seed=r.seed)
    idx = np.searchsorted(model.time, np.asarray(times, float) - 1e-9)
    r.attrs.update(peak_lower=float(pk.lower[0]), peak_upper=float(pk.upper[0]),
                   pso_particles=npart, pso_iterations=nit,
                   n_evaluations=int(res.info["n_evaluations"] + pk.info["n_evaluations"]))
    return Output({"lower": res.lower, "upper": res.upper,
                   "history_lower": (("iteration", "time"), res.info["history_lower"]),
                   "history_upper": (("iteration", "time"), res.info["history_upper"])},
                  {"iteration": np.arange(nit + 1)}, model.time[idx])


# -- hybrid ---------------------------------------------------------------------------------
_BOUNDS = ("mean_lower", "mean_upper", "std_lower", "std_upper")


def _hybrid_setup(r: Run):
    sig, dy = random_std(r.case, r.model), interval_halfwidths(r.case, r.model)
    _describe(r, sig, dy)
    return sig, dy


def _bounds(res) -> Output:
    return Output({v: getattr(res, v) for v in _BOUNDS})


def _rimm(r: Run) -> Output:
    from vbi.uq import hybrid

    sig, dy = _hybrid_setup(r)
    r.attrs["variance_bounds"] = "exact extremes of the first-order variance over the box"
    return _bounds(hybrid.rimm(r.model, sig, dy))


#: coarse grids tried by the LHNPSO variant of the optimised bounds (s)
_COARSE = (1.0, 0.5, 0.25, 0.2, 0.1, 0.05, 0.02, 0.01, 0.005, 0.002, 0.001)


def _coarse_dt(case: Mapping) -> float:
    """Largest step >= the case's dt whose grid holds every evaluation time: on a smooth road
    the decoupled closed form is exact at every time whatever dt, so a swarm can run on it."""
    dt = float(case["dt"])
    if case.get("road") or case.get("solver", "decoupled") != "decoupled" or not case.get(
            "times"):
        return dt
    from vbi.config import MIN_STEPS_PER_CROSSING

    crossing = case["bridge"]["L"] / case["speed"]
    for c in _COARSE:  # a grid the validation accepts (enough steps per crossing)
        if dt <= c <= crossing / MIN_STEPS_PER_CROSSING and all(
                abs(t / c - round(t / c)) < 1e-9 for t in case["times"]):
            return c
    return dt


def _optimised(order: int):
    def run(r: Run) -> Output:
        from vbi.uq import hybrid

        sig, dy = _hybrid_setup(r)
        if r.options.get("optimiser") == "lhnpso":
            return _optimised_lhnpso(r, sig, dy, order)
        res = hybrid.optimised_bounds(r.model, sig, dy, optimiser="vertex", order=order)
        r.attrs["optimiser"] = (f"vertex enumeration of {('first', 'second')[order - 1]}"
                                "-order inner moments")
        if order == 2:
            r.attrs["perturbation_order"] = 2
        r.attrs["monotone_fraction"] = float(np.mean(res.info["monotone_edges"]))
        return _bounds(res)
    return run


def _optimised_lhnpso(r: Run, sig, dy, order: int) -> Output:
    """LHNPSO over the interval box at the case's ``times``, on the coarsest exact grid
    (:func:`_coarse_dt`), checked there against the vertex bounds on the case's own grid."""
    from vbi.model import build_model
    from vbi.uq import hybrid

    times = [float(t) for t in r.case["times"]]
    dt_c = _coarse_dt(r.case)
    model = build_model(dict(r.case, dt=dt_c))

    def at(time):
        idx = np.array([int(np.argmin(np.abs(time - t))) for t in times])
        if np.max(np.abs(time[idx] - np.asarray(times))) > 1e-9:
            raise ValueError(f"times {times} are not on the grid")
        return idx

    idx, fidx = at(model.time), at(r.model.time)
    fine = hybrid.optimised_bounds(r.model, sig, dy, optimiser="vertex", order=order)
    check = hybrid.optimised_bounds(model, sig, dy, optimiser="vertex", order=order)
    dev = max(float(np.max(np.abs(getattr(check, v)[idx] - getattr(fine, v)[fidx])
                           / np.maximum(np.abs(getattr(fine, v)[fidx]), 1e-300)))
              for v in _BOUNDS)
    if not dev <= 1e-9:
        raise RuntimeError(f"the coarse grid (dt = {dt_c}) does not reproduce the vertex "
                           f"bounds at the evaluation times (max rel. deviation {dev:.2e})")
    npart, nit = _samples(r.case, "pso_particles", 50), _samples(r.case, "pso_iterations", 200)
    res = hybrid.optimised_bounds(model, sig, dy, optimiser="lhnpso", times=times,
                                  n_particles=npart, n_iter=nit, seed=r.seed, order=order)
    r.attrs.update(optimiser="lhnpso", coarse_dt=dt_c, check_max_rel_dev=dev,
                   pso_particles=npart, pso_iterations=nit, order=order,
                   n_evaluations=int(4 * len(times) * npart * (nit + 1)))
    return Output({v: getattr(res, v) for v in _BOUNDS}, None, model.time[idx])


def _hsm(r: Run) -> Output:
    from vbi.uq import hybrid

    sig, dy = _hybrid_setup(r)
    no, ni = _samples(r.case, "hsm_outer", 10_000), _samples(r.case, "hsm_inner", 10_000)
    from vbi.uq.answers import hsm_options

    res = hybrid.hsm(r.model, sig, dy, n_outer=no, n_inner=ni, seed=r.seed, shard=r.shard,
                     progress=r.progress, **hsm_options(r.case.get("samples")))
    r.attrs.update(samples_hsm_outer=no, samples_hsm_inner=ni,
                   shard=f"{r.shard[0]}/{r.shard[1]}",
                   superposition=int(res.info["superposition"]))
    opts = hsm_options(r.case.get("samples"))
    if opts["inner_rule"] == "mc":
        r.attrs.update(_inner_draw_moments(r.case, ni, r.seed))
    else:  # quadrature: the inner "samples" are the rule's nodes
        r.attrs.update(samples_hsm_inner_rule=opts["inner_rule"],
                       samples_hsm_inner_level=opts["inner_level"],
                       samples_hsm_inner=int(res.info["n_inner"]))
    return _bounds(res)


def _inner_draw_moments(case: Mapping, n_inner: int, seed: int) -> dict:
    """Realised mean and std of HSM's inner standard-normal draws per random parameter
    (attributes ``inner_draw_mean_<name>``, ``inner_draw_std_<name>``): a diagnostic of its
    own sampling error (with common random numbers every HSM std is, to first order, the
    exact std times the realised std of its dominant draw column)."""
    from vbi.uq.sampling import standard_normal

    names = sorted(case.get("random") or {})
    z = standard_normal(n_inner, len(names), int(seed))
    out = {}
    for j, k in enumerate(names):
        out[f"inner_draw_mean_{k}"] = float(z[:, j].mean())
        out[f"inner_draw_std_{k}"] = float(z[:, j].std(ddof=1))
    return out


def _answer(name: str):
    """A method of :mod:`vbi.uq.answers` (issue 13: Sobol, reliability, p-box)."""
    def run(r: Run) -> Output:
        from vbi.uq.answers import RUNNERS

        sig = random_std(r.case, r.model)
        dy = interval_halfwidths(r.case, r.model)
        _describe(r, sig, dy or None)
        a = RUNNERS[name](r.raw_model, sig, dy, r.case.get("samples"), r.case.get("qoi"),
                          r.case.get("limit"), r.seed, r.shard)
        r.attrs.update(a.attrs)
        if "limit" in a.attrs:  # in the units of the quantity of interest
            kind = (r.case.get("qoi") or {}).get("kind")
            r.attrs["limit_units"] = {"daf": "1", "time_above": "s"}.get(kind, "m")
        return Output(dict(a.data), dict(a.coords) or None)
    return run


_MC, _PSO, _HSM = ("mc",), ("pso_particles", "pso_iterations"), ("hsm_outer", "hsm_inner")
_SOBOL, _PB = ("sobol", "sobol_bootstrap"), ("pbox_outer", "pbox_inner", "pso_particles",
                                             "pso_iterations")
_IV = ("midpoint", "lower", "upper")

#: name -> Method (config order of the thesis: deterministic, random, interval, hybrid)
METHODS: dict[str, Method] = {m.name: m for m in (
    Method("deterministic", "none", ("deflection", "contact_force", "static_deflection"),
           _deterministic, "the response at the nominal parameters, the contact forces and "
           "the quasi-static response (for the dynamic amplification factor)"),
    Method("mcsm", "random", ("mean", "std", "mean_se", "std_se"), _mcsm,
           "Monte Carlo simulation of the Gaussian parameters (plain, LHS or Sobol) and of a "
           "random road", _MC, random_road=True),
    Method("rvfmm", "random", ("mean", "std", "std_contribution"), _rvfmm(1),
           "random variable functional moment method, first order (thesis Ch. 2)"),
    Method("rvfmm2", "random", ("mean", "std", "std_contribution"), _rvfmm(2),
           "RVFMM, second order (exact moments of the quadratic Taylor polynomial)"),
    Method("iam", "interval", _IV + ("interval_contribution",), _iam,
           "interval analysis, first-order Taylor (thesis Eqs 3.4-3.8)"),
    Method("vertex", "interval", _IV, _vertex, "extremes over the vertices of the box"),
    Method("lhnpso", "interval", ("lower", "upper", "history_lower", "history_upper"),
           _lhnpso, "LHNPSO particle swarm bounds at the evaluation times (Eq 3.22)", _PSO),
    Method("mcsm_interval", "interval", ("lower", "upper"), _mcsm_interval,
           "uniform Monte Carlo over the interval box", _MC),
    Method("rimm", "both", _BOUNDS, _rimm,
           "random interval moment method (thesis Ch. 4, Eqs 4.19-4.38)"),
    Method("ripm", "both", _BOUNDS, _rimm,
           "random interval perturbation method (thesis Ch. 5, Eq 5.48; RIMM's formulas)"),
    Method("rimm_opt", "both", _BOUNDS, _optimised(1),
           "first-order inner moments, bounds optimised over the interval box (vertices; "
           "variant _lhnpso: LHNPSO)", _PSO),
    Method("ripm2", "both", _BOUNDS, _optimised(2),
           "second-order inner moments, bounds over the interval vertices", _PSO),
    Method("hsm", "both", _BOUNDS, _hsm,
           "hybrid simulation: outer interval samples x inner Monte Carlo or quadrature "
           "(hsm_inner_rule); a random road is an inner input", _HSM
           + ("hsm_inner_rule", "hsm_inner_level"), True, random_road=True),
    Method("sobol", "random", ("S1", "ST", "S1_low", "S1_high", "ST_low", "ST_high"),
           _answer("sobol"), "first-order and total Sobol indices, 95 % bootstrap "
           "intervals (Saltelli/Jansen on scrambled Sobol points)", _SOBOL),
    Method("mc_exceedance", "random", ("pf", "pf_se", "beta"), _answer("mc_exceedance"),
           "P(QoI > limit) by Monte Carlo, with its standard error", _MC, limit=True),
    Method("form", "random", ("pf", "beta", "alpha", "design_point"), _answer("form"),
           "first-order reliability: HL-RF on exact gradients, pf = Phi(-beta)",
           qoi="required", limit=True, gradients=True),
    Method("is", "random", ("pf", "pf_se", "beta", "cov"), _answer("is"),
           "importance sampling around the FORM design point", ("is",), qoi="required",
           limit=True, gradients=True),
    Method("subset", "random", ("pf", "pf_se", "beta", "cov"), _answer("subset"),
           "subset simulation (modified Metropolis) for small probabilities", ("subset",),
           qoi="required", limit=True),
    Method("pbox", "both", ("pf_lower", "pf_upper", "pf_lower_se", "pf_upper_se",
                            "cdf_lower", "cdf_upper"), _answer("pbox"),
           "bounds of P(QoI > limit) and of the CDF over the interval box (vertices + "
           "LHNPSO, common random numbers)", _PB, qoi="required", limit=True),
)}
for _name in ("rvfmm", "rvfmm2", "iam", "vertex", "rimm", "ripm", "rimm_opt", "ripm2"):
    METHODS[_name] = dataclasses.replace(METHODS[_name], gradients=True)
METHODS["deterministic"] = dataclasses.replace(METHODS["deterministic"], qoi="ignored")
METHODS["lhnpso"] = dataclasses.replace(METHODS["lhnpso"], qoi="ignored")


def run_method(case: Mapping, method: str, *, case_id: str = "case", progress: bool = False,
               solver: str | None = None, shard: tuple[int, int] = (0, 1),
               command: str | None = None):
    """Run ``method`` (a method or output name of :mod:`vbi.tasks`) on one case and return its
    Dataset (``wall_time_s`` attribute: the computation's wall time).

    ``solver`` overrides the case's solver (same as the ``_coupled``/``_decoupled`` variants
    for ``deterministic``). Before any computation the case (variants applied) is validated
    (:func:`vbi.config.ensure_case`: free for a case validated before) and the method checked
    against it, resources included (:func:`vbi.config.check_method`); a bad input raises
    :class:`vbi.config.ConfigError` (``case.<key>: <rule>``). The Dataset records the case as
    run, seed included, in ``case_json``; ``command`` goes into ``history``.
    """
    from vbi.config import ConfigError, check_method, ensure_case
    from vbi.io import make_dataset
    from vbi.model import build_model
    from vbi.tasks import apply_variants, parse_output

    name, variants = parse_output(method, "method")
    spec = METHODS[name]
    case, options = apply_variants(case, variants)
    if solver is not None:
        case["solver"] = solver
    case.setdefault("seed", 0)  # recorded in case_json: the file alone reruns the same streams
    case = ensure_case(case, where="case")
    seed = int(case["seed"])
    check_method(case, name, key="method", where="case", shards=int(shard[1]))
    t0 = _time.perf_counter()
    model = build_model(case)
    attrs = {"solver": model.solver, "n_modes": model.beam.n_modes, "dt": model.dt,
             "speed": model.speed, "x": model.x}
    if variants:
        attrs["variant"] = "_".join(variants)
    raw = model
    if case.get("qoi") and spec.qoi == "optional":
        from vbi.uq.qoi import make_qoi

        model = make_qoi(model, case["qoi"])
        attrs["qoi"] = model.long_name
    r = Run(dict(case), model, seed, (int(shard[0]), int(shard[1])), progress, options, attrs,
            raw)
    try:
        out = spec.run(r)
    except ConfigError as exc:  # e.g. a Monte Carlo draw outside the range, before evaluating
        raise ConfigError(f"case.{exc.key}" if not exc.key.startswith("case") else exc.key,
                          exc.rule) from None
    t_out = model.time if out.time is None else out.time
    legacy = getattr(raw, "legacy", True)  # the deflection at one point: the thesis's Dataset
    if model is not raw:
        out.data = _outputs_of(model, out.data)
    elif not legacy:
        out.data = {k: _shaped(raw, v, t_out) for k, v in out.data.items()}
    L = float(case["bridge"]["L"]) if "L" in case["bridge"] else sum(case["bridge"]["spans"])
    if legacy or raw.quantity == "deflection":
        _check_result(out.data, name, L)
    attrs["wall_time_s"] = _time.perf_counter() - t0
    if not legacy:
        attrs["quantity"] = raw.quantity
    ds = make_dataset(t_out, out.data, method=name, case=case_id, case_config=case, seed=seed,
                      extra_attrs=attrs, coords=out.coords, command=command)
    if model is not raw:  # statistics of a quantity of interest: its names and units
        return _label_statistics(ds, model, raw.points, 1)
    return ds if legacy else _describe_quantity(ds, raw, name)


def _check_result(data: Mapping, method: str, L: float) -> None:
    """Last resort after the computation, for parameter combinations no input rule foresaw:
    a non-finite value (overflow, 0/0), or a deflection beyond the span (outside linear beam
    theory: e.g. a tyre stiffness of 1e300 on a rough road), is refused, never written."""
    from vbi.config import ConfigError
    from vbi.io import VARIABLES

    for name, val in data.items():
        arr = np.asarray(np.real(val[1] if isinstance(val, tuple) else val))
        if arr.dtype.kind != "f" or (method == "form" and name in ("pf", "beta")):
            continue  # (an unconverged FORM reports NaN, with a warning)
        if not np.all(np.isfinite(arr)):
            raise ConfigError("case", f"{method} produced non-finite values in {name!r} "
                                      "(overflow or 0/0: the parameters are outside what the "
                                      "solver represents); nothing written")
        peak = float(np.max(np.abs(arr))) if arr.size else 0.0
        if L and VARIABLES.get(name, ("", ""))[1] == "m" and peak > L:
            raise ConfigError("case", f"{method}: {name!r} reaches {peak:.3g} m, more than the "
                                      f"span L = {L:g} m: outside linear beam theory (check "
                                      "the road, tyre and bridge parameters); nothing written")


def _outputs_of(model, data: dict) -> dict:
    """Method arrays over a QoI model's outputs: the trailing ``time`` axis becomes the
    model's ``output_dims`` (``()`` for one point, ``("point",)`` for several)."""
    dims_out = tuple(model.output_dims)
    shape = tuple(model.output_shape)
    out = {}
    for name, val in data.items():
        dims, arr = val if isinstance(val, tuple) else (("time",), val)
        arr = np.asarray(arr)
        if dims and dims[-1] == "time":
            dims = tuple(dims[:-1]) + dims_out
            arr = arr.reshape(arr.shape[:-1] + shape)
        out[name] = (dims, arr)
    return out


#: statistics of the response and how their long names begin
_STATISTICS = {"mean": "mean of the", "std": "standard deviation of the",
               "mean_se": "Monte Carlo standard error of the mean of the",
               "std_se": "Monte Carlo standard error of the standard deviation of the",
               "midpoint": "interval midpoint of the", "lower": "lower bound of the",
               "upper": "upper bound of the", "mean_lower": "lower bound of the mean of the",
               "mean_upper": "upper bound of the mean of the",
               "std_lower": "lower bound of the standard deviation of the",
               "std_upper": "upper bound of the standard deviation of the",
               "history_lower": "best lower bound after each optimiser iteration of the",
               "history_upper": "best upper bound after each optimiser iteration of the",
               "std_contribution": "first-order contribution of each random parameter to the "
                                   "standard deviation of the"}
_POINT_COORDS = {"point": ("response point (reactions: support) along the bridge", "m"),
                 "axle": ("axle, <vehicle id>.<k> with k = 1 the front axle", None),
                 "vehicle": ("vehicle id", None)}


def _shaped(model, val, t_out):
    """A flattened ``(..., n_points * n_time)`` output as ``(dims, array)`` over the points
    (point-major, :attr:`vbi.model.Model.output_shape`)."""
    dims, arr = val if isinstance(val, tuple) else (("time",), val)
    arr = np.asarray(arr)
    if dims[-1] != "time" or len(model.output_shape) == 1:
        return (dims, arr) if isinstance(val, tuple) else arr
    n_t = np.size(t_out)
    if arr.shape[-1] == n_t:  # already over time (e.g. the deterministic axle forces)
        return (dims, arr) if isinstance(val, tuple) else arr
    if arr.shape[-1] != model.points.size * n_t:
        raise ValueError("method output: not a response over the points (times chosen with "
                         "several points?)")
    return (dims[:-1] + model.output_dims, arr.reshape(arr.shape[:-1] + (model.points.size,
                                                                            n_t)))


def _describe_quantity(ds, model, method):
    """The quantity's name, units, long names and point coordinate on a Dataset."""
    q = model.quantity
    if len(model.traffic.participants) > 1 or model.time[0] < 0:
        ds["time"].attrs["long_name"] = ("time since the first vehicle's front axle entered the "
                                         "bridge (negative: on the approach)")
    if method == "deterministic" and q != "deflection":
        ds = ds.rename({"deflection": q, "static_deflection": f"static_{q}"})
        ds[f"static_{q}"].attrs.update(long_name=f"quasi-static {model.long_name}",
                                       units=model.units)
    if method == "deterministic":
        ds[q].attrs.update(long_name=model.long_name, units=model.units)
    return _label_statistics(ds, model, model.points, 2)


def _label_statistics(ds, model, points, point_rank: int):
    """Long names and units of the statistics of ``model``'s quantity, and the point
    coordinate when the output has ``point_rank`` dimensions (points first)."""
    for name, head in _STATISTICS.items():
        if name in ds.data_vars:
            ds[name].attrs.update(long_name=f"{head} {model.long_name}", units=model.units)
    if len(model.output_shape) == point_rank:
        dim = model.output_dims[0]
        ds = ds.assign_coords({dim: (dim, points)})
        long_name, units = _POINT_COORDS[dim]
        ds[dim].attrs["long_name"] = long_name
        if units is not None:
            ds[dim].attrs["units"] = units
    return ds


#: attributes that must agree between the shards of one output
_SAME = ("case", "config_sha256", "seed", "samples_hsm_outer", "samples_hsm_inner", "method",
         "vbi_version")


def merge_shards(parts):
    """The Dataset of a shardable method merged from its shard Datasets (any order): HSM's
    bounds are the elementwise min of the lower and max of the upper shard bounds (exact, as
    every shard uses the same inner samples). Checks the shards belong together."""
    from vbi.uq.hybrid import HSMResult, merge_hsm

    parts = sorted(parts, key=lambda p: int(str(p.attrs["shard"]).split("/")[0]))
    idx = [int(str(p.attrs["shard"]).split("/")[0]) for p in parts]
    n = int(str(parts[0].attrs["shard"]).split("/")[1])
    if idx != list(range(n)):
        raise ValueError(f"shards {idx} are not 0..{n - 1} of {n}")
    for p in parts[1:]:
        if not np.array_equal(p["time"].values, parts[0]["time"].values) or any(
                p.attrs.get(k) != parts[0].attrs.get(k) for k in _SAME):
            raise ValueError("shards of different cases or settings cannot be merged")
    if parts[0].attrs["method"] != "hsm":
        raise ValueError(f"no merge rule for method {parts[0].attrs['method']!r}")
    merged = merge_hsm(HSMResult(*(p[v].values for v in _BOUNDS)) for p in parts)
    ds = parts[0].copy(deep=True)
    for v in _BOUNDS:
        ds[v].values[:] = getattr(merged, v)
    ds.attrs["shard"] = f"merged {n}"
    ds.attrs["wall_time_s"] = float(sum(float(p.attrs["wall_time_s"]) for p in parts))
    ds.attrs["wall_time_note"] = f"sum over {n} shard jobs"
    return ds


def methods_table() -> str:
    """The registry as a Markdown table (``vbi methods``; the README's method reference)."""
    rows = ["| method | needs | variables | sample keys | shardable | what it is |",
            "|---|---|---|---|---|---|"]
    for m in METHODS.values():
        rows.append(f"| `{m.name}` | {m.needs} | {', '.join(f'`{v}`' for v in m.outputs)} | "
                    f"{', '.join(f'`{s}`' for s in m.samples) or '-'} | "
                    f"{'yes' if m.shardable else 'no'} | {m.summary} |")
    return "\n".join(rows) + "\n"
