"""Verification of the fully coupled Newmark solver (vbi.solvers.coupled).

Each test compares against something independent of the solver's own algebra: the closed-form
moving-load solution, scipy's solve_ivp on separately written ODEs, a dense textbook Newmark
implementation, statics, the discrete energy of Newmark's free vibration, the convergence rate,
and finite differences of the solver itself (for the DDM sensitivities).
"""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from vbi.bridge import ModalBeam, static_deflection
from vbi.model import Model, build_model
from vbi.road import thesis_profile
from vbi.solvers import coupled
from vbi.vehicles import G_ACC, Axle, HalfCar, MovingForce, QuarterCar, Vehicle

# Chapter 2 bridge and quarter car (Tables 2.2, 2.3; k_s = 1.8e5 N/m, see ERRATA.md)
BRIDGE2 = dict(L=40.0, E=3.2e10, I=0.15, rho=5200.0, zeta=0.05)
QCAR = dict(m_s=1600.0, m_u=160.0, k_s=1.8e5, c_s=960.0, k_t=7.2e7, c_t=960.0)
# Chapter 3-5 bridge and half car (Table 3.2)
BRIDGE3 = dict(L=40.0, E=3.3e10, I=0.16, rho=7800.0, zeta=0.05)
HCAR = dict(m1=1000.0, m2=1500.0, m_v=17800.0, I_v=1.5e5, k_s1=2.5e6, k_s2=4.2e6,
            k_t1=5.2e6, k_t2=7.2e6, c_s1=9000.0, c_s2=9600.0, c_t1=920.0, c_t2=960.0,
            a1=0.52, a2=0.48, S=4.27)
QCAR_SCALED = ("m_s", "m_u", "k_s", "c_s", "k_t", "c_t")
HCAR_SCALED = ("m1", "m2", "m_v", "I_v", "k_s1", "k_s2", "k_t1", "k_t2", "c_s1", "c_s2",
               "c_t1", "c_t2")


class PointLoads(Vehicle):
    """Two constant moving forces ``P1``, ``P2`` a distance ``S`` apart (no vehicle DOFs)."""

    model = "point_loads"
    parameters = ("P1", "P2", "S")
    dof_names = ()

    def axles(self, p, contact="axles"):
        return [Axle(0.0, None, 0.0, 0.0, p["P1"]), Axle(p["S"], None, 0.0, 0.0, p["P2"])]

    def matrices(self, p):
        z = np.zeros((1, 0, 0))
        return z, z, z, np.zeros((1, 0))


def grid(T: float, dt: float) -> np.ndarray:
    return np.arange(int(round(T / dt)) + 1) * dt


def rel(a, b) -> float:
    """max |a - b| / max |b| over the last axis (per row)."""
    return np.abs(a - b).max(-1) / np.abs(b).max(-1)


# ---------------------------------------------------------------------------------------------
# 1. coupled -> decoupled as the vehicle mass -> 0
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("vehicle, bridge, params, scaled", [
    (QuarterCar(), BRIDGE2, QCAR, QCAR_SCALED),
    (HalfCar(), BRIDGE3, HCAR, HCAR_SCALED),
], ids=["quarter_car", "half_car"])
def test_vanishing_vehicle_mass_gives_decoupled(vehicle, bridge, params, scaled):
    """Masses, stiffnesses and dampers scaled by eps (frequencies and damping ratios fixed):
    W / eps tends to the decoupled moving-load response of the nominal axle loads, and the
    interaction part shrinks linearly in eps (DESIGN.md, "superposition")."""
    v, dt, nm = 10.0, 0.005, 5
    dec = Model(vehicle, params, bridge, n_modes=nm, speed=v, x=20.0, dt=dt)
    t, W_dec = dec.time, dec.response()[0]
    eps = np.array([1.0, 0.1, 0.01])
    p = {**bridge, **params}
    p.update({k: params[k] * eps for k in scaled})  # one batched run over eps
    res = coupled.simulate(ModalBeam(nm), p, vehicle, v, 20.0, t)
    W = res.deflection / eps[:, None]
    # the same Newmark discretisation with the axle loads as pure moving forces
    P = [a.P for a in vehicle.axles(params)]
    if len(P) == 1:
        ref = coupled.simulate(ModalBeam(nm), {**bridge, "m_v": P[0] / G_ACC}, MovingForce(),
                               v, 20.0, t)
    else:
        ref = coupled.simulate(ModalBeam(nm), {**bridge, "P1": P[0], "P2": P[1],
                                               "S": params["S"]}, PointLoads(), v, 20.0, t)
    e_int = rel(W, ref.deflection[0])  # interaction part, per eps
    ratio = e_int[:-1] / e_int[1:]
    assert_allclose(ratio, 10.0, rtol=0.1)  # linear in eps
    assert e_int[0] > 1e-3  # the interaction is visible at the nominal mass ...
    assert rel(W[-1], W_dec) < 5e-4  # ... and W / eps -> decoupled closed form
    assert rel(ref.deflection[0], W_dec) < 1e-4  # (Newmark error of the moving forces)
    # contact forces per unit eps tend to the static axle loads while on the span
    for i, Pa in enumerate(P):
        f = res.contact_force[:, i] / eps[:, None]
        on = f[0] != 0
        e_f = np.abs(f[:, on] - Pa).max(-1) / Pa
        assert_allclose(e_f[:-1] / e_f[1:], 10.0, rtol=0.15)


