"""Decoupled moving-load modal solution (thesis Eqs 2.16-2.20, 2.26-2.29, 2.32-2.34, 3.13).

With the vehicle mass neglected against the bridge mass, each axle ``a`` is a load ``P_a(t)``
moving at speed ``v``, entering the span at ``t_a = d_a / v`` (``d_a``: distance behind the
front axle) and leaving at ``t_a + L / v``. Mode ``j`` obeys

    q_j'' + 2 zeta w_j q_j' + w_j^2 q_j = (2 / (rho L)) sum_a P_a(t) sin(j pi (v t - d_a) / L)

and ``W(x, t) = sum_j sin(j pi x / L) q_j(t)`` (positive downward here). The response is
linear in the loads, so everything is computed as *unit responses* that depend on the bridge
only, then superposed:

* constant loads (Eqs 2.16, 2.26, 3.13): the closed form of Fryba (1972) while the axle is on
  the span and the exact free vibration after it leaves: exact at every time point, whatever
  ``dt``;
* the roughness force of Eq 2.32, ``k_t r + c_t r'`` at each axle: exact discretisation of
  each mode under a piecewise-linear (first-order-hold) force, exact when the force is linear
  between grid points (error O(dt^2) otherwise).

Arrays broadcast over a leading sample axis and accept complex parameters (complex-step
sensitivities): the two conjugate exponentials are kept separately for complex input and
folded into ``2 Re(...)`` for real input, which halves the work.

Besides the deflection at ``x``, any modal functional ``sum_o sum_j w_oj q_j^(o)(t)`` of the
modal coordinates and their first two time derivatives (``weights=``: velocity, acceleration,
moment, the modal part of the reactions; :mod:`vbi.responses`) is computed exactly by
differentiating the closed form (``q''`` of the first-order-hold solution from the modal
equation). Each axle may have its own entry time and direction (``entry=``, ``direction=``:
right to left is the mirror image, the weights times ``(-1)^(j + 1)``).
"""

from __future__ import annotations

import math
import threading
from collections import OrderedDict

import numpy as np

from vbi.bridge import ModalBeam

_BLOCK = 32  # time points per block in the blocked evaluation of exp(lambda t)

#: |phi_j(x)| below this is an exact zero of the mode shape (e.g. even modes at midspan)
_NODE_TOL = 1e-12
_SPLIT_GAP = 1e-3  # min |w - Om| T (rad) for the undamped split form (error ~ 1e-13 relative)


def _active_modes(phi_x):
    """Modes whose shape does not vanish at the response point. A mode with an exact node
    there (an even mode at midspan) contributes nothing, unless a complex-step perturbation
    of ``L`` moves the node (its imaginary part is then non-zero)."""
    return np.any((np.abs(phi_x.real) > _NODE_TOL) | (phi_x.imag != 0), axis=0)


def time_grid(L: float, v: float, dt: float, max_offset: float = 0.0) -> np.ndarray:
    """Time points ``k dt`` from the first axle entering to the last leaving the span."""
    if dt <= 0 or v <= 0:
        raise ValueError("dt and speed must be positive")
    T = (float(np.real(L)) + float(np.real(max_offset))) / float(np.real(v))
    n = int(np.ceil(T / dt - 1e-9))
    return np.arange(n + 1) * dt


def _as_batch(*arrays):
    """Broadcast parameter arrays to a common (nb,) shape; return them with nb and dtype."""
    arrs = [np.atleast_1d(np.asarray(a)) for a in arrays]
    shape = np.broadcast_shapes(*(a.shape for a in arrs))
    if len(shape) != 1:
        raise ValueError(f"parameters must be scalars or 1-D sample arrays, got shape {shape}")
    dtype = np.result_type(*arrs, float)
    return [np.broadcast_to(a, shape).astype(dtype, copy=False) for a in arrs], shape[0], dtype


