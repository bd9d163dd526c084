"""Random variable functional moment method (RVFMM), thesis Section 2.4 (Eqs 2.35-2.56).

For independent Gaussian parameters ``theta_i ~ N(mu_i, sigma_i^2)`` and a response
``W(theta)`` expanded about the mean:

* first order (the thesis): ``E[W] = W(mu)``, ``Var[W] = sum_i (dW/dtheta_i)^2 sigma_i^2``;
* second order (the thesis's "accuracy can be improved" extension): the exact mean and
  variance of the *second-order Taylor polynomial* of ``W`` with Gaussian inputs,
  ``E[W] = W(mu) + 1/2 sum_i H_ii sigma_i^2`` and
  ``Var[W] = sum_i g_i^2 sigma_i^2 + 1/2 sum_ij H_ij^2 sigma_i^2 sigma_j^2``.
  This improves the mean by two orders (error O(cov^4) instead of O(cov^2)); the variance
  gains no order, because the term ``sum_ij g_i T_ijj sigma_i^2 sigma_j^2`` of the third
  derivatives ``T`` is as large as the ``H^2`` term (tests/test_uq.py measures both rates).
  Adding it makes the variance O(cov^5) accurate but not positive definite at COV 0.05 for
  the oscillatory late-time response, so it is left out: a positive quadratic-surrogate
  variance is the better-behaved estimate.

The thesis writes the sensitivities out by hand (Eqs 2.36, 2.40-2.45, with the typos listed in
ERRATA.md); here they come from the model (exact complex step or DDM), which removes that
source of error.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np


def taylor_terms(model, names: Sequence[str], theta: Mapping | None = None,
                 second: bool | Sequence[tuple[str, str]] = False):
    """``(W, J, H)``: the response ``(batch, n_out)``, its first derivatives ``(batch, k,
    n_out)`` and second derivatives (``None``; the symmetric ``(batch, k, k, n_out)`` block for
    ``second=True``; ``(batch, n_pairs, n_out)`` for a list of name pairs), from the model's own
    ``derivatives`` where it has one (:meth:`vbi.model.Model.derivatives`: the coupled solver's
    DDM levels in one run), else from its ``response``, ``jacobian`` and ``hessian`` (e.g. a
    quantity of interest)."""
    names = list(names)
    if hasattr(model, "derivatives"):
        return model.derivatives(names, theta, second)
    W, J = model.response(theta), model.jacobian(names, theta)
    if second is False:
        return W, J, None
    H = model.hessian(names, theta)
    if second is True:
        return W, J, H
    idx = [(names.index(a), names.index(b)) for a, b in second]
    return W, J, np.stack([H[:, i, j] for i, j in idx], axis=1)


@dataclass
class PerturbationResult:
    mean: np.ndarray
    std: np.ndarray
    gradient: np.ndarray  # (k, nt)
    names: tuple[str, ...]


def rvfmm(model, random_std: Mapping[str, float], order: int = 1,
          at: Mapping[str, float] | None = None) -> PerturbationResult:
    """First- (``order=1``) or second-order (``order=2``) mean and std of the response."""
    if order not in (1, 2):
        raise ValueError(f"order must be 1 or 2, got {order}")
    names = tuple(random_std)
    sig = np.array([float(random_std[k]) for k in names])[:, None]
    W, J, H = taylor_terms(model, names, at, order == 2)
    W0, J = W[0].real, J[0]
    var = np.sum((J * sig) ** 2, axis=0)
    mean = W0
    if order == 2:
        H = H[0]
        s2 = sig[:, 0] ** 2
        mean = W0 + 0.5 * np.einsum("iit,i->t", H, s2)
        var = var + 0.5 * np.einsum("ijt,i,j->t", H**2, s2, s2)
    return PerturbationResult(mean, np.sqrt(var), J, names)
