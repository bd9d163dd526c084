"""Hybrid random-interval methods (thesis Chapter 4): RIMM, optimised bounds, HSM."""

import numpy as np
from numpy.testing import assert_allclose

from vbi import build_model
from vbi.uq import mcsm, rvfmm
from vbi.uq.hybrid import hsm, merge_hsm, optimised_bounds, rimm
from vbi.uq.interval import half_widths, iam

RANDOM = ("rho", "E", "I")
INTERVAL = ("m1", "m2", "m_v")


def _setup(case, cov, icr, contact="single_point"):
    case["vehicle"]["contact"] = contact
    case["speed"] = 5.0
    case["dt"] = 0.05
    m = build_model(case)
    sig = {k: cov * m.nominal[k] for k in RANDOM}
    dy = half_widths(m, {k: icr for k in INTERVAL})
    return m, sig, dy


def test_mean_bounds_do_not_depend_on_cov(half_car_case):
    m, s2, dy = _setup(half_car_case, 0.02, 0.2)
    s5 = {k: 2.5 * v for k, v in s2.items()}
    a, b = rimm(m, s2, dy), rimm(m, s5, dy)
    assert_allclose(a.mean_lower, b.mean_lower, rtol=0, atol=0)
    assert_allclose(a.mean_upper, b.mean_upper, rtol=0, atol=0)
    assert_allclose(b.std_upper, 2.5 * a.std_upper, rtol=1e-12)


def test_zero_icr_reduces_to_rvfmm_and_mcsm(half_car_case):
    m, sig, dy = _setup(half_car_case, 0.05, 0.0)
    r, p = rimm(m, sig, dy), rvfmm(m, sig)
    for q in (r.std_lower, r.std_upper):
        assert_allclose(q, p.std, rtol=1e-9, atol=1e-15)
    assert_allclose(r.mean_lower, p.mean, rtol=1e-12)
    h = hsm(m, sig, dy, n_outer=4, n_inner=500, seed=3)
    mc = mcsm(m, sig, n=500, seed=3)
    assert_allclose(h.mean_upper, mc.mean, rtol=1e-10)
    assert_allclose(h.std_upper, mc.std, rtol=1e-8, atol=1e-14)


def test_zero_cov_reduces_to_iam(half_car_case):
    m, sig, dy = _setup(half_car_case, 0.0, 0.1)
    r, a = rimm(m, sig, dy), iam(m, dy)
    assert_allclose(r.mean_lower, a.lower, rtol=1e-12)
    assert_allclose(r.mean_upper, a.upper, rtol=1e-12)
    assert np.all(r.std_upper == 0)


def test_hsm_contains_outer_samples_and_merges_exactly(half_car_case):
    m, sig, dy = _setup(half_car_case, 0.05, 0.2, contact="axles")
    full = hsm(m, sig, dy, n_outer=30, n_inner=200, seed=4, keep_outer=True)
    assert np.all(full.outer_mean >= full.mean_lower) and np.all(full.outer_mean <= full.mean_upper)
    assert np.all(full.outer_std >= full.std_lower) and np.all(full.outer_std <= full.std_upper)
    parts = [hsm(m, sig, dy, n_outer=30, n_inner=200, seed=4, shard=(i, 4)) for i in range(4)]
    merged = merge_hsm(parts)
    for q in ("mean_lower", "mean_upper", "std_lower", "std_upper"):
        assert np.array_equal(getattr(merged, q), getattr(full, q))


def test_hsm_superposition_equals_brute_force_nested_loop(half_car_case):
    m, sig, dy = _setup(half_car_case, 0.05, 0.2, contact="axles")
    a = hsm(m, sig, dy, n_outer=10, n_inner=150, seed=5, keep_outer=True)
    b = hsm(m, sig, dy, n_outer=10, n_inner=150, seed=5, keep_outer=True, fast=False)
    assert a.info["superposition"] and not b.info["superposition"]
    assert_allclose(a.outer_mean, b.outer_mean, rtol=1e-12, atol=1e-16)
    assert_allclose(a.outer_std, b.outer_std, rtol=1e-9, atol=1e-16)


