"""Fully coupled vehicle-bridge interaction in modal coordinates (thesis Eqs 5.34-5.43),
integrated with Newmark-beta (Appendix Eqs A.1-A.7), with exact first- and second-order
sensitivities by direct differentiation of the discrete recursion (the DDM of Eqs A.8-A.16,
re-derived from the recursion, not transcribed).

Formulation
-----------
Bridge (Eq 5.40 written per unit modal coordinate; ``phi_j`` not mass-normalised)::

    m_j (q_j'' + 2 zeta_j w_j q_j' + w_j^2 q_j) = sum_a phi_j(x_a) f_a,   W(x, t) = phi(x)^T q

with ``m_j = rho L / 2`` and ``phi_j = sin(j pi x / L)`` for the analytic beam (Eqs 2.6, 2.12,
2.13); any basis with the small :class:`ModalBasis` protocol plugs in, e.g. the Hermite FE modes
of Chapter 5 (:class:`vbi.fe.FEBasis`).
Vehicle (Eqs 5.34-5.36, 2.21-2.22; DOFs ``y`` positive downward from the unloaded state)::

    M_v y'' + C_v y' + K_v y = G - sum_a e_a f_a

Force of a tyre axle ``a`` on the deck, downward (Eqs 5.37-5.38, with the tyre on the axle-mass
DOF rather than the y1/y3 mix-up of Eqs 5.26/5.41, see ERRATA.md)::

    f_a = k_a s_a + c_a s_a',   s_a = e_a^T y - phi_a^T q + r_a,
    s_a' = e_a^T y' - phi_a^T q' - v phi_a'^T q + v r'(x_a)

at ``x_a = v t - d_a``, ``phi_a = phi(x_a)``, ``phi_a' = dphi/dx(x_a)``; ``v phi_a'^T q`` is
the convective part of ``dW/dt``. Off the span the shapes vanish and the axle rides on the rigid
road, whose elevation is the profile value at the nearer abutment (``r_a`` continuous, ``r' = 0``
there). An axle without a DOF is a constant moving force ``P_a``. Assembled, this is the
time-varying, non-symmetric system of Eqs 5.42-5.43, ``M z'' + C(t) z' + K(t) z = F(t)``,
``z = [q; y]``.

Newmark-beta (Eqs A.1-A.7) is used in its acceleration form, algebraically identical to
Eqs A.4-A.7 (``K* = K + d0 M + d1 C = d0 (M + gamma dt C + beta dt^2 K)``) but free of the
cancellation in ``a = d0 (u_{k+1} - u_k) - ...`` (Eq A.6), which costs about three digits::

    u~ = u + dt v + (1/2 - beta) dt^2 a,   v~ = v + (1 - gamma) dt a          (predictors)
    (M + gamma dt C_{k+1} + beta dt^2 K_{k+1}) a_{k+1} = F_{k+1} - C_{k+1} v~ - K_{k+1} u~
    u_{k+1} = u~ + beta dt^2 a_{k+1},      v_{k+1} = v~ + gamma dt a_{k+1}

The effective matrix is never formed: its modal block is diagonal, the vehicle block constant
in time and the coupling of rank ``n_c`` (number of tyres). Eliminating both blocks leaves an
``n_c x n_c`` Schur complement for the contact forces (``D_b``, ``D_v``: the diagonal modal and
the vehicle block; ``kap = beta dt^2 k + gamma dt c``, ``ch = beta dt^2 c``, ``Psi = v Phi'``)::

    S f = kap (E^T D_v^-1 b_y - Phi^T D_b^-1 b_q) - ch Psi^T D_b^-1 b_q + f~,
    S = I + diag(kap) (E^T D_v^-1 E + Phi^T D_b^-1 Phi) + diag(ch) Psi^T D_b^-1 Phi,
    a_q = D_b^-1 (b_q + Phi f),   a_y = D_v^-1 (b_y - E f)

with ``f~`` the tyre forces at the predictor state; the solution ``f`` is the contact force at
``t_{k+1}``. ``S`` is inverted in closed form (``n_c <= 2``), vectorised over the samples
(batch-last arrays); shape vectors are precomputed once when the geometry is common to all
samples, and large batches are split over threads (independent samples, numpy releases the GIL).
For a few samples (single runs with sensitivities: RVFMM, RIMM/RIPM) the Python overhead of
these many small operations dominates; a dense kernel (:class:`_Dense`, ``kernel=``) then uses
the assembled ``(N, N)`` matrices, folds predictor, solve and corrector into one matrix per
node and advances the response and every DDM direction as one stacked state (~10x faster at
batch 1; same numbers to round-off).

Initial state: bridge at rest and undeformed, vehicle in static equilibrium on the rigid road
including the road elevation under each axle at ``t = 0``, zero velocities, accelerations from
equilibrium at ``t = 0``. Where an axle is exactly at an abutment at a grid node (the slope terms
``v phi'`` and ``v r'`` jump there) the acceleration is re-computed from equilibrium with the
post-jump system before the next step, which keeps the scheme second order when axles enter and
leave at grid nodes (otherwise each passage costs one first-order error of the jump's size).

Sensitivities (DDM)
-------------------
Differentiating ``M a_{k+1} + C_{k+1} v_{k+1} + K_{k+1} u_{k+1} = F_{k+1}`` together with the
Newmark relations gives the same recursion, with the same effective matrix, for
``(du, dv, da)`` under the pseudo-load ``dF - dM a - dC v - dK u`` at ``t_{k+1}`` (what
Eqs A.8-A.11 intend; A.9 omits ``dF``, ERRATA.md). The initial state is differentiated too:
``d y_0 = K_st^-1 (dG - sum_a e_a dk_a r_a - dK_st y_0)``, ``K_st = K_v + sum_a k_a e_a e_a^T``,
and ``d a_0`` from the differentiated equilibrium at ``t = 0`` (and at every re-equilibration).
Derivatives of the assembled quantities (modal masses, frequencies, damping ratios,
``M_v, C_v, K_v, G``, ``k_t, c_t, P``) are taken by complex step on the assembly functions only
(exact to round-off); the recursion itself runs in real arithmetic. Parameters that move the
contact points or the span (``L``, axle spacing ``S``) are rejected (on-span windows).

Second order (``second_order=``). The Newmark relations are linear with parameter-free
coefficients, so differentiating the first-order recursion once more (w.r.t. ``b``; ``_a``
marks ``d/da``, ``_ab`` the second derivative) gives, once more, the same predictor,
corrector and effective matrix for ``(u_ab, v_ab, a_ab)``, under the pseudo-load at
``t_{k+1}``::

    M a_ab + C v_ab + K u_ab = F_ab - M_ab a - C_ab v - K_ab u
                               - (M_a a_b + C_a v_b + K_a u_b) - (M_b a_a + C_b v_a + K_b u_a)

with the primal and first-order states at ``t_{k+1}`` (so the three levels are advanced in
that order at every node). The tyre-force part of ``C, K, F`` is differentiated in the force
itself: ``f_ab = k s_ab + c s'_ab + k_ab s + c_ab s' + k_a s_b + c_a s'_b + k_b s_a + c_b s'_a``,
``s_a = e^T y_a - Phi^T q_a``, ``s'_a = e^T y'_a - Phi^T q'_a - Psi^T q_a`` (the road does not
depend on the parameters; ``s``, ``s'`` include it). Initial state:
``K_st y_ab = G_ab - E k_ab r_0 - K_st,ab y_0 - K_st,a y_b - K_st,b y_a``, ``q_ab = 0``, and
``a_ab`` from the twice-differentiated equilibrium at ``t = 0`` and at every
re-equilibration. Compared with the appendix, this is Eqs A.12-A.16 in acceleration form with
the loads' derivatives that A.9/A.12 omit (``F_a``, ``F_ab``: the gravity and axle loads depend
on the masses) and the damping terms of A.14 with ``delta_1, delta_4, delta_5`` where A.14
prints ``delta_0, delta_2, delta_3`` (ERRATA.md). Assembly second derivatives: fourth-order
central differences (step 1e-3 relative) of the complex-step first derivatives, on the
assembly functions only (:func:`_cs_fd_second`; ~1e-12 relative). For a bridge parameter with
a vehicle mass (and, the vehicles being linear in their masses, mass with mass) every
assembled array gets an exactly zero second derivative (the differenced complex-step values
are bit-identical); when all requested pairs are such (the mixed random x interval block of
RIMM/RIPM), the explicit part ``F_ab - M_ab a - ...`` is skipped and only the cross terms
remain. This is detected from the numbers, not assumed. Tests: central differences of the
first-order DDM agree to ~1e-9 (the differences' own accuracy).
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import ClassVar, Protocol, runtime_checkable

import numpy as np

from vbi.bridge import ModalBeam
from vbi.vehicles import Vehicle

_CS_STEP = 1e-20  # relative complex step on the assembly functions
_FD_STEP = 1e-3  # relative real step of the 4th-order difference of complex-step derivatives
_FD_STENCIL = np.array([2.0, 1.0, -1.0, -2.0])  # offsets / h; weights (-1, 8, -8, 1) / 12
_SNAP = 1e-9  # a contact point within _SNAP * L of an abutment is exactly at it
_MIN_CHUNK = 2048  # smallest batch chunk worth a thread of its own
_DENSE_MAX = 8  # batch chunks up to this size use the dense kernel (kernel='auto')


# ---------------------------------------------------------------------------------------------
# modal basis protocol and the analytic beam
# ---------------------------------------------------------------------------------------------
@runtime_checkable
class ModalBasis(Protocol):
    """What the coupled solver needs from a bridge (analytic or finite-element modes).

    Parameter-dependent arrays have a leading batch axis of length 1 or ``batch``:
    ``span(p)`` ``(b,)``; ``modal_mass``, ``omega``, ``damping_ratio`` ``(b, n_modes)``, the
    modal mass being per unit modal coordinate of the shapes returned by ``shapes``.
    ``shapes(x, p)``/``slopes(x, p)`` take positions of shape ``(b, ...)`` and return
    ``x.shape + (n_modes,)``, zero off the span. ``shape_parameters``: the parameters the
    shapes or the span depend on (the DDM rejects those).
    """

    n_modes: int
    shape_parameters: tuple[str, ...]

    def span(self, p: Mapping) -> np.ndarray: ...

    def modal_mass(self, p: Mapping) -> np.ndarray: ...

    def omega(self, p: Mapping) -> np.ndarray: ...

    def damping_ratio(self, p: Mapping) -> np.ndarray: ...

    def shapes(self, x: np.ndarray, p: Mapping) -> np.ndarray: ...

    def slopes(self, x: np.ndarray, p: Mapping) -> np.ndarray: ...


@dataclass(frozen=True)
class AnalyticBasis:
    """:class:`ModalBasis` adapter around :class:`vbi.bridge.ModalBeam` (Eqs 2.6, 2.11-2.13).

    Modal mass ``rho L / 2`` per unit modal coordinate of ``phi_j = sin(j pi x / L)``, modal
    damping ratio ``zeta`` for every mode. Parameters ``L, E, I, rho, zeta``.
    """

    beam: ModalBeam
    shape_parameters: ClassVar[tuple[str, ...]] = ("L",)

    @property
    def n_modes(self) -> int:
        return self.beam.n_modes

    def span(self, p):
        return np.atleast_1d(np.asarray(p["L"]))

    def modal_mass(self, p):
        m = np.atleast_1d(np.asarray(p["rho"]) * np.asarray(p["L"]) / 2.0)
        return m[:, None] * np.ones(self.n_modes)

    def omega(self, p):
        return self.beam.omega(*(np.atleast_1d(np.asarray(p[k])) for k in ("L", "E", "I", "rho")))

    def damping_ratio(self, p):
        return np.atleast_1d(np.asarray(p["zeta"]))[:, None] * np.ones(self.n_modes)

    def _L(self, x, p):
        L = self.span(p)
        return np.broadcast_to(L.reshape((-1,) + (1,) * (x.ndim - 1)), x.shape)

    def shapes(self, x, p):
        x = np.asarray(x)
        return self.beam.shapes(x, self._L(x, p))

    def slopes(self, x, p):
        x = np.asarray(x)
        return self.beam.shape_slopes(x, self._L(x, p))


def as_basis(beam) -> ModalBasis:
    """A :class:`ModalBasis` for ``beam`` (a ModalBeam is wrapped in :class:`AnalyticBasis`)."""
    if isinstance(beam, ModalBeam):
        return AnalyticBasis(beam)
    if isinstance(beam, ModalBasis):
        return beam
    raise TypeError(f"beam: expected a ModalBeam or a ModalBasis, got {type(beam).__name__}")


# ---------------------------------------------------------------------------------------------
# result
# ---------------------------------------------------------------------------------------------
@dataclass
class CoupledResult:
    """Histories on the time grid ``t`` (SI units, displacements positive downward).

    deflection : ``(batch, nt)`` bridge deflection at ``x``.
    contact_force : ``(batch, n_axles, nt)`` downward force of each axle on the deck, zero
        while the axle is off the span (``None`` if not kept).
    vehicle : ``(batch, n_dof, nt)`` vehicle displacements from the unloaded configuration
        (``None`` if not kept).
    d_deflection : ``(batch, k, nt)`` derivatives of ``deflection`` with respect to the
        parameters ``sensitivities`` (DDM), or ``None``.
    d2_deflection : second derivatives (second-order DDM), or ``None``: ``(batch, n_pairs,
        nt)`` for the name pairs ``pairs``, or the symmetric ``(batch, k, k, nt)`` block
        over ``sensitivities`` when ``simulate(..., second_order=True)``.
    """

    t: np.ndarray
    deflection: np.ndarray
    contact_force: np.ndarray | None
    vehicle: np.ndarray | None
    d_deflection: np.ndarray | None = None
    sensitivities: tuple[str, ...] = ()
    d2_deflection: np.ndarray | None = None
    pairs: tuple[tuple[str, str], ...] = ()


# ---------------------------------------------------------------------------------------------
# parameter handling and assembly (batch-first, as the physics modules return it)
# ---------------------------------------------------------------------------------------------
def _rows(a, n: int) -> np.ndarray:
    """List of ``n`` scalars / ``(batch,)`` arrays -> ``(b, n)``."""
    if n == 0:
        return np.zeros((1, 0))
    cols = [np.atleast_1d(np.asarray(v)) for v in a]
    b = max(c.shape[0] for c in cols)
    return np.stack([np.broadcast_to(c, (b,)) for c in cols], axis=1)


def _as_float_params(p: Mapping) -> tuple[dict, int]:
    out = {}
    for k, a in p.items():
        a = np.asarray(a)
        if np.iscomplexobj(a):
            raise TypeError(f"parameter {k!r}: complex input is not supported; use "
                            "sensitivities= for exact derivatives")
        if a.ndim > 1:
            raise ValueError(f"parameter {k!r}: must be a scalar or a 1-D (batch,) array, "
                             f"got shape {a.shape}")
        out[k] = a.astype(float)
    shape = np.broadcast_shapes(*(np.shape(v) for v in out.values()))
    return out, (shape[0] if shape else 1)


def _cs_derivative(fun, p: dict, name: str, h=None) -> list[np.ndarray]:
    """Complex-step derivative of every array returned by ``fun(p)`` w.r.t. ``p[name]``
    (imaginary step ``h``, default ``_CS_STEP`` relative)."""
    base = np.atleast_1d(p[name])
    if h is None:
        h = _CS_STEP * np.where(base == 0, 1.0, np.abs(base))
    pc = {k: np.asarray(v, dtype=complex) for k, v in p.items()}
    pc[name] = base + 1j * h
    res = []
    for o in fun(pc):
        o = np.asarray(o)
        res.append(np.imag(o) / h.reshape((-1,) + (1,) * (o.ndim - 1)))
    return res


def _cs_fd_second(fun, p: dict, name_i: str, name_j: str) -> list[np.ndarray]:
    """Second derivative ``d2/(d p_i d p_j)`` of every array returned by ``fun(p)``.

    Fourth-order central difference in ``p_j`` (step ``_FD_STEP`` relative, the four stencil
    points stacked on the batch axis: one call of ``fun``) of the complex-step derivative in
    ``p_i``. Truncation ~ ``h^4`` (~1e-12 relative for the power laws of the assembly, nil for
    polynomials of degree <= 5, e.g. everything linear in a mass, ``E``, ``I`` or ``rho``),
    round-off ~ ``eps / h``. An array that does not depend on ``p_j`` through ``d/dp_i``
    (a bridge matrix and a vehicle mass, say) gets exactly zero: the four complex-step
    derivatives are then bit-identical.
    """
    b = max(np.size(v) for v in p.values())
    base = {k: np.broadcast_to(np.atleast_1d(v), (b,)) for k, v in p.items()}
    xj = base[name_j]
    h = _FD_STEP * np.where(xj == 0, 1.0, np.abs(xj))  # (b,)
    p4 = {k: np.tile(v, 4) for k, v in base.items()}
    p4[name_j] = (xj[None, :] + _FD_STENCIL[:, None] * h[None, :]).ravel()
    xi = base[name_i]  # one imaginary step for all stencil points (also when i == j)
    hc = np.tile(_CS_STEP * np.where(xi == 0, 1.0, np.abs(xi)), 4)
    out = []
    for d in _cs_derivative(fun, p4, name_i, hc):
        d = np.broadcast_to(d, (4 * b,) + d.shape[1:]).reshape((4, b) + d.shape[1:])
        # differences first: identical stencil values give exactly zero
        out.append(((d[3] - d[0]) + 8.0 * (d[1] - d[2]))
                   / (12.0 * h.reshape((-1,) + (1,) * (d.ndim - 2))))
    return out


def _vehicle_matrices(vehicle: Vehicle, p: Mapping) -> list[np.ndarray]:
    """``vehicle.matrices(p)`` checked to be ``(b, n, n)`` x 3 and ``(b, n)``."""
    n = vehicle.n_dof
    out = []
    for A, nd in zip(vehicle.matrices(p), (3, 3, 3, 2), strict=True):
        A = np.asarray(A)
        if A.ndim != nd or A.shape[1:] != (n,) * (nd - 1):
            raise ValueError(f"vehicle {vehicle.model!r}: matrices() returned shape {A.shape}, "
                             f"expected (batch{', n' * (nd - 1)}) with n = {n}")
        out.append(A)
    return out


class _Assembly:
    """Everything parameter dependent: modal matrices, vehicle matrices, axles."""

    def __init__(self, basis: ModalBasis, vehicle: Vehicle, p: dict):
        self.basis, self.vehicle, self.p = basis, vehicle, p
        axles = vehicle.axles(p)
        self.n_axles = len(axles)
        self.tyre = [i for i, a in enumerate(axles) if a.dof is not None]
        self.force = [i for i, a in enumerate(axles) if a.dof is None]
        self.dofs = [axles[i].dof for i in self.tyre]
        self.arrays = self.assemble(p)

    def assemble(self, p):
        """``(M_b, C_b, K_b, M_v, C_v, K_v, G, k_t, c_t, P, offsets)``, batch axis first.

        ``M_b = m``, ``C_b = 2 zeta w m``, ``K_b = w^2 m`` (Eq 5.40 times the modal masses).
        """
        b = self.basis
        axles = self.vehicle.axles(p)
        M, C, K, G = _vehicle_matrices(self.vehicle, p)
        m, w, zeta = b.modal_mass(p), b.omega(p), b.damping_ratio(p)
        return (m, 2.0 * zeta * w * m, w**2 * m, M, C, K, G,
                _rows([axles[i].k_t for i in self.tyre], len(self.tyre)),
                _rows([axles[i].c_t for i in self.tyre], len(self.tyre)),
                _rows([axles[i].P for i in self.force], len(self.force)),
                _rows([a.offset for a in axles], len(axles)))

    def derivative(self, name: str) -> list[np.ndarray]:
        if name in self.basis.shape_parameters:
            raise NotImplementedError(
                f"sensitivities: {name!r} changes the mode shapes / span (the on-span windows); "
                "not supported by the DDM, use finite differences")
        d = _cs_derivative(self.assemble, self.p, name)
        if np.any(d[-1] != 0):
            raise NotImplementedError(
                f"sensitivities: {name!r} moves the contact points (axle offsets); not supported "
                "by the DDM, use finite differences")
        return d

    def second_derivative(self, name_i: str, name_j: str) -> list[np.ndarray]:
        """``d2/(d name_i d name_j)`` of :meth:`assemble` (:func:`_cs_fd_second`)."""
        for n_ in (name_i, name_j):
            self.derivative(n_)  # the same checks (shapes, contact points) as first order
        return _cs_fd_second(self.assemble, self.p, name_i, name_j)


def _last(A):
    """Batch axis first -> last (C-contiguous: strided operands slow every step down)."""
    return np.ascontiguousarray(np.moveaxis(np.asarray(A), 0, -1))


# ---------------------------------------------------------------------------------------------
# contact geometry (batch-last)
# ---------------------------------------------------------------------------------------------
class _Geometry:
    """Shape vectors, slopes and road terms at the contact points, per time node.

    ``at(k)``: the system at ``t_k^-`` (end of the step into node ``k``); ``at(k, True)``: at
    ``t_k^+``. They differ only where an axle is exactly at an abutment. With span and axle
    offsets common to all samples (the usual case) everything is precomputed for all nodes once;
    otherwise evaluated per node and sample. Returned per node: ``W = [Phi; Psi]`` of the tyres
    ``(2 n_c, nm[, B])``, ``Phi_f`` of the moving forces ``(n_f, nm[, B])``, road ``r``, ``v r'``
    ``(n_c, 1|B)`` and the on-span flags ``(n_a, 1|B)``.
    """

    def __init__(self, basis, p, offsets, tyre, force, v, t, road):
        self.basis, self.p, self.v, self.t, self.road = basis, p, v, t, road
        self.tyre, self.force = tyre, force
        L = np.atleast_1d(basis.span(p)).astype(float)
        uniform = [np.ptp(np.atleast_1d(p[k])) == 0 for k in basis.shape_parameters if k in p]
        self.shared = bool(np.ptp(L) == 0 and np.all(np.ptp(offsets, axis=0) == 0)
                           and all(uniform))
        if self.shared:  # one geometry for all samples: evaluate it with batch axis 1
            L, offsets = L[:1], offsets[:1]
            self.p = p = {k: np.atleast_1d(a)[:1] for k, a in p.items()}
        self.L = L[:, None]  # (b, 1)
        self.offsets = offsets  # (b, na)
        if self.shared:
            x = self._x(slice(None))  # (1, nt, na)
            on_arr, on_dep, on = self._masks(x)
            xc = np.clip(x, 0.0, self.L[:, :, None])
            self._phi = (basis.shapes(xc, p) * on[..., None])[0]  # (nt, na, nm)
            self._psi = (v * basis.slopes(xc, p) * on[..., None])[0]
            r, rs = self._road(xc)
            self._r, self._rs = r[0], (v * rs * on)[0]  # (nt, na)
            self._on = (on_arr[0], on_dep[0])
            jump = np.any(on_arr != on_dep, axis=-1)[0]
            self.jumps = set(np.nonzero(jump)[0].tolist()) - {0}
            self._arrive = self._node_arrays(on_arr[0])  # all nodes at once, (nt, ...)

    def _x(self, k):
        """Contact positions ``v t - d_a`` snapped onto the abutments, (b, [nt,] na)."""
        if isinstance(k, slice):
            x = self.v * self.t[k][None, :, None] - self.offsets[:, None, :]
            L = self.L[:, :, None]
        else:
            x = self.v * self.t[k] - self.offsets
            L = self.L
        tol = _SNAP * L
        x = np.where(np.abs(x) < tol, 0.0, x)
        return np.where(np.abs(x - L) < tol, L, x)

    def _masks(self, x):
        L = self.L if x.ndim == 2 else self.L[:, :, None]
        return (x > 0) & (x <= L), (x >= 0) & (x < L), (x >= 0) & (x <= L)

    def _road(self, xc):
        if self.road is None:
            return np.zeros(xc.shape), np.zeros(xc.shape)
        return self.road.elevation(xc), self.road.slope(xc)

    def _node_arrays(self, on, k=slice(None)):
        """Shared geometry at nodes ``k`` for the on-span flags ``on`` (nodes, na)."""
        T, F = self.tyre, self.force
        phi = self._phi[k] * on[..., None]
        psi = self._psi[k] * on[..., None]
        W = np.ascontiguousarray(np.concatenate([phi[..., T, :], psi[..., T, :]], axis=-2))
        return (W, np.ascontiguousarray(phi[..., F, :]), self._r[k][..., T, None],
                (self._rs[k] * on)[..., T, None], on[..., None])

    def at(self, k: int, depart: bool = False):
        T, F = self.tyre, self.force
        if self.shared:
            if depart:
                return self._node_arrays(self._on[1][k], k)
            return tuple(a[k] for a in self._arrive)
        x = self._x(k)  # (B, na)
        on_arr, on_dep, _ = self._masks(x)
        on = on_dep if depart else on_arr
        xc = np.clip(x, 0.0, self.L)
        phi = _last(self.basis.shapes(xc, self.p) * on[..., None])
        psi = _last(self.v * self.basis.slopes(xc, self.p) * on[..., None])
        r, rs = self._road(xc)  # phi, psi: (na, nm, B)
        return (np.concatenate([phi[T], psi[T]]), phi[F], r.T[T], (self.v * rs * on).T[T],
                on.T)

    def is_jump(self, k: int) -> bool:
        if self.shared:
            return k in self.jumps
        on_arr, on_dep, _ = self._masks(self._x(k))
        return bool(np.any(on_arr != on_dep))


# ---------------------------------------------------------------------------------------------
# batch-last linear algebra; every hot operation writes into preallocated buffers (allocating
# ~1 MB temporaries each step makes the allocator return and re-fault pages: 3-5x slower)
# ---------------------------------------------------------------------------------------------
def _proj(W, X, out):
    """``W``-projection of modal states: ``W (r, nm[, B])``, ``X (D, nm, B)`` -> out (D, r, B).

    Shared ``W``: one matrix-vector product per row (faster than a skinny GEMM here).
    """
    if W.ndim == 2:
        for i in range(W.shape[0]):
            np.matmul(W[i], X, out=out[:, i])
    else:
        np.einsum("rjb,djb->drb", W, X, out=out)
    return out


def _inverse(S):
    """Inverse of stacked matrices ``(..., n, n, b)`` (batch last), closed form for n <= 2."""
    n = S.shape[-2]
    if n == 1:
        return 1.0 / S
    if n == 2:
        a, b, c, d = S[..., 0, 0, :], S[..., 0, 1, :], S[..., 1, 0, :], S[..., 1, 1, :]
        idet = 1.0 / (a * d - b * c)
        return np.stack([np.stack([d * idet, -b * idet], -2),
                         np.stack([-c * idet, a * idet], -2)], -3)
    return np.moveaxis(np.linalg.inv(np.moveaxis(S, -1, -3)), -3, -1)


def _mv(A, x, out):
    """Batched mat-vec, batch last: ``A (n, m, b)``, ``x (D, m, B)`` -> out (D, n, B)."""
    return np.einsum("ijb,djb->dib", A, x, out=out)


class _Coefficients:
    """Block elimination of ``(D_b, D_v)`` plus the rank-``n_c`` tyre coupling.

    ``D_b = Mb + gdt Cb + bdt2 Kb`` (diagonal), ``D_v = Mv + gdt Cv + bdt2 Kv``, coupling
    ``kap = bdt2 k + gdt c``, ``ch = bdt2 c``. With ``gdt = bdt2 = 0`` this is the mass matrix
    alone (equilibrium accelerations; no Schur complement then).
    """

    def __init__(self, s, gdt: float, bdt2: float):
        self.Dbi = 1.0 / (s.Mb + gdt * s.Cb + bdt2 * s.Kb)  # (nm, b)
        self.nDbiC, self.nDbiK = -self.Dbi * s.Cb, -self.Dbi * s.Kb
        self.coupled = bdt2 > 0
        n = s.n
        Dv = s.Mv + gdt * s.Cv + bdt2 * s.Kv
        self.Dvi = _inverse(Dv) if n else np.zeros((0, 0, 1))  # (n, n, b)
        self.nDviC = -np.einsum("ijb,jkb->ikb", self.Dvi, s.Cv)
        self.nDviK = -np.einsum("ijb,jkb->ikb", self.Dvi, s.Kv)
        self.DviG = np.einsum("ijb,jb->ib", self.Dvi, s.G)  # (n, b)
        self.DviE = np.ascontiguousarray(self.Dvi[:, s.dofs])  # (n, nc, b)
        self.EDE = self.DviE[s.dofs]  # (nc, nc, b)
        self.kap = bdt2 * s.k + gdt * s.c  # (nc, b)
        self.ch = bdt2 * s.c
        self.nc = len(s.dofs)

    def schur(self, W, per_sample: bool = False):
        """``S^-1``, ``S = I + kap (E^T D_v^-1 E + Phi^T D_b^-1 Phi) + ch Psi^T D_b^-1 Phi``,
        for ``W = [Phi; Psi]`` of one node ``(2 nc, nm[, B])`` or of a block of nodes
        ``(m, 2 nc, nm)`` (shared geometry: one GEMM for the whole block); ``per_sample``:
        ``W`` is ``(2 nc, nm, B)``."""
        nc = self.nc
        if not (nc and self.coupled):
            return None
        if per_sample:
            phi, psi = W[:nc], W[nc:]
            Gpp = np.einsum("ajb,cjb,jb->acb", phi, phi, self.Dbi)
            Gsp = np.einsum("ajb,cjb,jb->acb", psi, phi, self.Dbi)
        else:
            phi, psi = W[..., :nc, :], W[..., nc:, :]
            prod = np.concatenate([phi[..., :, None, :] * phi[..., None, :, :],
                                   psi[..., :, None, :] * phi[..., None, :, :]], axis=-3)
            lead = prod.shape[:-3]
            G = (prod.reshape(-1, prod.shape[-1]) @ self.Dbi).reshape(
                lead + (2, nc, nc, -1))
            Gpp, Gsp = G[..., 0, :, :, :], G[..., 1, :, :, :]
        S = (np.eye(nc)[:, :, None] + self.kap[:, None] * (self.EDE + Gpp)
             + self.ch[:, None] * Gsp)
        return _inverse(S)


class _Work:
    """State and scratch buffers of ``D`` solution directions (1: the response; k: the DDM)."""

    def __init__(self, D, nm, n, nc, B):
        e = np.zeros
        self.q, self.qd, self.qdd, self.uq, self.vq, self.aq, self.tq, self.exq = (
            e((D, nm, B)) for _ in range(8))
        self.y, self.yd, self.ydd, self.uy, self.vy, self.ay, self.ty, self.exy = (
            e((D, n, B)) for _ in range(8))
        self.f, self.rhs, self.tf, self.exf, self.Pv = (e((D, nc, B)) for _ in range(5))
        self.Pu, self.Pa = e((D, 2 * nc, B)), e((D, 2 * nc, B))

    def predict(self, dt, c1, c2):
        """u~ = u + dt v + c1 a, v~ = v + c2 a (Eqs A.1-A.2 without the new acceleration)."""
        for u, v, a, uu, vv, tt in ((self.q, self.qd, self.qdd, self.uq, self.vq, self.tq),
                                    (self.y, self.yd, self.ydd, self.uy, self.vy, self.ty)):
            np.multiply(v, dt, out=uu)
            uu += u
            np.multiply(a, c1, out=tt)
            uu += tt
            np.multiply(a, c2, out=vv)
            vv += v

    def correct(self, bdt2, gdt):
        """u = u~ + bdt2 a, v = v~ + gdt a; the new acceleration becomes the state's."""
        for u, v, uu, vv, a in ((self.q, self.qd, self.uq, self.vq, self.aq),
                                (self.y, self.yd, self.uy, self.vy, self.ay)):
            np.multiply(a, bdt2, out=u)
            u += uu
            np.multiply(a, gdt, out=v)
            v += vv
        self.accept()

    def at_state(self):
        """Use the current state itself as the 'predictor' (equilibrium solve)."""
        for a, b in ((self.uq, self.q), (self.vq, self.qd), (self.uy, self.y),
                     (self.vy, self.yd)):
            np.copyto(a, b)

    def accept(self):
        self.qdd, self.aq = self.aq, self.qdd
        self.ydd, self.ay = self.ay, self.ydd


