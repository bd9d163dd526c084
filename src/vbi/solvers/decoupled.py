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
"""

from __future__ import annotations

import numpy as np

from vbi.bridge import ModalBeam

_BLOCK = 32  # time points per block in the blocked evaluation of exp(lambda t)

#: |phi_j(x)| below this is an exact zero of the mode shape (e.g. even modes at midspan)
_NODE_TOL = 1e-12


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


def unit_load_responses(beam: ModalBeam, L, E, I, rho, zeta, offsets, v: float, x: float,
                        t: np.ndarray) -> np.ndarray:
    """Deflection at ``x`` (positive downward) per unit constant load on each axle.

    Parameters
    ----------
    L, E, I, rho, zeta : bridge parameters, scalars or ``(nb,)`` arrays (may be complex).
    offsets : sequence of axle distances behind the front axle (m); scalars only.
    v : speed (m/s), ``x`` : response position (m), ``t`` : uniform time grid ``k dt``.

    Returns
    -------
    ndarray ``(nb, n_axles, nt)``: ``U_a(t)``, so a load ``P_a`` gives ``P_a U_a(t)``.
    """
    (L, E, I, rho, zeta), nb, dtype = _as_batch(L, E, I, rho, zeta)
    cplx = np.iscomplexobj(np.zeros(0, dtype))
    t = np.asarray(t, dtype=float)
    dt = t[1] - t[0] if t.size > 1 else 1.0
    nt = t.size
    w = beam.omega(L, E, I, rho)  # (nb, nm)
    phi_x = np.sin(beam.j * np.pi * x / L[:, None])  # (nb, nm) mode shapes at x
    keep = _active_modes(phi_x)
    w, phi_x = w[:, keep], phi_x[:, keep]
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
    n_ax = len(offsets)
    out = np.zeros((nb, n_ax, nt), dtype=dtype)
    Tr = float(np.real(T[0]))
    if not np.allclose(np.real(T), Tr, rtol=0, atol=1e-12):
        raise ValueError("bridge.L: the span cannot vary across samples in the decoupled solver")
    for a, d in enumerate(offsets):
        ta = float(d) / v
        k_in = int(np.searchsorted(t, ta - 1e-12))
        k_out = int(np.searchsorted(t, ta + Tr + 1e-12))  # first index after the exit
        # forced (particular) part on the span: sum_j phi_j (A_j sin + B_j cos)(Om_j tau)
        tau = t[k_in:k_out] - ta
        if undamped:
            q, _ = _undamped_on_span(F[..., None], w[..., None], Om[..., None], tau)
            out[:, a, k_in:k_out] += np.einsum("bj,bjt->bt", phi_x, q)
            if k_out < nt:  # free vibration after the exit
                out[:, a, k_out:] += _modal_sum_exp_real((D1 - 1j * D2) * phi_x, lam,
                                                         t[k_out] - ta - Tr, dt, nt - k_out)
            continue
        if not cplx and np.all(Om == Om[:1]):  # one set of load frequencies for the batch
            arg = Om[0][:, None] * tau  # (nm, n_on)
            coef = np.concatenate([A * phi_x, B * phi_x], axis=1)  # (nb, 2 nm)
            forced = coef @ np.concatenate([np.sin(arg), np.cos(arg)], axis=0)
        else:
            arg = Om[..., None] * tau  # (nb, nm, n_on)
            forced = np.einsum("bj,bjt->bt", A * phi_x, np.sin(arg)) + np.einsum(
                "bj,bjt->bt", B * phi_x, np.cos(arg))
        for (H1, H2, t_ref), k0, k1 in (((C1, C2, 0.0), k_in, k_out),
                                        ((D1, D2, Tr), k_out, nt)):
            n = k1 - k0
            if n <= 0:
                continue
            s0 = t[k0] - ta - t_ref  # local time of the segment's first point
            if cplx:  # direct real-form evaluation (complex step needs real arithmetic)
                sl = s0 + np.arange(n) * dt
                ee = np.exp(-zw[..., None] * sl)
                h = np.einsum("bj,bjt->bt", H1 * phi_x, ee * np.cos(wd[..., None] * sl)) + \
                    np.einsum("bj,bjt->bt", H2 * phi_x, ee * np.sin(wd[..., None] * sl))
            else:  # Re((H1 - i H2) exp(lam s)), blocked so that BLAS does the modal sum
                h = _modal_sum_exp_real((H1 - 1j * H2) * phi_x, lam, s0, dt, n)
            out[:, a, k0:k1] += h
        out[:, a, k_in:k_out] += forced
    return out


def foh_modal_response(w, zeta, g, dt):
    """Exact response of ``q'' + 2 zeta w q' + w^2 q = g(t)`` from rest when ``g`` is linear
    between the grid points ``k dt`` (first-order hold).

    ``w`` : (nb, nm) frequencies; ``zeta`` : (nb, 1) or scalar; ``g`` : (nb, nm, nt) or
    (nm, nt). Returns ``q`` of shape (nb, nm, nt).

    Over a step, ``q = q_p + q_h`` with the particular solution of the linear force
    ``a + b tau``, ``q_p = (a + b tau) / w^2 - 2 zeta b / w^3``, and the free vibration
    ``q_h`` propagated by the exact transition matrix ``Phi(dt)``. Real arithmetic only, so a
    complex-step perturbation of the parameters passes through exactly.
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
    g = np.broadcast_to(g, w.shape + g.shape[-1:])
    nt = g.shape[-1]
    dtype = np.result_type(w, g, zeta)
    out = np.zeros(w.shape + (nt,), dtype=dtype)
    q = np.zeros(w.shape, dtype=dtype)
    qd = np.zeros(w.shape, dtype=dtype)
    for k in range(nt - 1):
        a = g[..., k]
        b = (g[..., k + 1] - a) / dt
        q0 = a * iw2 - c2 * b
        v0 = b * iw2
        dq, dv = q - q0, qd - v0
        q = p11 * dq + p12 * dv + q0 + b * dt * iw2
        qd = p21 * dq + p22 * dv + v0
        out[..., k + 1] = q
    return out


