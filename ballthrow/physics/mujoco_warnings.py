"""MuJoCo's warnings, kept for the error that reports them instead of printed in passing.

MuJoCo prints a warning (a NaN in the accelerations, a full contact buffer) to the terminal and
goes on; for an unstable state it even resets the simulation to its start. The stepping loop
counts every warning (``MjData.warning``) and stops the run with one line that includes
MuJoCo's own text, kept here by the handler installed at import (process-wide, like every
MuJoCo callback)."""

from __future__ import annotations

import collections
import threading

import mujoco

_recent: collections.deque[str] = collections.deque(maxlen=8)
_lock = threading.Lock()


def _keep(text: str) -> None:
    with _lock:
        _recent.append(" ".join(str(text).split()))


def last() -> str:
    """The most recent MuJoCo warning's text ('' if none)."""
    with _lock:
        return _recent[-1] if _recent else ""


mujoco.set_mju_user_warning(_keep)
