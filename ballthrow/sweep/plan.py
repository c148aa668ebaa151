"""The chunk plan: every grid point's ensemble split into chunks of a fixed size, each with its
own child of the one seed, and the tasks that run on the workers.

The child of chunk c of grid point p is ``SeedSequence(seed, spawn_key=(p, c))``: the same
stream as ``SeedSequence(seed).spawn(p + 1)[p].spawn(c + 1)[c]``, found without spawning the
others. The samples therefore depend on the seed, the point's flat index in the grid, the chunk
size and ``n`` alone, never on the executor, the worker count or the order the chunks finish
in. The chunk size is part of what a sweep is: another size draws other streams."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..ensemble.engine import run_chunk
from ..pitch import Pitch
from .summary import PointSummary

CHUNK = 32768  # pitches per task: the per-task cost under 3% of it (benchmarks/sweep.py: how it was chosen)


def chunk_seed(seed: int, point: int, chunk: int) -> np.random.SeedSequence:
    return np.random.SeedSequence(seed, spawn_key=(point, chunk))


def chunk_sizes(n: int, chunk: int = CHUNK) -> list[int]:
    full, rest = divmod(n, chunk)
    return [chunk] * full + ([rest] if rest else [])


def chunk_task(pitch: Pitch, size: int, seed: int, point: int, chunk: int,
               summaries: tuple[PointSummary, ...]) -> tuple[Any, ...]:  # fmt: skip
    """On a worker: integrate one chunk and reduce it to each summary's small partial."""
    rows = run_chunk(pitch, size, chunk_seed(seed, point, chunk))
    return tuple(s.reduce(pitch, rows) for s in summaries)


def point_task(pitch: Pitch, summaries: tuple[PointSummary, ...]) -> tuple[Any, ...]:
    """On a worker: each summary's once-per-point work (e.g. the noiseless pitch's movement)."""
    return tuple(s.point(pitch) if s.has_point_task else None for s in summaries)


@dataclass(frozen=True)
class Task:
    point: int
    chunk: int  # -1: the point task
    size: int  # pitches (0 for the point task)
    last: bool  # the point's last task


def tasks(first: int, points: int, n: int, chunk: int, point_tasks: bool) -> Iterator[Task]:
    """Every task from grid point ``first`` on, in the fixed order they are reduced in."""
    sizes = chunk_sizes(n, chunk)
    for p in range(first, points):
        for c, size in enumerate(sizes):
            yield Task(p, c, size, last=not point_tasks and c == len(sizes) - 1)
        if point_tasks:
            yield Task(p, -1, 0, last=True)
