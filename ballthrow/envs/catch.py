"""``ballthrow/Catch-v0``: the catcher robot (a three-axis gantry with a mitt) against one pitch.

Each episode is one pitch of ``pitch`` (a preset or pitch file in the field) with one draw of the
difficulty's release scatter and gusts (the pitcher game's levels, :mod:`ballthrow.game.difficulty`;
``"pitch"``: the pitch file's own ``[scatter]`` and ``model.noise``). One step is one controller
tick, ``sim.timestep`` (1 ms).

Action: the target velocity of each axis (x, z, y), as a fraction of that motor's top speed, in
[-1, 1]. The drive turns it into motor inputs as the scripted controller's does: a velocity loop
(gain 60/s, at most 70, 70, 60 m/s^2 asked of the axes) through computed torque
(:class:`ballthrow.robots.actuation.Drive`) into the motors' force-speed limits. Why velocities,
not raw motor inputs: the motors' inputs depend on the robot's mass matrix and bias forces, which
a policy does not see; a velocity target is what a gantry's servo drives take, it is bounded by
the motors' own limits, and the scripted controller's time-optimal servo is exactly a velocity
target (its braking curve) through this loop, so the scripted catcher is a policy of this env.

Observation (float64, 523): t since release; the joints x, z, y and their velocities; the
pocket's centre (x, y, z, from the robot's own kinematics); how many tracker samples have been
delivered (at most 128); then the last 128 samples, newest first, each (age, x, y, z). Never the
true ball. Bounds (finite; bounds the physics cannot pass, nothing is clipped): t and the ages 0 ..
``sim.duration`` + one step; the joints their range + 0.1 m; their speeds 3x the motor's top speed;
the pocket where those joint bounds take it; the samples' positions within 1 km of the origin.

Reward: 1 when the catch judge rules the ball caught, else 0, at the end; ``info`` holds the
judge's reason (caught, in_the_dirt, dropped, out_of_reach, late, short), its miss distance at
the pocket's plane and whether the true path crossed the zone. Terminated when the judges have
seen all they need (0.32 s after the ball passes the plate); truncated at ``sim.duration``."""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

from ..errors import InputError
from ..game.difficulty import DIFFICULTIES
from ..pitch import Pitch, load_pitch
from ..robots.actuation import Drive
from ..robots.catcher import ACCEL, MARGIN, PREFIX
from ..robots.tracker import Tracker
from ..robots.trials import with_robot
from .base import (
    TRACK,
    ActionController,
    BallEnv,
    TrackView,
    check_choice,
    joint_bounds,
    observation_box,
    unit_box,
    velocity_loop,
)

AXES = ("x", "z", "y")
KV = 60.0  # 1/s: the velocity loop's gain (the scripted servo's)
DIFFICULTY_NAMES = (*DIFFICULTIES, "pitch")
OBS_SIZE = 11 + 4 * TRACK


def with_difficulty(p: Pitch, difficulty: str) -> Pitch:
    """The pitch with a game difficulty's release scatter and gusts ("pitch": its own)."""
    check_choice("difficulty", difficulty, DIFFICULTY_NAMES)
    if difficulty == "pitch":
        return p
    d = DIFFICULTIES[difficulty]
    return p.replace(scatter=d.scatter, model=dataclasses.replace(p.model, noise=d.gusts))


def robot_pitch(pitch: str | Pitch, robot: str, difficulty: str, overrides: Sequence[str], tracker_latency: float | None,
                tracker_noise: float | None) -> Pitch:  # fmt: skip
    p = pitch if isinstance(pitch, Pitch) else load_pitch(pitch, list(overrides))
    p = with_difficulty(with_robot(p, robot), difficulty)
    changes = {}
    for key, value in (("tracker_latency", tracker_latency), ("tracker_noise", tracker_noise)):
        if value is not None:
            if not (isinstance(value, int | float) and 0 <= value <= 1.0):
                raise InputError(f"{key}: {value!r} is outside 0 .. 1 (seconds or metres, SI)")
            changes[key] = float(value)
    return p.replace(robots=dataclasses.replace(p.robots, **changes)) if changes else p


