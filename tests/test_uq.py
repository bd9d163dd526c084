"""Verification of the uncertainty methods (vbi.uq): MCSM, RVFMM (1st/2nd order), samplers,
streaming moments.

The arbiter of "exact" moments is a tensor Gauss-Hermite quadrature written in this file
(independent of both methods; its convergence in the node count is checked). The Chapter 2
quarter-car case is used at a quick size (dt = 0.02 s, 401 time points).
"""

from __future__ import annotations

import csv
import itertools
from importlib import resources

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from vbi.model import Model
from vbi.uq import mcsm, rvfmm
from vbi.uq.moments import StreamingMoments
from vbi.uq.sampling import gaussian_samples, standard_normal
from vbi.vehicles import get_vehicle

BRIDGE = dict(L=40.0, E=3.2e10, I=0.15, rho=5200.0, zeta=0.05)  # Table 2.2
QC = dict(m_s=1600.0, m_u=160.0, k_s=1.8e5, c_s=960.0, k_t=7.2e7, c_t=960.0)  # Table 2.3
ALL = ("m_s", "m_u", "rho", "E", "I")  # "all" of Tables 2.9/2.10
N_MC = 10_000
SEED = 20140101


@pytest.fixture(scope="module")
def model():
    return Model(get_vehicle("quarter_car"), QC, BRIDGE, n_modes=10, speed=5.0, x=20.0,
                 dt=0.02)


def sigmas(model, cov, names=ALL):
    return {k: cov * abs(model.nominal[k]) for k in names}


def gauss_hermite(model, sig, nodes):
    """Mean and std of the response by tensor Gauss-Hermite quadrature (probabilists')."""
    names = list(sig)
    rules = [np.polynomial.hermite_e.hermegauss(nodes[k]) for k in names]
    Z = np.array(list(itertools.product(*[r[0] for r in rules])))
    wt = np.prod(np.array(list(itertools.product(*[r[1] for r in rules]))), axis=1)
    wt = wt / np.sqrt(2 * np.pi) ** len(names)
    Y = model.response({k: model.nominal[k] + sig[k] * Z[:, i] for i, k in enumerate(names)})
    mean = wt @ Y
    return mean, np.sqrt(wt @ (Y - mean) ** 2)


# masses enter linearly (2 nodes integrate the variance exactly); E, I, rho smoothly
GH_NODES = dict(m_s=2, m_u=2, rho=9, E=9, I=9)


@pytest.fixture(scope="module")
def runs(model):
    """MC (N_MC samples), RVFMM 1/2 and exact (GH) moments at COV 0.02 and 0.05."""
    out = {}
    for cov in (0.02, 0.05):
        sig = sigmas(model, cov)
        out[cov] = dict(mc=mcsm(model, sig, n=N_MC, seed=SEED), rv1=rvfmm(model, sig),
                        rv2=rvfmm(model, sig, order=2), gh=gauss_hermite(model, sig, GH_NODES))
    return out


def sup(a):
    return np.abs(a).max()


# ---------------------------------------------------------------------------------------
# 7. RVFMM vs MCSM
# ---------------------------------------------------------------------------------------
def test_gauss_hermite_reference_is_converged(model):
    sig = sigmas(model, 0.05)
    m7, s7 = gauss_hermite(model, sig, dict(m_s=2, m_u=2, rho=7, E=7, I=7))
    m9, s9 = gauss_hermite(model, sig, dict(m_s=3, m_u=3, rho=9, E=9, I=9))
    assert_allclose(m7, m9, rtol=0, atol=1e-7 * sup(m9))
    assert_allclose(s7, s9, rtol=0, atol=1e-6 * sup(s9))


