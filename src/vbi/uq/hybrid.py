"""Hybrid random-interval methods (thesis Chapter 4, Section 5.2): RIMM/RIPM, optimised bounds,
and the hybrid simulation method (HSM).

Random parameters ``x_i ~ N(mu_i, sigma_i^2)`` (independent) and interval parameters
``y_j in [y_j^c - dy_j, y_j^c + dy_j]``.

RIMM / RIPM (Eqs 4.2-4.4, 4.19-4.38, 5.48), first order in the random variables with the mixed
second-order terms of Eq 4.2, written in the interval increments ``delta_j in [-dy_j, dy_j]``:

    mu(delta)      = W + sum_j (dW/dy_j) delta_j                                   (Eq 4.3)
    sigma^2(delta) = sum_i sigma_i^2 (dW/dx_i + sum_j d2W/(dx_i dy_j) delta_j)^2   (Eq 4.4)

The mean is linear in ``delta``: its bounds are ``W -+ sum_j |dW/dy_j| dy_j`` (Eqs 4.35-4.36 with
the absolute values taken per parameter). The variance is a convex quadratic in ``delta``:

* ``bounds='exact'`` (default): its maximum over the box is at a vertex (convexity), found by
  enumerating the ``2^m`` vertices; its minimum is the box-constrained least-squares problem
  ``min ||A delta + b||^2``, solved exactly by enumerating the ``3^m`` KKT faces (each variable
  at its lower bound, upper bound, or free) per time step;
* ``bounds='interval'``: interval arithmetic term by term (Eqs 4.37-4.38 with the absolute
  values): ``(|c_i| -+ r_i)^2`` with ``r_i = sum_j |d2W/dx_i dy_j| dy_j``; conservative (wider)
  because each term takes its own worst case.

Optimised bounds (beyond the thesis, its Section 4.6 future work): the extremes over the
interval box of the mean and std of the response *at each interval point* (inner moments by
first- or second-order perturbation, or inner Monte Carlo), found by vertex enumeration (exact
when the moments are monotone in each interval variable) or by LHNPSO.

HSM (Section 4.5): outer samples of the interval variables (the ``2^m`` vertices first, then
uniform interior points) x inner Monte Carlo of the random ones; the bounds are the min/max of
the outer samples' inner mean and std. The inner samples are the same for every outer sample
(common random numbers), and for a model that is linear in load coefficients depending only
on the interval variables (the decoupled solver with vehicle masses interval and bridge
parameters random) the nested simulation is evaluated by superposition: with the inner basis
``B_k`` (unit responses of inner sample ``k``) and outer coefficients ``c``,
``W_ok = c_o . B_k`` so the inner sample mean and variance of outer sample ``o`` are exactly
``c_o . mean_k(B_k)`` and ``c_o^T cov_k(B_k) c_o``: the same numbers a brute-force double loop
gives (``fast=False`` runs that loop; the tests compare them), at O((n_outer + n_inner) nt)
cost. Shards split the outer samples; merging is a min/max, hence exact.

Fast inner loop (beyond the thesis): ``inner_rule='gauss_hermite'`` or ``'smolyak'`` replaces
the inner Monte Carlo by a quadrature in the Gaussian parameters (:mod:`vbi.uq.quadrature`),
so that each outer sample costs ``k^d`` (tensor) or fewer (sparse, for larger ``d``) runs
instead of thousands; the response is smooth in the bridge parameters, so a few nodes per
parameter integrate its mean and variance to far below the Monte Carlo error. The inner mean
and variance are then the quadrature's (no ``n/(n-1)`` factor). The Monte Carlo rule stays the
default and gives the same numbers as before.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from vbi.uq.moments import StreamingMoments
from vbi.uq.perturbation import taylor_terms


@dataclass
class HybridResult:
    mean_lower: np.ndarray
    mean_upper: np.ndarray
    std_lower: np.ndarray
    std_upper: np.ndarray
    info: dict = field(default_factory=dict)


def _signs(m: int) -> np.ndarray:
    return np.array(list(itertools.product((-1.0, 1.0), repeat=m)))


def perturbation_terms(model, random_std: Mapping[str, float], dy: Mapping[str, float],
                       at: Mapping | None = None):
    """``W``, ``dW/dx`` (k_r, nt), ``dW/dy`` (k_i, nt), ``d2W/dx dy`` (k_r, k_i, nt) at ``at``.

    When the model is linear in load coefficients ``c(y)`` with a basis ``B(x)``
    (:func:`_linear_split`), ``W = c . B`` gives every term exactly from complex-step
    derivatives of ``B`` and ``c`` alone: ``dW/dx_i = c . dB/dx_i``, ``dW/dy_j = dc/dy_j . B``
    and ``d2W/dx_i dy_j = dc/dy_j . dB/dx_i``. Otherwise the model's jacobian and hessian.
    """
    rn, yn = list(random_std), list(dy)
    if at is None and _linear_split(model, random_std, dy):
        sp = superposition(model)
        B0 = sp.basis()[0]  # (n_c, nt)
        c0 = sp.coefficients()[0]  # (n_c,)
        dB = (sp.basis_jacobian(rn) if hasattr(sp, "basis_jacobian")
              else _complex_step(sp.basis, model, rn))[:, 0]  # (k_r, n_c, nt)
        dc = _complex_step(sp.coefficients, model, yn)[:, 0]  # (k_i, n_c)
        W = c0 @ B0
        return (W, np.einsum("c,ict->it", c0, dB), dc @ B0,
                np.einsum("jc,ict->ijt", dc, dB))
    names = rn + yn
    W, J, H = taylor_terms(model, names, at, [(a, b) for a in rn for b in yn])
    kr = len(rn)
    J = J[0]
    return W[0].real, J[:kr], J[kr:], H[0].reshape((kr, len(yn)) + H.shape[2:])


def _complex_step(fun, model, names, h_rel=1e-30):
    """d fun(theta) / d theta_k at the nominal point for each name: ``(k, ...)``."""
    # (the analytic superposition's basis and coefficients take complex input; the coupled
    # FE basis does not and brings its own ``basis_jacobian``)
    out = []
    for k in names:
        h = h_rel * max(abs(model.nominal[k]), 1e-300)
        out.append(np.imag(fun({k: np.array([model.nominal[k] + 1j * h])})) / h)
    return np.stack(out)


def _min_box_lsq(A, b, lo, hi):
    """min ||A d + b||^2 over lo <= d <= hi, for A (nt, n, m), b (nt, n); exact by KKT face
    enumeration (every variable at a bound or free), vectorised over the leading axis."""
    nt, n, m = A.shape
    best = np.full(nt, np.inf)
    for state in itertools.product((0, 1, 2), repeat=m):  # 0 free, 1 lower, 2 upper
        state = np.array(state)
        d = np.zeros((nt, m))
        fixed = state > 0
        d[:, state == 1] = lo[state == 1]
        d[:, state == 2] = hi[state == 2]
        free = ~fixed
        if free.any():
            Af = A[:, :, free]
            rhs = -(b + np.einsum("tnm,tm->tn", A[:, :, fixed], d[:, fixed]))
            sol = np.linalg.lstsq(Af[0], rhs[0], rcond=None)[0] if nt == 1 else None
            if sol is None:
                G = np.einsum("tnf,tng->tfg", Af, Af)
                r = np.einsum("tnf,tn->tf", Af, rhs)
                G = G + 1e-300 * np.eye(G.shape[-1])
                try:
                    sol = np.linalg.solve(G, r[..., None])[..., 0]
                except np.linalg.LinAlgError:
                    sol = np.einsum("tfg,tg->tf", np.linalg.pinv(G), r)
            d[:, free] = sol
            ok = np.all((d[:, free] >= lo[free] - 1e-12 * (1 + abs(lo[free])))
                        & (d[:, free] <= hi[free] + 1e-12 * (1 + abs(hi[free]))), axis=1)
        else:
            ok = np.ones(nt, bool)
        val = np.sum((np.einsum("tnm,tm->tn", A, d) + b) ** 2, axis=1)
        best = np.where(ok & (val < best), val, best)
    return best


def rimm(model, random_std: Mapping[str, float], dy: Mapping[str, float], *,
         bounds: str = "exact", at: Mapping | None = None) -> HybridResult:
    """RIMM (analytic model) / RIPM (FE model) bounds of the mean and std; module docstring."""
    if bounds not in ("exact", "interval"):
        raise ValueError(f"bounds must be 'exact' or 'interval', got {bounds!r}")
    W, gx, gy, Hxy = perturbation_terms(model, random_std, dy, at)
    sig = np.array([float(random_std[k]) for k in random_std])
    d = np.array([float(dy[k]) for k in dy])
    mw = np.sum(np.abs(gy) * d[:, None], axis=0)
    info = {"midpoint_mean": W, "bounds": bounds}
    if bounds == "interval":
        c = np.abs(gx)  # (kr, nt)
        r = np.sum(np.abs(Hxy) * d[None, :, None], axis=1)
        vlo = np.sum(sig[:, None] ** 2 * np.maximum(c - r, 0.0) ** 2, axis=0)
        vhi = np.sum(sig[:, None] ** 2 * (c + r) ** 2, axis=0)
    else:
        # sigma^2(delta) = || A delta + b ||^2, A_ij = sigma_i H_ij, b_i = sigma_i g_i
        A = (sig[:, None, None] * Hxy).transpose(2, 0, 1)  # (nt, kr, ki)
        b = (sig[:, None] * gx).T  # (nt, kr)
        V = _signs(d.size) * d  # (2^m, ki)
        vals = np.sum((np.einsum("tij,vj->vti", A, V) + b) ** 2, axis=2)  # (2^m, nt)
        vhi = vals.max(0)
        vlo = _min_box_lsq(A, b, -d, d)
    return HybridResult(W - mw, W + mw, np.sqrt(vlo), np.sqrt(vhi), info)


def interval_points(model, dy: Mapping[str, float], n: int, seed: int,
                    include_vertices: bool = True) -> dict[str, np.ndarray]:
    """Outer samples: the ``2^m`` vertices (if asked) followed by uniform interior points,
    ``n`` in all (at least the vertices)."""
    names = list(dy)
    m = len(names)
    d = np.array([dy[k] for k in names])
    parts = []
    if include_vertices:
        parts.append(_signs(m))
    n_int = max(n - (2**m if include_vertices else 0), 0)
    rng = np.random.default_rng([int(seed), 5])
    parts.append(rng.uniform(-1.0, 1.0, size=(n_int, m)))
    u = np.concatenate(parts)[: max(n, 2**m if include_vertices else 0)]
    return {k: model.nominal[k] + u[:, j] * d[j] for j, k in enumerate(names)}


def inner_moments(model, random_std: Mapping[str, float], y: Mapping[str, np.ndarray],
                  order: int = 1):
    """Perturbation mean/std of the random response at each interval point ``y`` (batch):
    ``(n_y, nt)`` each. First order: ``W(y)`` and ``sum_i sigma_i^2 (dW/dx_i(y))^2``."""
    names = list(random_std)
    sig = np.array([float(random_std[k]) for k in names])[None, :, None]
    W, J, H = taylor_terms(model, names, y, order == 2)
    W = W.real
    var = np.sum((J * sig) ** 2, axis=1)
    if order == 2:
        s2 = sig[0, :, 0] ** 2
        W = W + 0.5 * np.einsum("yiit,i->yt", H, s2)
        var = var + 0.5 * np.einsum("yijt,i,j->yt", H**2, s2, s2)
    return W, np.sqrt(var)


def optimised_bounds(model, random_std: Mapping[str, float], dy: Mapping[str, float], *,
                     optimiser: str = "vertex", order: int = 1, times=None,
                     n_particles: int = 50, n_iter: int = 200, seed: int = 0) -> HybridResult:
    """Extremes over the interval box of the inner (perturbation) mean and std.

    ``optimiser='vertex'``: the ``2^m`` vertices (exact when the inner moments are monotone in
    each interval variable; ``info['monotone']`` reports it per time step from the signs of
    finite differences along the box edges). ``optimiser='lhnpso'``: one swarm per time in
    ``times`` and per bound (mean/std, lower/upper), results at those times only.
    """
    names = list(dy)
    if optimiser == "vertex":
        V = {k: model.nominal[k] + _signs(len(names))[:, j] * dy[k] for j, k in enumerate(names)}
        mu, sd = inner_moments(model, random_std, V, order)
        # monotone along every edge of the box <=> extremes at vertices (sufficient check)
        s = _signs(len(names))
        mono = np.ones(mu.shape[1], bool)
        for j in range(len(names)):
            lo_idx = np.where(s[:, j] < 0)[0]
            hi_idx = [int(np.where(np.all(s == np.where(np.arange(len(names)) == j, 1.0,
                                                         s[i]), axis=1))[0][0]) for i in lo_idx]
            for q in (mu, sd):
                dq = q[hi_idx] - q[lo_idx]
                mono &= np.all(dq >= 0, axis=0) | np.all(dq <= 0, axis=0)
        return HybridResult(mu.min(0), mu.max(0), sd.min(0), sd.max(0),
                            {"optimiser": "vertex", "monotone_edges": mono})
    if optimiser != "lhnpso":
        raise ValueError(f"optimiser must be 'vertex' or 'lhnpso', got {optimiser!r}")
    from vbi.uq.pso import at_times, maximize, minimize

    idx = np.searchsorted(model.time, np.asarray(times, float) - 1e-9)
    sub, pos = at_times(model, times)  # the moments at these times alone where it can
    lo = np.array([model.nominal[k] - dy[k] for k in names])
    hi = np.array([model.nominal[k] + dy[k] for k in names])
    out = {}
    for q_i, q in enumerate(("mean", "std")):
        def f(X, q_i=q_i):
            ns, npart, _ = X.shape
            y = {k: X[..., j].ravel() for j, k in enumerate(names)}
            mom = inner_moments(sub, random_std, y, order)[q_i].reshape(ns, npart, -1)
            return mom[np.arange(ns), :, pos]
        kw = dict(n_particles=n_particles, n_iter=n_iter, n_swarms=idx.size, seed=seed)
        out[q] = (minimize(f, lo, hi, **kw), maximize(f, lo, hi, **kw))
    return HybridResult(out["mean"][0].f, out["mean"][1].f, out["std"][0].f, out["std"][1].f,
                        {"optimiser": "lhnpso", "times": model.time[idx],
                         "history": {q: (r[0].history, r[1].history) for q, r in out.items()}})


@dataclass
class HSMResult(HybridResult):
    outer_mean: np.ndarray | None = None  # (n_outer, nt) inner mean of each outer sample
    outer_std: np.ndarray | None = None


class _LegacySuperposition:
    """``model.superposition`` for a model that only has the older names
    (``load_coefficients`` / ``load_basis`` / ``basis_parameters``)."""

    def __init__(self, model):
        self.parameters = tuple(model.basis_parameters)
        self.coefficients = model.load_coefficients
        self.basis = model.load_basis


_MISSING = object()


def superposition(model):
    """The model's superposition object (``parameters``, ``coefficients(theta)``,
    ``basis(theta)``) or ``None``: ``model.superposition`` where the model has that attribute,
    else the decoupled model's ``load_coefficients`` / ``load_basis``."""
    sp = getattr(model, "superposition", _MISSING)
    if sp is not _MISSING:
        return sp
    if getattr(model, "solver", None) == "decoupled" and hasattr(model, "load_basis"):
        return _LegacySuperposition(model)
    return None


