"""LHNPSO and PSO (thesis Section 3.5) on standard benchmark functions."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from vbi.uq.pso import inertia_weight, maximize, minimize


def sphere(X):
    return np.sum(X**2, -1)


def rosenbrock(X):
    return np.sum(100 * (X[..., 1:] - X[..., :-1] ** 2) ** 2 + (1 - X[..., :-1]) ** 2, -1)


def rastrigin(X):
    return 10 * X.shape[-1] + np.sum(X**2 - 10 * np.cos(2 * np.pi * X), -1)


def ackley(X):
    d = X.shape[-1]
    return (-20 * np.exp(-0.2 * np.sqrt(np.sum(X**2, -1) / d))
            - np.exp(np.sum(np.cos(2 * np.pi * X), -1) / d) + 20 + np.e)


# (function, half-width of the search box, dimension, tolerance on f - f*) with 50 particles x
# 200 iterations (the thesis's setting) and seed 1. The tolerances are what a competent PSO
# reaches at this budget: unimodal functions to near machine precision, the multimodal ones to
# the global basin in low dimension.
CASES = [
    (sphere, 5.12, 2, 1e-20), (sphere, 5.12, 5, 1e-12), (sphere, 5.12, 10, 1e-6),
    (rosenbrock, 2.048, 2, 1e-8), (rosenbrock, 2.048, 5, 1.0),
    (rastrigin, 5.12, 2, 1e-10), (rastrigin, 5.12, 5, 1e-4),
    (ackley, 32.768, 2, 1e-10), (ackley, 32.768, 5, 1e-6), (ackley, 32.768, 10, 1e-2),
]


@pytest.mark.parametrize("f,b,d,tol", CASES, ids=lambda v: getattr(v, "__name__", str(v)))
def test_lhnpso_finds_known_optima(f, b, d, tol):
    r = minimize(f, -b * np.ones(d), b * np.ones(d), seed=1)
    assert r.f[0] <= tol
    assert np.all(np.diff(r.history[:, 0]) <= 0)  # the global best never gets worse
    assert r.n_evaluations == 50 * 201


def test_lhnpso_beats_standard_pso_on_multimodal():
    d = 5
    wins = 0
    for seed in range(5):
        a = minimize(rastrigin, -5.12 * np.ones(d), 5.12 * np.ones(d), seed=seed).f[0]
        b = minimize(rastrigin, -5.12 * np.ones(d), 5.12 * np.ones(d), seed=seed,
                     variant="pso").f[0]
        wins += a <= b
    assert wins >= 4


def test_inertia_schedule_is_eq_3_22():
    k = np.arange(201)
    w = inertia_weight(k, 200)
    assert_allclose(w, 0.9 - 0.5 * (k / 200) ** (1 / np.pi**2))
    assert w[0] == 0.9 and abs(w[-1] - 0.4) < 1e-15
    assert np.all(np.diff(w) < 0)


def test_seeded_and_bounded():
    lo, hi = np.array([0.0, -1.0]), np.array([1.0, 2.0])
    f = lambda X: (X[..., 0] - 3.0) ** 2 + X[..., 1] ** 2  # noqa: E731  optimum outside the box
    r1 = minimize(f, lo, hi, seed=4)
    r2 = minimize(f, lo, hi, seed=4)
    assert_allclose(r1.x, r2.x, rtol=0, atol=0)
    assert_allclose(r1.x[0], [1.0, 0.0], atol=1e-6)  # the constrained optimum on the boundary
    g = maximize(lambda X: -f(X), lo, hi, seed=4)
    assert_allclose(g.f, -r1.f)


def test_many_swarms_independent():
    """Each swarm minimises its own objective column."""
    centres = np.array([[0.5, 0.5], [-0.5, 0.2], [0.1, -0.9]])
    f = lambda X: np.sum((X - centres[:, None, :]) ** 2, -1)  # noqa: E731
    r = minimize(f, -np.ones(2), np.ones(2), n_swarms=3, seed=0, n_iter=100)
    assert_allclose(r.x, centres, atol=1e-6)
