"""HSM inner loop by quadrature (Gauss-Hermite tensor, Smolyak) and HSM memory.

The quadrature rules are checked on polynomials whose Gaussian moments are known in closed
form; the quadrature HSM against the Monte Carlo HSM (within its standard errors) and against
a converged Gauss-Hermite rule; the chunked sample streams against one-shot draws, bit for bit.
"""

import itertools
import tracemalloc

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from vbi import build_model
from vbi.uq.hybrid import _normal_chunks, _outer_chunks, hsm, interval_points, merge_hsm
from vbi.uq.interval import half_widths
from vbi.uq.quadrature import gauss_hermite, inner_rule, smolyak
from vbi.uq.sampling import standard_normal

RANDOM = ("rho", "E", "I")
INTERVAL = ("m1", "m2", "m_v")


def gaussian_moment(a) -> float:
    """E[prod z_j^a_j] for independent standard normals: prod (a_j - 1)!! (0 for odd a_j)."""
    out = 1.0
    for aj in a:
        if aj % 2:
            return 0.0
        out *= float(np.prod(np.arange(aj - 1, 0, -2))) if aj else 1.0
    return out


@pytest.mark.parametrize("d", [1, 2, 3, 4])
@pytest.mark.parametrize("level", [1, 2, 3, 4, 5])
def test_smolyak_exact_on_its_polynomial_space(d, level):
    Z, W = smolyak(d, level)
    assert_allclose(W.sum(), 1.0, rtol=1e-13)
    n_checked = 0
    for a in itertools.product(range(2 * level + 2), repeat=d):
        val = W @ np.prod(Z ** np.array(a), axis=1)
        if sum(aj // 2 for aj in a) <= level - 1:  # the exactness set of the module docstring
            assert_allclose(val, gaussian_moment(a), rtol=1e-10, atol=1e-12), a
            n_checked += 1
    assert n_checked > 0
    if d > 1 and level > 1:  # and it is not exact beyond it: z_1^(2 level) is missed
        a = (2 * level,) + (0,) * (d - 1)
        assert abs(W @ Z[:, 0] ** (2 * level) - gaussian_moment(a)) > 1e-3


def test_smolyak_node_counts_and_one_dimension_is_gauss_hermite():
    # d = 3, level 3: centre, +-1 and +-sqrt(3) on each axis (12), (+-1, +-1) in each plane
    # (12); d = 10, level 3: 1 + 20 + 20 + 4 C(10, 2) = 221 (the tensor rule: 3^10 = 59,049)
    assert [smolyak(3, k)[0].shape[0] for k in (1, 2, 3, 4)] == [1, 7, 25, 69]
    assert [smolyak(10, k)[0].shape[0] for k in (2, 3)] == [21, 221]
    for k in (1, 4, 7):
        Z, W = smolyak(1, k)
        G, V = gauss_hermite(1, k)
        order = np.argsort(Z[:, 0])
        assert_allclose(Z[order], G, atol=1e-14)
        assert_allclose(W[order], V, rtol=1e-12)


def test_gauss_hermite_tensor_exact_per_variable():
    Z, W = gauss_hermite(3, 4)
    assert Z.shape == (64, 3)
    for a in itertools.product(range(8), repeat=3):  # degree <= 2*4 - 1 in each variable
        assert_allclose(W @ np.prod(Z ** np.array(a), axis=1), gaussian_moment(a),
                        rtol=1e-11, atol=1e-12)
    assert abs(W @ Z[:, 0] ** 8 - 105.0) > 1.0
    with pytest.raises(ValueError, match="hsm_inner_rule"):
        inner_rule("simpson", 2, 3)


def test_chunked_streams_are_bit_identical_to_one_draw():
    z = standard_normal(2345, 3, 17)
    assert_array_equal(np.concatenate(list(_normal_chunks(2345, 3, 17, 1000))), z)
    assert_array_equal(np.concatenate(list(_normal_chunks(2345, 3, 17, 7))), z)

    class M:
        nominal = {"a": 2.0, "b": -1.0}

    dy = {"a": 0.5, "b": 0.25}
    full = interval_points(M, dy, 1000, 9)
    for lo, hi, chunk in ((0, 1000, 1000), (0, 1000, 3), (2, 777, 50), (500, 1000, 64)):
        parts = list(_outer_chunks(M, dy, 1000, 9, lo, hi, chunk))
        assert all(next(iter(p.values())).size <= chunk for p in parts)
        for k in dy:
            assert_array_equal(np.concatenate([p[k] for p in parts]), full[k][lo:hi])


def _setup(case, contact="single_point", cov=0.05, icr=0.2):
    case["vehicle"]["contact"] = contact
    case["speed"] = 5.0
    case["dt"] = 0.05
    m = build_model(case)
    return m, {k: cov * m.nominal[k] for k in RANDOM}, half_widths(m, {k: icr for k in INTERVAL})


def test_quadrature_hsm_matches_mc_hsm_within_its_errors(half_car_case):
    """Table 4.2's random/interval set-up (COV 0.05, ICR 0.2) at a quick size: the bounds of
    the 5^3-node Gauss-Hermite HSM lie within 4 standard errors of the 4,000-sample MC HSM's,
    and within 1e-4 (relative to the peak) of a converged 9^3-node rule."""
    m, sig, dy = _setup(half_car_case)
    n = 4000
    mc = hsm(m, sig, dy, n_outer=16, n_inner=n, seed=2)
    gh = hsm(m, sig, dy, n_outer=16, seed=2, inner_rule="gauss_hermite", inner_level=5)
    ref = hsm(m, sig, dy, n_outer=16, seed=2, inner_rule="gauss_hermite", inner_level=9)
    assert gh.info["n_inner"] == 125 and gh.info["inner_rule"] == "gauss_hermite"
    se_mean = mc.std_upper / np.sqrt(n)
    se_std = mc.std_upper / np.sqrt(2 * (n - 1))
    for b, se in (("mean_lower", se_mean), ("mean_upper", se_mean), ("std_lower", se_std),
                  ("std_upper", se_std)):
        d = np.abs(getattr(gh, b) - getattr(mc, b))
        assert np.all(d <= 4 * se + 1e-12 * np.abs(getattr(mc, b)).max()), (b, np.max(d / se))
        scale = np.abs(getattr(ref, b)).max()
        assert_allclose(getattr(gh, b), getattr(ref, b), rtol=0, atol=1e-4 * scale)


def test_quadrature_hsm_superposition_equals_nested_loop(half_car_case):
    m, sig, dy = _setup(half_car_case, contact="axles")
    for rule, level in (("gauss_hermite", 3), ("smolyak", 3)):
        a = hsm(m, sig, dy, n_outer=10, seed=5, keep_outer=True, inner_rule=rule,
                inner_level=level)
        b = hsm(m, sig, dy, n_outer=10, seed=5, keep_outer=True, inner_rule=rule,
                inner_level=level, fast=False, batch_size=64, nested_batch=64)
        assert a.info["superposition"] and not b.info["superposition"]
        assert b.info["model_runs"] == 10 * a.info["n_inner"]
        tol = 1e-10 * np.abs(a.outer_mean).max()
        assert_allclose(a.outer_mean, b.outer_mean, rtol=1e-10, atol=tol)
        assert_allclose(a.outer_std, b.outer_std, rtol=1e-7, atol=tol)


def test_quadrature_hsm_at_zero_icr_is_the_quadrature_of_the_response(half_car_case):
    """With no interval width the HSM's bounds collapse onto one inner quadrature, which is
    computed here independently (weights times model responses at the nodes)."""
    m, sig, dy = _setup(half_car_case, icr=0.0)
    Z, W = gauss_hermite(3, 4)
    Y = m.response({k: m.nominal[k] + sig[k] * Z[:, j] for j, k in enumerate(RANDOM)})
    mean = W @ Y
    std = np.sqrt(W @ (Y - mean) ** 2)
    h = hsm(m, sig, dy, n_outer=3, seed=1, inner_rule="gauss_hermite", inner_level=4)
    for q, ref in ((h.mean_lower, mean), (h.mean_upper, mean), (h.std_lower, std),
                   (h.std_upper, std)):
        assert_allclose(q, ref, rtol=1e-9, atol=1e-12 * np.abs(ref).max())


def test_quadrature_hsm_shards_merge_exactly(half_car_case):
    m, sig, dy = _setup(half_car_case, contact="axles")
    kw = dict(n_outer=25, seed=4, inner_rule="gauss_hermite", inner_level=3, fast=False,
              batch_size=54, nested_batch=54)
    full = hsm(m, sig, dy, **kw)
    merged = merge_hsm([hsm(m, sig, dy, shard=(i, 3), **kw) for i in range(3)])
    for q in ("mean_lower", "mean_upper", "std_lower", "std_upper"):
        assert np.array_equal(getattr(merged, q), getattr(full, q))


def test_quadrature_needs_a_level(half_car_case):
    m, sig, dy = _setup(half_car_case)
    with pytest.raises(ValueError, match="hsm_inner_level"):
        hsm(m, sig, dy, n_outer=2, inner_rule="smolyak")


def _peak(fn) -> int:
    tracemalloc.start()
    try:
        fn()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_hsm_memory_does_not_grow_with_sample_counts(half_car_case):
    """Nested path: 10x more outer samples, or 10x more inner samples, leave the peak heap
    within 20 % (it was O(n_outer * nt) for the outer moments and O(n_inner) for the draws)."""
    m, sig, dy = _setup(half_car_case, contact="axles")
    kw = dict(seed=3, fast=False, batch_size=100, nested_batch=100)
    small = _peak(lambda: hsm(m, sig, dy, n_outer=10, n_inner=100, **kw))
    more_outer = _peak(lambda: hsm(m, sig, dy, n_outer=100, n_inner=100, **kw))
    more_inner = _peak(lambda: hsm(m, sig, dy, n_outer=10, n_inner=1000, **kw))
    assert more_outer < 1.2 * small, (small, more_outer)
    assert more_inner < 1.2 * small, (small, more_inner)
    kept = hsm(m, sig, dy, n_outer=100, n_inner=100, keep_outer=True, **kw)
    assert kept.outer_mean.shape == kept.outer_std.shape == (100, m.time.size)