def _undamped_on_span(F, w, Om, tau):
    """Undamped response to ``F sin(Om tau)`` from rest, ``F (sin Om tau - (Om/w) sin w tau)
    / (w^2 - Om^2)``, and its rate, written without the removable singularity at ``Om = w``:
    ``q = F [-tau cos((w+Om) tau/2) sinc((w-Om) tau/2) / (w+Om) + sin(w tau) / (w (w+Om))]``
    (``sinc z = sin z / z``), which tends to ``F (sin w tau - w tau cos w tau) / (2 w^2)``."""
    h = 0.5 * (w - Om) * tau
    sc = np.sinc(h / np.pi)  # numpy's sinc is sin(pi z)/(pi z)
    s = w + Om
    q = F * (-tau * np.cos(0.5 * s * tau) * sc / s + np.sin(w * tau) / (w * s))
    qd = F * Om * tau * np.sin(0.5 * s * tau) * sc / s
    return q, qd


_TRIG_CACHE: OrderedDict = OrderedDict()
_TRIG_CACHE_BYTES = 64 * 2**20  # at most this much kept (least recently used dropped first)
_TRIG_LOCK = threading.Lock()


def _load_trig(om, tau):
    """``[sin(om tau); cos(om tau)]``, ``(2 nm, n)``, for real load frequencies ``om (nm,)``
    and on-span times ``tau (n,)``: the forced part's time functions, which depend on the span,
    the speed and the times alone (not on the batch's other parameters). An optimiser or a
    sampler evaluates the same ones call after call, so the last few are kept, keyed by the
    exact bytes of ``om`` and ``tau`` (a hit returns the very numbers a recomputation would);
    the array is read-only."""
    om = np.ascontiguousarray(om, dtype=float)
    tau = np.ascontiguousarray(tau, dtype=float)
    key = (om.tobytes(), tau.tobytes())
    with _TRIG_LOCK:
        hit = _TRIG_CACHE.get(key)
        if hit is not None:
            _TRIG_CACHE.move_to_end(key)
            return hit
    arg = om[:, None] * tau
    val = np.concatenate([np.sin(arg), np.cos(arg)], axis=0)
    val.setflags(write=False)
    if val.nbytes <= _TRIG_CACHE_BYTES // 4:
        with _TRIG_LOCK:
            _TRIG_CACHE[key] = val
            total = sum(v.nbytes for v in _TRIG_CACHE.values())
            while total > _TRIG_CACHE_BYTES:
                total -= _TRIG_CACHE.popitem(last=False)[1].nbytes
    return val


def _powers(base, first, n):
    """``first * base**i`` for i = 0..n-1 along a new last axis, by cumulative products
    (relative error ~ n * eps, far cheaper than n complex exponentials)."""
    steps = np.empty(base.shape + (n,), dtype=complex)
    steps[..., 0] = first
    steps[..., 1:] = base[..., None]
    return np.cumprod(steps, axis=-1)


