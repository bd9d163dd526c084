"""Fully coupled vehicle-bridge interaction in modal coordinates (thesis Eqs 5.34-5.43),
integrated with Newmark-beta (Appendix Eqs A.1-A.7), with exact first-order sensitivities by
direct differentiation of the discrete recursion (the DDM of Eqs A.8-A.11, re-derived).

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
_SNAP = 1e-9  # a contact point within _SNAP * L of an abutment is exactly at it
_MIN_CHUNK = 2048  # smallest batch chunk worth a thread of its own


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
    """

    t: np.ndarray
    deflection: np.ndarray
    contact_force: np.ndarray | None
    vehicle: np.ndarray | None
    d_deflection: np.ndarray | None = None
    sensitivities: tuple[str, ...] = ()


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


def _cs_derivative(fun, p: dict, name: str) -> list[np.ndarray]:
    """Complex-step derivative of every array returned by ``fun(p)`` w.r.t. ``p[name]``."""
    base = np.atleast_1d(p[name])
    h = _CS_STEP * np.where(base == 0, 1.0, np.abs(base))
    pc = {k: np.asarray(v, dtype=complex) for k, v in p.items()}
    pc[name] = base + 1j * h
    res = []
    for o in fun(pc):
        o = np.asarray(o)
        res.append(np.imag(o) / h.reshape((-1,) + (1,) * (o.ndim - 1)))
    return res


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

    def pseudo(self, Dw: _Work, w: _Work, dA, g):
        """DDM pseudo-load ``dF - dM a - dC v - dK u`` at a node, from the primal state ``w``,
        into ``Dw``'s load buffers; -> flags as loads()."""
        nc, dofs = self.nc, self.dofs
        exq = dA["bridge"]
        if exq:
            np.multiply(dA["nMb"], w.qdd, out=Dw.exq)
            Dw.exq += np.multiply(dA["nCb"], w.qd, out=Dw.tq)
            Dw.exq += np.multiply(dA["nKb"], w.q, out=Dw.tq)
        if self.F:
            for i, phi_f in enumerate(g[1]):
                bp = (phi_f[:, None] if phi_f.ndim == 1 else phi_f) * dA["P"][:, i, None]
                if exq:
                    Dw.exq += bp
                else:
                    Dw.exq[...] = bp
                    exq = True
        exy = dA["vehicle"]
        if exy:
            Dw.exy[...] = dA["G"]
            for key, z in (("Mv", w.ydd), ("Cv", w.yd), ("Kv", w.y)):
                Dw.exy -= np.einsum("kijb,jb->kib", dA[key], z[0], out=Dw.ty)
        if nc:
            W = g[0]
            Pq = _proj(W, w.q, w.Pu)
            Pqd = _proj(W[:nc], w.qd, w.Pv)
            for i, d in enumerate(dofs):
                s = w.y[0, d] - Pq[0, i] + g[2][i]
                sd = w.yd[0, d] - Pqd[0, i] - Pq[0, nc + i] + g[3][i]
                np.multiply(dA["k"][:, i], s, out=Dw.exf[:, i])
                Dw.exf[:, i] += dA["c"][:, i] * sd
        return exq, exy, bool(nc)

    def derivatives(self, names):
        """Assembly derivatives stacked over the parameters, batch-last: dict of arrays."""
        ders = [self.asm.derivative(nm_) for nm_ in names]

        def stack(i):
            lead = max(d[i].shape[0] for d in ders)
            return np.stack([_last(np.broadcast_to(d[i], (lead,) + d[i].shape[1:]))
                             for d in ders])

        keys = ("Mb", "Cb", "Kb", "Mv", "Cv", "Kv", "G", "k", "c", "P")
        dA = {key: stack(i) for i, key in enumerate(keys)}
        for key in ("Mb", "Cb", "Kb"):
            dA["n" + key] = -dA[key]
        dA["bridge"] = bool(np.any(dA["Mb"]) or np.any(dA["Cb"]) or np.any(dA["Kb"]))
        dA["vehicle"] = bool(any(np.any(dA[key]) for key in ("Mv", "Cv", "Kv", "G")))
        return dA


# ---------------------------------------------------------------------------------------------
# the solver
# ---------------------------------------------------------------------------------------------
def simulate(beam, p: Mapping, vehicle: Vehicle, v: float, x: float, t: np.ndarray,
             road=None, sensitivities: Sequence[str] | None = None, beta: float = 0.25,
             gamma: float = 0.5, *, n_threads: int | None = None,
             histories: bool = True) -> CoupledResult:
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
    n_threads : threads, one per batch chunk of at least 2,048 samples (default: up to 2);
        samples are independent, so the split does not change the results.
    histories : keep ``contact_force`` and ``vehicle``; ``False`` returns them as ``None``
        (a quarter car's histories are 3x the deflection's memory: at 10,000 samples and
        8,001 steps 1.9 GB, about a quarter of the run time in first-touch page faults).

    Returns
    -------
    CoupledResult
        ``deflection (batch, nt)``, ``contact_force (batch, n_axles, nt)``,
        ``vehicle (batch, n_dof, nt)``, ``d_deflection (batch, k, nt)`` or ``None``.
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

    probe = _Assembly(basis, vehicle, {k: np.atleast_1d(a)[:1] for k, a in pf.items()})
    na, n, K, nt = probe.n_axles, vehicle.n_dof, len(names), t.size
    for n_ in names:  # fail early, before any integration
        probe.derivative(n_)
    outs = (np.zeros((nt, nb)), np.zeros((nt, na, nb)) if histories else None,
            np.zeros((nt, n, nb)) if histories else None, np.zeros((nt, K, nb)) if K else None)

    if n_threads is None:
        n_threads = min(2, os.cpu_count() or 1)
    n_chunks = max(1, min(int(n_threads), nb // _MIN_CHUNK))  # one chunk per thread
    edges = np.linspace(0, nb, n_chunks + 1).astype(int)

    def run(i):
        lo, hi = int(edges[i]), int(edges[i + 1])
        pc = {k: (a[lo:hi] if a.ndim and a.shape[0] == nb and nb > 1 else a)
              for k, a in pf.items()}
        _integrate(basis, pc, vehicle, float(v), float(x), t, road, names, beta, gamma,
                   [None if o is None else o[..., lo:hi] for o in outs], hi - lo)

    if n_chunks == 1:
        run(0)
    else:
        with ThreadPoolExecutor(n_chunks) as ex:
            for fut in [ex.submit(run, i) for i in range(n_chunks)]:
                fut.result()
    w, fc, yv, dw = outs
    return CoupledResult(t=t, deflection=w.T,
                         contact_force=None if fc is None else fc.transpose(2, 1, 0),
                         vehicle=None if yv is None else yv.transpose(2, 1, 0),
                         d_deflection=None if dw is None else dw.transpose(2, 1, 0),
                         sensitivities=names)


def _integrate(basis, p, vehicle, v, x, t, road, names, beta, gamma, outs, nb):
    """Newmark time stepping of one batch chunk; writes the time-major ``outs`` in place."""
    out_w, out_f, out_y, out_d = outs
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

    K = len(names)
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
        if geo.is_jump(k1):  # an axle at an abutment: re-equilibrate with the system at t_k^+
            gd = geo.at(k1, depart=True)
            w.at_state()
            S.solve(w, mass, None, gd, *S.loads(w, gd))
            w.accept()
            if K:
                Dw.at_state()
                S.solve(Dw, mass, None, gd, *S.pseudo(Dw, w, dA, gd))
                Dw.accept()