class _System:
    """The coupled system of one (chunk of a) batch, all arrays batch-last."""

    def __init__(self, basis, vehicle, p, v, t, road, beta, gamma):
        self.asm = asm = _Assembly(basis, vehicle, p)
        Mb, Cb, Kb, Mv, Cv, Kv, G, k, c, P, offsets = asm.arrays
        self.Mb, self.Cb, self.Kb = _last(Mb), _last(Cb), _last(Kb)  # (nm, b)
        self.Mv, self.Cv, self.Kv = _last(Mv), _last(Cv), _last(Kv)  # (n, n, b)
        self.G = _last(G)  # (n, b)
        self.k, self.c, self.P = _last(k), _last(c), _last(P)  # (nc, b), (nf, b)
        self.T, self.F, self.dofs = asm.tyre, asm.force, asm.dofs
        self.nc, self.n, self.nm = len(self.T), vehicle.n_dof, basis.n_modes
        self.geo = _Geometry(basis, p, offsets.astype(float), self.T, self.F, float(v), t, road)
        dt = float(t[1] - t[0])
        self.dt, self.bdt2, self.gdt = dt, beta * dt**2, gamma * dt
        self.c1, self.c2 = (0.5 - beta) * dt**2, (1.0 - gamma) * dt
        self.step = _Coefficients(self, self.gdt, self.bdt2)
        self.mass = _Coefficients(self, 0.0, 0.0)

    def solve(self, w: _Work, co: _Coefficients, Si, g, exq: bool, exy, exf: bool):
        """Accelerations from ``(M + gdt C + bdt2 K) a = F - C v~ - K u~`` (or ``M a = ...``).

        Reads the predictor ``w.uq, w.vq, w.uy, w.vy`` and the loads ``w.exq`` (modal loads
        other than the tyres), ``w.exy`` (vehicle loads; ``exy="G"``: gravity instead)
        and ``w.exf`` (tyre-force terms not proportional to the state: road terms, or the DDM's
        explicit parameter derivative); writes ``w.aq, w.ay`` and the tyre forces ``w.f`` at
        the new state. The diagonal modal block and the vehicle block are eliminated and the
        ``n_c x n_c`` Schur complement ``Si`` is applied (see the module docstring).
        """
        nc, dofs = self.nc, self.dofs
        W = g[0]
        aq, tq, ay, ty = w.aq, w.tq, w.ay, w.ty
        np.multiply(co.nDbiC, w.vq, out=aq)
        np.multiply(co.nDbiK, w.uq, out=tq)
        aq += tq
        if exq:
            np.multiply(co.Dbi, w.exq, out=tq)
            aq += tq
        if self.n:
            _mv(co.nDviC, w.vy, ay)
            ay += _mv(co.nDviK, w.uy, ty)
            if exy == "G":
                ay += co.DviG
            elif exy:
                ay += _mv(co.Dvi, w.exy, ty)
        if not nc:
            return
        f, tf = w.f, w.tf
        Pu, Pv = _proj(W, w.uq, w.Pu), _proj(W[:nc], w.vq, w.Pv)
        for i, d in enumerate(dofs):  # tyre forces at the predictor, Eqs 5.37-5.38
            np.subtract(w.uy[:, d], Pu[:, i], out=f[:, i])
            f[:, i] *= self.k[i]
            np.subtract(w.vy[:, d], Pv[:, i], out=tf[:, i])
            tf[:, i] -= Pu[:, nc + i]
            tf[:, i] *= self.c[i]
            f[:, i] += tf[:, i]
            if exf:
                f[:, i] += w.exf[:, i]
        if co.coupled:  # contact forces at t_{k+1} from the Schur complement
            Pa, rhs = _proj(W, aq, w.Pa), w.rhs
            for i, d in enumerate(dofs):
                np.subtract(ay[:, d], Pa[:, i], out=rhs[:, i])
                rhs[:, i] *= co.kap[i]
                np.multiply(Pa[:, nc + i], co.ch[i], out=tf[:, i])
                rhs[:, i] -= tf[:, i]
                rhs[:, i] += f[:, i]
            if nc == 1:
                np.multiply(rhs, Si[0, 0], out=f)
            else:
                np.einsum("acb,dcb->dab", Si, rhs, out=f)
        for i in range(nc):
            np.multiply(W[i] if W.ndim == 3 else W[i][:, None], f[:, i, None, :], out=tq)
            tq *= co.Dbi
            aq += tq
        if self.n:
            ay -= np.einsum("icb,dcb->dib", co.DviE, f, out=ty)

    def loads(self, w: _Work, g):
        """Primal loads into ``w``: moving forces, road terms ``k r + c v r'``; -> flags."""
        if self.F:
            w.exq[0] = sum(phi_f[:, None] * self.P[i] if phi_f.ndim == 1 else phi_f * self.P[i]
                           for i, phi_f in enumerate(g[1]))
        for i in range(self.nc):
            w.exf[0, i] = self.k[i] * g[2][i] + self.c[i] * g[3][i]
        return bool(self.F), "G", bool(self.nc)

    def pseudo(self, Dw: _Work, w: _Work, dA, g, explicit: bool = True):
        """DDM pseudo-load ``dF - dM a - dC v - dK u`` at a node into ``Dw``'s load buffers;
        -> flags as :meth:`loads`.

        ``dA``: assembly derivatives stacked over ``D`` directions (:meth:`derivatives`);
        ``w``: the state they multiply, one (``D = 1``, the primal, broadcast) or ``D``
        directions. In the tyre force ``f = k s + c s'`` the explicit term is
        ``dk s + dc s'`` with ``s = y_a - Phi^T q + r``, ``s' = y_a' - Phi^T q' - Psi^T q + v r'``.
        ``explicit=False`` gives the bilinear cross terms of the second-order recursion,
        ``-dM da - dC dv - dK du`` and ``dk ds + dc ds'``: no loads ``dG``, ``dP`` and no road
        (``r`` does not depend on the parameters). ``w`` may be ``Dw`` itself (its state
        arrays are only read, its load and scratch buffers only written).
        """
        nc, dofs = self.nc, self.dofs
        one = w.q.shape[0] == 1
        exq = dA["bridge"]
        if exq:
            np.multiply(dA["nMb"], w.qdd, out=Dw.exq)
            Dw.exq += np.multiply(dA["nCb"], w.qd, out=Dw.tq)
            Dw.exq += np.multiply(dA["nKb"], w.q, out=Dw.tq)
        if self.F and explicit and dA["force"]:
            for i, phi_f in enumerate(g[1]):
                bp = (phi_f[:, None] if phi_f.ndim == 1 else phi_f) * dA["P"][:, i, None]
                if exq:
                    Dw.exq += bp
                else:
                    Dw.exq[...] = bp
                    exq = True
        exy = dA["vehicle"]
        if exy:
            if explicit:
                Dw.exy[...] = dA["G"]
            else:
                Dw.exy[...] = 0.0
            spec = "kijb,jb->kib" if one else "kijb,kjb->kib"
            for key, z in (("Mv", w.ydd), ("Cv", w.yd), ("Kv", w.y)):
                Dw.exy -= np.einsum(spec, dA[key], z[0] if one else z, out=Dw.ty)
        exf = bool(nc) and dA["tyre"]
        if exf:
            W = g[0]
            Pq = _proj(W, w.q, w.Pu)
            Pqd = _proj(W[:nc], w.qd, w.Pv)
            for i, d in enumerate(dofs):
                s = w.y[:, d] - Pq[:, i]
                sd = w.yd[:, d] - Pqd[:, i] - Pq[:, nc + i]
                if explicit:
                    s += g[2][i]
                    sd += g[3][i]
                np.multiply(dA["k"][:, i], s, out=Dw.exf[:, i])
                Dw.exf[:, i] += dA["c"][:, i] * sd
        return exq, exy, exf

    def pseudo2(self, D2w: _Work, Xw: _Work, Dw: _Work, w: _Work, d2, g):
        """Second-order pseudo-load for the pairs ``(i_p, j_p)`` into ``D2w``'s load buffers::

            d2F - d2M a - d2C v - d2K u                               (explicit, primal w)
              - dM_i da_j - dC_i dv_j - dK_i du_j - (same with i <-> j)  (cross, first order)

        and, in the tyre force, ``d2k s + d2c s' + dk_i ds_j + dc_i ds'_j + (i <-> j)``.
        The first-order states are gathered into ``Xw`` (``2 P`` directions: ``j`` then
        ``i``) against the first derivatives ``dA_i`` then ``dA_j`` (``d2["cross"]``); the
        halves are summed. -> flags as :meth:`loads`.
        """
        J2 = d2["J2"]
        for name in ("q", "qd", "qdd", "y", "yd", "ydd"):
            np.take(getattr(Dw, name), J2, axis=0, out=getattr(Xw, name), mode="clip")
        fx = self.pseudo(Xw, Xw, d2["cross"], g, explicit=False)
        fe = (self.pseudo(D2w, w, d2["d2A"], g) if d2["d2A"]["any"]
              else (False, False, False))
        P = D2w.q.shape[0]
        for on_x, on_e, (a, x) in zip(fx, fe, ((D2w.exq, Xw.exq), (D2w.exy, Xw.exy),
                                              (D2w.exf, Xw.exf)), strict=True):
            if on_x:
                if on_e:
                    a += x[:P]
                else:
                    np.copyto(a, x[:P])
                a += x[P:]
        return tuple(bool(a or b) for a, b in zip(fx, fe, strict=True))

    def derivatives(self, names):
        """Assembly derivatives stacked over the parameters, batch-last: dict of arrays."""
        return _stack_derivatives([self.asm.derivative(nm_) for nm_ in names])

    def second_derivatives(self, pairs, names, dA):
        """Everything :meth:`pseudo2` needs for ``pairs`` of indices into ``names``: the
        assembly second derivatives ``d2A`` stacked over the pairs and the first derivatives
        re-stacked for the cross terms (``dA[i_p]`` then ``dA[j_p]``, against the first-order
        states ``j_p`` then ``i_p``, ``J2``)."""
        I = np.array([i for i, _ in pairs], dtype=np.intp)
        J = np.array([j for _, j in pairs], dtype=np.intp)
        d2A = _stack_derivatives([self.asm.second_derivative(names[i], names[j])
                                  for i, j in pairs])
        I2 = np.concatenate([I, J])
        cross = {key: (val[I2] if isinstance(val, np.ndarray) else val)
                 for key, val in dA.items()}
        return {"d2A": d2A, "cross": cross, "J2": np.concatenate([J, I])}


