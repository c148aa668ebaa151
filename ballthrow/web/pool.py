"""The physics pool: MuJoCo pitches run on worker processes, never on the event loop.

Threads would not help: the force law runs natively (no GIL), but the stepping loop around it
(recording, contact checks, judges) is Python, so whole pitches on threads stay GIL-bound (README,
benchmarks). Each worker is started with
``spawn`` (no fork of a running event loop and its threads) and warmed up by a first pitch, so
the numba kernels and the scene are compiled before the first player waits on them. The warming
runs in the background (:meth:`PhysicsPool.start` does not wait for it unless told to): the server
answers at once, and a pitch sent meanwhile waits in the queue for the first warm worker."""

from __future__ import annotations

import asyncio
import contextlib
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Callable, Iterator
from concurrent.futures import Executor, ProcessPoolExecutor
from typing import Any, TypeVar

from ..workers import _ignore_interrupts
from .http import ApiError
from .registry import APIS

T = TypeVar("T")
MAX_PENDING_PER_WORKER = 32  # a pitch takes ~10 ms of a worker: 32 queued is ~0.3 s of waiting


def _warm_up() -> None:
    """Each API group's physics, compiled in this worker before its first request."""
    os.environ.setdefault("MUJOCO_GL", "egl")

    for name in APIS.names():
        warm = APIS.get(name).warm_up
        if warm is not None:
            warm()


ORPHAN_POLL_S = 0.5  # how often a worker checks that its web process is still there


def _exit_when_orphaned(parent: int) -> None:
    """A web process killed outright (SIGKILL, out of memory) cannot stop its workers: each ends
    itself once its parent is gone, instead of idling on forever."""
    while os.getppid() == parent:
        time.sleep(ORPHAN_POLL_S)
    os._exit(0)


def _start_worker(warm: bool) -> None:
    """Ctrl-C reaches the whole terminal group: the server alone unwinds (ballthrow.workers)."""
    _ignore_interrupts()
    threading.Thread(target=_exit_when_orphaned, args=(os.getppid(),), daemon=True).start()
    if warm:
        _warm_up()


@contextlib.contextmanager
def _children_ignore_sigint() -> Iterator[None]:
    """Processes spawned inside start with SIGINT ignored. A spawned worker imports for seconds
    before its initializer (:func:`_start_worker`) runs; a Ctrl-C to the terminal's group in that
    time would print its KeyboardInterrupt traceback. An ignored signal stays ignored across exec,
    and Python installs its KeyboardInterrupt handler only where SIGINT is at its default, so the
    worker never raises it; the parent, whose handler comes back at once (a fork and an exec per
    worker later), handles the shutdown. Outside the main thread signals cannot be changed: as before."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


def default_workers() -> int:
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1))


class PhysicsPool:
    """An executor for physics (a process pool by default; any ``Executor`` may be given)."""

    def __init__(
        self, workers: int | None = None, executor: Executor | None = None, warm: bool = True,
        max_pending: int | None = None,
    ):  # fmt: skip
        self.workers = workers or default_workers()
        self._given = executor
        self._executor: Executor | None = executor
        self._warm = warm
        # load shedding: past this many jobs queued or running, a request is told to come back
        self.max_pending = max_pending if max_pending is not None else MAX_PENDING_PER_WORKER * self.workers
        self.pending = 0
        self.warmed = 0  # workers warm so far (start's warming)
        self.warm_s: float | None = None  # how long the warming took, once done
        self._all_warm = threading.Event()

    def start(self, progress: Callable[[int, int, float], None] | None = None, wait: bool = False) -> None:
        """Start the workers; each warms itself up in the background. ``progress(warm, of, seconds)``
        is called (from a pool thread) as each one is ready; ``wait``: return only once all are."""
        if self._executor is None:
            self._executor = ProcessPoolExecutor(
                self.workers, mp_context=multiprocessing.get_context("spawn"),
                initializer=_start_worker, initargs=(self._warm,),
            )  # fmt: skip
        else:
            self._all_warm.set()
        if self._warm and self._given is None:  # start every worker now (each warms itself up)
            t0, lock = time.perf_counter(), threading.Lock()

            def done(_f: object) -> None:
                with lock:
                    self.warmed += 1
                    warm = self.warmed
                if warm == self.workers:
                    self.warm_s = time.perf_counter() - t0
                    self._all_warm.set()
                if progress is not None:
                    progress(warm, self.workers, time.perf_counter() - t0)

            with _children_ignore_sigint():  # each submit spawns one worker (none is idle yet)
                futures = [self._executor.submit(os.getpid) for _ in range(self.workers)]
            for f in futures:
                f.add_done_callback(done)
            if wait:
                self._all_warm.wait()
        else:
            self._all_warm.set()

    def wait_warm(self, timeout: float | None = None) -> bool:
        return self._all_warm.wait(timeout)

    async def run(self, fn: Callable[..., T], *args: Any) -> T:
        if self._executor is None:
            self.start()
        if self.pending >= self.max_pending:
            raise ApiError(503, f"the physics queue is full ({self.pending} pitches waiting); try again shortly")
        self.pending += 1  # the event loop is one thread: no lock needed
        try:
            return await asyncio.get_running_loop().run_in_executor(self._executor, fn, *args)
        finally:
            self.pending -= 1

    def close(self) -> None:
        if self._executor is not None and self._given is None:
            if not self._all_warm.is_set():  # stopped while warming: no need to wait out the compiling
                for proc in list(getattr(self._executor, "_processes", {}).values()):
                    proc.terminate()  # SIGTERM: a worker just ends (ballthrow.workers)
            self._executor.shutdown(wait=True, cancel_futures=True)
        self._executor = None