# ---------------------------------------------------------------------------------------------
# 2. independent integration of the same ODEs
# ---------------------------------------------------------------------------------------------
def test_quarter_car_matches_solve_ivp():
    """The quarter car on a rough road, written out here as first-order ODEs (Eqs 2.21-2.25,
    convective dW/dt, rigid road after the exit) and integrated by DOP853 at tight tolerances,
    in two pieces split at the exit. The tyre is softened to k_t = 2e6 N/m (tyre mode
    112 rad/s): the thesis's 7.2e7 N/m puts it at 670 rad/s with a damping ratio of 0.005,
    which Newmark resolves only with dt << 1e-4 s (its contact force, not W, then differs)."""
    qcar = {**QCAR, "k_t": 2.0e6}
    L, E, I, rho, zeta = (BRIDGE2[k] for k in ("L", "E", "I", "rho", "zeta"))
    ms, mu, ks, cs, kt, ct = (qcar[k] for k in QCAR_SCALED)
    road = thesis_profile(L, A_r=2e-6, n_harmonics=40, seed=3)
    v, x, nm = 20.0, 20.0, 3
    j = np.arange(1, nm + 1)
    w = (j * np.pi / L) ** 2 * np.sqrt(E * I / rho)
    mb = rho * L / 2

    def tyre(t, z, on):
        q, qd, yu, ydu = z[:nm], z[nm:2 * nm], z[2 * nm + 1], z[2 * nm + 3]
        if on:
            xc = v * t
            phi, dphi = np.sin(j * np.pi * xc / L), j * np.pi / L * np.cos(j * np.pi * xc / L)
            r, rd = road.elevation(xc), v * road.slope(xc)
        else:
            phi = dphi = 0.0 * j
            r, rd = road.elevation(L), 0.0
        return kt * (yu - phi @ q + r) + ct * (ydu - phi @ qd - v * dphi @ q + rd), phi

    def rhs(t, z, on):
        q, qd = z[:nm], z[nm:2 * nm]
        ys, yu, yds, ydu = z[2 * nm:]
        f, phi = tyre(t, z, on)
        fs = ks * (ys - yu) + cs * (yds - ydu)
        qdd = -2 * zeta * w * qd - w**2 * q + phi * f / mb
        return np.concatenate([qd, qdd, [yds, ydu, (ms * G_ACC - fs) / ms,
                                         (mu * G_ACC + fs - f) / mu]])

    Kst = np.array([[ks, -ks], [-ks, ks + kt]])
    y0 = np.linalg.solve(Kst, [ms * G_ACC, mu * G_ACC - kt * road.elevation(0.0)])
    Te, T = L / v, L / v + 0.5
    opts = dict(method="DOP853", rtol=1e-10, atol=1e-12, max_step=2e-3, dense_output=True)
    s1 = solve_ivp(rhs, (0, Te), np.r_[np.zeros(2 * nm), y0, 0, 0], args=(True,), **opts)
    s2 = solve_ivp(rhs, (Te, T), s1.y[:, -1], args=(False,), **opts)
    t = grid(T, 5e-4)
    Z = np.where(t[:, None] <= Te, s1.sol(np.minimum(t, Te)).T, s2.sol(np.maximum(t, Te)).T)
    f_ref = np.array([tyre(tk, z, True)[0] if tk <= Te else 0.0
                      for tk, z in zip(t, Z, strict=True)])

    res = coupled.simulate(ModalBeam(nm), {**BRIDGE2, **qcar}, QuarterCar(), v, x, t, road=road)
    W_ref = Z[:, :nm] @ np.sin(j * np.pi * x / L)
    ys, yu = Z[:, 2 * nm], Z[:, 2 * nm + 1]
    assert rel(res.deflection[0], W_ref) < 1e-5
    assert np.abs(res.vehicle[0, 0] - ys).max() < 5e-5 * np.ptp(ys)
    assert np.abs(res.vehicle[0, 1] - yu).max() < 5e-4 * np.ptp(yu)
    assert np.abs(res.contact_force[0, 0] - f_ref).max() < 2e-3 * np.ptp(f_ref[t <= Te])


