"""The cricket model: drag with its Reynolds dependence, Magnus lift, spin decay, and swing: a
side force set by the seam's orientation, the Reynolds number and the ball's surface.

With u = v - wind (the velocity relative to the air), u_hat = u / |u|, K = rho_air A / 2,
Re = |u| d / nu, and n the unit normal of the seam's plane (the seam is the great circle
perpendicular to n; n = R(q) n_b, the ball's attitude q applied to the normal ``n_b`` it has in
the ball's own frame, set at release by the ``[seam]`` section):

    seam angle        alpha = asin |u_hat . n|
                      (the angle between the seam's plane and the flight direction: 0 with the
                      seam upright and pointing straight down the pitch)
    seam side         s_hat = -(u_hat . n) n_perp / |...|,   n_perp = n - (n . u_hat) u_hat
                      (the side on which the seam meets the oncoming air first: the side the
                      seam points to)
    F_drag  = -K C_D(Re) |u| u
    F_lift  =  K C_L(Sp) |u|^2 (omega x u_hat) / |omega x u_hat|,   C_L = Sp / (2.32 Sp + 0.4)
    F_swing =  K |u|^2 [ C_seam(Re) A(alpha) s_hat + C_contrast(Re) cos(alpha) r_hat ]
    torque  = -(I / tau) omega

``A(alpha) = sin(pi alpha / (2 alpha*))`` for alpha <= 2 alpha*, 0 beyond, with alpha* = 20 deg:
the seam angle of the wind-tunnel curves (Mehta 2005; Scobie et al. 2013), zero with the seam
upright (both sides alike) and at 40 deg, where the seam trips the boundary layer on both sides
(an assumed shape: the tunnel data are at 20 deg). C_seam(Re) is the ball's condition's curve:
positive (conventional swing, toward the seam side) up to its critical Reynolds number, negative
above it (reverse swing: both sides turbulent, the seam side's layer separates first), the
crossing lower for an old ball. ``r_hat`` is the rough hemisphere's direction across the flow
(n_perp, signed toward the rough side): a ball with one side roughened and the seam upright swings
toward the rough side (contrast swing); for new and old balls C_contrast = 0.

Wobble: a seam whose plane is not perpendicular to the spin axis precesses about the axis as the
ball turns, so alpha and s_hat sweep round in flight and the swing averages away. The attitude
is integrated (``uses_attitude``), so a wobbling seam is exact, not a noise term; the paper's
random force (``model.noise``) stays the gusts of wind. See docs/cricket-model.md for the points
each curve passes through and their sources."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..physics import air
from ..physics.laws import LAWS, ForceLaw
from ..pitch.fields import choice, quantity
from ..pitch.schema import Pitch

CONDITIONS = ("new", "old", "roughened")
MAX_SEAM_MOVEMENT = 10.0  # deg: a seam that turns a ball more than this is a stone
SEAM_ANGLE_PEAK = math.radians(20.0)  # alpha*: the tunnels' seam angle, where the side force is largest

# Air speeds (m/s) at which the curves below are given: the tunnel speeds of Mehta's and Scobie's
# plots; the law reads them as Reynolds numbers U d / nu at the standard air of those tunnels (the
# curves move with the weather through Re).
TUNNEL_DIAMETER = 0.0721  # m: the ball the tunnels used (22.65 cm round)
TUNNEL_NU = 1.50e-5  # m^2/s: air at 20 deg C, 1 atm
SPEEDS = (10.0, 15.0, 20.0, 25.0, 30.0, 33.0, 36.0, 40.0, 45.0)
# C_S at alpha* = 20 deg, spin ~11 rev/s along the seam. new: Mehta (2005, fig. 5; 1985, fig. 21):
# C_S rises to about 0.3 near 30 m/s, falls, crosses zero near 36 m/s and is reverse above it.
# old (a worn ball, both sides rough): Scobie et al. (2013, 2019): less conventional swing and
# reverse swing from a lower speed; the points are an assumed curve with those two features (peak
# 0.12, crossing at 30 m/s).
C_SEAM = {
    "new": (0.00, 0.08, 0.18, 0.26, 0.30, 0.22, 0.00, -0.10, -0.14),
    "old": (0.00, 0.05, 0.10, 0.12, 0.00, -0.09, -0.15, -0.18, -0.18),
    "roughened": (0.00, 0.05, 0.10, 0.12, 0.00, -0.09, -0.15, -0.18, -0.18),
}
# contrast swing toward the rough side with the seam upright (Mehta 2005: an old ball with one
# side rough and one smooth); an assumed curve of the size of the old ball's conventional swing
C_CONTRAST = {
    "new": (0.0,) * 9,
    "old": (0.0,) * 9,
    "roughened": (0.00, 0.04, 0.08, 0.12, 0.15, 0.15, 0.15, 0.14, 0.12),
}
# C_D against air speed: 0.5 in the subcritical range (Mehta 1985: 0.4-0.5), falling to 0.4 once
# the flow is turbulent on both sides (the reverse-swing range); an assumed smooth step
C_DRAG = (0.50, 0.50, 0.50, 0.49, 0.47, 0.45, 0.42, 0.40, 0.40)
N_TABLE = len(SPEEDS)
TABLE = 16  # params[TABLE:] = Re points, C_D, C_seam, C_contrast (N_TABLE each)


def tunnel_reynolds() -> tuple[float, ...]:
    return tuple(u * TUNNEL_DIAMETER / TUNNEL_NU for u in SPEEDS)


@dataclass(frozen=True)
class CricketParams(air.AirParams):
    """``[model]`` of the cricket law (docs/cricket-model.md): drag, lift, swing by seam and surface."""

    name: str = choice("cricket", LAWS.names, "force model")
    ball_condition: str = choice(
        "new", CONDITIONS,
        "new: polished both sides; old: worn both sides (reverse swing from a lower speed); "
        "roughened: one side rough (seam.rough_side), the other polished (contrast swing)",
    )  # fmt: skip
    # no published decay time for a cricket ball was found: an assumption (the flight lasts 0.5-1 s)
    spin_decay_time: float = quantity(20.0, "s", "spin decay time constant tau (20 s: assumed, none published)", "positive")
    swing_scale: float = quantity(1.0, "", "multiplies both swing coefficients (0: no swing)", "nonnegative")
    # seam movement: a random turn of the heading when the ball lands on its seam (ballthrow.cricket.scene)
    seam_movement: float = quantity(1.0, "deg", "sd of the random turn off the seam when the ball lands on it "
                                                "(1 deg: assumed; 0: none)", "nonnegative")  # fmt: skip

    def check(self, pitch: object) -> None:
        super().check(pitch)
        if self.swing_scale > air.MAX_COEFFICIENT:
            raise InputError(f"model.swing_scale: {self.swing_scale:.6g} is over {air.MAX_COEFFICIENT:g}")
        if self.seam_movement > MAX_SEAM_MOVEMENT:
            raise InputError(f"model.seam_movement: {self.seam_movement:.6g} deg is over {MAX_SEAM_MOVEMENT:g} deg")


def cricket_force(
    vx: float, vy: float, vz: float, wx: float, wy: float, wz: float, qw: float, qx: float, qy: float, qz: float, p
) -> tuple:  # noqa: ANN001
    """The scalar law (the MuJoCo callback runs it as Python, the ensemble engine compiles it);
    p = CricketLaw.params, q the ball's attitude (body -> world)."""
    k = p[0]
    ux, uy, uz = vx - p[2], vy - p[3], vz - p[4]
    u2 = ux * ux + uy * uy + uz * uz
    if u2 == 0.0:
        return (0.0, 0.0, 0.0)
    u = math.sqrt(u2)
    # where Re lies in the tables (one segment i, fraction f, for all three curves; flat outside)
    re = u * p[5]
    n = int(p[TABLE - 1])
    i, f = n - 2, 1.0
    if re <= p[TABLE]:
        i, f = 0, 0.0
    else:
        for j in range(n - 1):
            if re <= p[TABLE + j + 1]:
                i, f = j, (re - p[TABLE + j]) / (p[TABLE + j + 1] - p[TABLE + j])
                break
    cd = p[6]
    if cd < 0.0:
        c0 = TABLE + n + i
        cd = p[c0] + f * (p[c0 + 1] - p[c0])
    d = -k * cd * u
    fx, fy, fz = d * ux, d * uy, d * uz
    # Magnus: omega x u, C_L(Sp) = Sp / (2.32 Sp + 0.4)
    cx, cy, cz = wy * uz - wz * uy, wz * ux - wx * uz, wx * uy - wy * ux
    cn = math.sqrt(cx * cx + cy * cy + cz * cz)
    if cn > 0.0:
        cl = p[7]
        if cl < 0.0:
            sp = p[1] * cn / u2
            cl = sp / (2.32 * sp + 0.4)
        a = k * cl * u2 / cn
        fx, fy, fz = fx + a * cx, fy + a * cy, fz + a * cz
    scale = p[11]
    if scale == 0.0:
        return (fx, fy, fz)
    # the seam's normal in the world: n = q n_b q* (v' = v + 2 w (q x v) + 2 q x (q x v))
    bx, by, bz = p[8], p[9], p[10]
    tx, ty, tz = 2.0 * (qy * bz - qz * by), 2.0 * (qz * bx - qx * bz), 2.0 * (qx * by - qy * bx)
    nx = bx + qw * tx + (qy * tz - qz * ty)
    ny = by + qw * ty + (qz * tx - qx * tz)
    nz = bz + qw * tz + (qx * ty - qy * tx)
    ex, ey, ez = ux / u, uy / u, uz / u
    un = ex * nx + ey * ny + ez * nz  # sin(alpha), signed
    px, py, pz = nx - un * ex, ny - un * ey, nz - un * ez  # n across the flow, |n_perp| = cos(alpha)
    pn = math.sqrt(px * px + py * py + pz * pz)
    if pn == 0.0:  # the seam faces the flow head on: symmetric
        return (fx, fy, fz)
    px, py, pz = px / pn, py / pn, pz / pn
    sa = un if un >= 0.0 else -un
    alpha = math.asin(sa if sa < 1.0 else 1.0)
    shape = 0.0
    if alpha < 2.0 * p[12]:
        shape = math.sin(0.5 * math.pi * alpha / p[12])
    c0 = TABLE + 2 * n + i
    cs = (p[c0] + f * (p[c0 + 1] - p[c0])) * shape
    side = -1.0 if un > 0.0 else 1.0  # s_hat = -sign(u.n) n_perp_hat
    c0 = TABLE + 3 * n + i
    cc = (p[c0] + f * (p[c0 + 1] - p[c0])) * pn * p[13]  # cos(alpha) C_contrast, toward the rough side
    g = k * u2 * scale
    a_s, a_c = g * cs * side, g * cc
    return (fx + (a_s + a_c) * px, fy + (a_s + a_c) * py, fz + (a_s + a_c) * pz)


