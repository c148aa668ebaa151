"""The force laws, as pure functions of velocity and spin.

Every law is one pure scalar function ``kernel(vx, vy, vz, wx, wy, wz, params) -> (fx, fy, fz)``
of plain float arithmetic: the MuJoCo passive callback calls it as Python four times per RK4
step, and the ensemble engine compiles the very same function with numba for millions of balls.
``force(v, w)`` is the numpy face of the same law, on one ball (shape (3,)) or many
(shape (..., 3)); a test checks that the two agree.
Spin decay is a torque ``-spin_decay_rate * I * omega``-style linear law, returned as the
coefficient ``torque_coefficient`` (torque = -c omega, in any frame: it is isotropic).

Gravity is not here: MuJoCo applies it. The random force is not here either: it is drawn once
per step by the caller (see :func:`noise_force_std`)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from .aero import BaseballLaw
from .errors import UnknownNameError
from .pitch import MODELS, Pitch


class ForceLaw(Protocol):
    torque_coefficient: float

    @property
    def kernel(self) -> Callable[..., tuple[float, float, float]]: ...

    @property
    def params(self) -> tuple[float, ...]: ...

    def force(self, v: np.ndarray, w: np.ndarray) -> np.ndarray: ...


def paper_force(vx: float, vy: float, vz: float, wx: float, wy: float, wz: float, p) -> tuple:  # noqa: ANN001
    """The paper's F = -rho v - mu v x omega; p = (rho, mu)."""
    rho, mu = p[0], p[1]
    return (
        -rho * vx - mu * (vy * wz - vz * wy),
        -rho * vy - mu * (vz * wx - vx * wz),
        -rho * vz - mu * (vx * wy - vy * wx),
    )


def constant_force(vx: float, vy: float, vz: float, wx: float, wy: float, wz: float, p) -> tuple:  # noqa: ANN001
    """A constant force; p = (fx, fy, fz)."""
    return (p[0], p[1], p[2])


@dataclass(frozen=True)
class PaperLaw:
    """The paper's eqs. (2), (3): F = -rho v - mu v x omega, torque = -nu omega."""

    drag: float  # rho [kg/s]
    magnus: float  # mu [kg/rad]
    spin_damping: float  # nu [kg m^2/s]

    kernel = staticmethod(paper_force)

    @property
    def torque_coefficient(self) -> float:
        return self.spin_damping

    @property
    def params(self) -> tuple[float, ...]:
        return (self.drag, self.magnus)

    def force(self, v: np.ndarray, w: np.ndarray) -> np.ndarray:
        v = np.asarray(v, dtype=float)
        return -self.drag * v - self.magnus * np.cross(v, np.asarray(w, dtype=float))


@dataclass(frozen=True)
class ConstantAccelerationLaw:
    """Statcast's 9-parameter fit: the total acceleration is a constant ``a``. MuJoCo already
    applies gravity, so the force is m (a - g_vec); spin is left alone."""

    mass: float
    acceleration: tuple[float, float, float]
    gravity: float
    torque_coefficient: float = 0.0
    kernel = staticmethod(constant_force)

    @property
    def params(self) -> tuple[float, ...]:
        ax, ay, az = self.acceleration
        return (self.mass * ax, self.mass * ay, self.mass * (az + self.gravity))

    def force(self, v: np.ndarray, w: np.ndarray) -> np.ndarray:
        return np.broadcast_to(np.array(self.params), np.shape(v)).copy()


def law_for(pitch: Pitch) -> ForceLaw:
    """The force law a pitch asks for."""
    m = pitch.model
    if m.name == "paper":
        return PaperLaw(m.drag, m.magnus, m.spin_damping)
    if m.name == "statcast":
        return ConstantAccelerationLaw(pitch.ball.mass, m.acceleration, m.gravity)
    if m.name == "baseball":
        return BaseballLaw.for_pitch(pitch)
    raise UnknownNameError("force model", m.name, MODELS)


def noise_force_std(gamma: float, timestep: float, scaling: str) -> float:
    """Standard deviation of the random force held constant over one step of length h.

    The paper's eq. (5) has the force gamma W with W white noise. Over a step the velocity
    kick is gamma/m dB. ``wiener``: dB ~ N(0, h), so the held force is gamma N(0,1)/sqrt(h)
    and statistics do not depend on h. ``paper``: its eq. (12), dB = h N(0,1), i.e. a held
    force gamma N(0,1), whose effect vanishes as h -> 0."""
    if scaling == "wiener":
        return gamma / math.sqrt(timestep)
    if scaling == "paper":
        return gamma
    raise UnknownNameError("noise scaling", scaling, ["paper", "wiener"])