@pytest.mark.parametrize("cov", [0.02, 0.05])
def test_mcsm_agrees_with_exact_moments_within_its_standard_error(model, runs, cov):
    mc, (gm, gs) = runs[cov]["mc"], runs[cov]["gh"]
    on = model.time > 0  # t = 0: the load enters, W = 0 up to round-off
    assert np.all(gs[on] > 0)
    assert np.all(np.abs(mc.mean - gm)[on] <= 5 * mc.mean_se[on])
    assert np.all(np.abs(mc.std - gs)[on] <= 5 * mc.std_se[on])
    assert_allclose(mc.mean_se[on], mc.std[on] / np.sqrt(N_MC), rtol=1e-12)


@pytest.mark.parametrize("cov", [0.02, 0.05])
def test_rvfmm_agrees_with_mcsm_within_se_plus_truncation(runs, cov):
    """Sup over time: |MC - RVFMM| <= 5 SE + |RVFMM2 - RVFMM| (size of the next order)."""
    r = runs[cov]
    mc, rv1, rv2 = r["mc"], r["rv1"], r["rv2"]
    trunc_m = sup(rv2.mean - rv1.mean)
    trunc_s = sup(rv2.std - rv1.std)
    for rv in (rv1, rv2):
        assert sup(mc.mean - rv.mean) <= 5 * sup(mc.mean_se) + trunc_m
        assert sup(mc.std - rv.std) <= 5 * sup(mc.std_se) + trunc_s
    # the approximation is visible but small: RVFMM std within 15 % of MC at COV <= 0.05
    assert sup(mc.std - rv1.std) <= 0.15 * sup(mc.std)
    # the second-order mean is closer to MC than the first-order mean
    assert sup(mc.mean - rv2.mean) < 0.7 * sup(mc.mean - rv1.mean)
    if cov == 0.02:  # pointwise wherever MC resolves the second-order correction
        res = np.abs(rv2.mean - rv1.mean) > 5 * mc.mean_se
        assert res.sum() > 50
        assert np.all(np.abs(mc.mean - rv2.mean)[res] < np.abs(mc.mean - rv1.mean)[res])


def _third_derivatives(model, names):
    """T[i, j] = d^3 W / d theta_i d theta_j^2 by second differences of the exact gradient."""
    J = model.jacobian(names)[0]
    T = np.zeros((len(names),) + J.shape)
    for j, n in enumerate(names):
        h = 1e-3 * abs(model.nominal[n])
        Jp = model.jacobian(names, {n: model.nominal[n] + h})[0]
        Jm = model.jacobian(names, {n: model.nominal[n] - h})[0]
        T[:, j] = (Jp - 2 * J + Jm) / h**2
    return J, T


def test_perturbation_truncation_orders(model):
    """Against the exact moments, as COV -> 0: first-order mean error O(cov^2), second-order
    mean O(cov^4); the std error is O(cov^3) for BOTH orders, because rvfmm2's variance adds
    the 1/2 H_ij^2 sigma^4 term but not the equally large sum g_i T_ijj sigma_i^2 sigma_j^2;
    with that term added (computed here) the error becomes O(cov^5)."""
    covs = np.array([0.0025, 0.005, 0.01])
    J, T = _third_derivatives(model, ALL)
    errs = []
    for cov in covs:
        sig = sigmas(model, cov)
        s2 = np.array([sig[k] for k in ALL]) ** 2
        gm, gs = gauss_hermite(model, sig, GH_NODES)
        r1, r2 = rvfmm(model, sig), rvfmm(model, sig, order=2)
        var4 = r2.std**2 + np.einsum("it,ijt,i,j->t", J, T, s2, s2)
        errs.append([sup(r1.mean - gm), sup(r2.mean - gm), sup(r1.std - gs), sup(r2.std - gs),
                     sup(np.sqrt(np.maximum(var4, 0.0)) - gs)])
    slope = np.diff(np.log(np.array(errs)), axis=0) / np.diff(np.log(covs))[:, None]
    for k, (order, tol) in enumerate([(2, 0.1), (4, 0.15), (3, 0.25), (3, 0.25), (5, 0.3)]):
        assert_allclose(slope[:, k], order, atol=tol, err_msg=f"column {k}")


