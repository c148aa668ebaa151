"""What a robot sees of the ball: a tracker sampling its centre at a fixed rate, each sample off
by Gaussian noise and delivered late.

The tracker samples at the controller's ticks (the pitch's ``sim.timestep``) nearest its own
period, stamps each sample with the time it was taken, adds N(0, noise^2) to each coordinate,
and hands it over ``latency`` seconds later. Defaults: 240 Hz, 5 mm, 20 ms (``[robots]``)."""

from __future__ import annotations

import numpy as np


class Tracker:
    def __init__(self, rate: float, noise: float, latency: float, rng: np.random.Generator):
        self.period, self.noise, self.latency, self.rng = 1.0 / rate, noise, latency, rng
        self._next = 0.0
        self._n = 0  # samples taken
        self._t = np.empty(256)
        self._p = np.empty((256, 3))

    def observe(self, t: float, position: np.ndarray) -> None:
        """The controller's tick at time t: take a sample if one is due."""
        if t + 1e-9 < self._next:
            return
        while self._next <= t + 1e-9:
            self._next += self.period
        if self._n == len(self._t):
            self._t = np.resize(self._t, 2 * self._n)
            self._p = np.resize(self._p, (2 * self._n, 3))
        self._t[self._n] = t
        self._p[self._n] = position
        if self.noise > 0:
            self._p[self._n] += self.rng.standard_normal(3) * self.noise
        self._n += 1

    def available(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """The samples delivered by time t: their times (n,) and positions (n, 3) (views)."""
        n = int(np.searchsorted(self._t[: self._n], t - self.latency + 1e-9, side="right"))
        return self._t[:n], self._p[:n]