def rough_unit_responses(beam: ModalBeam, L, E, I, rho, zeta, offsets, v: float, x: float,
                         t: np.ndarray, road) -> np.ndarray:
    """Responses to the roughness force of Eq 2.32 per unit tyre stiffness and damping.

    Axle ``a`` at ``x_a(t) = v t - d_a`` pushes the deck with ``k_t r(x_a) + c_t v r'(x_a)``
    while on the span. Returns ``(nb, n_axles, 2, nt)``: ``[..., 0, :]`` per unit ``k_t``,
    ``[..., 1, :]`` per unit ``c_t``.
    """
    (L, E, I, rho, zeta), nb, dtype = _as_batch(L, E, I, rho, zeta)
    t = np.asarray(t, dtype=float)
    dt = t[1] - t[0]
    w = beam.omega(L, E, I, rho)
    phi_x = np.sin(beam.j * np.pi * x / L[:, None])
    keep = _active_modes(phi_x)
    w, phi_x = w[:, keep], phi_x[:, keep]
    jj = beam.j[keep]
    F = (2.0 / (rho * L))[:, None, None]
    out = np.zeros((nb, len(offsets), 2, t.size), dtype=dtype)
    Lr = float(np.real(L[0]))
    for a, d in enumerate(offsets):
        xa = v * t - float(d)
        on = (xa >= 0.0) & (xa <= Lr)
        xc = np.clip(xa, 0.0, Lr)
        r = np.where(on, road.elevation(xc), 0.0)
        rd = np.where(on, v * road.slope(xc), 0.0)
        # load's mode shapes (nb, nm, nt), with the complex L of a complex-step perturbation
        shp = np.where(on, np.sin(jj[:, None] * np.pi * xc / L[:, None, None]), 0.0)
        for c, force in enumerate((r, rd)):
            g = F * (shp * force)  # (nb, nm, nt)
            q = foh_modal_response(w, zeta[:, None], g, dt)
            out[:, a, c, :] = np.einsum("bj,bjt->bt", phi_x, q)
    return out
