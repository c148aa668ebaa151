"""What the three environments share: one MuJoCo run of the project's stepper per episode, driven
one controller tick (``sim.timestep``) per :meth:`BallEnv.step`, with the action taken from
outside instead of from a scripted controller.

The stepper (:class:`ballthrow.physics.stepper.Stepper`) already takes its controllers from its
caller: an environment hands it an *action controller* (:class:`ActionController`) whose
:meth:`act` applies the last action the agent gave, and steps the run itself (``start``, then
``step`` once per env step, ``end`` and ``trajectory`` once the judges have seen all they need).
Everything else (the force law and its random force, the sub-steps near contacts, impacts, the
bat's impulse, the judges' sensors and stop rules) is the same code that ``ballthrow simulate``
runs, so an episode is a pitch the judges rule on as they rule on any other.

Seeding: ``reset(seed=s)`` seeds the env's generator (Gymnasium's ``np_random``); each episode
then draws its own ``SeedSequence`` from it, and that one seed drives the episode as it drives a
sample of ``ballthrow catch``: the release scatter first, then the run's random force, then the
robot's tracker on the same branch its scripted controller would get
(:func:`ballthrow.physics.control.controller_rngs`). ``reset(options={"episode_seed": ss})``
plays a given ``SeedSequence`` (the i-th sample of a seed, as the CLI's trials draw it).

What the robot sees (never the true ball): its joints, and the tracker's samples delivered so far
(:class:`ballthrow.robots.tracker.Tracker`: noisy, late), the newest first, each as its age and
its position, at most :data:`TRACK` of them."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np

from ..errors import InputError, UnknownNameError
from ..judges import judge, judges_for
from ..physics.control import Controller, controller_rngs
from ..physics.laws import law_for
from ..physics.random import rng_for, scattered
from ..physics.simulate import reuse
from ..physics.stepper import Stepper
from ..pitch import Pitch
from ..scene.assemble import Scene, compile_scene
from ..scene.registry import ARENAS

TRACK = 128  # tracker samples in an observation (newest first): 0.53 s at 240 Hz, longer than a pitch's flight
TRACK_COLUMNS = 4  # age (s), x, y, z (world, m)
RENDER_SIZE = (640, 480)
MAX_ENTROPY = 2**63


def track_block(times: np.ndarray, samples: np.ndarray, now: float) -> np.ndarray:
    """The tracker's delivered samples as an observation block (TRACK, 4), newest first: (age,
    x, y, z); rows without a sample are zero."""
    out = np.zeros((TRACK, TRACK_COLUMNS))
    n = min(len(times), TRACK)
    if n:
        out[:n, 0] = now - times[::-1][:n]
        out[:n, 1:] = samples[::-1][:n]
    return out


class TrackView:
    """The observation's track block (:func:`track_block`) kept up to date cheaply: the rows are
    rebuilt only when a new sample has been delivered, the ages every step."""

    def __init__(self, block: np.ndarray):
        self.block = block  # a (TRACK, 4) view into the observation buffer
        self.n = -1
        self._times = np.zeros(0)

    def update(self, tracker: Any, now: float) -> int:
        times, samples = tracker.available(now)
        n = min(len(times), TRACK)
        if n != self.n:
            b = self.block
            b[:] = 0.0
            self._times = times[::-1][:n].copy()
            b[:n, 1:] = samples[::-1][:n]
            self.n = n
        self.block[:n, 0] = now - self._times
        return n


def samples_of(block: np.ndarray, count: int, now: float) -> tuple[np.ndarray, np.ndarray]:
    """The inverse of :func:`track_block`: (times (n,), positions (n, 3)), oldest first."""
    rows = block[:count][::-1]
    return now - rows[:, 0], rows[:, 1:].copy()


class ActionController(Controller):
    """The controller an environment puts in its robot's place: before every step it hands the
    agent's last action to :meth:`apply` (the subclass's drive), at the step's time."""

    def __init__(self) -> None:
        self.action: np.ndarray | None = None

    def act(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        self.apply(model, data, self.action)

    def apply(self, model: mujoco.MjModel, data: mujoco.MjData, action: np.ndarray | None) -> None:
        raise NotImplementedError


def check_choice(what: str, value: object, allowed: Sequence[str]) -> str:
    if not isinstance(value, str) or value not in allowed:
        raise UnknownNameError(what, value, allowed)
    return value


class BallEnv(gym.Env):
    """One pitch per episode, one controller tick per step. Subclasses say what the scene is
    (:meth:`_controller`), what the robot sees (:meth:`_observe`), how the judges' verdicts become
    a reward (:meth:`_reward`) and what they hold in ``info``."""

    metadata: dict[str, Any] = {"render_modes": ["rgb_array"], "render_fps": 30}
    robot: str = ""  # what the agent plays, for messages

    def __init__(self, pitch: Pitch, render_mode: str | None = None, camera: str | None = None,
                 size: tuple[int, int] = RENDER_SIZE):  # fmt: skip
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise UnknownNameError("render_mode", render_mode, self.metadata["render_modes"])
        self.pitch = pitch
        self.judges = judges_for(pitch)
        self.scene: Scene = compile_scene(pitch, self.judges)
        if len(self.scene.controllers) != 1:
            raise InputError(f"{self.robot}: the scene must hold exactly one moving thing, the agent's (it has {len(self.scene.controllers)})")
        self.h = pitch.sim.timestep
        self.render_mode, self.size = render_mode, tuple(size)
        self.camera = camera or ARENAS.get(pitch.scene).default_camera
        self.metadata = {**self.metadata, "render_fps": int(round(min(60.0, 1.0 / self.h)))}
        self._stepper: Stepper | None = None
        self._forces: Any = None
        self._done = True
        self._frames: Any = None
        self.episode_pitch: Pitch | None = None
        self.verdicts: dict[str, Any] | None = None
        self.trajectory = None

    # ---- what subclasses say -------------------------------------------------------------
    def _episode_pitch(self, rng: np.random.Generator) -> Pitch:
        """This episode's pitch: by default the env's with one draw of its release scatter."""
        return scattered(self.pitch, rng)

    def _controller(self, rng: np.random.Generator) -> ActionController:
        raise NotImplementedError

    def _observe(self) -> np.ndarray:
        raise NotImplementedError

    def _new_view(self) -> None:
        """A fresh observation buffer for the episode."""

    def _reward(self, verdicts: dict[str, Any]) -> tuple[float, dict[str, Any]]:
        raise NotImplementedError

    def _check_action(self, action: Any) -> np.ndarray:
        raise NotImplementedError

    def _after_step(self) -> bool:
        """Called after each step: True ends the agent's part of the episode early (the rest of
        the run is stepped without it, e.g. a batted ball's flight)."""
        return False

    # ---- the Gymnasium API -------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        options = dict(options or {})
        ss = options.pop("episode_seed", None)
        if options:
            raise InputError(f"reset options: unknown {sorted(options)}; allowed: episode_seed")
        if ss is None:
            ss = np.random.SeedSequence([int(x) for x in self.np_random.integers(0, MAX_ENTROPY, size=4)])
        elif not isinstance(ss, np.random.SeedSequence):
            if not isinstance(ss, int | np.integer) or ss < 0:
                raise InputError(f"reset options: episode_seed must be a numpy SeedSequence or an int >= 0, got {ss!r}")
            ss = np.random.SeedSequence(int(ss))
        self._close_run()
        self.episode_seed = ss
        rng = rng_for(ss)
        p = self._episode_pitch(rng)  # draws the release scatter first, as a trial does
        reuse(self.scene, p)
        crng = controller_rngs(rng, 1, self.scene.streams)[0]
        self.controller = self._controller(crng)
        self._new_view()
        self._stepper = Stepper(self.scene, p, law_for(p), rng, self.judges, [self.controller])
        self._forces = self._stepper.forces.__enter__()
        self._stepper.start()
        self.episode_pitch, self.verdicts, self.trajectory = p, None, None
        self._done = False
        return self._observe(), {"t": 0.0}

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self._done or self._stepper is None:
            raise InputError(f"{self.robot}: the episode is over; call reset() first")
        self.controller.action = self._check_action(action)
        st = self._stepper
        try:
            stopped = st.step()
            if not stopped and st.k < st.n and self._after_step():
                while not stopped and st.k < st.n:  # the rest of the run, without the agent
                    stopped = st.step()
        except BaseException:
            self._close_run()
            raise
        terminated, truncated = stopped, not stopped and st.k >= st.n
        obs = self._observe()
        reward, info = 0.0, {"t": float(st.data.time)}
        if terminated or truncated:
            st.end()
            self.trajectory = st.trajectory()
            self.verdicts = judge(self.trajectory, [j.name for j in self.judges])
            reward, more = self._reward(self.verdicts)
            info.update(more)
            self._close_run()
            self._done = True
        return obs, float(reward), bool(terminated), bool(truncated), info

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gym.logger.warn("render() without render_mode: make the env with render_mode='rgb_array'")
            return None
        if self._stepper is None and self.trajectory is None:
            raise InputError(f"{self.robot}: nothing to render before reset()")
        traj = self.trajectory if self._stepper is None else self._stepper.trajectory()
        if self._frames is None:
            from .render import LiveFrames  # reason: the renderer's GL context only when frames are asked for

            self._frames = LiveFrames(traj, self.camera, self.size)
        return self._frames.show(traj)

    def close(self) -> None:
        self._close_run()
        if self._frames is not None:
            self._frames.close()
            self._frames = None

    def _close_run(self) -> None:
        if self._forces is not None:
            self._forces.__exit__(None, None, None)
            self._forces = None
        self._stepper = None

    # ---- helpers -------------------------------------------------------------------------------
    @property
    def data(self) -> mujoco.MjData:
        return self._stepper.data

    @property
    def model(self) -> mujoco.MjModel:
        return self.scene.model

    def box_action(self, action: Any, space: gym.spaces.Box, names: Sequence[str]) -> np.ndarray:
        """A Box action checked: its shape, finite, inside the bounds (named in the message)."""
        try:
            a = np.asarray(action, dtype=float)
        except (TypeError, ValueError):
            raise InputError(f"{self.robot} action: expected {space.shape[0]} numbers ({', '.join(names)}), got {action!r}") from None
        if a.shape != space.shape:
            raise InputError(f"{self.robot} action: expected shape {space.shape} ({', '.join(names)}), got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise InputError(f"{self.robot} action: {a.tolist()} is not finite")
        if np.any(a < space.low) or np.any(a > space.high):
            bad = [f"{n}={v:.4g}" for n, v, lo, hi in zip(names, a, space.low, space.high, strict=True) if not lo <= v <= hi]
            raise InputError(f"{self.robot} action: {', '.join(bad)} outside {space.low[0]:g} .. {space.high[0]:g} (fractions of each motor's top speed)")
        return a


# The observation's bounds (finite, so that check_env is content and a learner can scale inputs).
# Each is a bound the physics cannot pass, not a clip: nothing is clipped, and the tests check
# that scripted and random-action episodes stay inside.
POSITION_LIMIT = 1.0e3  # m: no ball gets this far from the origin (80 m/s, faster than any ball here, for the longest episode, 12 s, is 960 m)
JOINT_SLACK = 0.1  # m or rad beyond a limited joint's range (MuJoCo's soft limits give way by millimetres)
SPEED_MARGIN = 3.0  # x a motor's top speed: a driven joint's speed bound (the motors stop pushing at 1x; an impact adds a fraction)


def observation_box(head_low: Sequence[float], head_high: Sequence[float], duration: float, timestep: float) -> gym.spaces.Box:
    """The observation space: the env's own head (its low and high bounds), then the count of
    tracker samples delivered (0 .. TRACK), then the TRACK rows (age 0 .. the episode's length,
    a position within :data:`POSITION_LIMIT` of the origin on each axis)."""
    t_max = duration + timestep  # the last step's time, with room for the sum of the steps' rounding
    row_lo, row_hi = [0.0] + [-POSITION_LIMIT] * 3, [t_max] + [POSITION_LIMIT] * 3
    lo = np.array([*head_low, 0.0, *row_lo * TRACK], dtype=np.float64)
    hi = np.array([*head_high, float(TRACK), *row_hi * TRACK], dtype=np.float64)
    return gym.spaces.Box(lo, hi, dtype=np.float64)


def joint_bounds(ranges: np.ndarray, limited: np.ndarray, vmax: np.ndarray, start: np.ndarray,
                 duration: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """Bounds of driven joints' positions (low, high) and speeds (``SPEED_MARGIN`` x top speed): a
    limited joint's range widened by :data:`JOINT_SLACK`; an unlimited one (the bat's swing) within
    how far its speed bound takes it from where it starts in the episode's length."""
    vbound = SPEED_MARGIN * np.asarray(vmax, dtype=float)
    reach = np.abs(np.asarray(start, dtype=float)) + vbound * duration + JOINT_SLACK
    lo = np.where(limited, ranges[:, 0] - JOINT_SLACK, -reach)
    hi = np.where(limited, ranges[:, 1] + JOINT_SLACK, reach)
    return lo, hi, vbound


def unit_box(n: int) -> gym.spaces.Box:
    return gym.spaces.Box(-1.0, 1.0, shape=(n,), dtype=np.float64)


def velocity_loop(target: float, velocity: float, kv: float, accel: float) -> float:
    """The drive's inner loop: the acceleration toward a target joint velocity, gain ``kv``,
    limited to ``accel`` (inf: no limit but the motor's)."""
    return max(-accel, min(accel, kv * (target - velocity))) if math.isfinite(accel) else kv * (target - velocity)