# ---------------------------------------------------------------------------------------------
# 3. Newmark convergence
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("vehicle, bridge, params, dof", [
    (QuarterCar(), BRIDGE2, {**QCAR, "k_t": 2e6, "c_t": 2e4}, 1),
    (HalfCar(), BRIDGE3, {**HCAR, "S": 4.0}, 3),
], ids=["quarter_car", "half_car"])
def test_newmark_time_step_convergence_is_second_order(vehicle, bridge, params, dof):
    """Rough road, dt halved three times: successive differences of the deflection and of an
    axle displacement fall by 4 (observed order 2). Axles enter and leave at grid nodes, where
    the tyre-damping force c_t v r' jumps (made large in the quarter-car case): the solver's
    re-equilibration there keeps the order 2 (without it the axle converges at order 1)."""
    road = thesis_profile(40.0, n_harmonics=50, seed=4)
    v, T, nm = 20.0, 2.6, 3
    dts = [0.004, 0.002, 0.001, 0.0005]
    runs = [coupled.simulate(ModalBeam(nm), {**bridge, **params}, vehicle, v, 20.0,
                             grid(T, dt), road=road) for dt in dts]
    for X in ([r.deflection[0] for r in runs], [r.vehicle[0, dof] for r in runs]):
        diff = np.array([np.abs(X[i][:: 2**i] - X[i + 1][:: 2 ** (i + 1)]).max()
                         for i in range(3)])
        assert_allclose(np.log2(diff[:-1] / diff[1:]), 2.0, atol=0.15)
        assert diff[-1] < 1e-3 * np.abs(X[-1]).max()


@pytest.mark.parametrize("kernel", ["block", "dense"])
def test_block_elimination_equals_dense_newmark(kernel):
    """The block-eliminated acceleration-form step (and the dense small-batch kernel) equals a
    dense textbook implementation of Eqs 5.42-5.43 (tyres on the axle DOFs) and Eqs A.3-A.7
    written out here: half car on a rough road (two tyres, convective term, time-varying
    K(t), C(t)), no node at an abutment."""
    L, nm, v, dt, x = 40.0, 4, 7.3, 0.01, 17.0
    p = {**BRIDGE3, **HCAR}
    road = thesis_profile(L, n_harmonics=50, seed=5)
    t = grid((L + HCAR["S"]) / v + 0.3, dt)
    res = coupled.simulate(ModalBeam(nm), p, HalfCar(), v, x, t, road=road, kernel=kernel)

    beam, veh = ModalBeam(nm), HalfCar()
    w = beam.omega(L, p["E"], p["I"], p["rho"])
    mb = p["rho"] * L / 2
    Mv, Cv, Kv, G = (a[0] for a in veh.matrices(p))
    axles = veh.axles(p)
    n, N = veh.n_dof, nm + veh.n_dof

    def system(tk):
        C = np.zeros((N, N))
        K = np.zeros((N, N))
        C[:nm, :nm] = np.diag(2 * p["zeta"] * w * mb)
        K[:nm, :nm] = np.diag(w**2 * mb)
        C[nm:, nm:], K[nm:, nm:] = Cv, Kv
        F = np.r_[np.zeros(nm), G]
        for a in axles:
            xa = v * tk - a.offset
            on = 0.0 <= xa <= L
            phi = beam.shapes(np.array(xa), np.array(L)) if on else np.zeros(nm)
            psi = v * beam.shape_slopes(np.array(xa), np.array(L)) if on else np.zeros(nm)
            r = road.elevation(np.clip(xa, 0, L))
            rd = v * road.slope(xa) if on else 0.0
            # s = b^T z + r, s' = b^T z' - psi^T q + r'; the tyre force f = k s + c s' acts
            # as -phi f on the bridge rows and +e_a f on the vehicle rows: b f on the left
            b = np.r_[-phi, np.eye(n)[a.dof]]
            K += np.outer(b, a.k_t * b + a.c_t * np.r_[-psi, np.zeros(n)])
            C += a.c_t * np.outer(b, b)
            F -= (a.k_t * r + a.c_t * rd) * b
        return C, K, F

    M = np.diag(np.r_[np.full(nm, mb), np.diag(Mv)])
    beta, gamma = 0.25, 0.5
    d0, d1, d2 = 1 / (beta * dt**2), gamma / (beta * dt), 1 / (beta * dt)
    d3, d4, d5 = 1 / (2 * beta) - 1, gamma / beta - 1, dt / 2 * (gamma / beta - 2)
    d6, d7 = dt * (1 - gamma), dt * gamma
    C, K, F = system(0.0)
    u = np.zeros(N)  # bridge at rest, vehicle static on the rigid road (elevation, no rate)
    Fst = G - sum(a.k_t * road.elevation(max(-a.offset, 0.0)) * np.eye(n)[a.dof] for a in axles)
    u[nm:] = np.linalg.solve(K[nm:, nm:], Fst)
    vel = np.zeros(N)
    acc = np.linalg.solve(M, F - C @ vel - K @ u)
    W = [0.0]
    for tk in t[1:]:
        C, K, F = system(tk)
        Fs = F + M @ (d0 * u + d2 * vel + d3 * acc) + C @ (d1 * u + d4 * vel + d5 * acc)
        un = np.linalg.solve(K + d0 * M + d1 * C, Fs)
        an = d0 * (un - u) - d2 * vel - d3 * acc
        vel = vel + d6 * acc + d7 * an
        u, acc = un, an
        W.append(beam.shapes(np.array(x), np.array(L)) @ u[:nm])
    assert_allclose(res.deflection[0], W, rtol=0, atol=1e-10 * np.abs(W).max())
    assert_allclose(res.vehicle[0, :, -1], u[nm:], rtol=1e-10)


