"""``ballthrow/Keeper-v0``: the goalkeeper against one penalty kick.

Each episode is one kick from the penalty mark (the soccer model: drag crisis, Magnus lift, the
knuckle): its aim drawn uniformly over the goal mouth (|x| <= 3.2 m, 0.3 <= z <= 2.1 m), its speed
70-110 km/h, sidespin -6..6 rev/s and topspin -2..4 rev/s, the release solved to cross at the aim
(:func:`ballthrow.physics.aim.aimed`, as the shoot-out aims a kick), then the preset's kick-to-kick
scatter. One step is one millisecond.

The keeper is the soccer keeper (an articulated body whose dives are prescribed motions,
:mod:`ballthrow.soccer.keeper`), so its action is *which dive and when*: Discrete(10), 0 = wait in
the ready stance, k = 1..9 = dive now toward panel k - 1 of the goal mouth (top-left, top-centre,
top-right, middle-left, ..., low-right as the kicker sees them), reaching full stretch after
``keeper.dive_time`` (0.6 s) on the same smoothstep as the scripted dives. A dive, once started,
is committed: later actions are checked and ignored.

Observation (float64, 522): t since the kick; whether the keeper has dived, toward which panel
(-1: not yet) and how long ago; the keeper's five joints; the number of tracker samples delivered;
the last 128, newest first, each (age, x, y, z). The keeper sees the ball through a tracker too:
240 Hz, 1 cm noise, no latency by default (his reaction is in when he chooses to go). Bounds:
the times 0 .. ``sim.duration`` + one step, the panel -1 .. 8, the joints between the ready stance
and the farthest stretch (a dive's smoothstep never overshoots), positions within 1 km.

Reward: 1 when the kick does not score (saved, or off target), 0 for a goal, at the end, from the
goal judge; ``info`` has its outcome (goal, saved, post, crossbar, wide, over, short)."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

from ..errors import InputError
from ..judges import judge
from ..physics.aim import aimed
from ..physics.random import rng_for, scattered
from ..physics.simulate import simulate
from ..pitch import Pitch, load_pitch
from ..robots.tracker import Tracker
from ..scene.actors import UNDECIDED
from ..scene.assemble import compile_scene
from ..soccer import geometry as geo
from ..soccer.keeper import JOINTS, KEEPER, READY, STRETCH
from ..soccer.kick import kick_spin
from ..units import MPS_TO_KMH
from .base import TRACK, ActionController, BallEnv, TrackView, observation_box

AIM_X, AIM_Z = (-3.2, 3.2), (0.3, 2.1)  # m
SPEED = (70.0 / MPS_TO_KMH, 110.0 / MPS_TO_KMH)
SIDESPIN, TOPSPIN = (-6.0, 6.0), (-2.0, 4.0)  # rev/s
TRACKER = (240.0, 0.01, 0.0)  # the keeper's eyes: Hz, m, s
OBS_SIZE = 5 + len(JOINTS) + 4 * TRACK  # t, dived, plan, since; the joints; n; the track
WAIT = 0


class KeeperDive(ActionController):
    """Poses the keeper for the chosen dive after every step and sub-step (kinematic: the ball
    cannot push him), as the scripted keeper's controller does."""

    follows = True

    def __init__(self, model: mujoco.MjModel, tracker: Tracker, dive_time: float):
        super().__init__()
        ids = [model.joint(KEEPER.prefix + j).id for j in JOINTS]
        self.qadr = np.array([model.jnt_qposadr[i] for i in ids], dtype=int)
        self.dadr = np.array([model.jnt_dofadr[i] for i in ids], dtype=int)
        self.tracker, self.dive_time = tracker, dive_time
        self.plan, self.t0 = UNDECIDED, math.inf
        self.name = "keeper"

    def start(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.follow(model, data)

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData, action: np.ndarray | None) -> None:
        if action is not None and int(action) != WAIT and self.plan == UNDECIDED:
            self.plan, self.t0 = int(action) - 1, float(data.time)
        self.follow(model, data)

    def follow(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        if self.plan == UNDECIDED:
            data.qpos[self.qadr], data.qvel[self.dadr] = READY, 0.0
            return
        u = min(1.0, max(0.0, (data.time - self.t0) / self.dive_time))
        s, ds = u * u * (3 - 2 * u), 6 * u * (1 - u) / self.dive_time
        d = STRETCH[self.plan] - READY
        data.qpos[self.qadr], data.qvel[self.dadr] = READY + s * d, ds * d

    def report(self) -> dict:
        plan = geo.PANELS[self.plan] if self.plan >= 0 else "stand"
        return {"plan": plan, "joints": [KEEPER.prefix + j for j in JOINTS], "t0": self.t0 if self.plan >= 0 else None}


def draw_kick(base: Pitch, rng: np.random.Generator) -> tuple[Pitch, dict[str, float]]:
    """One kick of the env's distribution: aim, speed and spin drawn, the release solved for
    the aim, then the preset's scatter (all from ``rng``, in this order)."""
    u = rng.random(5)
    aim = (AIM_X[0] + u[0] * (AIM_X[1] - AIM_X[0]), AIM_Z[0] + u[1] * (AIM_Z[1] - AIM_Z[0]))
    speed = SPEED[0] + u[2] * (SPEED[1] - SPEED[0])
    side, top = SIDESPIN[0] + u[3] * (SIDESPIN[1] - SIDESPIN[0]), TOPSPIN[0] + u[4] * (TOPSPIN[1] - TOPSPIN[0])
    w = kick_spin(aim, base.release.position, top, side)
    p = base.replace(release=dataclasses.replace(base.release, spin=w))
    p = scattered(aimed(p, aim, speed), rng)
    return p, {"aim_x": aim[0], "aim_z": aim[1], "speed": speed, "sidespin": side, "topspin": top}


class KeeperEnv(BallEnv):
    robot = "keeper"

    def __init__(self, pitch: str | Pitch = "penalty-top-corner", *, tracker_noise: float = TRACKER[1],
                 tracker_latency: float = TRACKER[2], render_mode: str | None = None, camera: str | None = None,
                 size: tuple[int, int] = (640, 480)):  # fmt: skip
        p = pitch if isinstance(pitch, Pitch) else load_pitch(pitch)
        if p.scene != "penalty":
            raise InputError(f"keeper: the pitch must be a kick in the penalty scene, not in {p.scene!r}")
        for key, value in (("tracker_latency", tracker_latency), ("tracker_noise", tracker_noise)):
            if not (isinstance(value, int | float) and 0 <= value <= 1.0):
                raise InputError(f"{key}: {value!r} is outside 0 .. 1 (seconds or metres, SI)")
        if p.keeper.dive == "none":
            p = p.replace(keeper=dataclasses.replace(p.keeper, dive="stand"))
        super().__init__(p, render_mode, camera, size)
        self.tracker_spec = (TRACKER[0], float(tracker_noise), float(tracker_latency))
        self.action_space = gym.spaces.Discrete(1 + len(geo.PANELS))
        # bounds: a dive moves each joint on a smoothstep from READY to its stretch, never beyond
        ends = np.vstack([READY, STRETCH])
        T, slack = p.sim.duration, 1e-9
        self.observation_space = observation_box([0.0, 0.0, -1.0, 0.0, *(ends.min(axis=0) - slack)],
                                                 [T + self.h, 1.0, len(geo.PANELS) - 1.0, T + self.h, *(ends.max(axis=0) + slack)],
                                                 T, self.h)  # fmt: skip
        self.robot_info = {
            "panels": geo.PANELS, "dive_time": p.keeper.dive_time, "reaction_time": p.keeper.reaction_time,
            "tracker_rate": TRACKER[0], "tracker_noise": float(tracker_noise), "tracker_latency": float(tracker_latency),
            "gravity": p.model.gravity, "timestep": self.h,
        }  # fmt: skip
        self._read_scene = None
        self.kick: dict[str, float] = {}

    def _episode_pitch(self, rng: np.random.Generator) -> Pitch:
        p, self.kick = draw_kick(self.pitch, rng)
        return p

    def _new_view(self) -> None:
        self._obs = np.zeros(OBS_SIZE)
        self._track = TrackView(self._obs[10:].reshape(TRACK, 4))

    def _controller(self, rng: np.random.Generator) -> KeeperDive:
        return KeeperDive(self.scene.model, Tracker(*self.tracker_spec, rng), self.pitch.keeper.dive_time)

    def _check_action(self, action: Any) -> int:
        n = self.action_space.n
        ok = isinstance(action, int | np.integer) or (isinstance(action, np.ndarray) and action.shape == () and action.dtype.kind in "iu")
        if not ok or not 0 <= int(action) < n:
            raise InputError(f"keeper action: {action!r} is not allowed; 0 (wait) or 1 .. {n - 1} (dive toward "
                             f"{', '.join(f'{i + 1} {name}' for i, name in enumerate(geo.PANELS))})")  # fmt: skip
        return int(action)

    def _observe(self) -> np.ndarray:
        data, c, obs = self.data, self.controller, self._obs
        t = float(data.time)
        q = self.scene.ids.qpos
        c.tracker.observe(t, data.qpos[q : q + 3])
        dived = c.plan != UNDECIDED
        obs[:4] = t, float(dived), float(c.plan), t - c.t0 if dived else 0.0
        obs[4:9] = data.qpos[c.qadr]
        obs[9] = self._track.update(c.tracker, t)
        return obs.copy()

    def _reward(self, verdicts: dict[str, Any]) -> tuple[float, dict[str, Any]]:
        shot = verdicts["goal"]
        return (0.0 if shot.scored else 1.0), {"outcome": shot.outcome, "then": shot.then, "scored": shot.scored,
                                               "saved": shot.outcome == "saved" or shot.then == "saved", **self.kick}  # fmt: skip

    def scripted_read(self, episode_seed: np.random.SeedSequence) -> Any:
        """The same kick against the engine's own scripted reading keeper (``keeper.dive = "read"``:
        it reads the ball's true state at ``keeper.reaction_time`` and dives for the panel a
        drag-free parabola points at): the goal judge's verdict."""
        rng = rng_for(episode_seed)
        p, _ = draw_kick(self.pitch, rng)
        p = p.replace(keeper=dataclasses.replace(p.keeper, dive="read"))
        if self._read_scene is None:
            self._read_scene = compile_scene(p, self.judges)
        return judge(simulate(p, rng=rng, judges=self.judges, scene=self._read_scene))["goal"]
