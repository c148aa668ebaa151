"""``ballthrow/Bat-v0``: the batter robot (a four-axis swing machine with a 34 in wood bat) against
one pitch.

Each episode is one pitch (release scatter and gusts of the difficulty, as in ``Catch-v0``) to the
batter robot standing in its stance (bat tilted at ``robots.attack_angle``, cocked 150 deg
behind contact). One step is one controller tick (1 ms).

Action: the target velocity of reach, lift, tilt and swing, each as a fraction of its motor's top
speed, in [-1, 1]. Reach, lift and tilt go through the velocity loop of the scripted servo (gain
60/s, at most 80 m/s^2, 70 m/s^2, 100 rad/s^2); the swing through a loop of gain 100/s and only
its motor's limit (the scripted swing's tracking law, position and feed-forward folded into the
velocity it asks for), all by computed torque into the motors' force-speed limits.

Observation (float64, 522): t since release; the four joints and their velocities; how many
tracker samples have been delivered; the last 128, newest first, each (age, x, y, z). Bounds as in
``Catch-v0`` (the joints' ranges + 0.1 m or rad, 3x the top speeds); the swing, an unlimited
hinge, within what 3x its top speed takes it from the stance in the episode's 12 s.

Reward, at the end, from the batting judge (the bat's impulse and the batted ball's flight with
the baseball model to its first landing): 0 without contact, 0.1 for a foul ball; a fair ball
earns its exit speed / 100 mph, 0.5 more with a launch angle in Statcast's sweet spot (8-32 deg)
and 1 more for a home run. Once the bat has met the ball the agent's part is over: the env steps
the batted ball's flight by itself (holding the last action: none brakes the swing) and the
episode ends at the landing."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import Any

import mujoco
import numpy as np

from ..pitch import Pitch
from ..robots.actuation import Drive
from ..robots.batter import ACCEL, COCK, KD, MARGIN, PREFIX, Geometry
from ..robots.tracker import Tracker
from ..units import MPS_TO_MPH
from .base import TRACK, ActionController, BallEnv, TrackView, joint_bounds, observation_box, unit_box, velocity_loop
from .catch import KV, robot_pitch

JOINTS = ("reach", "lift", "tilt", "swing")
SWING_DURATION = 12.0  # s: the pitch and the longest batted ball's flight
OBS_SIZE = 10 + 4 * TRACK
SWEET_LAUNCH = (8.0, 32.0)  # deg: Statcast's "sweet spot" launch angles
FOUL_REWARD, SWEET_BONUS, HOME_RUN_BONUS, SPEED_UNIT = 0.1, 0.5, 1.0, 100.0  # SPEED_UNIT in mph


def bat_reward(swing: Any) -> float:
    """The batting judge's verdict as a reward (see the module)."""
    if not swing.contact or swing.ball is None:
        return 0.0
    ball = swing.ball
    if ball.result == "foul":
        return FOUL_REWARD
    r = ball.exit_speed * MPS_TO_MPH / SPEED_UNIT
    if SWEET_LAUNCH[0] <= ball.launch_angle <= SWEET_LAUNCH[1]:
        r += SWEET_BONUS
    if ball.result == "home_run":
        r += HOME_RUN_BONUS
    return r


class BatterDrive(ActionController):
    def __init__(self, model: mujoco.MjModel, tracker: Tracker, stance: tuple[float, float]):
        super().__init__()
        self.drive = Drive(model, [PREFIX + n for n in JOINTS])
        self.accel = np.array([*ACCEL, math.inf])
        self.gain = np.array([KV, KV, KV, KD])
        self.tracker, self.stance = tracker, stance

    def start(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        q = self.drive.qadr
        data.qpos[q[2]], data.qpos[q[3]] = self.stance  # tilted, cocked (as the scripted batter stands)

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData, action: np.ndarray | None) -> None:
        a = np.zeros(4) if action is None else action
        qd = data.qvel[self.drive.dof]
        v = a * self.drive.vmax
        qdd = np.array([velocity_loop(v[i], qd[i], self.gain[i], self.accel[i]) for i in range(4)])
        self.drive.command(model, data, qdd)