# ---------------------------------------------------------------------------------------------
# 4. moving force: Newmark against the closed form
# ---------------------------------------------------------------------------------------------
def test_moving_force_matches_closed_form_to_second_order():
    """A moving force through the coupled solver equals the decoupled closed form (Fryba)
    up to the Newmark error, which falls by 4 when dt halves."""
    v, nm, P = 15.0, 3, 20e3
    err = []
    for dt in (0.004, 0.002, 0.001):
        dec = Model(MovingForce(), {"m_v": P / G_ACC}, BRIDGE2, n_modes=nm, speed=v, x=17.0,
                    dt=dt)
        res = coupled.simulate(ModalBeam(nm), {**BRIDGE2, "m_v": P / G_ACC}, MovingForce(), v,
                               17.0, dec.time)
        err.append(rel(res.deflection[0], dec.response()[0]))
        on = (v * dec.time <= BRIDGE2["L"])
        assert_allclose(res.contact_force[0, 0], np.where(on, P, 0.0))
    err = np.array(err)
    assert_allclose(err[:-1] / err[1:], 4.0, rtol=0.05)
    assert err[-1] < 1e-5


# ---------------------------------------------------------------------------------------------
# 5. statics and free vibration
# ---------------------------------------------------------------------------------------------
def test_half_car_crawling_gives_lever_rule_and_static_deflection():
    """A half car crawling over the bridge carries the lever-rule axle loads (m1 + a2 m_v) g
    and (m2 + a1 m_v) g and deflects the beam as the two static point loads; the remaining
    (dynamic) part vanishes at least in proportion to the speed."""
    hc = {**HCAR, "S": 4.0}
    P1 = (hc["m1"] + hc["a2"] * hc["m_v"]) * G_ACC
    P2 = (hc["m2"] + hc["a1"] * hc["m_v"]) * G_ACC
    L, E, I = BRIDGE3["L"], BRIDGE3["E"], BRIDGE3["I"]
    errs = []
    for v in (1.0, 0.5):
        t = grid((L + hc["S"]) / v, 0.025)
        res = coupled.simulate(ModalBeam(10), {**BRIDGE3, **hc}, HalfCar(), v, 20.0, t)
        x1, x2 = v * t, v * t - hc["S"]
        both = (x2 >= 2.0) & (x1 <= L - 2.0)
        f = res.contact_force[0]
        e_f = max(np.abs(f[0, both] / P1 - 1).max(), np.abs(f[1, both] / P2 - 1).max())
        W_st = sum(np.where((xa >= 0) & (xa <= L),
                            static_deflection(Pa, np.clip(xa, 0, L), 20.0, L, E, I), 0.0)
                   for Pa, xa in ((P1, x1), (P2, x2)))
        errs.append((e_f, rel(res.deflection[0, both], W_st[both])))
        assert_allclose(f[:, 0], [P1, 0.0])  # t = 0: static equilibrium, rear axle off span
    (ef1, ew1), (ef2, ew2) = errs
    assert ef2 < 1e-3 and ew2 < 3e-3
    assert ef2 < 0.6 * ef1 and ew2 < 0.6 * ew1


@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_free_vibration_after_exit_decays_at_the_bridge_damping(zeta):
    """After the vehicle (rough road) has left, the one-mode bridge vibrates freely: the
    discrete energy of the average-acceleration scheme, E_k = q_k^2 - s q_k q_(k-1)
    + d q_(k-1)^2, is multiplied by d = (1 - zeta w dt + h^2) / (1 + zeta w dt + h^2),
    h = w dt / 2, every step (conserved when undamped) -> exp(-2 zeta w t) as dt -> 0."""
    dt, v = 0.002, 10.0
    L = BRIDGE2["L"]
    road = thesis_profile(L, n_harmonics=50, seed=2)
    t = grid(L / v + 3.0, dt)
    res = coupled.simulate(ModalBeam(1), {**BRIDGE2, **QCAR, "zeta": zeta}, QuarterCar(), v,
                           13.0, t, road=road)
    assert np.all(res.contact_force[0, 0, t > L / v] == 0.0)
    q = res.deflection[0, t > L / v + 0.1]
    w = (np.pi / L) ** 2 * np.sqrt(BRIDGE2["E"] * BRIDGE2["I"] / BRIDGE2["rho"])
    h, zw = w * dt / 2, zeta * w * dt
    s, d = 2 * (1 - h * h) / (1 + zw + h * h), (1 - zw + h * h) / (1 + zw + h * h)
    E = q[1:] ** 2 - s * q[1:] * q[:-1] + d * q[:-1] ** 2
    assert_allclose(E[1:] / E[:-1], d, rtol=1e-7)
    assert_allclose(np.log(d) / dt, -2 * zeta * w, atol=1e-4 * w)
    assert np.abs(q).max() > 1e-5  # there is something to decay


