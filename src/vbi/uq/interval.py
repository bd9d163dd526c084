"""Interval methods (thesis Chapter 3): IAM, the vertex method, LHNPSO bounds, interval MC.

An interval parameter ``y^I = [y^c - dy, y^c + dy]`` has midpoint ``y^c`` (the nominal value)
and half-width ``dy = icr * |y^c|`` (Eq 3.1d: the interval change ratio is half-width over
midpoint, which the upper/lower ratios of Tables 4.2/5.3 confirm; ERRATA.md).

* IAM (Eqs 3.4-3.8): first-order Taylor about the midpoint, ``W^c = W(y^c)`` and
  ``dW = sum_j |dW/dy_j| dy_j`` (the absolute value, which Eq 3.6 omits, makes the bounds
  correct for several parameters of either sign of influence).
* vertex: the extremes over the ``2^m`` corners of the box; exact whenever the response is
  monotone in each parameter over the box, which :func:`vertex` checks (sign of the exact
  derivative at every vertex) and reports per time step.
* LHNPSO (Section 3.5.2) bounds of the response at chosen times or of its peak over time.
* MCSM_interval: uniform samples over the box, giving inner bounds (every sample lies inside
  the true range).
"""

from __future__ import annotations

import contextlib
import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from vbi.uq.perturbation import taylor_terms
from vbi.uq.pso import at_times, maximize, minimize


@dataclass
class IntervalResult:
    lower: np.ndarray
    upper: np.ndarray
    midpoint: np.ndarray | None = None
    info: dict = field(default_factory=dict)


def half_widths(model, icr: Mapping[str, float]) -> dict[str, float]:
    """``{name: icr * |nominal|}``."""
    return {k: float(v) * abs(model.nominal[k]) for k, v in icr.items()}


def iam(model, dy: Mapping[str, float], at: Mapping | None = None) -> IntervalResult:
    """Interval analysis method, Eqs 3.4-3.8 (first order, absolute sensitivities)."""
    names = list(dy)
    W, J, _ = taylor_terms(model, names, at)
    Wc, J = W[0].real, J[0]
    w = np.sum(np.abs(J) * np.array([dy[k] for k in names])[:, None], axis=0)
    return IntervalResult(Wc - w, Wc + w, Wc, {"half_width": w, "gradient": J})


def vertices(model, dy: Mapping[str, float]) -> dict[str, np.ndarray]:
    """The ``2^m`` corners of the box as a parameter batch ``{name: (2^m,)}``."""
    names = list(dy)
    signs = np.array(list(itertools.product((-1.0, 1.0), repeat=len(names))))
    return {k: model.nominal[k] + signs[:, i] * dy[k] for i, k in enumerate(names)}


def vertex(model, dy: Mapping[str, float], check_monotone: bool = True) -> IntervalResult:
    """Vertex method; ``info['monotone']`` (per time step) says where it is exact.

    Monotonicity is checked by the sign of the exact derivative with respect to each
    parameter at every vertex: a response whose derivative keeps its sign at all corners of
    the box is taken as monotone (exact for a response linear in the parameter, as the
    decoupled response is in every mass).
    """
    V = vertices(model, dy)
    if check_monotone:
        W, J, _ = taylor_terms(model, list(dy), V)  # J: (2^m, k, nt)
        W = W.real
    else:
        W = model.response(V).real
    info = {"n_vertices": W.shape[0]}
    if check_monotone:
        same = np.all(J >= 0, axis=0) | np.all(J <= 0, axis=0)  # (k, nt)
        info["monotone"] = np.all(same, axis=0)
    return IntervalResult(W.min(0), W.max(0), 0.5 * (W.min(0) + W.max(0)), info)


def mcsm_interval(model, dy: Mapping[str, float], n: int = 10_000, seed: int = 0,
                  batch_size: int = 1000) -> IntervalResult:
    """Uniform Monte Carlo over the box: inner bounds ``min/max`` over the samples.

    The samples are drawn chunk by chunk (sequential draws continue one PCG64 stream, so
    they are bit for bit one draw of ``(n, m)``): memory O(batch_size * nt), flat in ``n``.
    """
    names = list(dy)
    rng = np.random.default_rng([int(seed), 4])
    lo = hi = None
    for i in range(0, n, batch_size):
        u = rng.uniform(-1.0, 1.0, size=(min(batch_size, n - i), len(names)))
        th = {k: model.nominal[k] + u[:, j] * dy[k] for j, k in enumerate(names)}
        W = model.response(th).real
        lo = W.min(0) if lo is None else np.minimum(lo, W.min(0))
        hi = W.max(0) if hi is None else np.maximum(hi, W.max(0))
    return IntervalResult(lo, hi, None, {"n": n})


def _reuse(model):
    """The model's basis-reuse context (:meth:`vbi.model.Model.reuse_bases`: the same
    numbers, each distinct bridge computed once), or a null context."""
    ctx = getattr(model, "reuse_bases", None)
    return ctx() if ctx is not None else contextlib.nullcontext()


def _objective(model, names, lo, span, reduce):
    def f(X):  # X (n_swarms, n_particles, d) in physical units
        ns, npart, d = X.shape
        th = {k: X[..., j].ravel() for j, k in enumerate(names)}
        W = model.response(th).real.reshape(ns, npart, -1)
        return reduce(W)
    return f


def lhnpso_bounds(model, dy: Mapping[str, float], *, times: Sequence[float] | None = None,
                  peak: bool = False, n_particles: int = 50, n_iter: int = 200, seed: int = 0,
                  variant: str = "lhnpso") -> IntervalResult:
    """Lower/upper bounds of the response by LHNPSO (Eq 3.23).

    ``times``: bound the response at each of these times (one swarm per time and bound);
    ``peak=True``: bound the peak deflection ``max_t W(t)`` instead. The convergence history
    of each bound is returned in ``info['history_lower'/'history_upper']``.
    """
    names = list(dy)
    lo = np.array([model.nominal[k] - dy[k] for k in names])
    hi = np.array([model.nominal[k] + dy[k] for k in names])
    kw = dict(n_particles=n_particles, n_iter=n_iter, seed=seed, variant=variant)
    if peak:
        f = _objective(model, names, lo, hi - lo, lambda W: W.max(-1))
        with _reuse(model):  # particles back on a bridge seen before: its basis once
            rmin = minimize(f, lo, hi, **kw)
            rmax = maximize(f, lo, hi, **kw)
    else:
        sub, pos = at_times(model, times)  # the response at these times alone if it can
        ns = pos.size
        f = _objective(sub, names, lo, hi - lo,
                       lambda W: W[np.arange(ns), :, pos] if W.shape[0] == ns else W[..., pos])
        with _reuse(sub):
            rmin = minimize(f, lo, hi, n_swarms=ns, **kw)
            rmax = maximize(f, lo, hi, n_swarms=ns, **kw)
    info = {"history_lower": rmin.history, "history_upper": rmax.history,
            "argmin": rmin.x, "argmax": rmax.x, "names": names,
            "n_evaluations": rmin.n_evaluations + rmax.n_evaluations}
    return IntervalResult(rmin.f, rmax.f, None, info)