class BatEnv(BallEnv):
    robot = "batter"

    def __init__(self, pitch: str | Pitch = "four-seam", difficulty: str = "normal", *, overrides: Sequence[str] = (),
                 tracker_latency: float | None = None, tracker_noise: float | None = None,
                 render_mode: str | None = None, camera: str | None = None, size: tuple[int, int] = (640, 480)):  # fmt: skip
        p = robot_pitch(pitch, "batter", difficulty, overrides, tracker_latency, tracker_noise)
        if p.sim.duration < SWING_DURATION:
            p = p.replace(sim=dataclasses.replace(p.sim, duration=SWING_DURATION))
        super().__init__(p, render_mode, camera, size)
        self.difficulty = difficulty
        self.action_space = unit_box(4)
        model = self.scene.model
        drive = Drive(model, [PREFIX + n for n in JOINTS])
        r = self.pitch.robots
        self.hand = 1.0 if r.batter_side == "right" else -1.0
        theta_c = math.radians(r.swing_aim)
        cocked = theta_c - COCK
        self.stance = (math.radians(r.attack_angle), cocked if self.hand > 0 else math.pi - cocked)
        # bounds: the joints' (the swing, unlimited, within its speed bound's reach of its cocked stance)
        limited = model.jnt_limited[[model.joint(PREFIX + n).id for n in JOINTS]].astype(bool)
        lo, hi, vb = joint_bounds(drive.range, limited, drive.vmax, np.array([0.0, 0.0, *self.stance]), self.pitch.sim.duration)
        T = self.pitch.sim.duration
        self.observation_space = observation_box([0.0, *lo, *-vb], [T + self.h, *hi, *vb], T, self.h)
        data = mujoco.MjData(model)
        mujoco.mj_kinematics(model, data)
        self.robot_info = {  # what the robot knows of itself (never of the ball)
            "joints": JOINTS, "vmax": drive.vmax.copy(), "accel": np.array(ACCEL), "lo": drive.range[:3, 0] + MARGIN,
            "hi": drive.range[:3, 1] - MARGIN, "geometry": Geometry(model), "origin": data.xpos[model.body(PREFIX + "base").id].copy(),
            "hand": self.hand, "ball_radius": self.pitch.ball.radius, "gravity": self.pitch.model.gravity,
            "tracker_noise": r.tracker_noise, "tracker_latency": r.tracker_latency, "bat_speed": r.bat_speed,
            "attack_angle": r.attack_angle, "undercut": r.undercut, "swing_aim": r.swing_aim, "swing_timing": r.swing_timing,
            "timestep": self.h,
        }  # fmt: skip

    def _new_view(self) -> None:
        self._obs = np.zeros(OBS_SIZE)
        self._track = TrackView(self._obs[10:].reshape(TRACK, 4))

    def _controller(self, rng: np.random.Generator) -> BatterDrive:
        r = self.pitch.robots
        return BatterDrive(self.scene.model, Tracker(r.tracker_rate, r.tracker_noise, r.tracker_latency, rng), self.stance)

    def _check_action(self, action: Any) -> np.ndarray:
        return self.box_action(action, self.action_space, JOINTS)

    def _after_step(self) -> bool:
        if any(e.kind == "bat" for e in self._stepper.events):
            self.controller.action = np.zeros(4)  # the swing brakes; the ball flies on by itself
            return True
        return False

    def _observe(self) -> np.ndarray:
        data, c, obs = self.data, self.controller, self._obs
        t = float(data.time)
        q = self.scene.ids.qpos
        c.tracker.observe(t, data.qpos[q : q + 3])
        d = c.drive
        obs[0] = t
        obs[1:5], obs[5:9] = data.qpos[d.qadr], data.qvel[d.dof]
        obs[9] = self._track.update(c.tracker, t)
        return obs.copy()

    def _reward(self, verdicts: dict[str, Any]) -> tuple[float, dict[str, Any]]:
        s = verdicts["batting"]
        d = s.as_dict()
        keys = ("contact", "swung", "result", "exit_speed_mph", "launch_angle_deg", "spray_angle_deg", "distance_ft")
        return bat_reward(s), {k: d.get(k) for k in keys}