# ---------------------------------------------------------------------------------------------
# 6. DDM sensitivities against finite differences of the same solver
# ---------------------------------------------------------------------------------------------
@pytest.mark.parametrize("vehicle, bridge, params, names", [
    (QuarterCar(), BRIDGE2, QCAR, ("E", "rho", "I", "zeta", "m_s", "m_u", "k_t", "c_s")),
    (HalfCar(), BRIDGE3, HCAR, ("E", "rho", "I", "m1", "m_v", "k_t2", "I_v", "a1")),
], ids=["quarter_car", "half_car"])
@pytest.mark.parametrize("rough", [False, True], ids=["smooth", "rough"])
def test_ddm_sensitivities_equal_finite_differences(vehicle, bridge, params, names, rough):
    """dW/dtheta by direct differentiation of the Newmark recursion equals the fourth-order
    central difference of the solver itself (step 1e-4 relative; all runs in one batch) to
    1e-6 of max |dW/dtheta|, plus 1e-10 max|W| / theta for parameters of negligible influence
    (the tyre stiffness on a smooth road), which finite differences cannot resolve."""
    road = thesis_profile(40.0, n_harmonics=100, seed=1) if rough else None
    v, dt, nm = 10.0, 0.01, 5
    t = grid((40.0 + params.get("S", 0.0)) / v + 0.5, dt)
    p0 = {**bridge, **params}
    res = coupled.simulate(ModalBeam(nm), p0, vehicle, v, 20.0, t, road=road,
                           sensitivities=names)
    k, stencil = len(names), np.array([2.0, 1.0, -1.0, -2.0])
    pb = {key: np.full(4 * k, val) for key, val in p0.items()}
    h = np.array([1e-4 * p0[n] for n in names])
    for i, n in enumerate(names):
        pb[n][4 * i:4 * i + 4] += stencil * h[i]
    W = coupled.simulate(ModalBeam(nm), pb, vehicle, v, 20.0, t, road=road).deflection
    W = W.reshape(k, 4, -1)
    fd = (-W[:, 0] + 8 * W[:, 1] - 8 * W[:, 2] + W[:, 3]) / (12 * h[:, None])
    W0 = res.deflection[0]
    assert_allclose((W[:, 1] + W[:, 2]) / 2, np.broadcast_to(W0, fd.shape), rtol=0,
                    atol=1e-7 * np.abs(W0).max())  # the stencils straddle the nominal run
    ddm = res.d_deflection[0]
    for i, n in enumerate(names):
        scale = np.abs(ddm[i]).max()
        err = np.abs(ddm[i] - fd[i]).max()
        assert scale > 0, n
        assert err < 1e-6 * scale + 1e-10 * np.abs(W0).max() / p0[n], n


# ---------------------------------------------------------------------------------------------
# interface
# ---------------------------------------------------------------------------------------------
def test_batch_equals_single_runs_and_model_interface():
    """Samples of a batch (shared and sample-dependent geometry, threads) equal single runs;
    Model(solver='coupled') returns the same response and DDM Jacobian."""
    rng = np.random.default_rng(0)
    road = thesis_profile(40.0, n_harmonics=50, seed=1)
    t = grid(5.0, 0.01)
    p = {**BRIDGE3, **HCAR}
    for key in ("E", "m_v", "k_s1", "S"):
        p[key] = p[key] * (1 + 0.05 * rng.standard_normal(3))
    batch = coupled.simulate(ModalBeam(4), p, HalfCar(), 10.0, 20.0, t, road=road)
    for i in range(3):
        one = coupled.simulate(ModalBeam(4), {k: np.ravel(a)[i] if np.ndim(a) else a
                                              for k, a in p.items()}, HalfCar(), 10.0, 20.0,
                               t, road=road)
        assert_allclose(batch.deflection[i], one.deflection[0], rtol=1e-12, atol=1e-15)
        assert_allclose(batch.contact_force[i], one.contact_force[0], rtol=1e-12, atol=1e-9)
        assert_allclose(batch.vehicle[i], one.vehicle[0], rtol=1e-12, atol=1e-15)
    big = {**BRIDGE2, **QCAR, "E": BRIDGE2["E"] * (1 + 0.05 * rng.standard_normal(4200))}
    r1 = coupled.simulate(ModalBeam(3), big, QuarterCar(), 10.0, 20.0, t[:200], n_threads=1)
    r2 = coupled.simulate(ModalBeam(3), big, QuarterCar(), 10.0, 20.0, t[:200], n_threads=2)
    assert_allclose(r1.deflection, r2.deflection, rtol=1e-13, atol=1e-16)

    m = Model(QuarterCar(), QCAR, BRIDGE2, n_modes=4, speed=10.0, x=20.0, dt=0.01,
              solver="coupled")
    res = coupled.simulate(ModalBeam(4), {**BRIDGE2, **QCAR}, QuarterCar(), 10.0, 20.0, m.time,
                           sensitivities=["E", "m_s"])
    assert_allclose(m.response(), res.deflection)
    assert_allclose(m.jacobian(["E", "m_s"]), res.d_deflection)
    for i, name in enumerate(["E", "m_s"]):  # one parameter alone = its row of the set
        assert_allclose(m.jacobian([name])[:, 0], res.d_deflection[:, i], rtol=1e-12,
                        atol=1e-14 * np.abs(res.d_deflection[:, i]).max())
    with pytest.raises(NotImplementedError, match="contact points"):
        coupled.simulate(ModalBeam(4), {**BRIDGE3, **HCAR}, HalfCar(), 10.0, 20.0, t,
                         sensitivities=["S"])
    with pytest.raises(KeyError, match="sensitivities"):
        coupled.simulate(ModalBeam(4), {**BRIDGE3, **HCAR}, HalfCar(), 10.0, 20.0, t,
                         sensitivities=["nope"])


