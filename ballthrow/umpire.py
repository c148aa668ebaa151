"""The umpire: where the pitch crosses the front of home plate, and ball or strike.

The rule: a strike when any part of the ball passes through any part of the zone, the right
pentagonal prism over home plate between the zone's bottom and top. MuJoCo's contact sensor
on the inert zone volume sees overlaps at the end of each step; between steps the swept
ball is checked exactly against the prism (:func:`zone.closest_approach`), so a fast
ball and a long step cannot tunnel past an edge or a corner."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .report import M_TO_FT, M_TO_IN, MPS_TO_MPH
from .trajectory import Event, Trajectory
from .zone import PLATE_FRONT_Y, closest_approach, hermite, hermite_crossing


@dataclass(frozen=True)
class PlateCrossing:
    """Where the ball's centre crosses the plane y = 17 in (Statcast's plate_x, plate_z)."""

    t: float
    x: float
    z: float
    speed: float
    step: int  # the step (k -> k+1) in which it happens

    def as_dict(self) -> dict[str, Any]:
        return {
            "t": self.t,
            "x": self.x,
            "z": self.z,
            "speed": self.speed,
            "x_ft": self.x * M_TO_FT,
            "z_ft": self.z * M_TO_FT,
            "x_in": self.x * M_TO_IN,
            "z_in": self.z * M_TO_IN,
            "speed_mph": self.speed * MPS_TO_MPH,
        }


@dataclass(frozen=True)
class Call:
    call: str | None  # "strike", "ball" or None (never reached the plate)
    reason: str
    sensor_step: int | None  # first step at whose end the contact sensor saw the zone
    swept_step: int | None  # first step whose swept ball touches the zone
    min_distance: float  # closest approach of the ball's surface to the zone (m, 0 = touching)

    def as_dict(self) -> dict[str, Any]:
        return {
            "call": self.call,
            "reason": self.reason,
            "sensor_step": self.sensor_step,
            "swept_step": self.swept_step,
            "min_distance": self.min_distance,
        }


def plate_crossing(traj: Trajectory, y_plane: float = PLATE_FRONT_Y) -> PlateCrossing | None:
    """Interpolate (cubic Hermite) the first downward crossing of ``y = y_plane``."""
    y = traj.position[:, 1]
    k = np.flatnonzero((y[:-1] >= y_plane) & (y[1:] < y_plane))
    if len(k) == 0:
        return None
    k = int(k[0])
    h = float(traj.t[k + 1] - traj.t[k])
    p0, p1 = traj.position[k], traj.position[k + 1]
    v0, v1 = traj.velocity[k], traj.velocity[k + 1]
    s = float(hermite_crossing(p0, v0, p1, v1, h, 1, y_plane))
    p = hermite(p0, v0, p1, v1, h, np.array([s]))[0]
    v = v0 + s * (v1 - v0)
    return PlateCrossing(
        t=float(traj.t[k] + s * h), x=float(p[0]), z=float(p[2]), speed=float(np.linalg.norm(v)), step=k
    )


def judge(traj: Trajectory, plate: PlateCrossing | None) -> Call:
    """Ball or strike by the rulebook zone; no call for a pitch that never reaches the plate."""
    z = traj.pitch.zone
    r = traj.pitch.ball.radius
    sensor_hits = np.flatnonzero(traj.zone_contact) if traj.zone_contact is not None else np.array([], int)
    sensor_step = int(sensor_hits[0]) if len(sensor_hits) else None
    approach = closest_approach(traj.position, traj.velocity, traj.pitch.sim.timestep, z.bottom, z.top, r)
    swept_step = approach.touch_step
    min_distance = max(0.0, approach.distance - r)
    if plate is None:
        ground = traj.event("ground")
        why = "bounced before the plate" if ground else "never reached the plate"
        return Call(None, why, sensor_step, swept_step, min_distance)
    if sensor_step is not None or swept_step is not None:
        how = "contact sensor" if sensor_step is not None else "swept between steps"
        return Call("strike", f"touched the zone ({how})", sensor_step, swept_step, 0.0)
    return Call("ball", f"missed the zone by {min_distance * M_TO_IN:.2f} in", None, None, min_distance)


def call_pitch(traj: Trajectory) -> None:
    """Fill in ``traj.plate`` and ``traj.call``, add the ``plate`` event and the JSON fields."""
    plate = plate_crossing(traj)
    ground = traj.event("ground")
    if plate is not None and ground is not None and ground.t <= plate.t:
        plate = None  # it bounced first: the ball that reaches the plate is not a pitch any more
    call = judge(traj, plate)
    traj.plate, traj.call = plate, call
    if plate is not None:
        traj.events.append(Event("plate", plate.t, (plate.x, PLATE_FRONT_Y, plate.z)))
        traj.events.sort(key=lambda e: e.t)
    traj.extras["plate"] = plate.as_dict() if plate else None
    traj.extras["call"] = call.call
    traj.extras["umpire"] = call.as_dict()
