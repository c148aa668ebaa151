"""The physics pool: MuJoCo pitches run on worker processes, never on the event loop.

Threads would not help: the force law is Python and holds the GIL four times a step (README,
benchmarks: 2 threads run at 0.71x one, 2 processes at 1.73x). Each worker is started with
``spawn`` (no fork of a running event loop and its threads) and warmed up by a first pitch, so
the numba kernels and the scene are compiled before the first player waits on them."""

from __future__ import annotations

import asyncio
import multiprocessing
import os
from collections.abc import Callable
from concurrent.futures import Executor, ProcessPoolExecutor
from typing import Any, TypeVar

T = TypeVar("T")


def _warm_up() -> None:
    os.environ.setdefault("MUJOCO_GL", "egl")
    import numpy as np

    from ..game.pitching import Choice, play
    from ..units import INCH, MPH

    play(Choice("four-seam", 90 * MPH, 230.0, 210.0, 0.0, 30 * INCH), "normal", np.random.SeedSequence(0))


def default_workers() -> int:
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1))


class PhysicsPool:
    """An executor for physics (a process pool by default; any ``Executor`` may be given)."""

    def __init__(self, workers: int | None = None, executor: Executor | None = None, warm: bool = True):
        self.workers = workers or default_workers()
        self._given = executor
        self._executor: Executor | None = executor
        self._warm = warm

    def start(self) -> None:
        if self._executor is None:
            self._executor = ProcessPoolExecutor(
                self.workers, mp_context=multiprocessing.get_context("spawn"),
                initializer=_warm_up if self._warm else None,
            )  # fmt: skip
        if self._warm and self._given is None:  # start every worker now (each warms itself up)
            for f in [self._executor.submit(os.getpid) for _ in range(self.workers)]:
                f.result()

    async def run(self, fn: Callable[..., T], *args: Any) -> T:
        if self._executor is None:
            self.start()
        return await asyncio.get_running_loop().run_in_executor(self._executor, fn, *args)

    def close(self) -> None:
        if self._executor is not None and self._given is None:
            self._executor.shutdown(wait=True, cancel_futures=True)
        self._executor = None