# ---------------------------------------------------------------------------------------------
# 7. second-order DDM against finite differences of the first-order DDM
# ---------------------------------------------------------------------------------------------
RANDOM5 = ("rho", "E", "I")  # Chapter 5: random bridge parameters
INTERVAL5 = ("m1", "m2", "m_v")  # Chapter 5: interval vehicle masses
MIXED5 = [(a, b) for a in RANDOM5 for b in INTERVAL5]


def fd_of_ddm(simulate_ddm, p0, names, wrt, h_rel=1e-4):
    """Fourth-order central differences along each of ``wrt`` of the first-order DDM
    ``simulate_ddm(p, names) -> (batch, k, nt)``, all stencil runs in one batch:
    ``(len(wrt), k, nt)``, entry ``[j, i] = d/d wrt_j (dW/d names_i)``."""
    m, stencil = len(wrt), np.array([2.0, 1.0, -1.0, -2.0])
    pb = {key: np.full(4 * m, float(val)) for key, val in p0.items()}
    h = np.array([h_rel * p0[n] for n in wrt])
    for j, n in enumerate(wrt):
        pb[n][4 * j:4 * j + 4] += stencil * h[j]
    J = simulate_ddm(pb, names).reshape(m, 4, len(names), -1)
    return (-J[:, 0] + 8 * J[:, 1] - 8 * J[:, 2] + J[:, 3]) / (12 * h[:, None, None])


def fe_half_car_model(**kw):
    """The Chapter 5 case (half car on the Hermite FE bridge, coupled), short and coarse."""
    case = dict(vehicle=dict(model="half_car", **HCAR),
                bridge=dict(BRIDGE3, n_modes=4, n_elements=20), speed=10.0, x=20.0, dt=0.02,
                solver="coupled")
    case.update(kw)
    return build_model(case)


@pytest.mark.parametrize("basis", ["analytic_rough", "fe"])
def test_second_order_ddm_equals_finite_differences_of_first_order(basis):
    """d2W/(dtheta_i dtheta_j) by the second-order DDM equals the fourth-order central
    difference (step 1e-4 relative) of the first-order DDM of the same Newmark solver, to 1e-6
    of max |d2W|: the mixed random x interval block (rho, E, I) x (m1, m2, m_v) of RIMM/RIPM,
    the pure E-E and m_v-m_v terms, and (analytic beam on a rough road, with axles entering and
    leaving at grid nodes) pairs with tyre stiffness/damping, whose pseudo-load has the
    time-varying tyre terms dk ds + dc ds'."""
    v, dt = 10.0, 0.02
    if basis == "fe":
        model = fe_half_car_model()
        beam, road, t = model.beam, None, model.time
    else:
        beam, road = ModalBeam(4), thesis_profile(40.0, n_harmonics=100, seed=3)
        t = grid((40.0 + HCAR["S"]) / v + 0.5, dt)
    p0 = {**BRIDGE3, **HCAR}
    names = RANDOM5 + INTERVAL5 + (("k_t1", "c_t2") if basis != "fe" else ())
    pairs = MIXED5 + [("E", "E"), ("m_v", "m_v")]
    if basis != "fe":
        pairs += [("k_t1", "rho"), ("k_t1", "m_v"), ("c_t2", "E"), ("c_t2", "m1"),
                  ("k_t1", "k_t1")]
    wrt = tuple(dict.fromkeys(b for _, b in pairs))

    def run(p, sens, **kw):
        return coupled.simulate(beam, p, HalfCar(), v, 20.0, t, road=road, sensitivities=sens,
                                histories=False, **kw)

    res = run(p0, names, second_order=pairs)
    assert res.d2_deflection.shape == (1, len(pairs), t.size)
    assert res.pairs == tuple(pairs)
    fd = fd_of_ddm(lambda p, s: run(p, s).d_deflection, p0, names, wrt)
    for q, (a, b) in enumerate(pairs):
        d2 = res.d2_deflection[0, q]
        ref = fd[wrt.index(b), names.index(a)]
        scale = np.abs(d2).max()
        assert scale > 0, (a, b)
        assert np.abs(d2 - ref).max() < 1e-6 * scale, (a, b)