class CatcherDrive(ActionController):
    def __init__(self, model: mujoco.MjModel, tracker: Tracker):
        super().__init__()
        self.drive = Drive(model, [PREFIX + a for a in AXES])
        self.accel = np.array([ACCEL[a] for a in AXES])
        self.tracker = tracker

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData, action: np.ndarray | None) -> None:
        if action is None:
            return
        qd = data.qvel[self.drive.dof]
        v = action * self.drive.vmax
        qdd = np.array([velocity_loop(v[i], qd[i], KV, self.accel[i]) for i in range(3)])
        self.drive.command(model, data, qdd)


class CatchEnv(BallEnv):
    robot = "catcher"

    def __init__(self, pitch: str | Pitch = "four-seam", difficulty: str = "normal", *, overrides: Sequence[str] = (),
                 tracker_latency: float | None = None, tracker_noise: float | None = None,
                 render_mode: str | None = None, camera: str | None = None, size: tuple[int, int] = (640, 480)):  # fmt: skip
        super().__init__(robot_pitch(pitch, "catcher", difficulty, overrides, tracker_latency, tracker_noise),
                         render_mode, camera, size)  # fmt: skip
        self.difficulty = difficulty
        self.action_space = unit_box(3)
        model = self.scene.model
        self._pocket = model.site(PREFIX + "pocket").id
        drive = Drive(model, [PREFIX + a for a in AXES])
        self.observation_space = self._space(model, drive)
        r = self.pitch.robots
        self.robot_info = {  # what the robot knows of itself (never of the ball)
            "axes": AXES, "vmax": drive.vmax.copy(), "accel": np.array([ACCEL[a] for a in AXES]),
            "lo": drive.range[:, 0] + MARGIN, "hi": drive.range[:, 1] - MARGIN, "timestep": self.h,
            "tracker_rate": r.tracker_rate, "tracker_noise": r.tracker_noise, "tracker_latency": r.tracker_latency,
            "gravity": self.pitch.model.gravity,
        }  # fmt: skip

    def _space(self, model: mujoco.MjModel, drive: Drive) -> gym.spaces.Box:
        """The observation's bounds (:func:`observation_box`): the joints' (:func:`joint_bounds`),
        and the pocket's, its position at the joints' zero moved by their bounds (the axes move
        it along world x, z and y)."""
        limited = model.jnt_limited[[model.joint(PREFIX + a).id for a in AXES]].astype(bool)
        lo, hi, vb = joint_bounds(drive.range, limited, drive.vmax, np.zeros(3), self.pitch.sim.duration)
        data = mujoco.MjData(model)
        data.qpos[drive.qadr] = 0.0
        mujoco.mj_kinematics(model, data)
        home = data.site_xpos[self._pocket].copy()
        order = [0, 2, 1]  # world x, y, z of the pocket <- axes x, y (index 2), z (index 1)
        p_lo, p_hi = home + lo[order], home + hi[order]
        t_hi = self.pitch.sim.duration + self.h
        return observation_box([0.0, *lo, *-vb, *p_lo], [t_hi, *hi, *vb, *p_hi], self.pitch.sim.duration, self.h)

    def _new_view(self) -> None:
        self._obs = np.zeros(OBS_SIZE)
        self._track = TrackView(self._obs[11:].reshape(TRACK, 4))

    def _controller(self, rng: np.random.Generator) -> CatcherDrive:
        r = self.pitch.robots
        return CatcherDrive(self.scene.model, Tracker(r.tracker_rate, r.tracker_noise, r.tracker_latency, rng))

    def _check_action(self, action: Any) -> np.ndarray:
        return self.box_action(action, self.action_space, AXES)

    def _observe(self) -> np.ndarray:
        data, c, obs = self.data, self.controller, self._obs
        t = float(data.time)
        q = self.scene.ids.qpos
        c.tracker.observe(t, data.qpos[q : q + 3])
        d = c.drive
        obs[0] = t
        obs[1:4], obs[4:7], obs[7:10] = data.qpos[d.qadr], data.qvel[d.dof], data.site_xpos[self._pocket]
        obs[10] = self._track.update(c.tracker, t)
        return obs.copy()

    def _reward(self, verdicts: dict[str, Any]) -> tuple[float, dict[str, Any]]:
        c = verdicts["catch"]
        strike = verdicts["umpire"].call == "strike" if "umpire" in verdicts else None
        return (1.0 if c.caught else 0.0), {"reason": c.reason, "caught": c.caught, "miss_distance": c.miss_distance,
                                            "in_zone": strike}  # fmt: skip