def test_linear_in_a_gaussian_mass_rvfmm_is_exact(model):
    """W = (m_s + m_u) g U: with m_s alone random, W is Gaussian with std
    sigma * |W0| / (m_s + m_u). MC with the same samples reproduces that to round-off."""
    cov = 0.05
    sig = sigmas(model, cov, ("m_s",))
    W0 = model.response()[0]
    M = QC["m_s"] + QC["m_u"]
    r1 = rvfmm(model, sig)
    r2 = rvfmm(model, sig, order=2)
    J = model.jacobian(["m_s"])[0, 0]
    assert_allclose(r1.std, cov * QC["m_s"] * np.abs(J), rtol=1e-14, atol=0)
    assert_allclose(r1.std, cov * QC["m_s"] * np.abs(W0) / M, rtol=1e-12, atol=1e-20)
    assert_allclose(r1.mean, W0, rtol=0, atol=0)
    assert_allclose(r2.mean, W0, rtol=1e-9, atol=1e-20)  # H = 0 up to round-off
    assert_allclose(r2.std, r1.std, rtol=1e-9, atol=1e-20)
    mc = mcsm(model, sig, n=N_MC, seed=SEED)
    ms = gaussian_samples({"m_s": QC["m_s"]}, sig, N_MC, SEED)["m_s"]
    on = model.time > 0
    assert_allclose(mc.mean[on], W0[on] * (ms.mean() + QC["m_u"]) / M, rtol=1e-9)
    assert_allclose(mc.std[on], ms.std(ddof=1) * np.abs(W0[on]) / M, rtol=1e-7)
    assert np.all(np.abs(mc.std - r1.std)[on] <= 4 * mc.std_se[on])
    assert np.all(np.abs(mc.mean - r1.mean)[on] <= 4 * mc.mean_se[on])
    assert_allclose(mc.std_se[on], mc.std[on] / np.sqrt(2 * (N_MC - 1)), rtol=0.05)


# ---------------------------------------------------------------------------------------
# 8. consistency laws the thesis's Tables 2.4-2.10 violate
# ---------------------------------------------------------------------------------------
def _thesis(table, method):
    with resources.files("vbi").joinpath(f"data/thesis/table_{table}.csv").open() as f:
        rows = [r for r in csv.DictReader(f) if r["quantity"] == "std" and r["method"] == method]
    return {float(r["time_s"]): float(r["value"]) for r in rows}


def test_first_order_std_scales_exactly_with_cov(model):
    s05 = rvfmm(model, sigmas(model, 0.05)).std
    s10 = rvfmm(model, sigmas(model, 0.10)).std
    assert_allclose(s10, 2.0 * s05, rtol=1e-13, atol=0)
    # the thesis: Table 2.10 (COV 0.1) / Table 2.9 (COV 0.05), both "RVFMM", is not 2
    t9, t10 = _thesis("2_9", "RVFMM"), _thesis("2_10", "RVFMM")
    ratio = np.array([t10[t] / t9[t] for t in sorted(t9)])
    assert np.abs(ratio - 2.0).max() > 0.5  # 1.36 .. 2.19 as printed


def test_E_random_and_I_random_give_identical_results(model):
    rE = rvfmm(model, sigmas(model, 0.05, ("E",)))
    rI = rvfmm(model, sigmas(model, 0.05, ("I",)))
    assert_allclose(rE.std, rI.std, rtol=1e-12, atol=0)
    r2E = rvfmm(model, sigmas(model, 0.05, ("E",)), order=2)
    r2I = rvfmm(model, sigmas(model, 0.05, ("I",)), order=2)
    assert_allclose(r2E.mean, r2I.mean, rtol=1e-9, atol=0)
    assert_allclose(r2E.std, r2I.std, rtol=1e-6, atol=0)
    # same seed: E (1 + cov z) I == E I (1 + cov z), so MC agrees to round-off
    mE = mcsm(model, sigmas(model, 0.05, ("E",)), n=2000, seed=SEED)
    mI = mcsm(model, sigmas(model, 0.05, ("I",)), n=2000, seed=SEED)
    assert_allclose(mE.mean, mI.mean, rtol=1e-10, atol=1e-14 * sup(mE.mean))
    assert_allclose(mE.std, mI.std, rtol=1e-8, atol=1e-12 * sup(mE.std))


