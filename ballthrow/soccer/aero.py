"""The soccer model: quadratic drag with the drag crisis, Magnus lift C_L(Sp), spin decay, and
the knuckle as the paper's random force shaped into a side force.

With u = v - wind, K = rho_air A / 2, Sp = r |omega_T| / |u| (omega_T: the spin across u):
    F_drag = -K C_D |u| u,   C_D = max(C_D,design(Re), 0.4127 Sp^0.3056)
    F_lift = K C_L |u|^2 (omega x u) / |omega x u|,   C_L(Sp) interpolated in measured points
    torque = -(I / tau) omega
    F_knuckle = (|u| / U_k)^n exp(-(Sp / Sp_k)^2) P_u gamma W
C_D,design is the ball's drag crisis (:mod:`.designs`); the spin term is Goff & Carre's (2010,
eq. 4) fit for spinning balls, which makes a curled ball's drag 0.25-0.30 as Bray & Kerwin
(2003) measured. gamma W is the paper's random force (white or band-limited,
:mod:`ballthrow.physics.noise`), P_u removes its component along u (a side force), and the
envelope makes it grow with speed and fade with spin (knuckling needs a ball that barely turns).
Constant ``drag_coefficient``, ``lift_coefficient`` or a linear ``lift_slope`` (C_L = slope Sp,
the model of Dupeux et al.'s spiral) replace the curves. See docs/soccer-model.md."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..physics import air
from ..physics.laws import LAWS, ForceLaw
from ..pitch.fields import choice, quantity
from ..pitch.schema import Pitch
from .designs import BALL_DESIGNS


@dataclass(frozen=True)
class SoccerParams(air.AirParams):
    """``[model]`` of the soccer law (docs/soccer-model.md): a ball design's drag crisis, the
    measured lift, the knuckle."""

    name: str = choice("soccer", LAWS.names, "force model")

    ball_design: str = choice("teamgeist", BALL_DESIGNS.names, "the ball's drag crisis C_D(Re), from wind-tunnel data")
    # not the air laws' 25 s, which is baseball's: no published decay time for a soccer ball was
    # found (docs/soccer-model.md), so the presets' 8 s, an assumption
    spin_decay_time: float = quantity(8.0, "s", "spin decay time constant tau (8 s: assumed, none published)", "positive")
    lift_slope: float | None = quantity(
        None, "", "C_L = lift_slope * Sp instead of the measured C_L(Sp) (Dupeux et al.'s linear lift)", "nonnegative"
    )
    knuckle_speed: float = quantity(30.0, "m/s", "air speed at which the knuckle (the random force) has its full size", "positive")
    knuckle_exponent: float = quantity(2.0, "", "the knuckle scales as (speed / knuckle_speed)^exponent", "nonnegative")
    knuckle_spin: float = quantity(
        0.05, "", "spin parameter r w / v over which the knuckle fades (x exp(-(Sp / knuckle_spin)^2))", "positive"
    )
    coefficients = (*air.AirParams.coefficients, "lift_slope")

# C_L against Sp: Asai et al. 2007's wind tunnel as plotted by Goff & Carre 2010 (fig. 6), then
# Goff & Carre 2009's trajectory fits; 0 at no spin, flat beyond the last point.
LIFT_SP = (0.0, 0.05, 0.11, 0.16, 0.20, 0.27, 0.49, 0.71)
LIFT_CL = (0.0, 0.05, 0.22, 0.24, 0.29, 0.29, 0.285, 0.31)
SPIN_DRAG = (0.4127, 0.3056)  # Goff & Carre 2010 eq. 4: C_D = 0.4127 Sp^0.3056 for spinning balls
TABLE = 19  # params[TABLE] = n, then n Sp values, then n C_L values; params[TABLE - 1]: the spin term's threshold


def lift_coefficient(sp: float | np.ndarray) -> float | np.ndarray:
    out = np.interp(np.asarray(sp, dtype=float), LIFT_SP, LIFT_CL)
    return float(out) if out.ndim == 0 else out


def soccer_force(
    vx: float, vy: float, vz: float, wx: float, wy: float, wz: float, qw: float, qx: float, qy: float, qz: float, p
) -> tuple:  # noqa: ANN001
    """The scalar law (the MuJoCo callback runs it as Python, the ensemble engine compiles it);
    p = SoccerLaw.params."""
    k, radius = p[0], p[1]
    ux, uy, uz = vx - p[2], vy - p[3], vz - p[4]
    u2 = ux * ux + uy * uy + uz * uz
    if u2 == 0.0:
        return (0.0, 0.0, 0.0)
    u = math.sqrt(u2)
    cx, cy, cz = wy * uz - wz * uy, wz * ux - wx * uz, wx * uy - wy * ux  # omega x u
    cn = math.sqrt(cx * cx + cy * cy + cz * cz)  # |omega_T| |u|
    sp = radius * cn / u2
    cd = p[10]
    if cd < 0.0:
        x = (u * p[5] - p[8]) / p[9]
        x = 50.0 if x > 50.0 else (-50.0 if x < -50.0 else x)
        cd = p[7] + (p[6] - p[7]) / (1.0 + math.exp(x))
        if sp > p[TABLE - 1]:  # only there can the spin term beat the design's floor
            cs = p[13] * math.exp(p[14] * math.log(sp))  # 0.4127 Sp^0.3056 (exp-log: 3x faster than ** in numba)
            cd = cs if cs > cd else cd
    d = -k * cd * u
    fx, fy, fz = d * ux, d * uy, d * uz
    if cn == 0.0:
        return (fx, fy, fz)
    cl = p[11]
    if cl < 0.0:
        if p[12] >= 0.0:
            cl = p[12] * sp
        else:
            n = int(p[TABLE])
            cl = p[TABLE + 2 * n]  # flat beyond the last point
            for i in range(n - 1):
                s1 = p[TABLE + 2 + i]
                if sp <= s1:
                    s0, c0, c1 = p[TABLE + 1 + i], p[TABLE + 1 + n + i], p[TABLE + 2 + n + i]
                    cl = c0 + (c1 - c0) * (sp - s0) / (s1 - s0)
                    break
    a = k * cl * u2 / cn
    return (fx + a * cx, fy + a * cy, fz + a * cz)


def knuckle_force(
    nx: float, ny: float, nz: float, vx: float, vy: float, vz: float, wx: float, wy: float, wz: float,
    qw: float, qx: float, qy: float, qz: float, p,
) -> tuple:  # noqa: ANN001
    """The held random draw as a knuckling side force: across the flight, scaled by the envelope."""
    ux, uy, uz = vx - p[2], vy - p[3], vz - p[4]
    u2 = ux * ux + uy * uy + uz * uz
    if u2 == 0.0:
        return (0.0, 0.0, 0.0)
    along = (nx * ux + ny * uy + nz * uz) / u2
    cx, cy, cz = wy * uz - wz * uy, wz * ux - wx * uz, wx * uy - wy * ux
    sp = p[1] * math.sqrt(cx * cx + cy * cy + cz * cz) / u2
    q = sp / p[17]
    g = math.exp(p[16] * math.log(math.sqrt(u2) / p[15]) - q * q)  # (|u| / U_k)^n exp(-(Sp / Sp_k)^2)
    return (g * (nx - along * ux), g * (ny - along * uy), g * (nz - along * uz))


@LAWS.register("soccer")
@dataclass(frozen=True)
class SoccerLaw(ForceLaw):
    """Quadratic drag with a drag crisis, Magnus lift C_L(Sp), spin decay and the knuckle."""

    name = "soccer"
    Params = SoccerParams
    home_scene = "penalty"
    kernel = staticmethod(soccer_force)
    noise_kernel = staticmethod(knuckle_force)

    air_density: float  # kg/m^3
    viscosity: float  # kinematic, m^2/s
    radius: float  # m
    inertia: float  # kg m^2
    spin_decay_time: float  # s
    design: str = "teamgeist"
    wind: tuple[float, float, float] = (0.0, 0.0, 0.0)
    drag_coefficient: float | None = None  # None: the design's crisis (and the spin term)
    lift_coefficient: float | None = None  # None: the C_L(Sp) curve (or lift_slope)
    lift_slope: float | None = None
    knuckle_speed: float = 30.0
    knuckle_exponent: float = 2.0
    knuckle_spin: float = 0.05

    @classmethod
    def for_pitch(cls, pitch: Pitch) -> SoccerLaw:
        m = pitch.model
        rho = m.air_density if m.air_density is not None else air.density(m.temperature, m.pressure, m.elevation, m.humidity)
        return cls(
            air_density=rho, viscosity=air.kinematic_viscosity(m.temperature, rho), radius=pitch.ball.radius,
            inertia=pitch.ball.moment_of_inertia, spin_decay_time=m.spin_decay_time, design=m.ball_design,
            wind=m.wind, drag_coefficient=m.drag_coefficient, lift_coefficient=m.lift_coefficient,
            lift_slope=m.lift_slope, knuckle_speed=m.knuckle_speed, knuckle_exponent=m.knuckle_exponent,
            knuckle_spin=m.knuckle_spin,
        )  # fmt: skip

    @property
    def k(self) -> float:
        return 0.5 * self.air_density * math.pi * self.radius**2

    @property
    def torque_coefficient(self) -> float:
        return 0.0 if math.isinf(self.spin_decay_time) else self.inertia / self.spin_decay_time

    def reynolds(self, speed: float | np.ndarray) -> float | np.ndarray:
        return np.asarray(speed) * 2 * self.radius / self.viscosity

    @property
    def params(self) -> tuple[float, ...]:
        d = BALL_DESIGNS.get(self.design)
        const = (
            -1.0 if self.drag_coefficient is None else self.drag_coefficient,
            -1.0 if self.lift_coefficient is None else self.lift_coefficient,
            -1.0 if self.lift_slope is None else self.lift_slope,
        )
        return (
            self.k, self.radius, *self.wind, 2 * self.radius / self.viscosity, *d.params, *const, *SPIN_DRAG,
            self.knuckle_speed, self.knuckle_exponent, self.knuckle_spin, self.spin_drag_threshold,
            float(len(LIFT_SP)), *LIFT_SP, *LIFT_CL,
        )  # fmt: skip

    @property
    def spin_drag_threshold(self) -> float:
        """The Sp below which 0.4127 Sp^0.3056 stays under the design's supercritical floor (then it
        cannot be the larger C_D); inf where the C_D is a constant (no spin term)."""
        if self.drag_coefficient is not None:
            return math.inf
        a, b = SPIN_DRAG
        return (BALL_DESIGNS.get(self.design).cd_super / a) ** (1.0 / b)