def _modal_sum_exp_real(D, lam, t0, dt, n):
    """``Re sum_j D_j exp(lam_j (t0 + i dt))``, i = 0..n-1, for ``D, lam`` of shape (nb, nm).

    Time is split into blocks of ``_BLOCK`` points, ``exp(lam t) = exp(lam T_m) exp(lam r dt)``,
    so the modal sum becomes one real batched matrix product
    ``[Re L, -Im L] (nb, nblk, 2 nm) @ [Re R; Im R] (nb, 2 nm, B)``.
    """
    nb, nm = D.shape
    if n <= 0:
        return np.zeros((nb, 0))
    nblk = -(-n // _BLOCK)
    fine = _powers(np.exp(lam * dt), np.ones_like(lam), _BLOCK)  # (nb, nm, B)
    coarse = _powers(np.exp(lam * (_BLOCK * dt)), D * np.exp(lam * t0), nblk)  # (nb, nm, nblk)
    left = np.concatenate([coarse.real, -coarse.imag], axis=1).transpose(0, 2, 1)
    right = np.concatenate([fine.real, fine.imag], axis=1)
    out = np.matmul(left, right)  # (nb, nblk, B)
    return out.reshape(nb, -1)[:, :n]


def _modal_sum(D, lam, s, dt):
    """``Re sum_j D_j exp(lam_j s_i)`` at the local times ``s`` (n,): on a uniform grid of
    step ``dt`` by blocked matrix products (:func:`_modal_sum_exp_real`), else (``dt=None``,
    a few chosen times) by one direct sum."""
    if dt is not None:
        return _modal_sum_exp_real(D, lam, s[0] if s.size else 0.0, dt, s.size)
    return np.einsum("bj,bjt->bt", D, np.exp(lam[..., None] * s)).real


def _order_terms(o, A, B, Om, lam_re, lam_im):
    """Coefficients of the ``o``-th time derivative: forced ``A sin + B cos`` (of ``Om tau``)
    and homogeneous ``Re((H1 - i H2) exp(lam s))``, as functions of ``(H1, H2)`` written in
    real algebra (complex-step safe): multiplying by ``lam = a + i b`` maps ``(H1, H2)`` to
    ``(a H1 + b H2, a H2 - b H1)``."""
    Ao, Bo = A, B
    for _ in range(o):
        Ao, Bo = -Bo * Om, Ao * Om

    def hom(H1, H2):
        for _ in range(o):
            H1, H2 = lam_re * H1 + lam_im * H2, lam_re * H2 - lam_im * H1
        return H1, H2

    return Ao, Bo, hom


def unit_load_responses(beam: ModalBeam, L, E, I, rho, zeta, offsets, v: float, x: float,
                        t: np.ndarray, *, weights: dict | None = None, entry: float = 0.0,
                        direction: int = 1) -> np.ndarray:
    """Deflection at ``x`` (positive downward) per unit constant load on each axle, or any
    modal functional ``sum_o sum_j weights[o]_j q_j^(o)(t)`` of the modal coordinates and
    their time derivatives ``o = 0, 1, 2`` (exact: the closed form differentiated).

    Parameters
    ----------
    L, E, I, rho, zeta : bridge parameters, scalars or ``(nb,)`` arrays (may be complex).
    offsets : sequence of axle distances behind the front axle (m); scalars only.
    v : speed (m/s), ``x`` : response position (m), ``t`` : increasing times (s); a uniform
        grid ``t_0 + k dt`` takes the blocked sums, any other set is summed directly.
    weights : ``{order: (nb, nm)}`` modal weights replacing ``sin(j pi x / L)`` at order 0
        (:func:`vbi.responses.modal_weights`); ``x`` is then not used.
    entry : time (s) at which the front axle enters the span.
    direction : ``+1`` (enters at ``x = 0``) or ``-1`` (enters at ``x = L``, moving left: by
        the symmetry of the simply supported beam its response is that of the left-to-right
        load with the modal weights times ``(-1)^(j + 1)``).

    Returns
    -------
    ndarray ``(nb, n_axles, nt)``: ``U_a(t)``, so a load ``P_a`` gives ``P_a U_a(t)``.
    """
    (L, E, I, rho, zeta), nb, dtype = _as_batch(L, E, I, rho, zeta)
    t = np.asarray(t, dtype=float)
    dt = t[1] - t[0] if t.size > 1 else 1.0
    nt = t.size
    # any increasing times are exact (the closed form); a uniform grid takes the fast sums
    uniform = nt < 3 or bool(np.all(np.abs(np.diff(t) - dt) <= 1e-9 * abs(dt)))
    step = dt if uniform else None
    w = beam.omega(L, E, I, rho)  # (nb, nm)
    if weights is None:
        weights = {0: np.sin(beam.j * np.pi * x / L[:, None])}  # (nb, nm) mode shapes at x
    weights = {o: np.broadcast_to(wt, (nb, beam.n_modes)) for o, wt in weights.items()}
    if direction == -1:
        sign = (-1.0) ** (beam.j + 1)
        weights = {o: wt * sign for o, wt in weights.items()}
    dtype = np.result_type(dtype, *weights.values())
    cplx = np.iscomplexobj(np.zeros(0, dtype))
    keep = np.zeros(beam.n_modes, bool)
    for wt in weights.values():
        keep |= _active_modes(wt)
    w = w[:, keep]
    weights = {o: wt[:, keep] for o, wt in weights.items()}
    jj = beam.j[keep]
    F = (2.0 / (rho * L))[:, None]  # modal force per unit load, (nb, 1)
    Om = jj * np.pi * v / L[:, None]  # (nb, nm)
    wd = w * np.sqrt(1.0 - zeta[:, None] ** 2)
    zw = zeta[:, None] * w
    T = L / v  # time on the span, (nb,)
    Te = T[:, None]
    undamped = not cplx and not np.any(zeta)
    if undamped:  # resonance-safe form (D = 0 when Om = w, and cancellation near it)
        q_e, qd_e = _undamped_on_span(F, w, Om, Te)
        # away from resonance the split form a sin(Om tau) + b sin(w tau) is as accurate
        # (relative error ~ eps / (|w - Om| T)) and its time functions are shared by the batch
        split = bool(np.min(np.abs(w - Om) * Te, initial=np.inf) >= _SPLIT_GAP)
        a_u = F / (w**2 - Om**2) if split else None
        b_u = -a_u * Om / w if split else None
    else:  # particular-solution coefficients and exit state (real form, complex-step safe)
        Dn = (w**2 - Om**2) ** 2 + (2.0 * zw * Om) ** 2
        A = F * (w**2 - Om**2) / Dn
        B = -2.0 * zw * Om * F / Dn
        C1 = -B
        C2 = (zw * C1 - A * Om) / wd
        e, c, sn = np.exp(-zw * Te), np.cos(wd * Te), np.sin(wd * Te)
        q_e = A * np.sin(Om * Te) + B * np.cos(Om * Te) + e * (C1 * c + C2 * sn)
        qd_e = (A * Om * np.cos(Om * Te) - B * Om * np.sin(Om * Te)
                + e * ((-zw * C1 + wd * C2) * c + (-zw * C2 - wd * C1) * sn))
    # free vibration after the exit, s = tau - T: e^{-zw s}(D1 cos wd s + D2 sin wd s)
    D1 = q_e
    D2 = (qd_e + zw * q_e) / wd
    lam = -zw + 1j * wd  # used only on real input (fast blocked path)
    if undamped:  # undamped: one combined weight per order for the closed form below
        Dw = sum((D1 - 1j * D2) * lam**o * wt if o else (D1 - 1j * D2) * wt
                 for o, wt in weights.items())
    else:
        terms = {o: _order_terms(o, A, B, Om, -zw, wd) for o in weights}
        Ac = sum(terms[o][0] * wt for o, wt in weights.items())
        Bc = sum(terms[o][1] * wt for o, wt in weights.items())

        def hom(H1, H2, complex_form=False):
            h1 = h2 = 0.0
            for o, wt in weights.items():
                a, b = terms[o][2](H1, H2)
                if complex_form:
                    h1 = h1 + (a - 1j * b) * wt
                else:
                    h1, h2 = h1 + a * wt, h2 + b * wt
            return h1 if complex_form else (h1, h2)
    n_ax = len(offsets)
    out = np.zeros((nb, n_ax, nt), dtype=dtype)
    Tr = float(np.real(T[0]))
    if not np.allclose(np.real(T), Tr, rtol=0, atol=1e-12):
        raise ValueError("bridge.L: the span cannot vary across samples in the decoupled solver")
    for a, d in enumerate(offsets):
        ta = float(entry) + float(d) / v
        k_in = int(np.searchsorted(t, ta - 1e-12))
        k_out = int(np.searchsorted(t, ta + Tr + 1e-12))  # first index after the exit
        # forced (particular) part on the span: sum_j phi_j (A_j sin + B_j cos)(Om_j tau)
        tau = t[k_in:k_out] - ta
        if undamped and split:  # q = a sin(Om tau) + b sin(w tau): two matrix products
            # (nm, n_on) each: the load frequencies are the batch's
            sin_arg, cos_arg = np.split(_load_trig(Om[0], tau), 2)
            c_sin = sum(wt * (a_u, 0.0, -a_u * Om**2)[o] for o, wt in weights.items())
            c_cos = sum(wt * a_u * Om for o, wt in weights.items() if o == 1)
            forced = c_sin @ sin_arg
            if np.ndim(c_cos):
                forced += c_cos @ cos_arg
            # Re(H e^{i w tau}) per order: b sin, b w cos, -b w^2 sin
            H = sum(wt * (-1j * b_u, b_u * w, 1j * b_u * w**2)[o] for o, wt in weights.items())
            if tau.size:
                out[:, a, k_in:k_out] += forced + _modal_sum(H, 1j * w, tau, step)
            if k_out < nt:
                out[:, a, k_out:] += _modal_sum(Dw, lam, t[k_out:] - ta - Tr, step)
            continue
        if undamped:
            q, qd = _undamped_on_span(F[..., None], w[..., None], Om[..., None], tau)
            for o, wt in weights.items():
                qo = (q, qd, F[..., None] * np.sin(Om[..., None] * tau) - w[..., None] ** 2 * q)[o]
                out[:, a, k_in:k_out] += np.einsum("bj,bjt->bt", wt, qo)
            if k_out < nt:  # free vibration after the exit
                out[:, a, k_out:] += _modal_sum(Dw, lam, t[k_out:] - ta - Tr, step)
            continue
        if not cplx and np.all(Om == Om[:1]):  # one set of load frequencies for the batch
            coef = np.concatenate([Ac, Bc], axis=1)  # (nb, 2 nm)
            forced = coef @ _load_trig(Om[0], tau)
        else:
            arg = Om[..., None] * tau  # (nb, nm, n_on)
            forced = np.einsum("bj,bjt->bt", Ac, np.sin(arg)) + np.einsum(
                "bj,bjt->bt", Bc, np.cos(arg))
        for (H1, H2, t_ref), k0, k1 in (((C1, C2, 0.0), k_in, k_out),
                                        ((D1, D2, Tr), k_out, nt)):
            n = k1 - k0
            if n <= 0:
                continue
            s0 = t[k0] - ta - t_ref  # local time of the segment's first point
            h1, h2 = hom(H1, H2)
            if cplx:  # direct real-form evaluation (complex step needs real arithmetic)
                sl = s0 + np.arange(n) * dt if uniform else t[k0:k1] - ta - t_ref
                ee = np.exp(-zw[..., None] * sl)
                h = np.einsum("bj,bjt->bt", h1, ee * np.cos(wd[..., None] * sl)) + \
                    np.einsum("bj,bjt->bt", h2, ee * np.sin(wd[..., None] * sl))
            else:  # Re((H1 - i H2) exp(lam s)), blocked so that BLAS does the modal sum
                h = _modal_sum_exp_real(hom(H1, H2, complex_form=True), lam, s0, dt, n) \
                    if uniform else _modal_sum(hom(H1, H2, complex_form=True), lam,
                                               t[k0:k1] - ta - t_ref, None)
            out[:, a, k0:k1] += h
        out[:, a, k_in:k_out] += forced
    return out


_FOH_BLOCK = 64  # time points per block of the first-order-hold recursion (in cache)
_FOH_FILTER = True  # real input: the first-order-hold responses by lfilter (_foh_filtered)


def foh_modal_response(w, zeta, g, dt, rates: bool = False):
    """Exact response of ``q'' + 2 zeta w q' + w^2 q = g(t)`` from rest when ``g`` is linear
    between the grid points ``k dt`` (first-order hold).

    ``w`` : (nb, nm) frequencies; ``zeta`` : (nb, 1) or scalar; ``g`` : (nb, nm, nt) or
    (nm, nt). Returns ``q`` of shape (nb, nm, nt); ``rates=True``: ``(q, q')``.

    Over a step, ``q = q_p + q_h`` with the particular solution of the linear force
    ``a + b tau``, ``q_p = (a + b tau) / w^2 - 2 zeta b / w^3``, and the free vibration
    ``q_h`` propagated by the exact transition matrix ``Phi(dt)``. Real arithmetic only, so a
    complex-step perturbation of the parameters passes through exactly. The recursion runs
    block by block (:func:`_foh_blocks`).
    """
    shape = np.broadcast_shapes(np.shape(w), np.shape(g)[:-1])
    nt = np.shape(g)[-1]
    out = outd = None
    for j0, j1, Q, QD in _foh_blocks(w, zeta, g, dt, rates):
        if out is None:
            out = np.empty((nt,) + shape, dtype=Q.dtype)
            outd = np.empty((nt,) + shape, dtype=Q.dtype) if rates else None
        out[j0:j1] = Q
        if rates:
            outd[j0:j1] = QD
    out = np.moveaxis(out, 0, -1)
    return (out, np.moveaxis(outd, 0, -1)) if rates else out


def _foh_blocks(w, zeta, g, dt, rates=False, axis=0, block=_FOH_BLOCK):
    """The first-order-hold recursion of :func:`foh_modal_response`, ``block`` time points
    at a time: yields ``(j0, j1, Q, QD)`` with ``Q`` the ``q`` at the time indices
    ``j0..j1-1`` (``QD`` its rate, ``None`` unless ``rates``), the block's time axis at
    position ``axis`` of the state shape (the broadcast of ``w`` and ``g``'s leading axes:
    a stack of loads, e.g. ``(2, 1, nm, nt)``, runs as one recursion).

    Time-major, every step on contiguous state arrays, written in place; the terms that do
    not depend on the state (the step's particular solution) are evaluated for the whole
    block at once, by the same elementwise operations in the same order as a step-by-step
    loop, so the values are bit for bit those of that loop. Memory is O(block), not O(nt).
    """
    zw = zeta * w
    wd = w * np.sqrt(1.0 - zeta**2)
    e, c, s = np.exp(-zw * dt), np.cos(wd * dt), np.sin(wd * dt)
    p11 = e * (c + zw * s / wd)
    p12 = e * s / wd
    p21 = -e * w**2 * s / wd
    p22 = e * (c - zw * s / wd)
    iw2 = 1.0 / w**2
    c2 = 2.0 * zeta * iw2 / w
    g = np.asarray(g)
    nt = g.shape[-1]
    shape = np.broadcast_shapes(np.shape(w), g.shape[:-1])
    dtype = np.result_type(w, g, zeta)
    # (nt,) + the load's axes padded to the state's rank: a step's slice broadcasts
    gt = np.moveaxis(g.reshape((1,) * (len(shape) + 1 - g.ndim) + g.shape), -1, 0)
    # the transition matrix at the state's full shape: same-shape operands per step (the
    # values are those of the broadcast)
    p11, p12, p21, p22 = (np.broadcast_to(m, shape).astype(dtype) for m in (p11, p12, p21, p22))
    q = np.zeros(shape, dtype=dtype)
    qd = np.zeros(shape, dtype=dtype)
    dq, dv, t1, t2 = (np.empty(shape, dtype=dtype) for _ in range(4))
    lead = (slice(None),) * axis
    for j0 in range(0, nt, block):
        j1 = min(j0 + block, nt)
        n = j1 - j0
        Q = np.empty(shape[:axis] + (n,) + shape[axis:], dtype=dtype)
        QD = np.empty_like(Q) if rates else None
        i0 = 0
        if j0 == 0:  # at rest at t = 0
            Q[lead + (0,)] = 0.0
            if rates:
                QD[lead + (0,)] = 0.0
            i0 = 1
        # step k -> k + 1 for the block's points j = k + 1 (k = j0 - 1 + i)
        k0, k1 = j0 - 1 + i0, j1 - 1
        a = gt[k0:k1]
        b = (gt[k0 + 1:k1 + 1] - a) / dt
        q0 = a * iw2 - c2 * b
        v0 = b * iw2
        bdi = b * dt * iw2
        for i in range(k1 - k0):
            qv = Q[lead + (i0 + i,)]
            np.subtract(q, q0[i], out=dq)
            np.subtract(qd, v0[i], out=dv)
            np.multiply(p11, dq, out=t1)
            np.multiply(p12, dv, out=t2)
            np.add(t1, t2, out=t1)
            np.add(t1, q0[i], out=t1)
            np.add(t1, bdi[i], out=qv)
            np.multiply(p21, dq, out=t1)
            np.multiply(p22, dv, out=t2)
            np.add(t1, t2, out=t1)
            np.add(t1, v0[i], out=qd)
            q = qv
            if rates:
                QD[lead + (i0 + i,)] = qd
        q = q.copy()  # the next block must not read the yielded array
        yield j0, j1, Q, QD


def _phi12(x):
    """``phi1 = (e^x - 1) / x`` and ``phi2 = (e^x - 1 - x) / x^2`` for complex ``x``, free of
    cancellation: their Taylor series where ``|x| < 1/4`` (18 terms: 0.25^18 / 19! < 1e-27)."""
    x = np.asarray(x, dtype=complex)
    small = np.abs(x) < 0.25
    xs = np.where(small, x, 0.0)
    phi1, phi2, term = np.zeros_like(x), np.zeros_like(x), np.ones_like(x)
    for k in range(18):  # x^k / (k + 1)! and x^k / (k + 2)!
        phi1 = phi1 + term / math.factorial(k + 1)
        phi2 = phi2 + term / math.factorial(k + 2)
        term = term * xs
    xl = np.where(small, 1.0, x)
    p1 = np.expm1(xl) / xl
    return np.where(small, phi1, p1), np.where(small, phi2, (p1 - 1.0) / xl)


def _foh_filtered(w, zeta, G, dt, weights, scale=None):
    """``sum_o sum_j weights[o]_bj q^(o)_cbj(t)`` of the first-order-hold responses
    (:func:`foh_modal_response`) to the real loads ``G`` of shape ``(C, 1 or nb, nm, nt)``,
    times ``scale`` ``(nb, 1)`` if given; real input only. Returns ``(C, nb, nt)``.

    The same exact discretisation in the modal coordinate ``z = (conj(s) q - q') / (conj(s)
    - s)`` of ``s = -zeta w + i w_d``: ``z' = s z + g / (2 i w_d)``, over a step with ``g``
    linear ``z_{k+1} = lambda z_k + alpha g_k + beta g_{k+1}``, ``lambda = e^{s dt}``,
    ``alpha = dt (phi1 - phi2) / (2 i w_d)``, ``beta = dt phi2 / (2 i w_d)`` (``phi`` of ``s dt``,
    :func:`_phi12`), and ``q = 2 Re z``, ``q' = 2 Re(s z)``, ``q'' = g + 2 Re(s^2 z)``. Each
    ``(sample, mode, load)`` is one first-order complex recursion, run by
    :func:`scipy.signal.lfilter` with the output weight folded into its numerator. As
    accurate as the step-by-step real recursion (both ~1e-14 of the response from a 40-digit
    evaluation of the same recursion, mode 1 at ``w dt = 0.006``), to which it agrees to
    round-off; several times faster (one compiled pass per row instead of ~15 array passes
    per step).
    """
    from scipy.signal import lfilter  # here: importing scipy.signal takes ~1-2 s

    w = np.asarray(w, dtype=float)
    nb, nm = w.shape
    zeta = np.broadcast_to(np.asarray(zeta, dtype=float), w.shape)
    n_load, nbg, _, nt = G.shape
    zw = zeta * w
    wd = w * np.sqrt(1.0 - zeta**2)
    s = -zw + 1j * wd
    phi1, phi2 = _phi12(s * dt)
    cdt = dt / (2j * wd)
    om = sum(wt * s**o if o else wt.astype(complex) for o, wt in weights.items())
    direct = weights.get(2)  # q'' = g + 2 Re(s^2 z): the load itself, weighted
    if scale is not None:
        om = om * scale
        direct = None if direct is None else direct * scale
    b0, b1, lam = om * cdt * phi2, om * cdt * (phi1 - phi2), np.exp(s * dt)
    Gc = G.astype(complex) if nbg == 1 else None  # rows shared by the batch: cast once
    out = np.empty((n_load, nb, nt))
    Y = np.empty((nm, nt), dtype=complex)
    for c in range(n_load):
        for b in range(nb):
            g = G[c, b if nbg > 1 else 0]
            gc = Gc[c, 0] if Gc is not None else g
            for j in range(nm):
                # at rest at t = 0: the initial condition cancels the b0 g_0 of the first output
                Y[j] = lfilter([b0[b, j], b1[b, j]], [1.0, -lam[b, j]], gc[j],
                               zi=[-b0[b, j] * g[j, 0]])[0]
            y = 2.0 * Y.real.sum(axis=0)
            if direct is not None:
                y += direct[b] @ g
            out[c, b] = y
    return out


def rough_unit_responses(beam: ModalBeam, L, E, I, rho, zeta, offsets, v: float, x: float,
                         t: np.ndarray, road, *, weights: dict | None = None,
                         entry: float = 0.0, direction: int = 1, window=None) -> np.ndarray:
    """Responses to the roughness force of Eq 2.32 per unit tyre stiffness and damping.

    Axle ``a`` at ``x_a(t)`` pushes the deck with ``k_t r(x_a) + c_t x_a' r'(x_a)`` while on
    the span (``x_a = v (t - entry) - d_a`` left to right, ``L - v (t - entry) + d_a`` right
    to left). Returns ``(nb, n_axles, 2, nt)``: ``[..., 0, :]`` per unit ``k_t``,
    ``[..., 1, :]`` per unit ``c_t``. ``weights``: modal weights by time-derivative order as
    in :func:`unit_load_responses` (default the deflection at ``x``); the derivatives come
    from the exact first-order-hold solution (``q'``) and the modal equation (``q''``).
    ``road`` may be a batch of profiles (:class:`vbi.road.RoadBatch`, one per sample).
    """
    (L, E, I, rho, zeta), nb, dtype = _as_batch(L, E, I, rho, zeta)
    t = np.asarray(t, dtype=float)
    dt = t[1] - t[0]
    w = beam.omega(L, E, I, rho)
    if weights is None:
        weights = {0: np.sin(beam.j * np.pi * x / L[:, None])}
    weights = {o: np.broadcast_to(wt, (nb, beam.n_modes)) for o, wt in weights.items()}
    keep = np.zeros(beam.n_modes, bool)
    for wt in weights.values():
        keep |= _active_modes(wt)
    w = w[:, keep]
    weights = {o: wt[:, keep] for o, wt in weights.items()}
    dtype = np.result_type(dtype, *weights.values())
    jj = beam.j[keep]
    F = (2.0 / (rho * L))[:, None, None]
    out = np.zeros((nb, len(offsets), 2, t.size), dtype=dtype)
    Lr = float(np.real(L[0]))
    common_span = not np.iscomplexobj(L) and bool(np.all(L == Lr))
    rates = any(o > 0 for o in weights)
    # real input: the filter form; complex (a complex step): the real-arithmetic recursion
    real = np.dtype(dtype).kind != "c" and _FOH_FILTER
    for a, d in enumerate(offsets):
        xa, u = axle_path(t, float(d), v, entry, direction, Lr)
        on = (xa >= 0.0) & (xa <= Lr)
        xc = np.clip(xa, 0.0, Lr)
        xe = xc[None] if getattr(road, "batched", False) else xc  # a batch of roads: (B, nt)
        r = np.where(on, road.elevation(xe), 0.0)
        rd = np.where(on, u * road.slope(xe), 0.0)
        # load's mode shapes: (nm, nt) for the batch's one real span, else (nb, nm, nt) (the
        # complex L of a complex-step perturbation)
        Ls = Lr if common_span else L[:, None, None]
        shp = np.where(on, np.sin(jj[:, None] * np.pi * xc / Ls), 0.0)
        # both forces (per unit k_t, per unit c_t) as one recursion: loads (2, ., nm, nt)
        forces = [force[:, None, :] if force.ndim == 2 else force for force in (r, rd)]
        # the unit modal load (nm, nt) when the batch shares it, q = F q_unit, else g
        shared = common_span and forces[0].ndim == 1
        G = np.stack([shp * force if shared else F * (shp * force) for force in forces])
        if shared:
            G = G[:, None]  # (2, 1, nm, nt): broadcasts over the batch
        if real:  # the modal recursions as linear filters (:func:`_foh_filtered`)
            out[:, a] = np.moveaxis(_foh_filtered(w, zeta[:, None], G, dt, weights,
                                                  F[..., 0] if shared else None), 0, 1)
            continue
        zw2 = 2.0 * (zeta[:, None] * w)[..., None] if rates else None
        for j0, j1, Q, QD in _foh_blocks(w, zeta[:, None], G, dt, rates=rates, axis=1):
            for c in range(2):  # Q[c]: (n, nb, nm), time-major like the whole-history loop
                q = np.moveaxis(Q[c], 0, -1)
                if not rates:
                    if shared:
                        q = q * F
                    out[:, a, c, j0:j1] = sum(np.einsum("bj,bjt->bt", wt, q)
                                              for wt in weights.values())
                    continue
                qd = np.moveaxis(QD[c], 0, -1)
                g = G[c, ..., j0:j1]
                if shared:
                    q, qd, g = q * F, qd * F, F * g
                for o, wt in weights.items():
                    qo = (q, qd, g - zw2 * qd - (w**2)[..., None] * q)[o]
                    out[:, a, c, j0:j1] += np.einsum("bj,bjt->bt", wt, qo)
    return out


def axle_path(t, d: float, v: float, entry: float = 0.0, direction: int = 1, L: float = 0.0):
    """Position ``x_a(t)`` (m) of an axle ``d`` behind the front axle, and its velocity
    ``x_a'``: ``v (t - entry) - d`` (``direction=1``) or ``L - v (t - entry) + d`` (``-1``)."""
    if direction == 1:
        return (v * t - d if entry == 0.0 else v * (t - entry) - d), v
    return L - (v * (t - entry) - d), -v