def test_single_parameter_variances_add_up_to_the_all_parameter_variance(model):
    total = rvfmm(model, sigmas(model, 0.05)).std ** 2
    parts = sum(rvfmm(model, sigmas(model, 0.05, (k,))).std ** 2 for k in ALL)
    assert_allclose(parts, total, rtol=1e-12, atol=0)
    # the thesis: sqrt(sum of Tables 2.4-2.8) != Table 2.9 at 3.6 s and 4.4 s, whichever
    # reading of Table 2.5 (its RVFMM column is 10x its MCSM column)
    single = [_thesis(t, "RVFMM") for t in ("2_4", "2_6", "2_7", "2_8")]
    t9 = _thesis("2_9", "RVFMM")
    for scale in (1.0, 0.1):
        for t in (3.6, 4.4):
            s = np.sqrt(sum(d[t] ** 2 for d in single) + (scale * _thesis("2_5", "RVFMM")[t]) ** 2)
            assert abs(s / t9[t] - 1.0) > 0.05  # 7.5 % .. 10 %


# ---------------------------------------------------------------------------------------
# 9. seeds, samplers, streaming moments
# ---------------------------------------------------------------------------------------
def test_same_seed_same_samples_and_results(model):
    sig = sigmas(model, 0.05)
    sd = {k: 0.01 * abs(v) for k, v in model.nominal.items()}
    a = gaussian_samples(model.nominal, sd, 50, 7)
    b = gaussian_samples(model.nominal, sd, 50, 7)
    c = gaussian_samples(model.nominal, sd, 50, 8)
    for k in a:
        assert_array_equal(a[k], b[k])
        assert not np.array_equal(a[k], c[k])
    r1 = mcsm(model, sig, n=2000, seed=11)
    r2 = mcsm(model, sig, n=2000, seed=11)
    r3 = mcsm(model, sig, n=2000, seed=12)
    for f in ("mean", "std", "mean_se", "std_se"):
        assert_array_equal(getattr(r1, f), getattr(r2, f))
        assert not np.array_equal(getattr(r1, f), getattr(r3, f))
    on = model.time > 0
    assert np.all(np.abs(r1.mean - r3.mean)[on]
                  <= 5 * np.hypot(r1.mean_se, r3.mean_se)[on])
    assert np.all(np.abs(r1.std - r3.std)[on] <= 5 * np.hypot(r1.std_se, r3.std_se)[on])


def test_mcsm_does_not_depend_on_the_batch_size(model):
    sig = sigmas(model, 0.05)
    a = mcsm(model, sig, n=3000, seed=5, batch_size=1000)
    b = mcsm(model, sig, n=3000, seed=5, batch_size=377)
    assert_allclose(a.mean, b.mean, rtol=1e-13, atol=1e-16 * sup(a.mean))
    assert_allclose(a.std, b.std, rtol=1e-9, atol=1e-12 * sup(a.std))


def test_samples_are_gaussian_with_the_requested_moments():
    n = 20_000
    s = gaussian_samples({"E": 3.2e10, "rho": 5200.0}, {"E": 1.6e9, "rho": 260.0}, n, 3)
    for k, mu, sd in (("E", 3.2e10, 1.6e9), ("rho", 5200.0, 260.0)):
        assert abs(s[k].mean() - mu) < 5 * sd / np.sqrt(n)
        assert abs(s[k].std(ddof=1) / sd - 1) < 5 / np.sqrt(2 * n)
    assert abs(np.corrcoef(s["E"], s["rho"])[0, 1]) < 5 / np.sqrt(n)  # independent