def _linear_split(model, random_std, dy) -> bool:
    """True if the model is linear in load coefficients that depend only on the interval
    variables, with a basis that depends only on the random ones (superposition applies)."""
    sp = superposition(model)
    if sp is None:
        return False
    basis = set(sp.parameters)
    return set(random_std) <= basis and not (set(dy) & basis)


def _outer_chunks(model, dy: Mapping[str, float], n: int, seed: int, lo: int, hi: int,
                  chunk: int):
    """Rows ``[lo, hi)`` of :func:`interval_points` (vertices included), in chunks of at most
    ``chunk`` rows starting at ``lo``, without holding all ``n`` rows: the interior points are
    drawn from the same stream in sequential pieces (a float64 uniform takes one 64-bit draw,
    so the pieces are bit-identical to one large draw; the tests check it)."""
    names = list(dy)
    m = len(names)
    d = np.array([dy[k] for k in names])
    nv = 2**m
    n_all = max(n, nv)
    hi = min(hi, n_all)
    rng = np.random.default_rng([int(seed), 5])
    drawn = 0  # interior rows drawn so far
    for r0 in range(lo, hi, chunk):
        r1 = min(r0 + chunk, hi)
        parts = []
        if r0 < nv:
            parts.append(_signs(m)[r0:min(r1, nv)])
        i0, i1 = max(r0 - nv, 0), r1 - nv  # interior rows wanted
        if i1 > i0:
            while drawn < i0:  # skip rows of earlier shards, piece by piece
                step = min(chunk, i0 - drawn)
                rng.uniform(-1.0, 1.0, size=(step, m))
                drawn += step
            parts.append(rng.uniform(-1.0, 1.0, size=(i1 - i0, m)))
            drawn = i1
        u = np.concatenate(parts)
        yield {k: model.nominal[k] + u[:, j] * d[j] for j, k in enumerate(names)}