_DERIV_KEYS = ("Mb", "Cb", "Kb", "Mv", "Cv", "Kv", "G", "k", "c", "P")


def _stack_derivatives(ders):
    """Assembly derivatives (lists as :meth:`_Assembly.assemble` minus the offsets) stacked
    over the directions, batch-last, with the flags of the blocks that are not zero."""
    def stack(i):
        lead = max(d[i].shape[0] for d in ders)
        return np.stack([_last(np.broadcast_to(d[i], (lead,) + d[i].shape[1:]))
                         for d in ders])

    dA = {key: stack(i) for i, key in enumerate(_DERIV_KEYS)}
    for key in ("Mb", "Cb", "Kb"):
        dA["n" + key] = -dA[key]
    dA["bridge"] = bool(np.any(dA["Mb"]) or np.any(dA["Cb"]) or np.any(dA["Kb"]))
    dA["vehicle"] = bool(any(np.any(dA[key]) for key in ("Mv", "Cv", "Kv", "G")))
    dA["tyre"] = bool(np.any(dA["k"]) or np.any(dA["c"]))
    dA["force"] = bool(np.any(dA["P"]))
    dA["any"] = dA["bridge"] or dA["vehicle"] or dA["tyre"] or dA["force"]
    return dA


# ---------------------------------------------------------------------------------------------
# dense kernel for small batches
# ---------------------------------------------------------------------------------------------
def _per(a, B: int) -> np.ndarray:
    """Batch axis last (length 1 or ``B``) -> first, broadcast to ``B``."""
    a = np.asarray(a)
    return np.moveaxis(np.broadcast_to(a, a.shape[:-1] + (B,)), -1, 0)


