"""Seeded samples of independent Gaussian parameters (mean = nominal, std = cov * |mean|)."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

SAMPLERS = ("mc", "lhs", "sobol")


def standard_normal(n: int, d: int, seed: int, sampler: str = "mc") -> np.ndarray:
    """``(n, d)`` standard normal draws; stream 2 of the seed (the road uses stream 1).

    ``mc``: numpy's PCG64; ``lhs``/``sobol``: scipy.stats.qmc (scrambled) mapped through the
    normal inverse CDF.
    """
    rng = np.random.default_rng([int(seed), 2])
    if sampler == "mc":
        return rng.standard_normal((n, d))
    from scipy import stats  # imported here: scipy.stats costs ~1 s at start-up
    from scipy.stats import qmc

    if sampler == "lhs":
        u = qmc.LatinHypercube(d=d, rng=rng).random(n)
    elif sampler == "sobol":
        u = qmc.Sobol(d=d, scramble=True, rng=rng).random(n)
    else:
        raise ValueError(f"sampler: must be one of {SAMPLERS}, got {sampler!r}")
    return stats.norm.ppf(u)


def gaussian_samples(mean: Mapping[str, float], std: Mapping[str, float], n: int, seed: int,
                     sampler: str = "mc") -> dict[str, np.ndarray]:
    """Independent Gaussian samples ``{name: (n,)}``, in the order of ``mean``'s keys."""
    names = list(mean)
    z = standard_normal(n, len(names), seed, sampler)
    out = {k: float(mean[k]) + float(std[k]) * z[:, i] for i, k in enumerate(names)}
    for k, v in out.items():
        if float(mean[k]) > 0 and np.any(v <= 0):
            raise ValueError(f"random.{k}: a Gaussian sample is <= 0; the cov is too large for a "
                             "positive parameter")
    return out
