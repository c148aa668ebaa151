"""Force laws: the registry, the common interface, and the random force's scale.

A law is one pure scalar function ``kernel(vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, params) ->
(fx, fy, fz)`` of plain float arithmetic (the aerodynamic force on the ball, gravity excluded:
MuJoCo applies it) plus a linear spin-decay torque ``-torque_coefficient * omega``: v and omega in
the world frame, q = (qw, qx, qy, qz) the ball's attitude, the unit quaternion MuJoCo keeps for
the free joint (body -> world). Only a law that declares ``uses_attitude = True`` (a seam's force)
is given the attitude; every other law gets the identity, on every path, and the compiled engine
does not integrate the attitude for it. The MuJoCo passive callback calls the kernel four times
per RK4 step, compiled with numba (:mod:`.native`; as Python with ``BALLTHROW_NATIVE_CALLBACK=0``,
the reference); the ensemble engine compiles the very same function for millions of balls. ``force(v, w, q)`` is the numpy face of the law, on one ball (shape (3,), q
(4,)) or many (shape (..., 3)); a test checks that the two agree.

Adding a law is one module that defines a :class:`ForceLaw` subclass decorated with
``@LAWS.register(name)`` and its parameters, ``Params``: a frozen dataclass extending
:class:`ModelParams` (the ``[model]`` section is parsed through it). The core's laws are listed in
``LAWS`` below; a sport's are in its plugin's ``provides["laws"]`` (:mod:`ballthrow.plugins`).
The random force is drawn once per step by the caller (:func:`noise_force_std`,
:mod:`.noise`); a law may shape it with ``noise_kernel(nx, ny, nz, vx, vy, vz, wx, wy, wz, qw,
qx, qy, qz, params) -> (fx, fy, fz)``, a pure function like ``kernel`` that maps the held draw to
the force on the ball in its state (the soccer law's knuckle: a side force that depends on speed
and spin).
The default, :func:`held_noise`, is the paper's: the draw itself. It must map zero to zero."""

from __future__ import annotations

import sys
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass, field
from types import ModuleType
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from ..errors import InputError
from ..pitch.fields import Section, choice, quantity
from ..registry import Registry
from .noise import NOISE_SCALINGS, NOISE_SPECTRA, noise_force_std  # noqa: F401 - noise_force_std re-exported

if TYPE_CHECKING:
    from ..pitch import Pitch

Kernel = Callable[..., tuple[float, float, float]]
IDENTITY = (1.0, 0.0, 0.0, 0.0)  # the attitude a law that does not read it is given

LAWS: Registry[type[ForceLaw]] = Registry(
    "force model", modules=("ballthrow.physics.paper_law", "ballthrow.physics.fit_law"), key="laws"
)

# gamma W: with Wiener scaling the held force is gamma N(0,1)/sqrt(h), so gamma is N s^(1/2); the
# paper's dB = h N(0,1) holds gamma N(0,1) as the force, so gamma is in N
NOISE_UNITS = {"wiener": "N*s^(1/2)", "paper": "N"}
BAND_NOISE_UNITS = {"band": "N"}  # band-limited noise: gamma is the force's stationary std


@dataclass(frozen=True)
class ModelParams(Section):
    """The ``[model]`` section: what every force law's parameters share (its name, gravity, the
    random force). Each law extends it with its own fields (:attr:`ForceLaw.Params`)."""

    name: str = choice("paper", LAWS.names, "force model")
    gravity: float = quantity(9.81, "m/s^2", "gravitational acceleration g", "nonnegative")
    noise: float = field(
        default=0.0,
        metadata={
            "unit": NOISE_UNITS["wiener"], "kind": "scalar", "check": "nonnegative",
            "unit_by": (("noise_spectrum", BAND_NOISE_UNITS), ("noise_scaling", NOISE_UNITS)),
            "doc": "random force scale gamma: N s^(1/2) with noise_scaling = wiener (the default), N with paper; "
                   "with noise_spectrum = band the force's stationary std, in N",
        },
    )  # fmt: skip
    noise_scaling: str = choice("wiener", NOISE_SCALINGS, "white noise: wiener: dB ~ sqrt(h) N(0,1); paper: dB = h N(0,1)")
    noise_spectrum: str = choice(
        "white", NOISE_SPECTRA, "white: the paper's; band: band-limited (coloured), stationary std model.noise in N"
    )
    noise_frequency: float = quantity(2.5, "Hz", "band noise: natural frequency (a knuckling ball's at 30 m/s)", "positive")
    noise_bandwidth: float = quantity(1.5, "Hz", "band noise: half-power bandwidth (less than 2 x noise_frequency)", "positive")

    def check(self, pitch: object) -> None:
        if self.noise_spectrum == "band" and not self.noise_bandwidth < 2 * self.noise_frequency:
            raise InputError(
                f"model.noise_bandwidth: {self.noise_bandwidth} Hz must be below 2 x model.noise_frequency "
                f"({2 * self.noise_frequency} Hz): the band process is an underdamped oscillator"
            )