def _normal_chunks(n: int, d: int, seed: int, chunk: int):
    """:func:`vbi.uq.sampling.standard_normal` ``(n, d)`` (sampler ``mc``) in sequential
    pieces of ``chunk`` rows (bit-identical to one draw: the tests check it)."""
    rng = np.random.default_rng([int(seed), 2])
    for k0 in range(0, n, chunk):
        yield rng.standard_normal((min(chunk, n - k0), d))


class _Inner:
    """The inner "samples" of the HSM: Monte Carlo draws (equal weights, unbiased variance)
    or quadrature nodes with weights (:mod:`vbi.uq.quadrature`). ``chunks(size)`` yields
    ``(theta, weights or None)`` pieces in a fixed order."""

    def __init__(self, model, random_std, n_inner, seed, rule, level):
        self.names = list(random_std)
        self.mu = {k: model.nominal[k] for k in self.names}
        self.sig = dict(random_std)
        self.rule = rule
        self.seed = seed
        self.random_road = bool(getattr(model, "random_road", False))
        if self.random_road and rule != "mc":
            raise ValueError("samples.hsm_inner_rule: a random road (road.random: true) needs "
                             "the Monte Carlo inner loop (a quadrature rule integrates over "
                             "the Gaussian parameters only)")
        if rule == "mc":
            self.n = int(n_inner)
            self.Z = self.w = None
        else:
            from vbi.uq.quadrature import inner_rule

            if level is None:
                raise ValueError("samples.hsm_inner_level: required with hsm_inner_rule "
                                 f"{rule}")
            self.Z, self.w = inner_rule(rule, len(self.names), int(level))
            self.n = self.w.size

    def chunks(self, size: int):
        if self.rule == "mc":
            from vbi.uq.sampling import road_seeds

            lo = 0
            for z in _normal_chunks(self.n, len(self.names), self.seed, size):
                theta = {k: self.mu[k] + self.sig[k] * z[:, j] for j, k in enumerate(self.names)}
                if self.random_road:  # each inner sample its own road, the same at every
                    theta["road_seed"] = road_seeds(self.seed, lo, lo + z.shape[0])  # outer
                lo += z.shape[0]
                yield theta, None
        else:
            for k0 in range(0, self.n, size):
                z = self.Z[k0:k0 + size]
                yield ({k: self.mu[k] + self.sig[k] * z[:, j] for j, k in enumerate(self.names)},
                       self.w[k0:k0 + size])


