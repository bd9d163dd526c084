"""Verification of the decoupled moving-load modal solver (vbi.solvers.decoupled, Model).

Every expected value here comes from an independent source written in this file:

* Fryba's closed form for a moving constant force (DESIGN.md "Reference solutions"), coded
  from the formula, itself checked against a high-accuracy ``solve_ivp`` of the modal ODE;
* ``solve_ivp`` of the modal ODEs (dynamic amplification, roughness forcing);
* beam statics (curvature = -M / EI, boundary conditions) for the influence line;
* exact algebraic identities (linearity in the loads, W depends on E I only).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import solve_ivp

from vbi.bridge import ModalBeam, static_deflection
from vbi.model import Model, build_model
from vbi.road import RoadProfile, thesis_profile
from vbi.solvers import decoupled
from vbi.vehicles import G_ACC, get_vehicle

# Table 2.2 bridge, Table 2.3 quarter car (k_s does not enter the decoupled solution)
BRIDGE = dict(L=40.0, E=3.2e10, I=0.15, rho=5200.0, zeta=0.05)
QC = dict(m_s=1600.0, m_u=160.0, k_s=1.8e5, c_s=960.0, k_t=7.2e7, c_t=960.0)
HALF = dict(m1=1000.0, m2=1500.0, m_v=17800.0, I_v=1.5e5, k_s1=2.5e6, k_s2=4.2e6,
            k_t1=5.2e6, k_t2=7.2e6, c_s1=9000.0, c_s2=9600.0, c_t1=920.0, c_t2=960.0,
            a1=0.52, a2=0.48, S=4.0)


# ---------------------------------------------------------------------------------------
# independent reference: Fryba's modal closed form (DESIGN.md), free vibration after exit
# ---------------------------------------------------------------------------------------
def fryba_q(t, F, w, zeta, Om, T):
    """q'' + 2 zeta w q' + w^2 q = F sin(Om t) for 0 <= t <= T, 0 after; q(0) = q'(0) = 0."""
    t = np.asarray(t, dtype=float)
    wd = w * np.sqrt(1.0 - zeta**2)
    zw = zeta * w
    D = (w**2 - Om**2) ** 2 + (2.0 * zw * Om) ** 2
    A = F * (w**2 - Om**2) / D
    B = -2.0 * zw * Om * F / D
    C1 = -B
    C2 = (zw * C1 - A * Om) / wd

    def on(s):
        e = np.exp(-zw * s)
        q = A * np.sin(Om * s) + B * np.cos(Om * s) + e * (C1 * np.cos(wd * s)
                                                            + C2 * np.sin(wd * s))
        qd = (A * Om * np.cos(Om * s) - B * Om * np.sin(Om * s)
              + e * ((wd * C2 - zw * C1) * np.cos(wd * s) - (wd * C1 + zw * C2) * np.sin(wd * s)))
        return q, qd

    q_on, _ = on(np.minimum(t, T))
    if not np.isfinite(T):  # the force never stops
        return np.where(t < 0, 0.0, q_on)
    qe, qde = on(T)
    s = np.maximum(t - T, 0.0)
    q_off = np.exp(-zw * s) * (qe * np.cos(wd * s) + (qde + zw * qe) / wd * np.sin(wd * s))
    out = np.where(t <= T, q_on, q_off)
    return np.where(t < 0, 0.0, out)


def fryba_deflection(x, t, P, L, E, I, rho, zeta, v, n_modes, t_enter=0.0):
    """W(x, t) = sum_j sin(j pi x / L) q_j(t - t_enter), positive downward for P > 0."""
    W = np.zeros_like(np.asarray(t, dtype=float))
    for j in range(1, n_modes + 1):
        w = (j * np.pi / L) ** 2 * np.sqrt(E * I / rho)
        W = W + np.sin(j * np.pi * x / L) * fryba_q(
            np.asarray(t) - t_enter, 2.0 * P / (rho * L), w, zeta, j * np.pi * v / L, L / v)
    return W


def ivp_modal(force, w, zeta, t, T, rtol=1e-11):
    """High-accuracy solve_ivp of q'' + 2 zeta w q' + w^2 q = force(t) on [0, T], free after
    (q(0) = q'(0) = 0), sampled at ``t`` (sorted, from 0)."""
    fmax = max(abs(force(s)) for s in np.linspace(0.0, T, 97)) + 1e-300
    atol = 1e-13 * fmax / w**2

    def rhs(s, y):
        f = force(s) if s <= T else 0.0
        return [y[1], f - 2.0 * zeta * w * y[1] - w * w * y[0]]

    on = t <= T
    te = np.unique(np.append(t[on], T))
    s1 = solve_ivp(rhs, (0.0, T), [0.0, 0.0], method="DOP853", rtol=rtol, atol=atol, t_eval=te)
    q = np.zeros_like(t)
    q[on] = s1.y[0][np.searchsorted(te, t[on])]
    if np.any(~on):
        s2 = solve_ivp(rhs, (T, t[-1]), s1.y[:, -1], method="DOP853", rtol=rtol, atol=atol,
                       t_eval=t[~on])
        q[~on] = s2.y[0]
    return q


def _model(vehicle="quarter_car", vparams=None, bridge=None, **kw):
    kw.setdefault("n_modes", 10)
    kw.setdefault("speed", 5.0)
    kw.setdefault("x", 20.0)
    kw.setdefault("dt", 0.02)
    return Model(get_vehicle(vehicle), dict(QC if vparams is None else vparams),
                 dict(BRIDGE if bridge is None else bridge), **kw)


# ---------------------------------------------------------------------------------------
# 1. closed form of Fryba
# ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("zeta", [0.0, 0.05])
@pytest.mark.parametrize("ratio", [0.3, 2.0])  # Om / w below and above resonance
def test_reference_closed_form_solves_the_modal_ode(zeta, ratio):
    """The test's own reference formula satisfies the ODE (checked by solve_ivp), including
    the free vibration after the force leaves, so it can be trusted below."""
    w, F = 7.0, 3.0
    Om = ratio * w
    T = np.pi / Om  # one half-wave of the force = one crossing of the span for mode 1
    t = np.linspace(0.0, 3.0 * T, 301)
    ref = ivp_modal(lambda s: F * np.sin(Om * s), w, zeta, t, T, rtol=1e-12)
    assert_allclose(fryba_q(t, F, w, zeta, Om, T), ref, rtol=0, atol=1e-9 * np.abs(ref).max())


@pytest.mark.parametrize("zeta", [0.0, 0.02, 0.05])
@pytest.mark.parametrize("v", [2.0, 12.0, 45.0])
@pytest.mark.parametrize("x", [7.3, 20.0, 31.9])
def test_unit_load_response_matches_fryba_closed_form(zeta, v, x):
    """U(x, t) per unit load on the span and after the load has left (t up to 1.6 L/v)."""
    L, E, I, rho = BRIDGE["L"], BRIDGE["E"], BRIDGE["I"], BRIDGE["rho"]
    T = L / v
    dt = T / 400
    t = np.arange(641) * dt
    U = decoupled.unit_load_responses(ModalBeam(15), L, E, I, rho, zeta, [0.0], v, x, t)
    ref = fryba_deflection(x, t, 1.0, L, E, I, rho, zeta, v, 15)
    assert U.shape == (1, 1, t.size)
    assert_allclose(U[0, 0], ref, rtol=0, atol=1e-10 * np.abs(ref).max())
    assert np.abs(ref[t > T]).max() > 0.01 * np.abs(ref).max()  # the free vibration is tested


def test_model_moving_force_matches_fryba_table_2_1_bridge():
    """Model(solver='decoupled', moving_force) = m_v g x Fryba, Table 2.1 bridge, v = 10."""
    br = dict(L=40.0, E=2.3e10, I=0.16, rho=5000.0, zeta=0.05)
    m = _model("moving_force", dict(m_v=1500.0), br, n_modes=12, speed=10.0, x=13.0, dt=0.01)
    assert m.solver == "decoupled"
    W = m.response()
    ref = fryba_deflection(13.0, m.time, 1500.0 * G_ACC, br["L"], br["E"], br["I"], br["rho"],
                           0.05, 10.0, 12)
    assert_allclose(m.time[-1], 4.0)
    assert_allclose(W[0], ref, rtol=0, atol=1e-10 * np.abs(ref).max())
    assert ref.max() > 0  # positive downward


def test_response_is_exact_whatever_dt():
    """The constant-load part is exact at each time point: dt only chooses where to look."""
    coarse = _model(dt=0.1)
    fine = _model(dt=0.025)
    assert_allclose(fine.response()[0, ::4], coarse.response()[0], rtol=1e-11, atol=1e-17)


def test_batch_equals_individual_evaluations():
    """The vectorised (blocked BLAS) path equals one-sample evaluations."""
    m = _model()
    E = BRIDGE["E"] * np.array([0.9, 1.0, 1.13])
    rho = BRIDGE["rho"] * np.array([1.05, 0.97, 1.0])
    Wb = m.response({"E": E, "rho": rho})
    for i in range(3):
        Wi = m.response({"E": float(E[i]), "rho": float(rho[i])})
        assert_allclose(Wb[i], Wi[0], rtol=1e-12, atol=1e-18)


# ---------------------------------------------------------------------------------------
# 2. Fryba's dynamic amplification (undamped)
# ---------------------------------------------------------------------------------------
def _daf_package(alpha, n_modes, npts):
    L, E, I, rho = BRIDGE["L"], BRIDGE["E"], BRIDGE["I"], BRIDGE["rho"]
    v = alpha * np.pi * np.sqrt(E * I / rho) / L  # alpha = v L / (pi sqrt(EI / rho))
    m = _model("moving_force", dict(m_v=1000.0), dict(BRIDGE, zeta=0.0), n_modes=n_modes,
               speed=v, x=L / 2, dt=(L / v) / (npts - 1))
    st = 1000.0 * G_ACC * L**3 / (48 * E * I)
    return m.response()[0].max() / st, m.time


def _daf_ivp(alpha, n_modes, t):
    L, E, I, rho = BRIDGE["L"], BRIDGE["E"], BRIDGE["I"], BRIDGE["rho"]
    v = alpha * np.pi * np.sqrt(E * I / rho) / L
    P = 1000.0 * G_ACC
    W = np.zeros_like(t)
    for j in range(1, n_modes + 1, 2):  # even modes vanish at midspan
        w = (j * np.pi / L) ** 2 * np.sqrt(E * I / rho)
        Om, F = j * np.pi * v / L, 2 * P / (rho * L)
        W += np.sin(j * np.pi / 2) * ivp_modal(lambda s, F=F, Om=Om: F * np.sin(Om * s), w, 0.0,
                                               t, L / v, rtol=1e-10)
    return W.max() / (P * L**3 / (48 * E * I))


def test_dynamic_amplification_single_mode_vs_ivp():
    """Single-mode, undamped: DAF(alpha) by the package equals solve_ivp (the reference).
    The curve has its maximum, about 1.74, near alpha ~ 0.6 (Fryba's single-mode curve;
    1.707 at alpha = 0.5). As alpha -> 0 it tends to 96 / pi^4 (one-mode static / exact
    static): q = q_st (sin(Om t) - alpha sin(w t)) / (1 - alpha^2), so
    q_st <~ max q <= q_st / (1 - alpha)."""
    alphas = [0.05, 0.25, 0.5, 0.62, 0.7, 1.5]
    daf = []
    for a in alphas:
        d, t = _daf_package(a, 1, 801)
        assert_allclose(d, _daf_ivp(a, 1, t), rtol=1e-8)
        daf.append(d)
    k = int(np.argmax(daf))
    assert alphas[k] in (0.5, 0.62, 0.7)
    assert 1.70 < daf[k] < 1.76
    assert 96 / np.pi**4 * (1 - 1e-3) < daf[0] <= 96 / np.pi**4 / (1 - alphas[0])


@pytest.mark.parametrize("alpha", [0.25, 0.62])
def test_dynamic_amplification_several_modes_vs_ivp(alpha):
    d, t = _daf_package(alpha, 5, 801)
    assert_allclose(d, _daf_ivp(alpha, 5, t), rtol=1e-8)


def test_dynamic_amplification_at_critical_speed_alpha_1():
    """Undamped, alpha = 1 (mode 1 at resonance): q = F/(2 w^2) (sin wt - wt cos wt) grows
    monotonically to pi F / (2 w^2) at exit and keeps that amplitude after; relative to the
    exact static P L^3 / 48 EI this is 48 / pi^3 = 1.548 (single mode, Fryba). (The closed
    form once divided by D = 0 here and returned NaN.)"""
    d, _ = _daf_package(1.0, 1, 401)
    assert_allclose(d, 48 / np.pi**3, rtol=1e-6)


@pytest.mark.parametrize("alpha", [1 - 1e-5, 1 - 1e-3, 3 * (1 - 1e-3)])
def test_undamped_near_resonance_both_forms_vs_ivp(alpha, monkeypatch):
    """Near alpha = 1 (mode 1 resonates) or 3 (mode j resonates at alpha = j) the undamped
    response is taken in the resonance-safe sinc form when |w - Om| T < 1e-3 (alpha = 1 - 1e-5)
    and in the split form a sin(Om t) + b sin(w t) otherwise; both equal solve_ivp, and forcing
    the other form where both are usable gives the same history."""
    import vbi.solvers.decoupled as dec

    d, t = _daf_package(alpha, 5, 801)
    assert_allclose(d, _daf_ivp(alpha, 5, t), rtol=1e-8)
    if alpha != 1 - 1e-5:
        monkeypatch.setattr(dec, "_SPLIT_GAP", np.inf)  # the sinc form everywhere
        assert_allclose(_daf_package(alpha, 5, 801)[0], d, rtol=1e-11)


# ---------------------------------------------------------------------------------------
# 3. static limit and convergence in the number of modes
# ---------------------------------------------------------------------------------------
def test_static_deflection_is_the_beam_solution():
    """Check vbi.bridge.static_deflection against beam statics: midspan P L^3 / 48 EI,
    zero at the supports, Maxwell reciprocity, curvature w'' = -M(x) / EI."""
    L, E, I, P = 40.0, 3.2e10, 0.15, 1.0e5
    assert_allclose(static_deflection(P, L / 2, L / 2, L, E, I), P * L**3 / (48 * E * I),
                    rtol=1e-14)
    a = np.array([3.0, 11.0, 20.0, 27.5, 38.0])
    x = np.array([0.0, 5.0, 13.3, 20.0, 31.0, 40.0])
    A, X = np.meshgrid(a, x)
    w = static_deflection(P, A, X, L, E, I)
    assert_allclose(w[[0, -1]], 0.0, atol=1e-20)
    assert_allclose(w, static_deflection(P, X, A, L, E, I), rtol=1e-13)  # w(x; a) = w(a; x)
    assert np.all(w[1:-1] > 0)  # downward
    for ai in (7.0, 20.0, 29.0):
        xs = np.linspace(0.5, L - 0.5, 79)
        xs = xs[np.abs(xs - ai) > 0.3]
        h = 1e-3
        curv = (static_deflection(P, ai, xs + h, L, E, I) - 2 * static_deflection(P, ai, xs, L,
                E, I) + static_deflection(P, ai, xs - h, L, E, I)) / h**2
        M = np.where(xs <= ai, P * (L - ai) * xs / L, P * ai * (L - xs) / L)
        assert_allclose(curv, -M / (E * I), rtol=1e-5)


@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_quasi_static_limit_is_the_influence_line(zeta):
    """v -> 0 (alpha = 1e-9): W(x, t) with the load at a = v t equals the static
    influence line P b x (L^2 - b^2 - x^2) / (6 L E I) (many modes)."""
    L, E, I, rho = BRIDGE["L"], BRIDGE["E"], BRIDGE["I"], BRIDGE["rho"]
    v = 1e-9 * np.pi * np.sqrt(E * I / rho) / L
    T = L / v
    t = np.arange(9) * (T / 8)  # load at a = 0, L/8, ..., L
    for x in (5.0, 13.3, 20.0, 31.0):
        U = decoupled.unit_load_responses(ModalBeam(201), L, E, I, rho, zeta, [0.0], v, x, t)
        ref = static_deflection(1.0, v * t, x, L, E, I)
        assert_allclose(U[0, 0], ref, rtol=0, atol=2e-6 * ref.max())


def test_modal_truncation_error_decays_as_n_to_minus_3():
    """Point load at midspan, deflection at midspan: the truncation error is
    (2 P L^3 / pi^4 E I) sum_{odd j > n} j^-4 ~ 16 / (pi^4 (n + 1)^3) relative."""
    L, E, I, rho = BRIDGE["L"], BRIDGE["E"], BRIDGE["I"], BRIDGE["rho"]
    v = 1e-9 * np.pi * np.sqrt(E * I / rho) / L
    t = np.array([0.0, 0.5 * L / v])
    exact = L**3 / (48 * E * I)
    ns = np.array([5, 9, 17, 33, 65])
    err = np.array([exact - decoupled.unit_load_responses(ModalBeam(int(n)), L, E, I, rho, 0.05,
                                                          [0.0], v, L / 2, t)[0, 0, 1]
                    for n in ns]) / exact
    assert np.all(err > 0) and np.all(np.diff(err) < 0)
    slope = np.diff(np.log(err)) / np.diff(np.log(ns + 1.0))
    assert_allclose(slope[-2:], -3.0, atol=0.08)
    assert_allclose(err[-1] * (ns[-1] + 1.0) ** 3 * np.pi**4 / 16, 1.0, rtol=0.03)


# ---------------------------------------------------------------------------------------
# 4. superposition and linearity
# ---------------------------------------------------------------------------------------
def test_response_is_linear_in_the_load():
    m = _model("moving_force", dict(m_v=1000.0))
    W1 = m.response()
    W3 = m.response({"m_v": 3000.0})
    Wb = m.response({"m_v": np.array([500.0, 2000.0])})
    assert_allclose(W3, 3.0 * W1, rtol=1e-13)
    assert_allclose(Wb, np.array([[0.5], [2.0]]) * W1, rtol=1e-13)


def test_second_axle_is_the_first_shifted_in_time():
    L, E, I, rho, zeta = (BRIDGE[k] for k in ("L", "E", "I", "rho", "zeta"))
    v, dt, d = 5.0, 0.02, 4.0
    t = decoupled.time_grid(L, v, dt, max_offset=d)
    shift = int(round(d / v / dt))
    U = decoupled.unit_load_responses(ModalBeam(10), L, E, I, rho, zeta, [0.0, d], v, 17.0, t)
    assert_allclose(t[-1], (L + d) / v)
    assert_allclose(U[0, 1, :shift], 0.0, atol=0)
    assert_allclose(U[0, 1, shift:], U[0, 0, :-shift], rtol=1e-11, atol=1e-20)


def test_quarter_car_decoupled_is_a_moving_force_of_its_weight():
    qc = _model("quarter_car").response()
    mf = _model("moving_force", dict(m_v=QC["m_s"] + QC["m_u"])).response()
    assert_allclose(qc, mf, rtol=1e-13)


def test_half_car_single_point_is_a_moving_force_of_the_total_weight():
    hc = _model("half_car", HALF, contact="single_point")
    mf = _model("moving_force", dict(m_v=HALF["m1"] + HALF["m2"] + HALF["m_v"]))
    assert_allclose(hc.time, mf.time)
    assert_allclose(hc.response(), mf.response(), rtol=1e-13)


def test_half_car_axles_are_two_fryba_loads_at_offsets_0_and_S():
    """Static axle loads from the lever rule: front (m1 + a2 m_v) g, rear (m2 + a1 m_v) g;
    the rear one enters S / v later; the front one is in free vibration at the end."""
    hc = _model("half_car", HALF, contact="axles")
    t = hc.time
    L, E, I, rho, zeta = (BRIDGE[k] for k in ("L", "E", "I", "rho", "zeta"))
    P1 = (HALF["m1"] + HALF["a2"] * HALF["m_v"]) * G_ACC
    P2 = (HALF["m2"] + HALF["a1"] * HALF["m_v"]) * G_ACC
    ref = (fryba_deflection(20.0, t, P1, L, E, I, rho, zeta, 5.0, 10)
           + fryba_deflection(20.0, t, P2, L, E, I, rho, zeta, 5.0, 10, t_enter=HALF["S"] / 5.0))
    assert_allclose(t[-1], (L + HALF["S"]) / 5.0)
    assert_allclose(hc.response()[0], ref, rtol=0, atol=1e-10 * np.abs(ref).max())


# ---------------------------------------------------------------------------------------
# 5. roughness: first-order-hold modal integrator and the Eq 2.32 forcing
# ---------------------------------------------------------------------------------------
def _ivp_piecewise_linear(t, g, w, zeta):
    """solve_ivp on each interval with the exactly linear force of that interval."""
    y = np.zeros(2)
    out = [0.0]
    for k in range(t.size - 1):
        a, b = g[k], (g[k + 1] - g[k]) / (t[k + 1] - t[k])
        s = solve_ivp(lambda s, y, a=a, b=b, t0=t[k]: [y[1], a + b * (s - t0) - 2 * zeta * w
                                                        * y[1] - w * w * y[0]],
                      (t[k], t[k + 1]), y, method="DOP853", rtol=1e-12, atol=1e-16)
        y = s.y[:, -1]
        out.append(y[0])
    return np.array(out)


@pytest.mark.parametrize("zeta", [0.0, 0.05])
def test_foh_is_exact_for_piecewise_linear_forcing(zeta):
    rng = np.random.default_rng(7)
    dt, nt = 0.05, 81
    t = np.arange(nt) * dt
    w = np.array([[3.0, 19.0]])
    g = rng.normal(size=(1, 2, nt))
    q = decoupled.foh_modal_response(w, np.array([[zeta]]), g, dt)
    for j in range(2):
        ref = _ivp_piecewise_linear(t, g[0, j], w[0, j], zeta)
        assert_allclose(q[0, j], ref, rtol=0, atol=1e-9 * np.abs(ref).max())


def test_foh_converges_at_second_order_for_a_sine_force():
    """Exact solution of a sine force from rest: the Fryba closed form (T = infinity)."""
    w, zeta, F, Om = np.array([[6.0, 40.0]]), 0.05, 2.0, 4.5
    Tend = 4.0
    errs = []
    dts = [0.04, 0.02, 0.01, 0.005]
    for dt in dts:
        t = np.arange(int(round(Tend / dt)) + 1) * dt
        q = decoupled.foh_modal_response(w, np.array([[zeta]]), F * np.sin(Om * t), dt)
        ref = np.stack([fryba_q(t, F, wj, zeta, Om, np.inf) for wj in w[0]])
        errs.append(np.abs(q[0] - ref).max() / np.abs(ref).max())
    order = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert_allclose(order, 2.0, atol=0.1)


def _foh_step_by_step(w, zeta, g, dt, rates=False):
    """The first-order-hold recursion as first written, one step at a time over the whole
    history: the reference the blocked recursion must reproduce bit for bit."""
    zw = zeta * w
    wd = w * np.sqrt(1.0 - zeta**2)
    e, c, s = np.exp(-zw * dt), np.cos(wd * dt), np.sin(wd * dt)
    p11, p12 = e * (c + zw * s / wd), e * s / wd
    p21, p22 = -e * w**2 * s / wd, e * (c - zw * s / wd)
    iw2 = 1.0 / w**2
    c2 = 2.0 * zeta * iw2 / w
    nt = g.shape[-1]
    dtype = np.result_type(w, g, zeta)
    gt = np.ascontiguousarray(np.moveaxis(g, -1, 0))
    out = np.zeros((nt,) + w.shape, dtype=dtype)
    outd = np.zeros((nt,) + w.shape, dtype=dtype)
    q = np.zeros(w.shape, dtype=dtype)
    qd = np.zeros(w.shape, dtype=dtype)
    for k in range(nt - 1):
        a = gt[k]
        b = (gt[k + 1] - a) / dt
        q0 = a * iw2 - c2 * b
        v0 = b * iw2
        dq, dv = q - q0, qd - v0
        q = p11 * dq + p12 * dv + q0 + b * dt * iw2
        qd = p21 * dq + p22 * dv + v0
        out[k + 1] = q
        outd[k + 1] = qd
    out, outd = np.moveaxis(out, 0, -1), np.moveaxis(outd, 0, -1)
    return (out, outd) if rates else out


@pytest.mark.parametrize("nt", [1, 2, 64, 65, 130, 201])
@pytest.mark.parametrize("kind", ["real", "complex", "batch_load"])
def test_blocked_foh_is_the_step_by_step_recursion_bit_for_bit(nt, kind):
    """Blocks of 64 time points, a load common to the batch ((nm, nt)) or one per sample,
    complex-step (complex) parameters, both rates: the same numbers as one step at a time."""
    rng = np.random.default_rng(nt)
    nb, nm, dt = 3, 4, 2e-3
    w = rng.uniform(5.0, 400.0, (nb, nm))
    zeta = np.full((nb, 1), 0.05)
    if kind == "complex":
        w = w + 1j * 1e-30 * w * rng.normal(size=w.shape)
    g = rng.normal(size=(nb, nm, nt) if kind == "batch_load" else (nm, nt))
    q, qd = decoupled.foh_modal_response(w, zeta, g, dt, rates=True)
    rq, rqd = _foh_step_by_step(w, zeta, g, dt, rates=True)
    assert q.dtype == rq.dtype and q.shape == rq.shape == (nb, nm, nt)
    assert np.array_equal(q, rq) and np.array_equal(qd, rqd)
    assert np.array_equal(decoupled.foh_modal_response(w, zeta, g, dt), rq)
    if nt > 2:
        assert np.abs(rq).max() > 0
    # a stack of two loads as one recursion, time axis inside the state (the rough road's
    # k_t and c_t loads): each load's response unchanged
    g2 = np.stack([g, 3.0 * g[..., ::-1]])
    G = g2 if kind == "batch_load" else g2[:, None]
    Q = np.concatenate([B for _, _, B, _ in decoupled._foh_blocks(w, zeta, G, dt, axis=1)],
                       axis=1)  # (2, nt, nb, nm)
    for c in range(2):
        assert np.array_equal(np.moveaxis(Q[c], 0, -1), _foh_step_by_step(w, zeta, g2[c], dt))


@pytest.mark.parametrize("shared", [True, False])
@pytest.mark.parametrize("orders", [(0,), (0, 1, 2), (1,)])
def test_filtered_foh_equals_the_real_recursion(shared, orders):
    """The real-input filter form (one complex first-order lfilter per sample, mode and load,
    the weights folded in) against the step-by-step real recursion it replaces, weighted the
    same way, for a load common to the batch or one per sample, with modes from w dt = 0.006
    (the series branch of phi) to w dt = 2. Tolerance 1e-10: the step-by-step recursion's own
    round-off reaches ~2e-12 under a white-noise load at w dt = 0.006 (the next test); an
    error of the formulas is O(1)."""
    rng = np.random.default_rng(len(orders) + 7 * shared)
    nb, nm, nt, dt = 3, 4, 1500, 1e-3
    w = np.array([6.0, 54.0, 400.0, 2000.0]) * rng.uniform(0.9, 1.1, (nb, 1))
    zeta = np.full((nb, 1), 0.05)
    tt = np.arange(nt) * dt
    g = np.sin(np.arange(1, nm + 1)[:, None] * 0.3 * tt) * (np.cos(7.0 * tt) + 0.5
                                                             * np.cos(41.0 * tt + 1.0))
    G = np.stack([g, rng.normal(size=g.shape)])  # (2, nm, nt): a smooth and a rough load
    G = G[:, None] if shared else G[:, None] * rng.uniform(0.5, 2.0, (1, nb, 1, 1))
    scale = rng.uniform(1.0, 2.0, (nb, 1))
    weights = {o: rng.normal(size=(nb, nm)) for o in orders}
    fast = decoupled._foh_filtered(w, zeta, G, dt, weights, scale)
    for c in range(2):
        gc = np.broadcast_to(G[c], (nb, nm, nt))
        q, qd = _foh_step_by_step(w, zeta, gc, dt, rates=True)
        qdd = gc - 2.0 * (zeta * w)[..., None] * qd - (w**2)[..., None] * q
        ref = sum(np.einsum("bj,bjt->bt", weights[o], (q, qd, qdd)[o]) for o in orders)
        ref = ref * scale
        assert np.abs(ref).max() > 0
        assert_allclose(fast[c], ref, rtol=0, atol=1e-10 * np.abs(ref).max())


def test_filtered_foh_against_a_40_digit_recursion():
    """Accuracy: the filter form and the step-by-step real recursion against the same exact
    discretisation evaluated in 40-digit arithmetic (mpmath), mode 1 of the thesis bridge
    (w dt = 0.006) under a white-noise load: the filter ~1e-14, the real recursion ~1e-12."""
    mpmath = pytest.importorskip("mpmath")
    rng = np.random.default_rng(7)
    nt, dt, wv, zv = 1500, 1e-3, 6.0, 0.05
    load = rng.normal(size=(1, nt))
    w, zeta = np.array([[wv]]), np.array([[zv]])
    fast = decoupled._foh_filtered(w, zeta, load[None, None], dt, {0: np.ones((1, 1))})[0, 0]
    step = _foh_step_by_step(w, zeta, load[None], dt)[0, 0]
    with mpmath.workdps(40):
        W, Z, h = mpmath.mpf(wv), mpmath.mpf(zv), mpmath.mpf(dt)
        wd = W * mpmath.sqrt(1 - Z**2)
        x = (-Z * W + 1j * wd) * h
        p1, p2 = (mpmath.exp(x) - 1) / x, (mpmath.exp(x) - 1 - x) / x**2
        c = h / (2j * wd)
        al, be, lam = c * (p1 - p2), c * p2, mpmath.exp(x)
        z, ref = mpmath.mpc(0), [0.0]
        g = [mpmath.mpf(float(v)) for v in load[0]]
        for k in range(nt - 1):
            z = lam * z + al * g[k] + be * g[k + 1]
            ref.append(float(2 * z.real))
    ref = np.array(ref)
    scale = np.abs(ref).max()
    assert np.abs(fast - ref).max() < 1e-13 * scale
    assert np.abs(step - ref).max() < 1e-11 * scale


def test_rough_responses_filter_form_equals_the_recursion(monkeypatch):
    """rough_unit_responses on real input (the filter form) against the same call through the
    real-arithmetic recursion (the complex-step path), deflection and a rate functional."""
    road = thesis_profile(BRIDGE["L"], A_r=2e-6, n_harmonics=40, seed=5)
    L, E, I, rho, zeta = (BRIDGE[k] for k in ("L", "E", "I", "rho", "zeta"))
    E = E * np.array([0.95, 1.0, 1.07])
    t = np.arange(0, 9.0, 0.005)
    wts = {0: np.full((3, 6), 0.3), 1: np.linspace(0.1, 1.0, 18).reshape(3, 6) * 1e-2}
    args = (ModalBeam(6), L, E, I, rho, zeta, [0.0, 2.5], 5.0, 17.0, t, road)
    fast = [decoupled.rough_unit_responses(*args), decoupled.rough_unit_responses(
        *args, weights=wts)]
    monkeypatch.setattr(decoupled, "_FOH_FILTER", False)
    for f, ref in zip(fast, [decoupled.rough_unit_responses(*args),
                             decoupled.rough_unit_responses(*args, weights=wts)], strict=True):
        assert np.abs(ref).max() > 0
        for c in range(2):
            assert_allclose(f[:, :, c], ref[:, :, c], rtol=0,
                            atol=1e-12 * np.abs(ref[:, :, c]).max())


AMP, KAPPA, PHASE = 3e-3, 2 * np.pi / 3.1, 0.8  # one harmonic: r(x) = a cos(kappa x - phi)


def test_rough_unit_responses_match_ivp_and_converge_at_second_order():
    """Per unit k_t the axle adds the force + r(x_a) (a bump pushes the deck down, Eq 2.32),
    per unit c_t the force + v r'(x_a), both only while on the span; reference: solve_ivp of
    each mode with the exact force, through the exit."""
    L, E, I, rho, zeta = (BRIDGE[k] for k in ("L", "E", "I", "rho", "zeta"))
    v, x, nm = 5.0, 17.0, 4
    road = RoadProfile(amplitude=np.array([AMP]), wavenumber=np.array([KAPPA]),
                       phase=np.array([PHASE]))
    xs = np.array([0.0, 1.3, 17.0])
    assert_allclose(road.elevation(xs), AMP * np.cos(KAPPA * xs - PHASE), rtol=1e-14)
    assert_allclose(road.slope(xs), -AMP * KAPPA * np.sin(KAPPA * xs - PHASE), rtol=1e-14)
    T = L / v
    t_ref = np.arange(0, 1.25 * T + 1e-9, 0.04)
    ref = np.zeros((2, t_ref.size))
    profiles = (lambda y: AMP * math.cos(KAPPA * y - PHASE),
                lambda y: -v * AMP * KAPPA * math.sin(KAPPA * y - PHASE))
    for j in range(1, nm + 1):
        w = (j * np.pi / L) ** 2 * np.sqrt(E * I / rho)
        for c, prof in enumerate(profiles):
            def force(s, j=j, prof=prof):
                return 2.0 / (rho * L) * math.sin(j * math.pi * v * s / L) * prof(v * s)
            ref[c] += np.sin(j * np.pi * x / L) * ivp_modal(force, w, zeta, t_ref, T, 1e-10)
    errs = []
    for dt in (0.04, 0.02, 0.01):
        t = np.arange(0, 1.25 * T + 1e-9, dt)
        R = decoupled.rough_unit_responses(ModalBeam(nm), L, E, I, rho, zeta, [0.0], v, x, t,
                                           road)
        step = int(round(0.04 / dt))
        errs.append(np.abs(R[0, 0, :, ::step] - ref).max(axis=1) / np.abs(ref).max(axis=1))
    errs = np.array(errs)
    assert np.all(errs[-1] < 2e-3)
    order = np.log2(errs[:-1] / errs[1:])
    assert np.all(order > 1.8), order


def test_rough_response_is_linear_in_k_t_and_c_t():
    road = thesis_profile(BRIDGE["L"], A_r=2e-6, n_harmonics=60, seed=3)
    m = _model(road=road)
    smooth = _model().response()
    D = lambda k, c: m.response({"k_t": k, "c_t": c}) - smooth  # noqa: E731
    k1, c1, k2, c2 = 7.2e7, 960.0, 2.0e6, 5000.0
    assert_allclose(D(2 * k1 + 3 * k2, 2 * c1 + 3 * c2), 2 * D(k1, c1) + 3 * D(k2, c2),
                    rtol=1e-9, atol=1e-14)
    assert_allclose(D(0.0, 0.0), 0.0, atol=1e-18)
    assert np.abs(D(k1, c1)).max() > 1e-5  # the roughness part is not negligible


def test_rough_response_tends_to_smooth_as_A_r_to_zero():
    """Amplitudes scale with sqrt(A_r) (Eq 2.2), so the roughness part scales exactly so."""
    smooth = _model().response()
    parts = [_model(road=thesis_profile(BRIDGE["L"], A_r=A, n_harmonics=60, seed=3)).response()
             - smooth for A in (2e-6, 2e-8, 2e-24)]
    assert_allclose(parts[1], parts[0] / 10.0, rtol=1e-9, atol=1e-20)
    assert_allclose(parts[2], parts[0] * 1e-9, rtol=1e-6, atol=1e-25)
    assert np.abs(parts[2]).max() < 1e-6 * np.abs(smooth).max()


# ---------------------------------------------------------------------------------------
# 6. complex-step sensitivities
# ---------------------------------------------------------------------------------------
PARAMS = ("E", "I", "rho", "zeta", "m_s", "m_u", "k_t", "c_t")


def _fd_jacobian(m, names, theta=None, h=1e-5):
    theta = dict(theta or {})
    out = []
    for n in names:
        base = theta.get(n, m.nominal[n])
        d = h * abs(base)
        out.append((m.response({**theta, n: base + d})[0] - m.response({**theta, n: base - d})[0])
                   / (2 * d))
    return np.array(out)


@pytest.mark.parametrize("rough", [False, True])
def test_jacobian_equals_central_differences(rough):
    road = thesis_profile(BRIDGE["L"], A_r=2e-6, n_harmonics=60, seed=3) if rough else None
    m = _model(road=road)
    J = m.jacobian(PARAMS)[0]
    fd = _fd_jacobian(m, PARAMS)
    for i, n in enumerate(PARAMS):
        scale = np.abs(fd[i]).max()
        if n in ("k_t", "c_t") and not rough:
            assert_allclose(J[i], 0.0, atol=0)  # the smooth decoupled response ignores tyres
            continue
        assert scale > 0, n
        assert_allclose(J[i], fd[i], rtol=0, atol=2e-6 * scale, err_msg=n)


def test_jacobian_on_a_batch_of_parameter_values():
    m = _model()
    th = {"E": BRIDGE["E"] * np.array([0.95, 1.08]), "m_s": np.array([1500.0, 1700.0])}
    J = m.jacobian(("E", "rho", "m_s"), th)
    for b in range(2):
        one = {k: float(v[b]) for k, v in th.items()}
        assert_allclose(J[b], m.jacobian(("E", "rho", "m_s"), one)[0], rtol=1e-12, atol=1e-30)
        assert_allclose(J[b], _fd_jacobian(m, ("E", "rho", "m_s"), one), rtol=0,
                        atol=2e-6 * np.abs(J[b]).max())


@pytest.mark.parametrize("x", [17.0, 20.0])
def test_jacobian_wrt_span_smooth_road(x):
    """Eq 2.39 has sigma_L. At midspan (x = 20) the even modes have a node and are dropped
    from the sum; their d phi_j / dL is not zero, so the complex step must keep them (it once
    missed them: 4 % error)."""
    m = _model(x=x)
    assert_allclose(m.jacobian(["L"])[0, 0], _fd_jacobian(m, ["L"])[0], rtol=0,
                    atol=1e-5 * np.abs(_fd_jacobian(m, ["L"])[0]).max())


def test_jacobian_wrt_span_rough_road():
    """The complex step of L must reach the load's mode shapes in rough_unit_responses (it
    once used the real part of L: 27 % error). The last sample, t = L/v, is left out: there
    the rough force switches off exactly as the axle leaves, so W is not differentiable in L
    at that instant and the central difference straddles the jump."""
    road = thesis_profile(BRIDGE["L"], A_r=2e-6, n_harmonics=60, seed=3)
    m = _model(x=17.0, road=road)
    fd = _fd_jacobian(m, ["L"])[0]
    assert_allclose(m.jacobian(["L"])[0, 0, :-1], fd[:-1], rtol=0,
                    atol=1e-5 * np.abs(fd).max())


@pytest.mark.parametrize("rough", [False, True])
def test_W_depends_on_EI_only_and_is_linear_in_the_weight(rough):
    road = thesis_profile(BRIDGE["L"], A_r=2e-6, n_harmonics=60, seed=3) if rough else None
    m = _model(road=road)
    J = dict(zip(PARAMS, m.jacobian(PARAMS)[0], strict=True))
    W = m.response()[0]
    scale = np.abs(W).max()
    assert_allclose(BRIDGE["E"] * J["E"], BRIDGE["I"] * J["I"], rtol=0, atol=1e-13 * scale)
    Ms = QC["m_s"] + QC["m_u"]
    smooth = _model().response()[0]
    # W = (m_s + m_u) g U + k_t R_k + c_t R_c: only the weight part is proportional to mass
    assert_allclose(Ms * J["m_s"], smooth, rtol=0, atol=1e-13 * scale)
    assert_allclose(J["m_s"], J["m_u"], rtol=0, atol=1e-13 * np.abs(J["m_s"]).max())
    if rough:
        assert_allclose(QC["k_t"] * J["k_t"] + QC["c_t"] * J["c_t"], W - smooth, rtol=0,
                        atol=1e-12 * scale)


def _fd2(m, a, b, h=1e-4):
    """Second derivative of the response by differences of responses only (no jacobian)."""
    def W(rel):
        return m.response({k: m.nominal[k] * (1 + r) for k, r in rel.items()})[0]
    ha, hb = h * abs(m.nominal[a]), h * abs(m.nominal[b])
    if a == b:
        return (W({a: h}) - 2 * W({}) + W({a: -h})) / ha**2
    return (W({a: h, b: h}) - W({a: h, b: -h}) - W({a: -h, b: h}) + W({a: -h, b: -h})) / (
        4 * ha * hb)


@pytest.mark.parametrize("setting", ["nominal", "batch", "random_road", "vehicle_only"])
def test_hessian_stacks_its_shifted_jacobians(setting, monkeypatch):
    """On a rough road the 2 k shifted jacobians of the Hessian are one stacked complex-step
    call (taken where it applies: one call), with the values of one call each: every row the
    same operations, up to an ulp of numpy's vectorised exp/sin by array position, which the
    central difference (step 1e-4) turns into ~1e-12 of an entry."""
    import vbi.model as vm

    road = thesis_profile(BRIDGE["L"], A_r=2e-6, n_harmonics=30, seed=3)
    names, theta = ("E", "rho", "zeta", "m_s", "k_t"), None
    m = _model(road=road, dt=0.05)
    if setting == "batch":
        theta = {"E": BRIDGE["E"] * np.array([0.97, 1.05]), "k_t": QC["k_t"] * np.array([1.0, 0.9])}
    elif setting == "random_road":
        m = _model(road=road, dt=0.05, random_road=True, road_seed_nominal=3)
        theta = {"road_seed": np.array([3, 11])}
    elif setting == "vehicle_only":  # no basis parameter shifted: the loop (common basis)
        names = ("m_s", "k_t", "c_t")
    calls = []
    jac = vm.DecoupledEngine.jacobian

    def counted(self, *a, **kw):
        calls.append(1)
        return jac(self, *a, **kw)

    monkeypatch.setattr(vm.DecoupledEngine, "jacobian", counted)
    H = m.hessian(names, theta)
    assert len(calls) == (2 * len(names) if setting == "vehicle_only" else 1)
    monkeypatch.setattr(vm, "_HESSIAN_SIZE", 0)  # one call per shifted parameter set
    calls.clear()
    H_loop = m.hessian(names, theta)
    assert len(calls) == 2 * len(names)
    assert H.shape == H_loop.shape and np.abs(H).max() > 0
    for i in range(len(names)):
        for j in range(len(names)):
            scale = np.abs(H_loop[:, i, j]).max()
            assert_allclose(H[:, i, j], H_loop[:, i, j], rtol=0, atol=1e-9 * scale,
                            err_msg=f"{names[i]},{names[j]}")


def test_hessian_equals_finite_differences():
    road = thesis_profile(BRIDGE["L"], A_r=2e-6, n_harmonics=60, seed=3)
    m = _model(road=road)
    names = ("E", "I", "rho", "zeta", "m_s", "k_t")
    H = m.hessian(names)[0]
    J = m.jacobian(names)[0]
    assert H.shape == (6, 6, m.time.size)
    assert_allclose(H, H.transpose(1, 0, 2), atol=0)
    # against differences of the jacobian with another step
    for j, n in enumerate(names):
        d = 3e-4 * abs(m.nominal[n])  # not the model's own step (1e-4)
        fdj = (m.jacobian(names, {n: m.nominal[n] + d})[0]
               - m.jacobian(names, {n: m.nominal[n] - d})[0]) / (2 * d)
        for i in range(len(names)):
            # tolerance: truncation of the differences + their round-off (zero entries)
            tol = 1e-5 * np.abs(fdj[i]).max() + 1e-10 * np.abs(J[i]).max() / abs(m.nominal[n])
            assert_allclose(H[i, j], fdj[i], rtol=0, atol=tol, err_msg=f"{names[i]},{n}")
    # against second differences of the response
    for a, b in [("E", "E"), ("rho", "rho"), ("zeta", "zeta"), ("E", "rho"), ("rho", "zeta")]:
        i, j = names.index(a), names.index(b)
        ref = _fd2(m, a, b)
        assert_allclose(H[i, j], ref, rtol=0, atol=1e-4 * np.abs(ref).max(), err_msg=f"{a},{b}")
    # exact identities: W = (m_s + m_u) g U(EI, rho) + k_t R_k + c_t R_c
    E, I = BRIDGE["E"], BRIDGE["I"]
    iE, iI, iM, iK = (names.index(k) for k in ("E", "I", "m_s", "k_t"))
    s = np.abs(H[iE, iE]).max()
    assert_allclose(H[iM, iM], 0.0, atol=1e-8 * np.abs(H[iM, iE]).max() * E / QC["m_s"])
    assert_allclose(H[iK, iK], 0.0, atol=1e-8 * np.abs(H[iK, iE]).max() * E / QC["k_t"])
    smooth_JE = _model().jacobian(["E"])[0, 0]
    assert_allclose(H[iM, iE], smooth_JE / (QC["m_s"] + QC["m_u"]), rtol=0,
                    atol=1e-6 * np.abs(smooth_JE).max() / QC["m_s"])
    assert_allclose(E**2 * H[iE, iE], I**2 * H[iI, iI], rtol=0, atol=1e-6 * E**2 * s)
    assert_allclose(E * I * H[iE, iI], E * J[iE] + E**2 * H[iE, iE], rtol=0,
                    atol=1e-6 * E**2 * s)


# ---------------------------------------------------------------------------------------
# the closed form at chosen times only (Model.at_times, used by LHNPSO at given times)
# ---------------------------------------------------------------------------------------
_HCAR = dict(model="half_car", m1=1000.0, m2=1500.0, m_v=17800.0, I_v=1.5e5, k_s1=2.5e6,
             k_s2=4.2e6, k_t1=5.2e6, k_t2=7.2e6, c_s1=9000.0, c_s2=9600.0, c_t1=920.0,
             c_t2=960.0, a1=0.52, a2=0.48, S=4.27)
_QCAR = dict(model="quarter_car", m_s=1600.0, m_u=160.0, k_s=1.8e5, c_s=960.0, k_t=2.0e6,
             c_t=960.0)


@pytest.mark.parametrize("kw", [
    dict(vehicle=_HCAR),
    dict(vehicle=_HCAR, bridge=dict(BRIDGE, zeta=0.0, n_modes=6)),  # undamped, both forms
    dict(vehicle=_HCAR, response={"quantity": "acceleration", "x": [13.0]}),
    dict(vehicle=_HCAR, response={"quantity": "moment", "x": [13.0, 20.0]}),
    dict(vehicle=_HCAR, response={"quantity": "reaction"}),
    dict(vehicle=_HCAR, response={"quantity": "contact_force"}),
    dict(vehicles=[dict(_QCAR, id="c"), dict(_HCAR, id="h", speed=12.0, entry=0.7,
                                             direction=-1)]),
], ids=["deflection", "undamped", "acceleration", "moments", "reactions", "contact", "traffic"])
def test_response_at_chosen_times_equals_the_history_there(kw):
    """The decoupled closed form evaluated at a few scattered times (on the span, after an
    axle left it, at the first and last points) equals the whole history at those times,
    for a batch of bridges; a rough road (a recursion in time) and the coupled solver have
    no such evaluation."""
    case = dict(bridge=dict(BRIDGE, n_modes=6), speed=10.0, x=17.0, dt=0.005, seed=3)
    case.update(kw)
    m = build_model(case)
    idx = np.array([0, 3, 101, 333, 640, m.time.size - 2, m.time.size - 1])
    sub = m.at_times(m.time[idx])
    theta = {"E": m.nominal["E"] * np.array([0.9, 1.0, 1.1]),
             "rho": m.nominal["rho"] * np.array([1.05, 1.0, 0.95])}
    W = m.response(theta).reshape(3, -1, m.time.size)
    Ws = sub.response(theta).reshape(3, -1, idx.size)
    assert sub.time.size == idx.size and np.ptp(np.diff(sub.time)) > 0  # not a uniform grid
    assert_allclose(Ws, W[..., idx], rtol=1e-11, atol=1e-12 * np.abs(W).max())
    assert m.response(theta).shape == W.reshape(3, -1).shape  # the original is untouched
    assert build_model(dict(case, road={"A_r": 2e-6, "n_harmonics": 20})).at_times(
        m.time[idx]) is None
    assert build_model(dict(case, solver="coupled")).at_times(m.time[idx]) is None


@pytest.mark.parametrize("kw", [
    dict(vehicle=_HCAR),
    dict(vehicle=_HCAR, response={"quantity": "moment", "x": [13.0, 20.0]}),
    dict(vehicles=[dict(_QCAR, id="c"), dict(_HCAR, id="h", speed=12.0, entry=0.7,
                                             direction=-1)]),
], ids=["deflection", "moments", "traffic"])
def test_jacobian_of_a_batch_sharing_one_bridge_equals_each_sample_alone(kw):
    """A batch whose samples differ only in the load coefficients (vehicle masses over an
    interval box, the bridge at its nominal) takes the shared-basis Jacobian; it equals the
    per-sample complex-step Jacobian (batch of one), for bridge and vehicle parameters."""
    case = dict(bridge=dict(BRIDGE, n_modes=6), speed=10.0, x=17.0, dt=0.01, seed=3)
    case.update(kw)
    m = build_model(case)
    masses = [n for n in m.names if n.endswith(("m1", "m_v", "m_s"))]
    theta = {n: m.nominal[n] * np.array([0.8, 1.0, 1.2, 0.9]) for n in masses}
    names = ["E", "rho", *masses]
    J = m.jacobian(names, theta)
    for i in range(4):
        Ji = m.jacobian(names, {n: v[i:i + 1] for n, v in theta.items()})[0]
        assert_allclose(J[i], Ji, rtol=1e-12, atol=1e-14 * np.abs(Ji).max())


@pytest.mark.parametrize("kw", [
    dict(vehicle=dict(_HCAR, contact="axles")),
    dict(vehicle=_HCAR, response={"quantity": "moment", "x": [13.0, 20.0]}),
    dict(vehicle=_HCAR, road={"A_r": 2e-6, "n_harmonics": 20}),
    dict(vehicle=_HCAR, road={"class": "C", "n_harmonics": 10, "random": True}),
    dict(vehicles=[dict(_QCAR, id="c"), dict(_HCAR, id="h", speed=12.0, entry=0.7,
                                             direction=-1)]),
], ids=["axles", "moments", "rough", "random_road", "traffic"])
def test_repeated_basis_rows_computed_once_equal_every_row_computed(kw, monkeypatch):
    """Samples repeating another's bridge (the vertices of a box over bridge and mass
    parameters, the complex-step rows of the mass directions, clipped swarm particles) take
    their unit responses from the one computed row: the response and the Jacobian equal
    those computed for every row (the de-duplication switched off)."""
    from vbi.model import Superposition

    case = dict(bridge=dict(BRIDGE, n_modes=6), speed=10.0, x=17.0, dt=0.01, seed=3)
    case.update(kw)
    m = build_model(case)
    pre = "h." if "vehicles" in case else ""
    E = m.nominal["E"] * np.array([0.9, 1.1, 0.9, 1.0, 1.1, 0.9])
    rho = m.nominal["rho"] * np.array([1.0, 1.05, 1.0, 0.95, 1.05, 1.0])
    theta = {"E": E, "rho": rho, pre + "m1": m.nominal[pre + "m1"] * np.linspace(0.8, 1.2, 6)}
    if m.random_road:
        theta["road_seed"] = np.array([4, 4, 4, 5, 4, 4])
    names = ["E", "rho", pre + "m1"]
    p, nb = m._params(theta)
    idx, inv = Superposition._distinct(p, nb, m.superposition.parameters)
    assert idx.tolist() == [0, 1, 3] and inv.tolist() == [0, 1, 0, 2, 1, 0]
    W, J = m.response(theta), m.jacobian(names, theta)
    monkeypatch.setattr(Superposition, "_distinct", staticmethod(lambda p, nb, keys: None))
    W0, J0 = m.response(theta), m.jacobian(names, theta)
    assert_allclose(W, W0, rtol=1e-13, atol=1e-15 * np.abs(W0).max())
    assert_allclose(J, J0, rtol=1e-13, atol=1e-15 * np.abs(J0).max())


def test_cached_load_time_functions_are_the_computed_ones():
    """The forced part's ``sin/cos(Om tau)`` kept between calls (keyed by the exact load
    frequencies and times) equal a fresh computation; another grid or span is another
    entry, and the kept arrays are read-only."""
    beam = ModalBeam(6)
    args = (BRIDGE["L"], BRIDGE["E"], BRIDGE["I"], BRIDGE["rho"] * np.array([1.0, 1.1]),
            BRIDGE["zeta"])
    decoupled._TRIG_CACHE.clear()
    t1, t2 = np.arange(0, 9.0, 0.01), np.arange(0, 9.0, 0.02)
    first = decoupled.unit_load_responses(beam, *args, [0.0, 4.0], 5.0, 17.0, t1)
    n = len(decoupled._TRIG_CACHE)
    assert n == 2  # one per axle
    again = decoupled.unit_load_responses(beam, *args, [0.0, 4.0], 5.0, 17.0, t1)
    np.testing.assert_array_equal(again, first)
    other = decoupled.unit_load_responses(beam, *args, [0.0, 4.0], 5.0, 17.0, t2)
    assert len(decoupled._TRIG_CACHE) == n + 2
    assert_allclose(other, first[..., ::2], rtol=1e-11, atol=1e-12 * np.abs(first).max())
    om, tau = np.array([0.3, 1.7]), np.linspace(0.0, 2.0, 7)
    S = decoupled._load_trig(om, tau)
    np.testing.assert_array_equal(S, np.concatenate([np.sin(om[:, None] * tau),
                                                     np.cos(om[:, None] * tau)]))
    assert decoupled._load_trig(om, tau) is S and not S.flags.writeable
    assert decoupled._load_trig(om * 1.5, tau) is not S


def test_reused_bases_are_served_exactly_and_only_within_the_context(monkeypatch):
    """Within ``Model.reuse_bases()`` a bridge computed once is served again (no second
    closed-form evaluation), as the very numbers computing it would give, for a batch of
    mixed bridges and for a batch sharing one (which is computed alone, as outside); the
    kept rows are dropped at the end of the context."""
    m = build_model(dict(bridge=dict(BRIDGE, n_modes=6), speed=10.0, x=17.0, dt=0.01, seed=3,
                         vehicle=dict(_HCAR, contact="axles")))
    E0, r0 = m.nominal["E"], m.nominal["rho"]
    batches = [{"E": E0 * np.array([0.9, 1.1, 0.9]), "rho": r0 * np.array([1.0, 1.0, 1.05])},
               {"E": E0 * np.array([1.1, 0.9, 1.2]), "rho": r0 * np.array([1.0, 1.05, 1.0]),
                "m1": m.nominal["m1"] * np.array([0.8, 1.0, 1.2])},
               {"m1": m.nominal["m1"] * np.array([0.8, 1.2])},
               {"m2": m.nominal["m2"] * np.array([0.9, 1.1])}]
    expected = [m.response(th) for th in batches]
    rows = []
    real = decoupled.unit_load_responses
    monkeypatch.setattr(decoupled, "unit_load_responses",
                        lambda *a, **k: rows.append(np.size(a[4])) or real(*a, **k))
    with m.reuse_bases():
        got = [m.response(th) for th in batches]
        with m.reuse_bases():  # nested: the outer context keeps them
            again = m.response(batches[0])
    for g, e in zip(got + [again], expected + expected[:1], strict=True):
        np.testing.assert_array_equal(g, e)
    # 3 distinct bridges (padded to a batch of 8), then 1 new one, then the nominal alone
    assert len(rows) == 3 and rows[0] == rows[1] == 8 and rows[2] == 1
    assert m.superposition._kept is None
    m.response(batches[0])
    assert len(rows) == 4  # outside the context: computed again