def test_second_order_ddm_symmetry_batching_and_errors():
    """(i, j) and (j, i) agree (their pseudo-loads are assembled in different orders and the
    assembly second derivative is differenced along the other parameter); the full block
    (second_order=True) is symmetric and contains the listed pairs; a batch with sample-
    dependent parameters and geometry (axle spacing S, per-sample shapes) equals single runs;
    pair names must be first-order sensitivities."""
    rng = np.random.default_rng(7)
    road = thesis_profile(40.0, n_harmonics=50, seed=2)
    t = grid(5.0, 0.02)
    names = ("E", "rho", "m1", "m_v", "k_s2")
    pairs = [("E", "m1"), ("m1", "E"), ("rho", "m_v"), ("m_v", "rho"), ("k_s2", "k_s2")]
    p = {**BRIDGE3, **HCAR}

    def run(pp, **kw):
        return coupled.simulate(ModalBeam(3), pp, HalfCar(), 10.0, 20.0, t, road=road,
                                sensitivities=names, histories=False, **kw)

    one = run(p, second_order=pairs).d2_deflection[0]
    for q in (0, 2):
        assert_allclose(one[q], one[q + 1], rtol=0, atol=1e-9 * np.abs(one[q]).max())
    full = run(p, second_order=True)
    H = full.d2_deflection[0]
    assert H.shape == (5, 5, t.size)
    assert_allclose(H, H.transpose(1, 0, 2), rtol=0, atol=0)
    for q, (a, b) in enumerate(pairs):
        assert_allclose(H[names.index(a), names.index(b)], one[q], rtol=0,
                        atol=1e-9 * np.abs(one[q]).max())

    for key in ("E", "m_v", "k_s1", "S"):
        p[key] = p[key] * (1 + 0.05 * rng.standard_normal(3))
    batch = run(p, second_order=pairs)
    for i in range(3):
        pi = {k: np.ravel(a)[i] if np.ndim(a) else a for k, a in p.items()}
        single = run(pi, second_order=pairs)
        for X, Y in ((batch.d2_deflection, single.d2_deflection),
                     (batch.d_deflection, single.d_deflection)):
            assert_allclose(X[i], Y[0], rtol=1e-12, atol=1e-12 * np.abs(Y[0]).max())

    with pytest.raises(KeyError, match="not in sensitivities"):
        run({**BRIDGE3, **HCAR}, second_order=[("E", "m2")])
    with pytest.raises(TypeError, match="pair"):
        run({**BRIDGE3, **HCAR}, second_order=[("E", "m1", "rho")])


def _hessian_fd_of_ddm(model, names, theta=None):
    """The Model.hessian that the second-order DDM replaced for solver='coupled': central
    differences (step 1e-4 relative) of DDM Jacobians, symmetrised."""
    p, nb = model._params(theta)
    k = len(names)
    out = np.zeros((nb, k, k, model.time.size))
    for j, n in enumerate(names):
        base = np.broadcast_to(np.asarray(p[n], float), (nb,))
        h = 1e-4 * np.maximum(np.abs(base), 1e-300)
        Jp = model.jacobian(names, {**p, n: base + h})
        Jm = model.jacobian(names, {**p, n: base - h})
        out[:, :, j] = (Jp - Jm) / (2 * h[:, None, None])
    return 0.5 * (out + out.transpose(0, 2, 1, 3))


@pytest.mark.parametrize("contact", ["axles", "single_point"])
def test_model_hessian_coupled_is_second_order_ddm(contact):
    """Model.hessian(solver='coupled', FE bridge) is the second-order DDM and agrees with the
    central differences of DDM Jacobians it replaced to 3e-6 of each entry's max (the
    truncation error of that second-order difference: 2e-8 .. 1.1e-6 here). Single-point
    contact: a moving force (m1 + m2 + m_v) g, linear in the masses, so the second mass
    derivatives are exactly zero (the assembly's second derivative is differenced from
    bit-identical complex-step values, and nothing else feeds the pseudo-load)."""
    veh = dict(model="half_car", contact=contact, **HCAR)
    model = fe_half_car_model(vehicle=veh)
    names = list(RANDOM5 + INTERVAL5)
    H = model.hessian(names)
    res = model._simulate(model.nominal, sensitivities=names, second_order=True,
                          histories=False)
    assert_allclose(H, res.d2_deflection, rtol=0, atol=0)
    ref = _hessian_fd_of_ddm(model, names)
    for i in range(len(names)):
        for j in range(len(names)):
            scale = np.abs(ref[0, i, j]).max()
            if contact == "single_point" and i >= 3 and j >= 3:
                assert np.all(H[0, i, j] == 0.0)
                continue
            assert scale > 0
            assert np.abs(H[0, i, j] - ref[0, i, j]).max() < 3e-6 * scale, (names[i], names[j])


