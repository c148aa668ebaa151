"""Process pools whose workers leave interrupts to the parent.

Ctrl-C reaches every process of the terminal's group. Workers that got it too would each print a
traceback. Instead they ignore SIGINT: the parent alone unwinds, cancels the pending work and
removes its partial outputs, and the pool shuts its workers down. SIGTERM ends a worker outright
(the parent's handler, inherited through fork, would make it raise and live on). A worker that dies anyway
(killed, out of memory) breaks the pool; :func:`broken` turns that into one line."""

from __future__ import annotations

import signal
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

from .errors import RunError


def _ignore_interrupts() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not the parent's handler: a terminated worker just ends


def process_pool(workers: int) -> ProcessPoolExecutor:
    return ProcessPoolExecutor(workers, initializer=_ignore_interrupts)


def broken(what: str) -> RunError:
    return RunError(f"a worker process died while running {what} (killed, or out of memory); nothing was written")


__all__ = ["BrokenProcessPool", "broken", "process_pool"]
