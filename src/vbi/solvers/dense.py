"""Dense Newmark kernel for a few samples (part of :mod:`vbi.solvers.coupled`): the assembled
``(N, N)`` matrices, predictor, effective solve and corrector folded into one matrix per node,
the response and every DDM direction advanced as one stacked state.
"""

from __future__ import annotations

import numpy as np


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

    def __init__(self, S, dA, d2, pairs, B: int):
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
        # the effective matrix without the tyres, A_0 = M + gamma dt C_0 + beta dt^2 K_0:
        # constant, inverted once; each node's A_k is A_0 plus the rank-n_c tyre coupling
        self.A0i = np.linalg.inv(self.M + S.gdt * self.C0 + S.bdt2 * self.K0)  # (B, N, N)
        self.kap = S.gdt * self.c + S.bdt2 * self.k  # (B, nc)
        self.chb = S.bdt2 * self.c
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
        ``s_a = b_a^T z + r_a``, rate ``s_a' = b_a^T z' - p_a^T z + v r_a'``). The effective
        matrix ``A_k = A_0 + U V^T`` (``U = [b_a]``, ``V = [kap_a b_a - ch_a p_a]``,
        ``kap = gamma dt c + beta dt^2 k``, ``ch = beta dt^2 c``) is inverted by the
        Sherman-Morrison-Woodbury identity from the constant ``A_0^-1``:
        ``A_k^-1 = A_0^-1 - X (I + V^T X)^-1 V^T A_0^-1``, ``X = A_0^-1 U``. The corrector
        ``Cr = [beta dt^2 I | gamma dt I | I]`` is applied as the three scalings it is.
        """
        from vbi.solvers.newmark import _inverse

        S, N, nm, nc = self.S, self.N, self.S.nm, self.S.nc
        sl = slice(k0, k0 + self.blk)
        W, Phi_f, r, rs = (a[sl] for a in S.geo._arrive[:4])
        m = W.shape[0]
        Bv = np.zeros((m, nc, N))
        Bv[:, :, :nm] = -W[:, :nc]
        Bv += self.E
        Pv = np.zeros((m, nc, N))
        Pv[:, :, :nm] = W[:, nc:]
        per_sample = r.shape[-1] > 1  # a road per sample (random road): (m, nc, B)
        if per_sample:
            r, rs = np.moveaxis(r, -1, 1), np.moveaxis(rs, -1, 1)  # (m, B, nc)
        else:
            r, rs = r[..., 0], rs[..., 0]  # (m, nc)
        BvT = np.swapaxes(Bv, -1, -2)[:, None]  # (m, 1, N, nc)
        cB = self.c[None, :, :, None] * Bv[:, None]  # (m, B, nc, N): c_a b_a^T
        C = self.C0 + BvT @ cB
        K = self.K0 + BvT @ (self.k[None, :, :, None] * Bv[:, None]
                             - self.c[None, :, :, None] * Pv[:, None])
        if per_sample:
            load = self.k * r + self.c * rs  # (m, B, nc)
        else:
            load = self.k[None] * r[:, None] + self.c[None] * rs[:, None]
        F = self.G - (load[..., None, :] @ Bv[:, None])[..., 0, :]  # (m, B, N)
        if S.F:
            F[..., :nm] += np.einsum("mfj,bf->mbj", Phi_f, self.Pf)
        # A_k^-1 by Woodbury (rank n_c): no (N, N) inversion per node
        Vt = (self.kap[None, :, :, None] * Bv[:, None]
              - self.chb[None, :, :, None] * Pv[:, None])  # (m, B, nc, N)
        if nc:
            X = self.A0i @ BvT  # (m, B, N, nc)
            Sm = np.eye(nc) + Vt @ X  # (m, B, nc, nc); batch last for _inverse
            Sinv = np.moveaxis(_inverse(np.moveaxis(Sm, 1, -1)), -1, 1)
            Ai = self.A0i - X @ (Sinv @ (Vt @ self.A0i))
        else:  # moving forces only: A_k = A_0
            Ai = np.broadcast_to(self.A0i, (m,) + self.A0i.shape)
        AiT = np.swapaxes(Ai, -1, -2)
        tr = lambda X_: np.swapaxes(X_, -1, -2)  # noqa: E731
        H = -np.concatenate([tr(K), tr(C + S.dt * K), tr(S.c2 * C + S.c1 * K)], axis=-2)
        cr = (S.bdt2, S.gdt, 1.0)
        self._AiCr = np.concatenate([c_ * AiT for c_ in cr], axis=-1)  # (m, B, N, 3N)
        Y = H @ AiT  # (m, B, 3N, N)
        self._T = self.Pred + np.concatenate([c_ * Y for c_ in cr], axis=-1)  # T_k
        e = (F[..., None, :] @ AiT)[..., 0, :]  # (m, B, N)
        self._e = np.concatenate([c_ * e for c_ in cr], axis=-1)  # (m, B, 3N)
        Sk = np.zeros((m, 3 * N, 2 * nc))  # [u; v; a] -> [s - r, s' - v r']
        Sk[:, :N, :nc] = tr(Bv)
        Sk[:, :N, nc:] = -tr(Pv)
        Sk[:, N:2 * N, nc:] = tr(Bv)
        rr = np.concatenate([r, rs], axis=-1)  # (m, [B,] 2 nc)
        self._Sk = Sk
        self._rr = rr[:, :, None, :] if per_sample else rr[:, None, None, :]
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


def _integrate_dense(S, ws, dA, d2, pairs, phix, outs, nb, reequilibrate, output=None):
    """The time stepping of :func:`_integrate` with the dense kernel (:class:`_Dense`);
    ``output``: the output functional (``None``: the deflection ``phix``)."""
    out_w, out_f, out_y, out_d, out_d2 = outs
    geo, nm = S.geo, S.nm
    dn = _Dense(S, dA, d2, pairs, nb)
    K, P = dn.K, dn.P
    N = dn.N
    Z = np.zeros((nb, 1 + K + P, 3 * dn.N))
    dn.load(ws, Z)
    on_all = geo._arrive[4]
    na = len(S.T) + len(S.F)
    for k1 in range(1, geo.t.size):
        Z, f = dn.step(k1, Z)
        if output is None:
            W = Z[:, :, :nm] @ phix  # (B, 1 + K + P)
            out_w[k1] = W[:, 0]
            if K:
                out_d[k1] = W[:, 1:1 + K].T
            if P:
                out_d2[k1] = W[:, 1 + K:].T
        else:  # forces are needed only without DDM levels (the block path has their rates)
            Zt = Z.transpose(1, 2, 0)  # (1 + K + P, 3N, B)
            X = [Zt[:, o * N:o * N + nm] for o in range(3)]
            ydd = Zt[:, 2 * N + nm:]
            Fa = None
            if output.spec.uses_forces:
                on = on_all[k1]
                Fa = np.zeros((1, na, nb))
                for i, a in enumerate(S.T):
                    Fa[0, a] = f[:, i] * on[a]
                for i, a in enumerate(S.F):
                    Fa[0, a] = S.P[i] * on[a]
            X0 = [x[:1] for x in X]
            output.evaluate(k1, X0, ydd[:1], Fa, out=out_w[k1:k1 + 1])
            if K:
                output.evaluate(k1, [x[1:1 + K] for x in X], ydd[1:1 + K], None, X0=X0,
                                level=1, out=out_d[k1])
            if P:
                output.evaluate(k1, [x[1 + K:] for x in X], ydd[1 + K:], None, X0=X0,
                                X1=[x[1:1 + K] for x in X], level=2, pairs=pairs,
                                out=out_d2[k1])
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