@pytest.mark.parametrize("batch", [1, 3, 12])  # dense kernel (<= 8 samples) and block path
def test_model_derivatives_one_run_equals_separate_calls(batch):
    """Model.derivatives (one coupled run: response, first-order DDM and the asked
    second-order pairs) gives the numbers of Model.response, .jacobian and .hessian called
    one by one: the full block, a mixed random x interval list of pairs, first order only;
    the composed path of a model without it (vbi.uq.perturbation.taylor_terms) gives them too."""
    from vbi.uq.perturbation import taylor_terms

    model = fe_half_car_model()
    names = list(RANDOM5 + INTERVAL5)
    theta = None
    if batch > 1:
        u = np.linspace(-1.0, 1.0, batch)
        theta = {"m1": model.nominal["m1"] * (1 + 0.1 * u),
                 "m_v": model.nominal["m_v"] * (1 - 0.1 * u)}
    W0, J0, H0 = model.response(theta), model.jacobian(names, theta), model.hessian(names, theta)
    idx = [(names.index(a), names.index(b)) for a, b in MIXED5]
    for second, H_ref in ((True, H0), (MIXED5, np.stack([H0[:, i, j] for i, j in idx], 1)),
                          (False, None)):
        W, J, H = model.derivatives(names, theta, second)
        for got, ref in ((W, W0), (J, J0), (H, H_ref)):
            if ref is None:
                assert got is None
                continue
            assert got.shape == ref.shape
            scale = np.abs(ref).max(axis=-1, keepdims=True)
            assert np.all(np.abs(got - ref) <= 1e-12 * scale + 1e-300)

    class Composed:  # only the three calls (e.g. a quantity of interest)
        response, jacobian, hessian = model.response, model.jacobian, model.hessian

    W, J, H = taylor_terms(Composed(), names, theta, MIXED5)
    assert np.array_equal(W, W0) and np.array_equal(J, J0)
    assert np.array_equal(H, np.stack([H0[:, i, j] for i, j in idx], 1))


@pytest.mark.parametrize("solver,response", [("coupled", None), ("decoupled", None),
                                              ("coupled", {"quantity": "moment",
                                                           "x": [10.0, 20.0]})])
def test_response_and_contact_forces_in_one_call(solver, response):
    """Model.response_and_contact_forces (one coupled run, histories kept) gives exactly
    Model.response and Model.contact_forces called one by one."""
    kw = {"solver": solver}
    if response is not None:
        kw["response"] = response
    if solver == "decoupled":  # the analytic sine modes
        kw["bridge"] = dict(BRIDGE3, n_modes=4)
    model = fe_half_car_model(**kw)
    W, F = model.response_and_contact_forces()
    assert np.array_equal(W, model.response())
    assert np.array_equal(F, model.contact_forces())


@pytest.mark.parametrize("case", ["quarter_car_rough", "half_car_fe", "point_loads"])
def test_dense_kernel_equals_block_elimination(case):
    """The dense small-batch kernel (assembled matrices, predictor-solve-corrector folded into
    one matrix per node) and the block elimination give the same response, histories, first-
    and second-order DDM, for one sample and for a batch of three: rough road (axles at the
    abutments at grid nodes: re-equilibrations), Hermite FE modes, moving forces."""
    from vbi.fe import FEBasis

    road = thesis_profile(40.0, n_harmonics=60, seed=5) if case == "quarter_car_rough" else None
    beam, p, veh, names = {
        "quarter_car_rough": (ModalBeam(3), {**BRIDGE2, **QCAR}, QuarterCar(),
                              ("E", "m_s", "k_t", "c_t", "zeta")),
        "half_car_fe": (FEBasis(4, 20), {**BRIDGE3, **HCAR}, HalfCar(),
                        ("rho", "E", "I", "m1", "m_v", "c_t1")),
        "point_loads": (ModalBeam(3), {**BRIDGE2, "P1": 1e4, "P2": 2e4, "S": 3.0},
                        PointLoads(), ("E", "P1", "rho")),
    }[case]
    t = grid(5.0, 0.02)
    for batch in (1, 3):
        pp = dict(p)
        if batch > 1:
            pp["E"] = p["E"] * np.array([1.0, 1.03, 0.97])
            pp["rho"] = p["rho"] * np.array([1.0, 0.98, 1.01])
        r = [coupled.simulate(beam, pp, veh, 10.0, 20.0, t, road=road, sensitivities=names,
                              second_order=True, kernel=kern) for kern in ("dense", "block")]
        for attr, tol in (("deflection", 1e-13), ("contact_force", 1e-12), ("vehicle", 1e-13),
                          ("d_deflection", 1e-10), ("d2_deflection", 1e-10)):
            a, b = getattr(r[0], attr), getattr(r[1], attr)
            assert a.shape == b.shape
            if b.size:
                scale = np.abs(b).max(axis=-1, keepdims=True)
                assert np.all(np.abs(a - b) <= tol * scale), (attr, batch)
    with pytest.raises(ValueError, match="common to the batch"):
        coupled.simulate(ModalBeam(3), {**BRIDGE3, **HCAR, "S": np.array([4.0, 4.2])},
                         HalfCar(), 10.0, 20.0, t, kernel="dense")