class _Dense:
    """The same Newmark step with the assembled ``(N, N)`` matrices, ``N = n_modes + n_dof``,
    for a few samples (batch first) and a shared geometry.

    With ``B`` small, the block elimination's cost is the Python overhead of its many small
    operations, paid again for every DDM level. Here the response and all DDM directions are
    one stacked state ``Z = [u | v | a]`` of shape ``(B, 1 + K + P, 3N)``, and predictor,
    effective solve and corrector are folded, per node, into one ``(3N, 3N)`` matrix::

        a' = A_k^-1 (F_k - K_k u - (C_k + dt K_k) v - (c2 C_k + c1 K_k) a),
        A_k = M + gamma dt C_k + beta dt^2 K_k,
        [u', v', a'] = [u + dt v + c1 a + beta dt^2 a', v + c2 a + gamma dt a', a']

    (``c1 = (1/2 - beta) dt^2``, ``c2 = (1 - gamma) dt``; Eqs A.1-A.2 and the acceleration
    form in the module docstring), so ``Z' = Z T_k + e_k`` for every level at once
    (``e_k``: the load, level 0 only). The DDM levels then add their pseudo-loads in order,
    ``Q A_k^-T [beta dt^2 | gamma dt | 1]``. The matrices of ``blk`` nodes are built and
    inverted together. Initial state and re-equilibrations are the block path's
    (:func:`_integrate`), the state copied in and out. Same numbers as the block elimination
    to round-off (tests).
    """

    blk = 128

    def __init__(self, S: _System, dA, d2, pairs, B: int):
        self.S, self.B = S, B
        nm, n, nc = S.nm, S.n, S.nc
        self.N = N = nm + n
        self.K = 0 if dA is None else dA["G"].shape[0]
        self.P = len(pairs)
        I = np.eye(N)
        dt, c1, c2 = S.dt, S.c1, S.c2
        # predictor [u~, v~, 0] = Z Pred (Eqs A.1-A.2 without the new acceleration)
        self.Pred = np.block([[I, 0 * I, 0 * I], [dt * I, I, 0 * I],
                              [c1 * I, c2 * I, 0 * I]])
        self.Cr = np.concatenate([S.bdt2 * I, S.gdt * I, I], axis=1)  # (N, 3N)

        def blockdiag(b_diag, v_mat):  # (.., nm, b), (.., n, n, b) -> (B, .., N, N)
            bd, vm = _per(b_diag, B), _per(v_mat, B)
            out = np.zeros(bd.shape[:-1] + (N, N))
            out[..., np.arange(nm), np.arange(nm)] = bd
            out[..., nm:, nm:] = vm
            return out

        self._bd = blockdiag
        self.M = blockdiag(S.Mb, S.Mv)
        self.C0 = blockdiag(S.Cb, S.Cv)
        self.K0 = blockdiag(S.Kb, S.Kv)
        self.G = np.zeros((B, N))
        self.G[:, nm:] = _per(S.G, B)
        self.k, self.c = _per(S.k, B), _per(S.c, B)  # (B, nc)
        self.Pf = _per(S.P, B)  # (B, nf)
        self.E = np.zeros((nc, N))  # tyre DOF selectors e_a
        for i, d in enumerate(S.dofs):
            self.E[i, nm + d] = 1.0
        self.d1 = self._derivs(dA) if self.K else None
        if self.P:
            self.d2, self.dc = self._derivs(d2["d2A"]), self._derivs(d2["cross"])
            self.J2 = 1 + d2["J2"]  # rows of the first-order directions in Z
        self._k0 = -(1 << 62)  # no block yet

    def _derivs(self, dA):
        """Dense derivative arrays, direction-major: ``D = [dK | dC | dM]`` (B, D, N, 3N)
        (``-D z`` is ``-dK u - dC v - dM a``), loads ``G = [0; dG]`` (B, D, N), ``P``
        (B, D, nf), tyre ``kc = [dk | dc]`` (B, D, 2 nc)."""
        B, bd = self.B, self._bd
        D = np.concatenate([bd(dA["Kb"], dA["Kv"]), bd(dA["Cb"], dA["Cv"]),
                            bd(dA["Mb"], dA["Mv"])], axis=-1)
        G = np.zeros((B, dA["G"].shape[0], self.N))
        G[:, :, self.S.nm:] = _per(dA["G"], B)
        kc = np.concatenate([_per(dA["k"], B), _per(dA["c"], B)], axis=-1)
        return {"D": D, "G": G, "P": _per(dA["P"], B), "kc": kc, "tyre": dA["tyre"],
                "force": dA["force"], "any": dA["any"]}

    def _block(self, k0: int):
        """Matrices of the nodes ``k0 .. k0 + blk - 1`` (arrival side, Eqs 5.42-5.43)::

            C_k = C_0 + sum_a c_a b_a b_a^T,   K_k = K_0 + sum_a b_a (k_a b_a - c_a p_a)^T,
            F_k = [Phi_f^T P; G] - sum_a b_a (k_a r_a + c_a v r_a')

        with ``b_a = [-phi_a; e_a]`` and ``p_a = [v phi_a'; 0]`` (tyre deflection
        ``s_a = b_a^T z + r_a``, rate ``s_a' = b_a^T z' - p_a^T z + v r_a'``).
        """
        S, N, nm, nc = self.S, self.N, self.S.nm, self.S.nc
        sl = slice(k0, k0 + self.blk)
        W, Phi_f, r, rs = (a[sl] for a in S.geo._arrive[:4])
        m = W.shape[0]
        Bv = np.zeros((m, nc, N))
        Bv[:, :, :nm] = -W[:, :nc]
        Bv += self.E
        Pv = np.zeros((m, nc, N))
        Pv[:, :, :nm] = W[:, nc:]
        r, rs = r[..., 0], rs[..., 0]  # (m, nc)
        C = self.C0 + np.einsum("bA,mAi,mAj->mbij", self.c, Bv, Bv)
        K = (self.K0 + np.einsum("mAi,bA,mAj->mbij", Bv, self.k, Bv)
             - np.einsum("mAi,bA,mAj->mbij", Bv, self.c, Pv))
        F = (self.G - np.einsum("mAi,bA,mA->mbi", Bv, self.k, r)
             - np.einsum("mAi,bA,mA->mbi", Bv, self.c, rs))
        if S.F:
            F[..., :nm] += np.einsum("mfj,bf->mbj", Phi_f, self.Pf)
        AiT = np.swapaxes(np.linalg.inv(self.M + S.gdt * C + S.bdt2 * K), -1, -2)
        tr = lambda X: np.swapaxes(X, -1, -2)  # noqa: E731
        H = -np.concatenate([tr(K), tr(C + S.dt * K), tr(S.c2 * C + S.c1 * K)], axis=-2)
        self._AiCr = AiT @ self.Cr  # (m, B, N, 3N): pseudo-load -> state increment
        self._T = self.Pred + (H @ AiT) @ self.Cr  # (m, B, 3N, 3N): T_k
        self._e = ((F[..., None, :] @ AiT) @ self.Cr)[..., 0, :]  # (m, B, 3N)
        Sk = np.zeros((m, 3 * N, 2 * nc))  # [u; v; a] -> [s - r, s' - v r']
        Sk[:, :N, :nc] = tr(Bv)
        Sk[:, :N, nc:] = -tr(Pv)
        Sk[:, N:2 * N, nc:] = tr(Bv)
        self._Sk, self._rr = Sk, np.concatenate([r, rs], axis=-1)[:, None, None, :]
        self._BB = np.concatenate([Bv, Bv], axis=1)  # (m, 2 nc, N)
        self._Phi_f = Phi_f
        self._k0 = k0

    def _pseudo(self, d, z, i, sv=None):
        """``-D z - [dk | dc] [s | s'] [b; b]`` (B, D, N) for states ``z`` (B, D or 1, 3N);
        ``sv`` the tyre terms (primal, with the road) or from ``z`` (cross terms)."""
        Q = -(d["D"] @ z[..., None])[..., 0]
        if d["tyre"]:
            if sv is None:
                sv = z @ self._Sk[i]
            Q -= (d["kc"] * sv) @ self._BB[i]
        return Q

    def _loads(self, d, i):
        """Explicit loads ``[Phi_f^T dP; dG]`` of the derivative set ``d`` at block node i."""
        if not (self.S.F and d["force"]):
            return d["G"]
        out = d["G"].copy()
        out[..., :self.S.nm] += np.einsum("fj,bdf->bdj", self._Phi_f[i], d["P"])
        return out

    def step(self, k1: int, Z: np.ndarray) -> np.ndarray:
        """One Newmark step of all levels, ``Z`` (B, 1 + K + P, 3N) -> the new ``Z``;
        also the primal tyre forces ``(B, nc)`` at ``t_{k+1}``."""
        K, P, nc = self.K, self.P, self.S.nc
        if not self._k0 <= k1 < self._k0 + self.blk:
            self._block(k1)
        i = k1 - self._k0
        Zn = Z @ self._T[i]  # every level, without its pseudo-load
        Zn[:, 0] += self._e[i]
        sv = Zn[:, :1] @ self._Sk[i] + self._rr[i]  # primal [s | s'] (B, 1, 2 nc)
        if K:  # first order: dF - dM a - dC v - dK u (Eqs A.8-A.11 re-derived)
            Q1 = self._loads(self.d1, i) + self._pseudo(self.d1, Zn[:, :1], i, sv)
            Zn[:, 1:1 + K] += Q1 @ self._AiCr[i]
        if P:  # second order: cross terms of the first-order states, then d2F - d2M a - ...
            Qc = self._pseudo(self.dc, Zn[:, self.J2], i)
            Q2 = Qc[:, :P] + Qc[:, P:]
            if self.d2["any"]:
                Q2 += self._loads(self.d2, i) + self._pseudo(self.d2, Zn[:, :1], i, sv)
            Zn[:, 1 + K:] += Q2 @ self._AiCr[i]
        f = self.k * sv[:, 0, :nc] + self.c * sv[:, 0, nc:]
        return Zn, f

    # -- state transfer to and from the block path's work arrays --------------------------
    def levels(self, ws):
        """``(work, rows of Z)`` of each level present."""
        K = self.K
        rows = [slice(0, 1), slice(1, 1 + K), slice(1 + K, 1 + K + self.P)]
        return [(w, r) for w, r in zip(ws, rows, strict=True) if w is not None]

    def fields(self, w):
        nm, N = self.S.nm, self.N
        return ((w.q, 0, nm), (w.y, nm, N), (w.qd, N, N + nm), (w.yd, N + nm, 2 * N),
                (w.qdd, 2 * N, 2 * N + nm), (w.ydd, 2 * N + nm, 3 * N))

    def load(self, ws, Z):
        for w, r in self.levels(ws):
            for a, lo, hi in self.fields(w):
                Z[:, r, lo:hi] = a.transpose(2, 0, 1)

    def store(self, ws, Z):
        for w, r in self.levels(ws):
            for a, lo, hi in self.fields(w):
                a[...] = Z[:, r, lo:hi].transpose(1, 2, 0)