def test_lhs_is_stratified_and_sobol_is_low_discrepancy():
    from scipy import stats

    n = 1024
    z = standard_normal(n, 3, 9, "lhs")
    strata = np.floor(stats.norm.cdf(z) * n)
    for j in range(3):  # one point in each of the n equiprobable strata, per dimension
        assert_array_equal(np.sort(strata[:, j]), np.arange(n))
    zs = standard_normal(n, 3, 9, "sobol")
    zm = standard_normal(n, 3, 9, "mc")
    assert np.abs(zs.mean(0)).max() < 0.1 / np.sqrt(n)  # MC: ~ 1 / sqrt(n)
    assert np.abs(zm.mean(0)).max() > np.abs(zs.mean(0)).max()
    with pytest.raises(ValueError, match="sampler"):
        standard_normal(4, 1, 0, "halton")


@pytest.mark.parametrize("sampler", ["lhs", "sobol"])
def test_lhs_and_sobol_agree_with_plain_mc(model, sampler):
    sig = sigmas(model, 0.05)
    n = 4096  # a power of 2 for Sobol' balance
    mc = mcsm(model, sig, n=n, seed=21)
    qm = mcsm(model, sig, n=n, seed=21, sampler=sampler)
    on = model.time > 0
    assert np.all(np.abs(qm.mean - mc.mean)[on] <= 5 * np.hypot(mc.mean_se, qm.mean_se)[on])
    assert np.all(np.abs(qm.std - mc.std)[on] <= 5 * np.hypot(mc.std_se, qm.std_se)[on])


def test_streaming_moments_merge_equals_one_pass():
    rng = np.random.default_rng(0)
    y = 1e6 + rng.normal(size=(5001, 7)) * np.arange(1, 8)  # large offset: cancellation test
    shift = y[0]
    one = StreamingMoments(shift)
    for i in range(0, 5001, 1000):
        one.update(y[i:i + 1000])
    a, b = StreamingMoments(shift), StreamingMoments(shift)
    a.update(y[:2345])
    b.update(y[2345:])
    ab = a.merge(b)
    assert ab.n == one.n == 5001
    for f in ("mean", "var", "std", "mean_se", "std_se"):
        assert_allclose(getattr(ab, f), getattr(one, f), rtol=1e-12, atol=0, err_msg=f)
    assert_allclose(one.mean, y.mean(0), rtol=1e-14)
    assert_allclose(one.var, y.var(0, ddof=1), rtol=1e-10)
    with pytest.raises(ValueError):
        a.merge(StreamingMoments(shift + 1.0))


def test_std_se_is_the_textbook_gaussian_value():
    """Gaussian data: se(s) = sigma / sqrt(2 (n - 1)); the m4 estimate carries ~1 % noise."""
    rng = np.random.default_rng(1)
    n = 100_000
    acc = StreamingMoments(np.zeros(4))
    acc.update(rng.normal(size=(n, 4)) * np.array([1.0, 2.0, 1e-3, 5e4]))
    assert_allclose(acc.std_se, acc.std / np.sqrt(2 * (n - 1)), rtol=0.03)
    assert_allclose(acc.mean_se, acc.std / np.sqrt(n), rtol=1e-14)


@pytest.mark.parametrize("dist", ["normal", "uniform"])
def test_standard_errors_match_the_spread_of_repeated_experiments(dist):
    """4000 independent experiments of n = 200 samples (the columns): the reported SEs equal
    the observed spread of the estimates, for Gaussian and for uniform data (no normality
    assumed: for uniform data the Gaussian formula would be 1.58x too large)."""
    rng = np.random.default_rng(2)
    n, reps = 200, 4000
    y = rng.normal(size=(n, reps)) if dist == "normal" else rng.uniform(size=(n, reps))
    acc = StreamingMoments(np.full(reps, 0.5))
    acc.update(y)
    # the spread of 4000 estimates is itself known to ~1.1 % (1 sigma)
    assert_allclose(acc.std.std(ddof=1), acc.std_se.mean(), rtol=0.06)
    assert_allclose(acc.mean.std(ddof=1), acc.mean_se.mean(), rtol=0.06)
