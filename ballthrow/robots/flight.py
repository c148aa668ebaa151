"""A batted ball alone (``ballthrow hit``): launched from the contact point with an exit speed,
launch and spray angles, backspin and sidespin, it flies with the baseball model (drag, lift
from its spin, spin decay) until it first lands, and is reported as Statcast does.

The launch point is Nathan's calculator's: 2 ft in front of home plate, 3 ft up. Spin as in
that calculator: backspin about the horizontal axis across the flight, sidespin about the axis
perpendicular to the flight in its vertical plane (+ curves the ball toward left field)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..judges.base import JUDGES, EventRule, Judge
from ..physics.simulate import simulate
from ..physics.trajectory import Trajectory
from ..pitch import Pitch
from ..units import FT
from .batting import LANDING_KINDS, BattedBall, batted_ball, spin_axes

LAUNCH_POINT = (0.0, 2 * FT, 3 * FT)
FLIGHT_DURATION = 15.0  # s: longer than any batted ball's hang time


def launch(speed: float, launch_angle: float, spray_angle: float, backspin: float, sidespin: float) -> tuple[np.ndarray, np.ndarray]:
    """Velocity and world spin (SI; angles in degrees) of a ball launched so."""
    th, ph = math.radians(launch_angle), math.radians(spray_angle)
    v = speed * np.array([math.cos(th) * math.sin(ph), math.cos(th) * math.cos(ph), math.sin(th)])
    back, side = spin_axes(launch_angle, spray_angle)
    return v, backspin * back + sidespin * side


class FlightJudge(Judge):
    """Rules on a ball that starts as a batted ball: its flight from release to the first landing."""

    name = "flight"

    def stop_event(self, pitch: Pitch) -> EventRule:
        return lambda event: "" if event.kind in LANDING_KINDS else None

    def judge(self, traj: Trajectory) -> BattedBall:
        return batted_ball(traj, float(traj.t[0]), traj.velocity[0], traj.spin[0])


FLIGHT = JUDGES.add("flight", FlightJudge())


def flight_pitch(base: Pitch, speed: float, launch_angle: float, spray_angle: float, backspin: float, sidespin: float) -> Pitch:
    """``base`` (its ball, air and step) launched as a batted ball in the field."""
    v, w = launch(speed, launch_angle, spray_angle, backspin, sidespin)
    release = base.release.explicit(position=LAUNCH_POINT, velocity=tuple(v.tolist()), spin=tuple(w.tolist()))
    sim = dataclasses.replace(base.sim, duration=max(base.sim.duration, FLIGHT_DURATION))
    robots = dataclasses.replace(base.robots, use=())
    return base.replace(scene="field", name="batted-ball", release=release, sim=sim, robots=robots)


def fly(pitch: Pitch) -> tuple[Trajectory, BattedBall]:
    """Simulate a batted ball (a pitch from :func:`flight_pitch`) to its landing."""
    traj = simulate(pitch, judges=[FLIGHT])
    return traj, FLIGHT.judge(traj)


