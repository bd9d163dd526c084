"""Interval methods (thesis Chapter 3): IAM, vertex, LHNPSO, interval MC."""

import numpy as np
from numpy.testing import assert_allclose

from vbi import build_model
from vbi.uq.interval import half_widths, iam, lhnpso_bounds, mcsm_interval, vertex


def test_single_mass_iam_equals_vertex_and_optimiser(half_car_case):
    """W is linear in each mass: IAM is exact and equals the vertex and LHNPSO bounds."""
    m = build_model(half_car_case)
    for name in ("m1", "m2", "m_v"):
        dy = half_widths(m, {name: 0.1})
        a, v = iam(m, dy), vertex(m, dy)
        scale = np.abs(a.midpoint).max()
        assert_allclose(a.lower, v.lower, atol=1e-12 * scale)
        assert_allclose(a.upper, v.upper, atol=1e-12 * scale)
        assert v.info["monotone"].all()
        times = [1.0, 2.0, 3.0]
        p = lhnpso_bounds(m, dy, times=times, n_particles=10, n_iter=20, seed=1)
        idx = np.searchsorted(m.time, np.array(times) - 1e-9)
        assert_allclose(p.lower, a.lower[idx], atol=1e-12 * scale)
        assert_allclose(p.upper, a.upper[idx], atol=1e-12 * scale)


def test_mass_halfwidth_identity(half_car_case):
    """M dW/dM = W summed over the masses (W is proportional to the weight): the IAM
    half-width for a common ICR of m1, m2, m_v equals ICR * |W| (the thesis's tables break it)."""
    m = build_model(half_car_case)
    m.contact = "single_point"
    a = iam(m, half_widths(m, {k: 0.05 for k in ("m1", "m2", "m_v")}))
    assert_allclose(a.info["half_width"], 0.05 * np.abs(a.midpoint), rtol=1e-10,
                    atol=1e-14)


def test_mc_samples_inside_pso_bounds(half_car_case):
    m = build_model(half_car_case)
    dy = half_widths(m, {k: 0.1 for k in ("m1", "m2", "m_v", "rho", "E", "I")})
    times = [1.0, 2.0, 3.0]
    p = lhnpso_bounds(m, dy, times=times, n_particles=30, n_iter=60, seed=2)
    mc = mcsm_interval(m, dy, n=400, seed=3)
    idx = np.searchsorted(m.time, np.array(times) - 1e-9)
    tol = 1e-12 * np.abs(p.upper).max()
    assert np.all(mc.lower[idx] >= p.lower - tol)
    assert np.all(mc.upper[idx] <= p.upper + tol)
    pk = lhnpso_bounds(m, dy, peak=True, n_particles=30, n_iter=60, seed=2)
    assert mc.upper.max() <= pk.upper[0] + tol


def test_iam_width_error_is_second_order(half_car_case):
    """Half-width error of first-order IAM against the exact (vertex, monotone here) range
    shrinks as ICR^2 (the width itself as ICR)."""
    m = build_model(half_car_case)
    i = int(np.argmax(m.response()[0]))
    errs = []
    icrs = (0.04, 0.02, 0.01)
    for icr in icrs:
        dy = half_widths(m, {"E": icr, "rho": icr})
        a, v = iam(m, dy), vertex(m, dy)
        exact_w = 0.5 * (v.upper[i] - v.lower[i])
        errs.append(abs(a.info["half_width"][i] - exact_w) / exact_w)
    rates = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(rates > 0.8)  # relative error ~ ICR  <=> absolute width error ~ ICR^2
    assert errs[-1] < 0.02


def test_E_and_I_identical(half_car_case):
    m = build_model(half_car_case)
    aE = iam(m, half_widths(m, {"E": 0.05}))
    aI = iam(m, half_widths(m, {"I": 0.05}))
    assert_allclose(aE.upper, aI.upper, rtol=1e-12)
    vE = vertex(m, half_widths(m, {"E": 0.05}))
    vI = vertex(m, half_widths(m, {"I": 0.05}))
    assert_allclose(vE.lower, vI.lower, rtol=1e-12)
