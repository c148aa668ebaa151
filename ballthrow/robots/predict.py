"""Where and when the ball will be: Statcast's nine-parameter fit to the track.

The forecast model is the project's ``statcast`` force law: constant acceleration,
p(t) = p0 + v0 (t - t0) + a (t - t0)^2 / 2 per coordinate, the model Statcast fits to every
pitch (and whose replay here lands within 0.1 in of Statcast's plate locations). It is linear in
its nine parameters, so the fit is one small least-squares solve per tick; drag and lift change
the acceleration by only a few percent over the short extrapolation left at the end, and the fit
follows them as samples come in. A filter (a Kalman filter on the same model) would give the same
estimate for a constant-acceleration model; the batch fit is simpler and exact at every tick.

With few samples the acceleration is poorly known, so it carries a Gaussian prior: gravity,
+- 15 m/s^2 per coordinate (drag and Magnus lift on a pitch are below 12 m/s^2). The samples
weigh by the tracker's noise."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

ACCELERATION_PRIOR_SD = 15.0  # m/s^2
MIN_NOISE = 1e-4  # m: the weight of noise-free samples


@dataclass(frozen=True)
class Forecast:
    t0: float
    p0: np.ndarray
    v0: np.ndarray
    a: np.ndarray

    def at(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        tau = t - self.t0
        return self.p0 + self.v0 * tau + 0.5 * self.a * tau * tau, self.v0 + self.a * tau

    def crossing(self, axis: int, value: float, after: float) -> float | None:
        """The first time after ``after`` that coordinate ``axis`` reaches ``value``, or None."""
        c, b, a = self.p0[axis] - value, self.v0[axis], 0.5 * self.a[axis]
        taus = [-c / b] if abs(a) < 1e-12 and b != 0 else []
        if abs(a) >= 1e-12:
            disc = b * b - 4 * a * c
            if disc >= 0:
                r = math.sqrt(disc)
                taus = [(-b - r) / (2 * a), (-b + r) / (2 * a)]
        future = sorted(t for t in (tau + self.t0 for tau in taus) if t > after)
        return future[0] if future else None


def fit(t: np.ndarray, p: np.ndarray, noise: float, gravity: float) -> Forecast | None:
    """Fit the constant-acceleration model to samples (times t, positions p (n, 3)); None
    with fewer than three samples."""
    if len(t) < 3:
        return None
    t0 = float(t[-1])
    tau = t - t0
    design = np.column_stack([np.ones_like(tau), tau, 0.5 * tau * tau])
    w = 1.0 / max(noise, MIN_NOISE) ** 2
    normal = w * design.T @ design
    normal[2, 2] += 1.0 / ACCELERATION_PRIOR_SD**2
    prior = np.zeros((3, 3))
    prior[2] = np.array([0.0, 0.0, -gravity]) / ACCELERATION_PRIOR_SD**2
    theta = np.linalg.solve(normal, w * design.T @ p + prior)  # rows: p0, v0, a; columns: x, y, z
    return Forecast(t0, theta[0], theta[1], theta[2])
