"""Streaming first to fourth moments along a batch axis, exactly mergeable.

Power sums of ``y - shift`` are accumulated in float64 (``shift`` close to the mean, e.g. the
nominal response, avoids cancellation). Two accumulators with the same ``shift`` merge by
adding their sums, so Monte Carlo shards computed in separate jobs combine into the same
estimate as one run.
"""

from __future__ import annotations

import numpy as np


class StreamingMoments:
    def __init__(self, shift: np.ndarray):
        self.shift = np.asarray(shift, dtype=float)
        self.n = 0
        self.s = np.zeros((4,) + self.shift.shape)

    def update(self, y: np.ndarray) -> None:
        """Add a batch ``y`` of shape ``(b, ...)``."""
        d = np.asarray(y, dtype=float) - self.shift
        d2 = d * d
        self.s[0] += d.sum(0)
        self.s[1] += d2.sum(0)
        self.s[2] += np.einsum("i...,i...->...", d2, d)  # no temporaries for the powers
        self.s[3] += np.einsum("i...,i...->...", d2, d2)
        self.n += d.shape[0]

    def merge(self, other: StreamingMoments) -> StreamingMoments:
        if not np.array_equal(self.shift, other.shift):
            raise ValueError("cannot merge moments accumulated about different shifts")
        out = StreamingMoments(self.shift)
        out.n = self.n + other.n
        out.s = self.s + other.s
        return out

    @property
    def mean(self) -> np.ndarray:
        return self.shift + self.s[0] / self.n

    def _central(self):
        n = self.n
        m1 = self.s[0] / n
        m2 = self.s[1] / n - m1**2
        m4 = (self.s[3] / n - 4 * m1 * self.s[2] / n + 6 * m1**2 * self.s[1] / n
              - 3 * m1**4)
        return np.maximum(m2, 0.0), np.maximum(m4, 0.0)

    @property
    def var(self) -> np.ndarray:
        """Unbiased sample variance."""
        m2, _ = self._central()
        return m2 * self.n / (self.n - 1)

    @property
    def std(self) -> np.ndarray:
        return np.sqrt(self.var)

    @property
    def mean_se(self) -> np.ndarray:
        """Standard error of the mean, ``s / sqrt(n)``."""
        return self.std / np.sqrt(self.n)

    @property
    def std_se(self) -> np.ndarray:
        """Standard error of the sample std (delta method on the variance):
        ``se(s) = sqrt((m4 - (n-3)/(n-1) s^4) / n) / (2 s)``; no normality assumed."""
        n = self.n
        s2 = self.var
        _, m4 = self._central()
        var_s2 = np.maximum(m4 - (n - 3) / (n - 1) * s2**2, 0.0) / n
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(s2 > 0, np.sqrt(var_s2) / (2 * np.sqrt(s2)), 0.0)