# ---------------------------------------------------------------------------------------------
# the solver
# ---------------------------------------------------------------------------------------------
def simulate(beam, p: Mapping, vehicle: Vehicle, v: float, x: float, t: np.ndarray,
             road=None, sensitivities: Sequence[str] | None = None, beta: float = 0.25,
             gamma: float = 0.5, *, second_order: bool | Sequence[tuple[str, str]] = False,
             n_threads: int | None = None, histories: bool = True,
             kernel: str = "auto") -> CoupledResult:
    """Coupled vehicle-bridge response by Newmark-beta, vectorised over a sample batch.

    Parameters
    ----------
    beam : :class:`vbi.bridge.ModalBeam` or any :class:`ModalBasis`.
    p : bridge parameters (``L, E, I, rho, zeta`` for the analytic beam) and
        ``vehicle.parameters``; floats or ``(batch,)`` arrays.
    vehicle : a :class:`vbi.vehicles.Vehicle` (only its ``matrices`` and ``axles``).
    v : speed, m/s; the front axle enters at ``t = 0``, axle ``a`` at ``offset_a / v``.
    x : response position, m.
    t : uniform time grid ``k dt`` starting at 0.
    road : ``None`` (smooth) or a profile with ``elevation(x)`` and ``slope(x)`` (upward).
    sensitivities : parameter names for exact derivatives of the deflection (DDM).
    beta, gamma : Newmark parameters (Eqs A.1-A.2); default average acceleration.
    second_order : exact second derivatives of the deflection (second-order DDM, see the
        module docstring): ``True`` for the full symmetric block over ``sensitivities``
        (``d2_deflection (batch, k, k, nt)``), or a sequence of name pairs ``(a, b)``, both in
        ``sensitivities`` (``d2_deflection (batch, n_pairs, nt)``, in the order given; mixed
        random x interval pairs ``(rho, m1)`` etc. are what RIMM/RIPM need, Eq 4.4).
    n_threads : threads, one per batch chunk of at least 2,048 samples (default: up to 2);
        samples are independent, so the split does not change the results.
    histories : keep ``contact_force`` and ``vehicle``; ``False`` returns them as ``None``
        (a quarter car's histories are 3x the deflection's memory: at 10,000 samples and
        8,001 steps 1.9 GB, about a quarter of the run time in first-touch page faults).
    kernel : ``"block"`` (block elimination, vectorised over the batch), ``"dense"`` (the
        assembled matrices, for a few samples with a common geometry: single runs with
        sensitivities are ~10x faster) or ``"auto"`` (dense for batch chunks of at most 8
        samples with a common geometry). Both give the same numbers to round-off.

    Returns
    -------
    CoupledResult
        ``deflection (batch, nt)``, ``contact_force (batch, n_axles, nt)``,
        ``vehicle (batch, n_dof, nt)``, ``d_deflection (batch, k, nt)`` or ``None``,
        ``d2_deflection`` (shape above) or ``None``.
    """
    basis = as_basis(beam)
    t = np.asarray(t, dtype=float)
    if t.ndim != 1 or t.size < 2 or t[0] != 0.0:
        raise ValueError("t: must be a 1-D uniform grid k*dt starting at 0 with >= 2 points")
    dt = float(t[1] - t[0])
    if dt <= 0 or not np.allclose(np.diff(t), dt, rtol=1e-9, atol=0):
        raise ValueError("t: must be uniform and increasing")
    if not v > 0:
        raise ValueError(f"v: the speed must be positive, got {v}")
    if not (beta > 0 and gamma > 0):
        raise ValueError(f"beta, gamma: invalid Newmark parameters ({beta}, {gamma})")
    missing = [k for k in vehicle.parameters if k not in p]
    if missing:
        raise KeyError(f"p: vehicle parameter(s) {missing} missing for {vehicle.model!r}")
    pf, nb = _as_float_params(p)
    names = tuple(sensitivities or ())
    for n_ in names:
        if n_ not in pf:
            raise KeyError(f"sensitivities: unknown parameter {n_!r}; available: {tuple(pf)}")
    if kernel not in ("auto", "block", "dense"):
        raise ValueError(f"kernel: must be 'auto', 'block' or 'dense', got {kernel!r}")
    full = second_order is True
    pairs = _pairs(second_order, names)

    probe = _Assembly(basis, vehicle, {k: np.atleast_1d(a)[:1] for k, a in pf.items()})
    na, n, K, nt, P = probe.n_axles, vehicle.n_dof, len(names), t.size, len(pairs)
    for n_ in names:  # fail early, before any integration
        probe.derivative(n_)
    outs = (np.zeros((nt, nb)), np.zeros((nt, na, nb)) if histories else None,
            np.zeros((nt, n, nb)) if histories else None, np.zeros((nt, K, nb)) if K else None,
            np.zeros((nt, P, nb)) if P else None)

    if n_threads is None:
        n_threads = min(2, os.cpu_count() or 1)
    n_chunks = max(1, min(int(n_threads), nb // _MIN_CHUNK))  # one chunk per thread
    edges = np.linspace(0, nb, n_chunks + 1).astype(int)

    def run(i):
        lo, hi = int(edges[i]), int(edges[i + 1])
        pc = {k: (a[lo:hi] if a.ndim and a.shape[0] == nb and nb > 1 else a)
              for k, a in pf.items()}
        _integrate(basis, pc, vehicle, float(v), float(x), t, road, names, pairs, beta, gamma,
                   [None if o is None else o[..., lo:hi] for o in outs], hi - lo, kernel)

    if n_chunks == 1:
        run(0)
    else:
        with ThreadPoolExecutor(n_chunks) as ex:
            for fut in [ex.submit(run, i) for i in range(n_chunks)]:
                fut.result()
    w, fc, yv, dw, d2w = outs
    if d2w is not None:
        d2w = d2w.transpose(2, 1, 0)  # (batch, P, nt)
        if full:  # mirror the upper triangle into the symmetric (batch, k, k, nt) block
            H = np.empty((nb, K, K, nt))
            for q, (i, j) in enumerate(pairs):
                H[:, i, j] = H[:, j, i] = d2w[:, q]
            d2w = H
    return CoupledResult(t=t, deflection=w.T,
                         contact_force=None if fc is None else fc.transpose(2, 1, 0),
                         vehicle=None if yv is None else yv.transpose(2, 1, 0),
                         d_deflection=None if dw is None else dw.transpose(2, 1, 0),
                         sensitivities=names, d2_deflection=d2w,
                         pairs=tuple((names[i], names[j]) for i, j in pairs))


def _pairs(second_order, names) -> list[tuple[int, int]]:
    """Index pairs into ``names`` for ``second_order`` (``True``: the upper triangle)."""
    if second_order is False or second_order is None:
        return []
    if second_order is True:
        if not names:
            raise ValueError("second_order: needs sensitivities (the first-order DDM)")
        return [(i, j) for i in range(len(names)) for j in range(i, len(names))]
    if isinstance(second_order, str):
        raise TypeError("second_order: expected True or a sequence of (name, name) pairs")
    out = []
    for pr in second_order:
        if isinstance(pr, str) or len(pr) != 2:
            raise TypeError(f"second_order: each entry must be a (name, name) pair, got {pr!r}")
        for n_ in pr:
            if n_ not in names:
                raise KeyError(f"second_order: {n_!r} is not in sensitivities {names}; the "
                               "second-order DDM needs its first-order DDM")
        out.append((names.index(pr[0]), names.index(pr[1])))
    return out


def _integrate(basis, p, vehicle, v, x, t, road, names, pairs, beta, gamma, outs, nb,
               kernel="auto"):
    """Newmark time stepping of one batch chunk; writes the time-major ``outs`` in place.

    Three levels share every node's effective matrix (Schur complement): the response, the
    first-order DDM (``names``) and the second-order DDM (``pairs`` of indices into
    ``names``); each level's pseudo-load needs the levels below at the same node, so they are
    advanced in that order.
    """
    out_w, out_f, out_y, out_d, out_d2 = outs
    S = _System(basis, vehicle, p, v, t, road, beta, gamma)
    geo, step, mass = S.geo, S.step, S.mass
    T, F, n, nm, nc = S.T, S.F, S.n, S.nm, S.nc
    dt, bdt2, gdt, c1, c2 = S.dt, S.bdt2, S.gdt, S.c1, S.c2
    Lb = np.size(basis.span(geo.p))
    phix = _last(basis.shapes(np.full((Lb, 1), x), geo.p)[:, 0, :])  # (nm, b)
    phix = phix[:, 0].copy() if phix.shape[1] == 1 else phix

    def deflection(q, out):  # W(x) = phi(x)^T q
        if phix.ndim == 1:
            np.matmul(phix, q, out=out)
        else:
            out[...] = (phix * q).sum(-2)

    def record(k, w, on):
        if out_f is None:
            return
        for i, a in enumerate(T):
            np.multiply(w.f[0, i], on[a], out=out_f[k, a])
        for i, a in enumerate(F):
            np.multiply(S.P[i], on[a], out=out_f[k, a])
        out_y[k] = w.y[0]

    # initial state: bridge at rest, vehicle in static equilibrium on the rigid road (t = 0)
    w = _Work(1, nm, n, nc, nb)
    g0 = geo.at(0, depart=True)
    if n:
        Kst = S.Kv + np.zeros((1, 1, nb))
        rhs = S.G + np.zeros((1, nb))
        for i, d in enumerate(S.dofs):
            Kst[d, d] += S.k[i]
            rhs[d] -= S.k[i] * g0[2][i]
        Ksti = _inverse(Kst)
        w.y[0] = np.einsum("ijb,jb->ib", Ksti, rhs)
    w.at_state()
    S.solve(w, mass, None, g0, *S.loads(w, g0))
    w.accept()
    record(0, w, g0[4])

    K, P = len(names), len(pairs)
    if K:  # d y_0 = K_st^-1 (dG - E dk r_0 - dK_st y_0); the bridge stays at rest (dq_0 = 0)
        dA = S.derivatives(names)
        Dw = _Work(K, nm, n, nc, nb)
        if n:
            rhs = dA["G"] - np.einsum("kijb,jb->kib", dA["Kv"], w.y[0]) + np.zeros((K, n, nb))
            for i, d in enumerate(S.dofs):
                rhs[:, d] -= dA["k"][:, i] * (w.y[0, d] + g0[2][i])
            Dw.y[...] = np.einsum("ijb,kjb->kib", Ksti, rhs)
        Dw.at_state()
        S.solve(Dw, mass, None, g0, *S.pseudo(Dw, w, dA, g0))
        Dw.accept()
    if P:  # d2 y_0 = K_st^-1 (d2G - E d2k r_0 - d2K_st y_0 - dK_st,i dy_j - dK_st,j dy_i)
        d2 = S.second_derivatives(pairs, names, dA)
        d2A, cr, J2 = d2["d2A"], d2["cross"], d2["J2"]
        D2w, Xw = _Work(P, nm, n, nc, nb), _Work(2 * P, nm, n, nc, nb)
        if n:
            yj = Dw.y[J2]  # (2P, n, B): dy_j then dy_i, against dK_st,i then dK_st,j
            rhs = (d2A["G"] - np.einsum("kijb,jb->kib", d2A["Kv"], w.y[0])
                   + np.zeros((P, n, nb)))
            cx = -np.einsum("kijb,kjb->kib", cr["Kv"], yj)
            for i, d in enumerate(S.dofs):
                rhs[:, d] -= d2A["k"][:, i] * (w.y[0, d] + g0[2][i])
                cx[:, d] -= cr["k"][:, i] * yj[:, d]
            rhs += cx[:P] + cx[P:]
            D2w.y[...] = np.einsum("ijb,kjb->kib", Ksti, rhs)
        D2w.at_state()
        S.solve(D2w, mass, None, g0, *S.pseudo2(D2w, Xw, Dw, w, d2, g0))
        D2w.accept()

    def reequilibrate(k1):  # an axle at an abutment: accelerations with the system at t_k^+
        gd = geo.at(k1, depart=True)
        w.at_state()
        S.solve(w, mass, None, gd, *S.loads(w, gd))
        w.accept()
        if K:
            Dw.at_state()
            S.solve(Dw, mass, None, gd, *S.pseudo(Dw, w, dA, gd))
            Dw.accept()
        if P:
            D2w.at_state()
            S.solve(D2w, mass, None, gd, *S.pseudo2(D2w, Xw, Dw, w, d2, gd))
            D2w.accept()

    if kernel == "dense" or (kernel == "auto" and nb <= _DENSE_MAX):
        if not geo.shared:
            if kernel == "dense":
                raise ValueError("kernel='dense' needs a geometry common to the batch "
                                 "(span, axle offsets)")
        else:
            return _integrate_dense(S, (w, Dw if K else None, D2w if P else None),
                                    dA if K else None, d2 if P else None, pairs, phix, outs,
                                    nb, reequilibrate)

    blk, Sblk = 128, None  # shared geometry: Schur complements for blocks of nodes

    # Newmark steps (Eqs A.1-A.7, acceleration form); the DDM with the same effective matrix
    for k1 in range(1, t.size):
        g = geo.at(k1)
        if not geo.shared:
            Si = step.schur(g[0], per_sample=True)
        elif nc:
            if (k1 - 1) % blk == 0:
                Sblk = step.schur(geo._arrive[0][k1:k1 + blk])
            Si = Sblk[(k1 - 1) % blk]
        else:
            Si = None
        w.predict(dt, c1, c2)
        S.solve(w, step, Si, g, *S.loads(w, g))
        w.correct(bdt2, gdt)
        deflection(w.q[0], out_w[k1])
        record(k1, w, g[4])
        if K:  # pseudo-load dF - dM a - dC v - dK u at t_{k+1}
            Dw.predict(dt, c1, c2)
            S.solve(Dw, step, Si, g, *S.pseudo(Dw, w, dA, g))
            Dw.correct(bdt2, gdt)
            deflection(Dw.q, out_d[k1])
        if P:  # pseudo-load d2F - d2M a - ... - dM_i da_j - ... at t_{k+1}
            D2w.predict(dt, c1, c2)
            S.solve(D2w, step, Si, g, *S.pseudo2(D2w, Xw, Dw, w, d2, g))
            D2w.correct(bdt2, gdt)
            deflection(D2w.q, out_d2[k1])
        if geo.is_jump(k1):
            reequilibrate(k1)


def _integrate_dense(S, ws, dA, d2, pairs, phix, outs, nb, reequilibrate):
    """The time stepping of :func:`_integrate` with the dense kernel (:class:`_Dense`)."""
    out_w, out_f, out_y, out_d, out_d2 = outs
    geo, nm = S.geo, S.nm
    dn = _Dense(S, dA, d2, pairs, nb)
    K, P = dn.K, dn.P
    Z = np.zeros((nb, 1 + K + P, 3 * dn.N))
    dn.load(ws, Z)
    on_all = geo._arrive[4]
    for k1 in range(1, geo.t.size):
        Z, f = dn.step(k1, Z)
        W = Z[:, :, :nm] @ phix  # (B, 1 + K + P)
        out_w[k1] = W[:, 0]
        if K:
            out_d[k1] = W[:, 1:1 + K].T
        if P:
            out_d2[k1] = W[:, 1 + K:].T
        if out_f is not None:
            on = on_all[k1]
            for i, a in enumerate(S.T):
                np.multiply(f[:, i], on[a], out=out_f[k1, a])
            for i, a in enumerate(S.F):
                np.multiply(S.P[i], on[a], out=out_f[k1, a])
            out_y[k1] = Z[:, 0, nm:dn.N].T
        if geo.is_jump(k1):
            dn.store(ws, Z)
            reequilibrate(k1)
            dn.load(ws, Z)