def params_class(name: str) -> type[ModelParams]:
    """The ``[model]`` dataclass of the law ``name`` (UnknownNameError lists the laws)."""
    return LAWS.get(name).Params


def model_params(name: str, **values: object) -> ModelParams:
    """The parameters of law ``name`` with ``values`` (SI) and the law's defaults for the rest."""
    return params_class(name)(name=name, **values)


class ForceLaw(ABC):
    """One pitch's force law with its parameters bound."""

    name: ClassVar[str]
    Params: ClassVar[type[ModelParams]] = ModelParams  # the law's [model] section
    home_scene: ClassVar[str] = "free"  # the arena a pitch file with this law and no ``scene`` is in
    kernel: ClassVar[Kernel]  # a staticmethod: the pure scalar function
    # further modules whose numba functions ``kernel`` calls (the compiled engine follows them)
    kernel_dependencies: ClassVar[tuple[str, ...]] = ()
    # None: the paper's additive random force (held_noise); else a pure shaping function
    noise_kernel: ClassVar[Kernel | None] = None
    # True: the kernels read the ball's attitude q (else they are given the identity)
    uses_attitude: ClassVar[bool] = False

    @classmethod
    @abstractmethod
    def for_pitch(cls, pitch: Pitch) -> ForceLaw: ...

    @property
    @abstractmethod
    def params(self) -> tuple[float, ...]:
        """The kernel's last argument: a flat tuple of floats (an array in the compiled engine)."""

    @property
    def torque_coefficient(self) -> float:
        """c in the spin torque -c omega (kg m^2/s); 0: the spin does not decay."""
        return 0.0

    def force(self, v: np.ndarray, w: np.ndarray, q: np.ndarray | None = None) -> np.ndarray:
        """The numpy face: the kernel applied to every row, at attitudes q (w, x, y, z; default the
        identity) where the law reads them (laws may override with array math)."""
        v, w = np.broadcast_arrays(np.asarray(v, dtype=float), np.asarray(w, dtype=float))
        p = self.params
        if q is None or not self.uses_attitude:
            rows = [self.kernel(*a, *b, *IDENTITY, p) for a, b in zip(v.reshape(-1, 3), w.reshape(-1, 3), strict=True)]
            return np.array(rows, dtype=float).reshape(v.shape)
        q = np.asarray(q, dtype=float)
        shape = np.broadcast_shapes(v.shape[:-1], q.shape[:-1])
        v, w = (np.broadcast_to(a, (*shape, 3)).reshape(-1, 3) for a in (v, w))
        q = np.broadcast_to(q, (*shape, 4)).reshape(-1, 4)
        rows = [self.kernel(*a, *b, *c, p) for a, b, c in zip(v, w, q, strict=True)]
        return np.array(rows, dtype=float).reshape((*shape, 3))

    @classmethod
    def shaped_noise(cls) -> Kernel:
        """The function that turns the held random draw into a force (default: the draw)."""
        return cls.noise_kernel if cls.noise_kernel is not None else held_noise

    @classmethod
    def source_modules(cls) -> list[ModuleType]:
        """The modules whose source the compiled kernel depends on."""
        names = [cls.kernel.__module__, *cls.kernel_dependencies, cls.shaped_noise().__module__]
        return [sys.modules[n] if n in sys.modules else __import__(n, fromlist=["_"]) for n in dict.fromkeys(names)]


def held_noise(
    nx: float, ny: float, nz: float, vx: float, vy: float, vz: float, wx: float, wy: float, wz: float,
    qw: float, qx: float, qy: float, qz: float, p,
) -> tuple:  # noqa: ANN001
    """The paper's random force: the held draw, whatever the ball's state."""
    return (nx, ny, nz)


def law_for(pitch: Pitch) -> ForceLaw:
    """The force law a pitch asks for (``model.name``), with the pitch's parameters."""
    return LAWS.get(pitch.model.name).for_pitch(pitch)