def test_rimm_agrees_with_hsm_small_cov(half_car_case):
    """COV 0.02 / ICR 0.1: RIMM within HSM's Monte Carlo error plus the truncation term."""
    m, sig, dy = _setup(half_car_case, 0.02, 0.1)
    r = rimm(m, sig, dy)
    n_inner = 4000
    h = hsm(m, sig, dy, n_outer=8, n_inner=n_inner, seed=6)  # vertices only: exact extremes
    on = np.abs(r.mean_upper) > 0.2 * np.abs(r.mean_upper).max()
    se_mean = h.std_upper / np.sqrt(n_inner)
    assert np.all(np.abs(r.mean_upper - h.mean_upper)[on] < 4 * se_mean[on]
                  + 0.01 * np.abs(h.mean_upper[on]))
    se_std = h.std_upper / np.sqrt(2 * (n_inner - 1))
    trunc = 0.1 * h.std_upper  # first order in COV 0.02 of a response nonlinear in E, I, rho
    assert np.all(np.abs(r.std_upper - h.std_upper)[on] < 4 * se_std[on] + trunc[on])


def test_exact_variance_bounds_inside_interval_arithmetic(half_car_case):
    m, sig, dy = _setup(half_car_case, 0.05, 0.2, contact="axles")
    ex, ia = rimm(m, sig, dy), rimm(m, sig, dy, bounds="interval")
    tol = 1e-12 * ex.std_upper.max()
    assert np.all(ia.std_lower <= ex.std_lower + tol)
    assert np.all(ia.std_upper >= ex.std_upper - tol)
    # W is linear in the masses, so the mixed expansion of Eq 4.2 is exact in them and the
    # exact RIMM maximum is the first-order inner std at the worst vertex (up to the 1e-8
    # truncation of the finite-difference Hessian)
    o = optimised_bounds(m, sig, dy)  # inner first order at the vertices
    assert_allclose(o.std_upper, ex.std_upper, rtol=1e-6, atol=tol)


def test_optimised_lhnpso_matches_vertex_when_monotone(half_car_case):
    m, sig, dy = _setup(half_car_case, 0.05, 0.2)
    v = optimised_bounds(m, sig, dy)
    assert v.info["monotone_edges"].mean() > 0.9
    times = [2.0, 4.0]
    p = optimised_bounds(m, sig, dy, optimiser="lhnpso", times=times, n_particles=10,
                         n_iter=20, seed=1)
    idx = np.searchsorted(m.time, np.array(times) - 1e-9)
    assert_allclose(p.mean_upper, v.mean_upper[idx], rtol=1e-9)
    assert_allclose(p.std_lower, v.std_lower[idx], rtol=1e-9)


def test_superposed_perturbation_terms_equal_generic_derivatives(half_car_case):
    """The exact superposition path of perturbation_terms (c(y) . B(x)) equals the model's
    complex-step jacobian and finite-difference hessian."""
    from vbi.uq.hybrid import perturbation_terms

    m, sig, dy = _setup(half_car_case, 0.05, 0.2, contact="axles")
    fast = perturbation_terms(m, sig, dy)
    names = list(sig) + list(dy)
    J = m.jacobian(names)[0]
    H = m.hessian(names)[0]
    ref = (m.response()[0], J[:3], J[3:], H[:3, 3:])
    for a, b in zip(fast, ref, strict=True):
        assert_allclose(a, b, rtol=1e-6, atol=1e-7 * np.abs(b).max())


def test_second_order_ripm2_sharpens_the_mean_bounds(half_car_case):
    """COV 0.1 of E alone, ICR 0.1 of m_v: the second-order inner mean (method ``ripm2``)
    carries the sigma^2 W''/2 shift that first order (``rimm_opt``, same vertex extremes)
    misses, so it is several times closer to the HSM's mean bounds (measured: 4x; the rest is
    the O(COV^4) truncation, which grows 4x from COV 0.1 to 0.15 while the first-order error
    grows 2.3x). The HSM's standard error is far below the first-order error here."""
    from vbi.config import validate_case
    from vbi.methods import run_method

    case = validate_case(dict(half_car_case, vehicle=dict(half_car_case["vehicle"],
                                                          contact="single_point"),
                              speed=5.0, dt=0.05, random={"E": {"cov": 0.1}},
                              interval={"m_v": {"icr": 0.1}},
                              samples={"hsm_outer": 2, "hsm_inner": 40_000}))
    first, second = run_method(case, "rimm_opt"), run_method(case, "ripm2")
    h = run_method(case, "hsm")
    assert second.attrs["method"] == "ripm2" and second.attrs["perturbation_order"] == 2
    on = np.abs(h["mean_upper"].values) > 0.5 * np.abs(h["mean_upper"].values).max()
    se = h["std_upper"].values[on] / np.sqrt(40_000)
    for bound in ("mean_lower", "mean_upper"):
        err1 = np.abs(first[bound].values - h[bound].values)[on]
        err2 = np.abs(second[bound].values - h[bound].values)[on]
        assert np.median(err1) > 8 * np.median(se), "the shift must exceed the MC error"
        assert np.median(err2) < 0.35 * np.median(err1), (np.median(err2), np.median(err1))