class _WeightedMoments:
    """Weighted mean and variance ``sum w (y - mean)^2`` (weights summing to one, possibly
    negative: Smolyak), accumulated about a shift; the variance is clipped at zero."""

    def __init__(self, shift):
        self.shift = np.asarray(shift, float)
        self.sw = 0.0
        self.s1 = np.zeros_like(self.shift)
        self.s2 = np.zeros_like(self.shift)

    def update(self, y, w):  # y (b, ...), w (b,)
        d = np.asarray(y, float) - self.shift
        self.sw += float(w.sum())
        self.s1 += np.tensordot(w, d, axes=1)
        self.s2 += np.tensordot(w, d * d, axes=1)

    @property
    def mean(self):
        return self.shift + self.s1 / self.sw

    @property
    def std(self):
        m = self.s1 / self.sw
        return np.sqrt(np.maximum(self.s2 / self.sw - m * m, 0.0))


def hsm(model, random_std: Mapping[str, float], dy: Mapping[str, float], *,
        n_outer: int = 10_000, n_inner: int = 10_000, seed: int = 0,
        shard: tuple[int, int] = (0, 1), batch_size: int = 1000, fast: bool | None = None,
        keep_outer: bool = False, progress: bool = False, inner_rule: str = "mc",
        inner_level: int | None = None, nested_batch: int | None = None) -> HSMResult:
    """Hybrid simulation: outer interval samples x inner expectations (module docstring).

    ``shard=(i, n)`` computes the i-th of n contiguous slices of the outer samples; the inner
    samples are the same in every shard, so merging shards (:func:`merge_hsm`) is exact.
    ``fast=None`` uses superposition when it applies (:func:`_linear_split`), else the
    brute-force double loop.

    Inner rule: ``inner_rule='mc'`` (default), ``n_inner`` Monte Carlo draws (stream 2 of the
    seed), unbiased sample variance; ``'gauss_hermite'`` or ``'smolyak'`` with
    ``inner_level=k`` (:mod:`vbi.uq.quadrature`): the inner mean and variance are the
    quadrature's ``sum_q w_q W_q`` and ``sum_q w_q (W_q - mean)^2`` (``n_inner`` is ignored).
    Every outer sample sees the same inner points (common random numbers / common nodes).

    Memory does not grow with ``n_outer`` or ``n_inner``: the outer samples are generated and
    reduced in chunks of ``batch_size`` (running min/max), the inner draws are generated in
    chunks; ``keep_outer=True`` (opt-in) keeps the ``(n_outer, nt)`` inner moments. The nested
    loop calls the model on ``nested_batch`` samples at a time (inner draws x outer samples;
    default :data:`vbi.limits.NESTED_BATCH`).
    """
    nv = 2 ** len(dy)
    n_all = max(int(n_outer), nv)
    i, n_sh = shard
    lo_o, hi_o = (n_all * i) // n_sh, (n_all * (i + 1)) // n_sh
    no = hi_o - lo_o
    inner = _Inner(model, random_std, n_inner, seed, inner_rule, inner_level)
    ni = inner.n
    use_fast = _linear_split(model, random_std, dy) if fast is None else fast
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=ni if use_fast else ni * no, desc="HSM", leave=False)
    bounds = None
    kept = ([], [])

    def reduce(mu, sd):
        nonlocal bounds
        if bounds is None:
            bounds = [np.full(mu.shape[1:], np.inf), np.full(mu.shape[1:], -np.inf)] * 2
        for j, (q, f) in enumerate(((mu, np.minimum), (mu, np.maximum),
                                    (sd, np.minimum), (sd, np.maximum))):
            bounds[j] = f(bounds[j], q.min(0) if f is np.minimum else q.max(0))
        if keep_outer:
            kept[0].append(mu)
            kept[1].append(sd)

    if use_fast:
        sp = superposition(model)
        B0 = sp.basis()[0]  # (n_c, nt): shift (nominal basis)
        n_c, nt = B0.shape
        s1 = np.zeros((n_c, nt))
        s2 = np.zeros((n_c, n_c, nt))
        sw = 0.0
        for th, w in inner.chunks(batch_size):
            b = next(iter(th.values())).size
            Bk = np.broadcast_to(sp.basis(th) - B0, (b, n_c, nt))
            if w is None:
                s1 += Bk.sum(0)
                s2 += np.einsum("bct,bdt->cdt", Bk, Bk)
            else:
                sw += float(w.sum())
                s1 += np.einsum("b,bct->ct", w, Bk)
                s2 += np.einsum("b,bct,bdt->cdt", w, Bk, Bk)
            if bar is not None:
                bar.update(b)
        if inner.rule == "mc":
            mB = s1 / ni
            cov = (s2 - ni * mB[:, None] * mB[None]) / (ni - 1)
        else:
            mB = s1 / sw
            cov = s2 / sw - mB[:, None] * mB[None]
        mean_B = B0 + mB
        # reduce over the outer samples in chunks: memory O(chunk * nt)
        cov2 = cov.reshape(n_c * n_c, nt)
        for y in _outer_chunks(model, dy, n_outer, seed, lo_o, hi_o, batch_size):
            Co = sp.coefficients(y)  # (chunk, n_c)
            # c^T cov c as one product: the outer products of c against the flattened cov
            var = (Co[:, :, None] * Co[:, None, :]).reshape(-1, n_c * n_c) @ cov2
            np.maximum(var, 0.0, out=var)
            reduce(Co @ mean_B, np.sqrt(var, out=var))
    else:  # the nested loop itself, several outer samples per model call
        from vbi.limits import NESTED_BATCH

        nested = NESTED_BATCH if nested_batch is None else int(nested_batch)
        bi = min(ni, nested)
        go = max(1, nested // bi)
        for yo in _outer_chunks(model, dy, n_outer, seed, lo_o, hi_o, go):
            g = next(iter(yo.values())).size
            acc = None
            for xs, w in inner.chunks(bi):
                b = next(iter(xs.values())).size
                th = {k: np.repeat(v, g) for k, v in xs.items()}
                th.update({k: np.tile(v, b) for k, v in yo.items()})
                r = model.response(th).real.reshape(b, g, -1)
                if acc is None:  # shift: each outer sample's response at the first inner point
                    kind = StreamingMoments if inner.rule == "mc" else _WeightedMoments
                    acc = kind(r[0].copy())  # a copy: the chunk is not held
                if w is None:
                    acc.update(r)
                else:
                    acc.update(r, w)
                if bar is not None:
                    bar.update(b * g)
            reduce(acc.mean, acc.std)
    if bar is not None:
        bar.close()
    info = {"n_outer": n_all, "n_inner": ni, "shard": shard, "outer_range": (lo_o, hi_o),
            "superposition": bool(use_fast), "inner_rule": inner.rule,
            "inner_level": None if inner.rule == "mc" else int(inner_level),
            "model_runs": ni if use_fast else no * ni}
    outer = [np.concatenate(k) for k in kept] if keep_outer else [None, None]
    return HSMResult(*bounds, info, *outer)


def merge_hsm(parts) -> HSMResult:
    """Merge HSM shards: elementwise min of the lower and max of the upper bounds (exact)."""
    parts = list(parts)
    ml = np.min([p.mean_lower for p in parts], axis=0)
    mu = np.max([p.mean_upper for p in parts], axis=0)
    sl = np.min([p.std_lower for p in parts], axis=0)
    su = np.max([p.std_upper for p in parts], axis=0)
    info = dict(parts[0].info)
    info["shards"] = len(parts)
    return HSMResult(ml, mu, sl, su, info)
