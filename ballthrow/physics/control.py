"""Controllers: whatever acts in a scene while it runs (a robot's brain, a goalkeeper's dive).

Something attached to a scene (a robot, :mod:`ballthrow.robots`; an arena's actor,
:mod:`ballthrow.scene.actors`) registers a controller factory with the scene's builder
(:meth:`ballthrow.scene.assemble.Builder.add_controller`); the stepper makes one controller per
run and calls it before every step, at the pitch's ``sim.timestep``: the controller reads
``data`` (its joints, the ball through a tracker), and writes ``data.ctrl``. The control is held
over the step, sub-steps near a contact included, as a real controller's output is held between
its ticks. A controller that prescribes its bodies' motion instead (``follows``) is also called
after every step and sub-step, before the state is recorded, to pose them for ``data.time``.

Each controller gets its own random generator, a child of the run's seed that does not disturb
the ball's noise stream (:func:`controller_rngs`): by default on the branch of its place in the
scene's list, or on a branch it names (an actor's, which the ensemble engine draws from too)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from typing import Any, ClassVar

import mujoco
import numpy as np

CONTROLLER_STREAM = 0x0B07  # spawn-key branch for controllers: a pitch's own draws never change


class Controller(ABC):
    """Acts in the scene every step."""

    name: str = ""  # the key of its report in ``Trajectory.controls`` ("": it reports nothing)
    follows: ClassVar[bool] = False  # True: :meth:`follow` poses its bodies after every (sub-)step

    def start(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:  # noqa: B027 - optional hook
        """Called once, with the release state set and forwarded, before the first step."""

    @abstractmethod
    def act(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Called before every step, at ``data.time``: set ``data.ctrl`` (or the joints it drives)."""

    def follow(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:  # noqa: B027 - optional hook
        """With ``follows``: called after every step and sub-step, before the state is recorded,
        to set the joints it prescribes for ``data.time`` (a kinematic driver: nothing pushes them)."""

    def report(self) -> dict[str, Any] | None:
        """What the trajectory keeps of this run (JSON-ready), under :attr:`name`; None: nothing."""
        return None


def stream_rng(rng: np.random.Generator, key: Sequence[int]) -> np.random.Generator:
    """A generator on the spawn-key branch ``key`` under ``rng``'s seed, without touching ``rng``
    or its seed sequence, so the same seed gives the same draws however often it is used."""
    ss = rng.bit_generator.seed_seq
    if not isinstance(ss, np.random.SeedSequence):  # a generator seeded some other way
        ss = np.random.SeedSequence(int(rng.bit_generator.random_raw()))
    return np.random.Generator(type(rng.bit_generator)(np.random.SeedSequence(ss.entropy, spawn_key=(*ss.spawn_key, *key))))


def controller_rngs(
    rng: np.random.Generator, n: int, streams: Sequence[Sequence[int] | None] | None = None
) -> list[np.random.Generator]:
    """n generators derived from ``rng``'s seed (:func:`stream_rng`): controller i's on the branch
    ``streams[i]`` where one is named, else on (:data:`CONTROLLER_STREAM`, i)."""
    streams = streams or [None] * n
    return [stream_rng(rng, key if key is not None else (CONTROLLER_STREAM, i)) for i, key in enumerate(streams)]
