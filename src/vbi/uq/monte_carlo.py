"""Monte Carlo simulation method (MCSM), the thesis's reference method (Section 2.5.2.1)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from vbi.uq.moments import StreamingMoments
from vbi.uq.sampling import gaussian_samples


@dataclass
class MCResult:
    mean: np.ndarray
    std: np.ndarray
    mean_se: np.ndarray
    std_se: np.ndarray
    n: int


def _progress(total: int, enabled: bool, desc: str):
    if not enabled:
        return None
    from tqdm.auto import tqdm

    return tqdm(total=total, desc=desc, unit="sample", leave=False)


def mcsm(model, random_std: Mapping[str, float], n: int = 10_000, seed: int = 0,
         batch_size: int = 1000, sampler: str = "mc", progress: bool = False,
         mean: Mapping[str, float] | None = None) -> MCResult:
    """Mean and std of ``model.response`` over independent Gaussian parameters.

    Parameters
    ----------
    model : a :class:`vbi.model.Model` (anything with ``nominal`` and ``response``).
    random_std : ``{name: sigma}``; the mean is ``model.nominal[name]`` unless ``mean`` is given.
    n, seed, sampler : sample count, seed (same seed -> same samples), ``mc|lhs|sobol``.
    batch_size : samples per model call; memory is O(batch_size * nt), independent of ``n``.
    """
    mu = {k: (mean or model.nominal)[k] for k in random_std}
    samples = gaussian_samples(mu, random_std, n, seed, sampler)
    acc = StreamingMoments(model.response()[0].real)
    bar = _progress(n, progress, "MCSM")
    for i in range(0, n, batch_size):
        acc.update(model.response({k: v[i:i + batch_size] for k, v in samples.items()}))
        if bar is not None:
            bar.update(min(batch_size, n - i))
    if bar is not None:
        bar.close()
    return MCResult(acc.mean, acc.std, acc.mean_se, acc.std_se, n)
