"""Streaming statistics for ensembles: mean and covariance merged chunk by chunk (Chan et
al.'s parallel update, so memory does not grow with the number of samples), and the Wilson
interval for a probability."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Moments:
    """Running count, mean and sum of outer deviations of d-dimensional samples."""

    dim: int
    n: int = 0
    mean: np.ndarray = field(init=False)
    m2: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.mean = np.zeros(self.dim)
        self.m2 = np.zeros((self.dim, self.dim))

    def add(self, x: np.ndarray) -> None:
        x = np.asarray(x, dtype=float).reshape(-1, self.dim)
        nb = len(x)
        if nb == 0:
            return
        mb = x.mean(axis=0)
        db = x - mb
        self._fold(nb, mb, db.T @ db)

    def merge(self, other: Moments) -> None:
        """Fold in another sample's moments (Chan et al.): the same as :meth:`add` of its rows."""
        if other.n == 0:
            return
        self._fold(other.n, other.mean, other.m2)

    def _fold(self, nb: int, mb: np.ndarray, m2b: np.ndarray) -> None:
        """Chan et al.'s pairwise update with a sample of nb rows, mean mb and M2 m2b."""
        delta = mb - self.mean
        n = self.n + nb
        self.mean = self.mean + delta * (nb / n)
        self.m2 = self.m2 + m2b + np.outer(delta, delta) * (self.n * nb / n)
        self.n = n

    @property
    def cov(self) -> np.ndarray:
        return self.m2 / (self.n - 1) if self.n > 1 else np.full((self.dim, self.dim), np.nan)


def wilson_interval(successes: int, n: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """The 95% Wilson score interval of a binomial proportion (good at p = 0 or 1 too)."""
    if n == 0:
        return (math.nan, math.nan)
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))
