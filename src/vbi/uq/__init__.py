"""Uncertainty propagation, generic over :class:`vbi.model.Model` (nothing here knows beams).

* :mod:`vbi.uq.sampling` - seeded Gaussian samples (plain MC, LHS, Sobol via scipy.stats.qmc);
* :mod:`vbi.uq.moments` - streaming, mergeable moments with standard errors;
* :mod:`vbi.uq.monte_carlo` - MCSM, batched so memory does not grow with the sample count;
* :mod:`vbi.uq.perturbation` - RVFMM, first and second order.
"""

from vbi.uq.monte_carlo import MCResult, mcsm
from vbi.uq.perturbation import PerturbationResult, rvfmm

__all__ = ["MCResult", "PerturbationResult", "mcsm", "rvfmm"]