@LAWS.register("cricket")
@dataclass(frozen=True)
class CricketLaw(ForceLaw):
    """Drag C_D(Re), Magnus lift, spin decay and swing by the seam's angle, Re and the surface."""

    name = "cricket"
    Params = CricketParams
    home_scene = "cricket"
    kernel = staticmethod(cricket_force)
    uses_attitude = True

    air_density: float  # kg/m^3
    viscosity: float  # kinematic, m^2/s
    radius: float  # m
    inertia: float  # kg m^2
    spin_decay_time: float  # s
    seam_normal: tuple[float, float, float] = (1.0, 0.0, 0.0)  # n_b, in the ball's frame
    rough_sign: float = 1.0  # the rough hemisphere is on the side of +rough_sign n
    condition: str = "new"
    wind: tuple[float, float, float] = (0.0, 0.0, 0.0)
    drag_coefficient: float | None = None
    lift_coefficient: float | None = None
    swing_scale: float = 1.0

    @classmethod
    def for_pitch(cls, pitch: Pitch) -> CricketLaw:
        m = pitch.model
        rho = m.air_density if m.air_density is not None else air.density(m.temperature, m.pressure, m.elevation, m.humidity)
        normal, rough = seam_frame(pitch)
        return cls(
            air_density=rho, viscosity=air.kinematic_viscosity(m.temperature, rho), radius=pitch.ball.radius,
            inertia=pitch.ball.moment_of_inertia, spin_decay_time=m.spin_decay_time, seam_normal=normal,
            rough_sign=rough, condition=m.ball_condition, wind=m.wind, drag_coefficient=m.drag_coefficient,
            lift_coefficient=m.lift_coefficient, swing_scale=m.swing_scale,
        )  # fmt: skip

    @property
    def k(self) -> float:
        return 0.5 * self.air_density * math.pi * self.radius**2

    @property
    def torque_coefficient(self) -> float:
        return self.inertia / self.spin_decay_time

    def reynolds(self, speed: float | np.ndarray) -> float | np.ndarray:
        return np.asarray(speed) * 2 * self.radius / self.viscosity

    def force(self, v: np.ndarray, w: np.ndarray, q: np.ndarray | None = None) -> np.ndarray:
        """The kernel in array math, on one ball or many (rows of v, w and q broadcast): what the
        tracker's predictions fly thousands of balls with (a test holds it to the kernel)."""
        v, w = np.asarray(v, float), np.asarray(w, float)
        q = np.array([1.0, 0.0, 0.0, 0.0]) if q is None else np.asarray(q, float)
        shape = np.broadcast_shapes(v.shape[:-1], w.shape[:-1], q.shape[:-1])
        v, w = np.broadcast_to(v, (*shape, 3)), np.broadcast_to(w, (*shape, 3))
        q = np.broadcast_to(q, (*shape, 4))
        p = np.asarray(self.params)
        u = v - p[2:5]
        u2 = np.sum(u * u, axis=-1)
        speed = np.sqrt(u2)
        ok = u2 > 0
        safe = np.where(ok, speed, 1.0)
        re = speed * p[5]
        n = int(p[TABLE - 1])
        xs = p[TABLE : TABLE + n]
        cd = np.interp(re, xs, p[TABLE + n : TABLE + 2 * n]) if p[6] < 0 else np.full(shape, p[6])
        f = -(p[0] * cd * speed)[..., None] * u
        c = np.cross(w, u)
        cn = np.linalg.norm(c, axis=-1)
        sp = p[1] * cn / np.where(ok, u2, 1.0)
        cl = sp / (2.32 * sp + 0.4) if p[7] < 0 else np.full(shape, p[7])
        lift = np.where(cn > 0, p[0] * cl * u2 / np.where(cn > 0, cn, 1.0), 0.0)
        f = f + lift[..., None] * c
        if p[11] != 0.0:
            b = p[8:11]
            qw, qv = q[..., :1], q[..., 1:]
            t = 2.0 * np.cross(qv, np.broadcast_to(b, qv.shape))
            nrm = b + qw * t + np.cross(qv, t)
            e = u / safe[..., None]
            un = np.sum(e * nrm, axis=-1)
            perp = nrm - un[..., None] * e
            pn = np.linalg.norm(perp, axis=-1)
            has = ok & (pn > 0)
            perp = perp / np.where(has, pn, 1.0)[..., None]
            alpha = np.arcsin(np.minimum(np.abs(un), 1.0))
            shape_a = np.where(alpha < 2.0 * p[12], np.sin(0.5 * np.pi * alpha / p[12]), 0.0)
            cs = np.interp(re, xs, p[TABLE + 2 * n : TABLE + 3 * n]) * shape_a
            side = np.where(un > 0.0, -1.0, 1.0)
            cc = np.interp(re, xs, p[TABLE + 3 * n : TABLE + 4 * n]) * pn * p[13]
            g = p[0] * u2 * p[11] * (cs * side + cc)
            f = f + np.where(has, g, 0.0)[..., None] * perp
        return np.where(ok[..., None], f, 0.0)

    @property
    def params(self) -> tuple[float, ...]:
        return (
            self.k, self.radius, *self.wind, 2 * self.radius / self.viscosity,
            -1.0 if self.drag_coefficient is None else self.drag_coefficient,
            -1.0 if self.lift_coefficient is None else self.lift_coefficient,
            *self.seam_normal, self.swing_scale, SEAM_ANGLE_PEAK, self.rough_sign, 0.0, float(N_TABLE),
            *tunnel_reynolds(), *C_DRAG, *C_SEAM[self.condition], *C_CONTRAST[self.condition],
        )  # fmt: skip


