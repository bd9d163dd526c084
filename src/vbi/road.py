"""Road surface roughness (thesis Section 2.2, Eqs 2.1-2.2; ISO 8608).

A profile is a harmonic series ``r(x) = sum_k a_k cos(n_k x - phi_k)`` (``n_k`` in rad/m,
``r`` is the road elevation, positive upward) with phases ``phi_k`` drawn uniformly in
``[0, 2 pi)`` from a seeded generator, so the same seed always gives the same road.

* :func:`thesis_profile` is Eq 2.2 literally: ``a_k = [4 A_r (w_sk / w_so)^-2]^(1/2)`` with
  ``w_sk = k 2 pi / L_c``, ``w_so = 1 / (2 pi)``, ``L_c = 2 L`` (twice the bridge length) and
  ``k = 1..N``; the thesis uses ``A_r = 2e-6`` (Section 2.5.2.2).
* :func:`iso_profile` is the ISO 8608 series ``a_k = sqrt(2 G_d(n_k) dn)`` with
  ``G_d(n) = G_d(n_0) (n / n_0)^-2``, ``n_0 = 0.1`` cycle/m, for road classes A-H.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: ISO 8608 geometric-mean displacement PSD G_d(n_0) in m^3 (n_0 = 0.1 cycle/m), classes A-H.
ISO_CLASSES = {c: 16e-6 * 4.0**i for i, c in enumerate("ABCDEFGH")}


@dataclass(frozen=True)
class RoadProfile:
    amplitude: np.ndarray  # m
    wavenumber: np.ndarray  # rad/m
    phase: np.ndarray  # rad

    def elevation(self, x):
        """r(x), m (upward). ``x`` any shape; returns the same shape."""
        x = np.asarray(x, dtype=float)
        arg = x[..., None] * self.wavenumber - self.phase
        return np.cos(arg) @ self.amplitude

    def slope(self, x):
        """dr/dx at x."""
        x = np.asarray(x, dtype=float)
        arg = x[..., None] * self.wavenumber - self.phase
        return -np.sin(arg) @ (self.amplitude * self.wavenumber)


def _phases(n: int, seed: int) -> np.ndarray:
    # stream 1 of the case seed: independent of the Monte Carlo stream (vbi.uq.sampling)
    return np.random.default_rng([seed, 1]).uniform(0.0, 2.0 * np.pi, size=n)


def thesis_profile(L: float, A_r: float = 2e-6, n_harmonics: int = 200, seed: int = 0,
                   L_c: float | None = None) -> RoadProfile:
    """Eq 2.2 with ``L_c = 2 L`` unless given."""
    L_c = 2.0 * L if L_c is None else L_c
    k = np.arange(1, n_harmonics + 1, dtype=float)
    w_s = k * 2.0 * np.pi / L_c
    w_so = 1.0 / (2.0 * np.pi)
    amp = np.sqrt(4.0 * A_r * (w_s / w_so) ** -2.0)
    return RoadProfile(amp, w_s, _phases(n_harmonics, seed))


def iso_profile(road_class: str, L: float, n_harmonics: int = 200, seed: int = 0,
                n_min: float = 0.011, n_max: float = 2.83) -> RoadProfile:
    """ISO 8608 harmonic profile of class ``A``..``H`` over spatial frequencies
    ``[n_min, n_max]`` cycle/m (the standard's range)."""
    Gd0 = ISO_CLASSES[road_class]
    n = np.linspace(n_min, n_max, n_harmonics)
    dn = n[1] - n[0]
    Gd = Gd0 * (n / 0.1) ** -2.0
    return RoadProfile(np.sqrt(2.0 * Gd * dn), 2.0 * np.pi * n, _phases(n_harmonics, seed))


def make_profile(spec: dict | None, L: float, seed: int) -> RoadProfile | None:
    """Build a profile from a case's ``road`` section (``None`` = smooth road).

    ``{A_r, n_harmonics}`` -> Eq 2.2; ``{class: 'A'..'H', n_harmonics}`` -> ISO 8608. The
    phases use ``spec['seed']`` if given, else the case seed.
    """
    if not spec:
        return None
    n = int(spec.get("n_harmonics", 200))
    s = int(spec.get("seed", seed))
    if "class" in spec:
        return iso_profile(spec["class"], L, n, s)
    return thesis_profile(L, float(spec.get("A_r", 2e-6)), n, s)
