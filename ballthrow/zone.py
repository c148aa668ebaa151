"""Exact geometry of home plate and the strike zone (Statcast frame, metres).

The zone is the right prism over the plate's pentagon between ``bottom`` and ``top``. A prism
is the product of a polygon and an interval, so the distance from a point to it is
sqrt(d_polygon(x, y)^2 + d_interval(z)^2) exactly. All functions work on arrays of points."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

INCH = 0.0254
PLATE_FRONT_Y = 17 * INCH  # the plane of the front edge of home plate
PLATE_HALF_WIDTH = 8.5 * INCH
# The pentagon, counter-clockwise seen from above: front corners, side corners, back tip.
PLATE_XY = np.array(
    [
        (-8.5 * INCH, 17 * INCH),
        (-8.5 * INCH, 8.5 * INCH),
        (0.0, 0.0),
        (8.5 * INCH, 8.5 * INCH),
        (8.5 * INCH, 17 * INCH),
    ]
)
_A = PLATE_XY
_B = np.roll(PLATE_XY, -1, axis=0)
_EDGE = _B - _A
_NORMAL = np.stack([_EDGE[:, 1], -_EDGE[:, 0]], axis=1) / np.linalg.norm(_EDGE, axis=1)[:, None]  # outward


def polygon_distance(xy: np.ndarray) -> np.ndarray:
    """Distance from points (..., 2) to the plate pentagon (0 inside)."""
    xy = np.asarray(xy, dtype=float)[..., None, :]  # (..., 1, 2)
    rel = xy - _A
    s = np.clip(np.sum(rel * _EDGE, axis=-1) / np.sum(_EDGE * _EDGE, axis=-1), 0.0, 1.0)
    nearest = _A + s[..., None] * _EDGE
    d_edges = np.linalg.norm(xy - nearest, axis=-1).min(axis=-1)
    inside = (np.sum(rel * _NORMAL, axis=-1) <= 0.0).all(axis=-1)
    return np.where(inside, 0.0, d_edges)


def distance_to_zone(points: np.ndarray, bottom: float, top: float) -> np.ndarray:
    """Distance from points (..., 3) to the strike-zone prism (0 inside)."""
    p = np.asarray(points, dtype=float)
    dxy = polygon_distance(p[..., :2])
    dz = np.maximum(0.0, np.maximum(bottom - p[..., 2], p[..., 2] - top))
    return np.hypot(dxy, dz)


def hermite(p0: np.ndarray, v0: np.ndarray, p1: np.ndarray, v1: np.ndarray, h: float, s: np.ndarray) -> np.ndarray:
    """Cubic Hermite interpolation of a step: positions at s in [0, 1] from the end states.
    Exact for constant acceleration, O(h^4) otherwise. Shapes: states (..., 3), s (..., k)."""
    s = s[..., None]
    s2, s3 = s * s, s * s * s
    h00, h10, h01, h11 = 2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, -2 * s3 + 3 * s2, s3 - s2
    return h00 * p0[..., None, :] + h10 * h * v0[..., None, :] + h01 * p1[..., None, :] + h11 * h * v1[..., None, :]


def hermite_crossing(
    p0: np.ndarray, v0: np.ndarray, p1: np.ndarray, v1: np.ndarray, h: float, axis: int, value: float
) -> float:
    """The fraction s of a step where coordinate ``axis`` of the Hermite path equals ``value``
    (it must change sign over the step): a linear guess refined by Newton on the cubic."""
    s = (p0[axis] - value) / (p0[axis] - p1[axis])
    for _ in range(8):
        ps = hermite(p0, v0, p1, v1, h, np.array([s, s + 1e-7]))
        slope = (ps[1, axis] - ps[0, axis]) / 1e-7
        if slope == 0:
            break
        s = float(np.clip(s - (ps[0, axis] - value) / slope, 0.0, 1.0))
    return s


COARSE = 17  # samples per step before refining
REFINE = 40  # ternary-search iterations: the bracket shrinks to (2/3)^40 ~ 1e-7 of a step


@dataclass(frozen=True)
class Approach:
    distance: float  # closest approach of the ball's centre path to the zone (m; 0 = inside)
    touch_step: int | None  # first step (k -> k+1) in which the centre comes within ``radius``


def closest_approach(pos: np.ndarray, vel: np.ndarray, h: float, bottom: float, top: float, radius: float) -> Approach:
    """Sweep the ball's centre along each step's cubic Hermite path (exact for constant
    acceleration) and measure it against the prism. Steps that the bound below cannot rule
    out are sampled coarsely; those whose samples cannot rule them out either are refined by
    ternary search, so the answer is exact to ~1e-9 m however long the steps."""
    d_ends = distance_to_zone(pos, bottom, top)
    if len(pos) < 2:
        return Approach(float(d_ends.min()), None)
    # The distance is 1-Lipschitz along the path, and a step's arc is at most its chord plus
    # the Hermite bulge: within a step it dips at most half the arc below the nearer end.
    arc = np.linalg.norm(pos[1:] - pos[:-1], axis=1) + 0.25 * h * np.linalg.norm(vel[1:] - vel[:-1], axis=1)
    lower = np.minimum(d_ends[:-1], d_ends[1:]) - 0.5 * arc
    steps = np.flatnonzero(lower <= max(d_ends.min(), radius))
    p0, p1, v0, v1 = pos[steps], pos[steps + 1], vel[steps], vel[steps + 1]
    s = np.linspace(0.0, 1.0, COARSE)
    d = distance_to_zone(hermite(p0, v0, p1, v1, h, np.broadcast_to(s, (len(p0), COARSE))), bottom, top)
    i = d.argmin(axis=1)
    d_coarse = d[np.arange(len(p0)), i]
    slack = 0.5 * arc[steps] / (COARSE - 1)  # the same bound between coarse samples
    todo = np.flatnonzero(d_coarse - slack <= max(d_coarse.min(), radius))
    a, b = s[np.maximum(i[todo] - 1, 0)], s[np.minimum(i[todo] + 1, COARSE - 1)]
    q0, q1, u0, u1 = p0[todo], p1[todo], v0[todo], v1[todo]

    def f(x: np.ndarray) -> np.ndarray:
        return distance_to_zone(hermite(q0, u0, q1, u1, h, x[:, None])[:, 0], bottom, top)

    for _ in range(REFINE):
        m1, m2 = a + (b - a) / 3, b - (b - a) / 3
        left = f(m1) < f(m2)
        a, b = np.where(left, a, m1), np.where(left, m2, b)
    refined = np.minimum(f((a + b) / 2), d_coarse[todo])
    touching = steps[todo[refined <= radius]]
    return Approach(float(refined.min()), int(touching[0]) if len(touching) else None)