def seam_coefficient(speed: float | np.ndarray, condition: str = "new") -> float | np.ndarray:
    """C_seam at the tunnel air (speed in m/s), the curve at alpha* (numpy face of the table)."""
    out = np.interp(np.asarray(speed, float), SPEEDS, C_SEAM[condition])
    return float(out) if out.ndim == 0 else out


def seam_frame(pitch: Pitch) -> tuple[tuple[float, float, float], float]:
    """The seam's normal at release (the ball's own frame, since it is released unrotated) and the
    sign that puts the rough hemisphere on ``seam.rough_side``.

    The seam's direction d is the release velocity's horizontal direction turned by ``seam.angle``
    about the vertical (+ toward +x); its plane holds d and the vertical leaned about d by
    ``seam.tilt`` (+ leans the seam's top toward +x); n is d crossed with that leaned vertical, so
    a seam at angle 0 and tilt 0 is upright and points straight down the line."""
    seam = pitch.seam
    v = np.asarray(pitch.release.velocity, float)
    h = np.array([v[0], v[1], 0.0])
    if not np.linalg.norm(h) > 0:
        raise InputError("seam.angle: the release velocity has no horizontal direction to measure the seam from")
    h /= np.linalg.norm(h)
    a, t = math.radians(seam.angle), math.radians(seam.tilt)
    side = np.array([h[1], -h[0], 0.0])  # horizontal, across h
    right = side if side[0] >= 0 else -side  # ... the one toward +x
    d = math.cos(a) * h + math.sin(a) * right
    across = np.array([d[1], -d[0], 0.0])
    across = across if across[0] >= 0 else -across  # horizontal, across d, toward +x
    up = math.cos(t) * np.array([0.0, 0.0, 1.0]) + math.sin(t) * across
    n = np.cross(d, up)
    n /= np.linalg.norm(n)
    want = 1.0 if seam.rough_side == "+x" else -1.0
    rough = 1.0 if n[0] * want > 0 else -1.0
    if abs(n[0]) < 1e-12:
        rough = 1.0
    return (float(n[0]), float(n[1]), float(n[2])), rough
