"""Running a sweep: tasks submitted in a bounded window, reduced in the fixed order of the plan,
each grid point's row streamed into the output and the checkpoint as soon as it and every point
before it are done. Memory holds the window's small partials, not the samples."""

from __future__ import annotations

import math
import sys
import time
from collections import deque
from collections.abc import Callable, Iterator
from concurrent.futures import Executor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..ensemble.engine import run_chunk
from ..errors import InputError
from ..outputs import atomic_path, check_writable
from ..pitch import Pitch
from ..workers import BrokenProcessPool, broken
from .checkpoint import Checkpoint
from .executors import Executors, open_executor
from .grid import Grid
from .output import check_format, open_table
from .plan import CHUNK, Task, chunk_task, point_task, tasks
from .summary import Column, PointSummary, summaries_for

MAX_N = 100_000_000


@dataclass
class Sweep:
    grid: Grid
    n: int
    seed: int
    chunk: int = CHUNK
    summaries: list[PointSummary] = field(default_factory=list)

    def __post_init__(self) -> None:
        if not 1 <= self.n <= MAX_N:
            raise InputError(f"-n: {self.n} is outside 1 .. {MAX_N} pitches per grid point")
        if self.seed < 0:
            raise InputError(f"--seed: must be a non-negative integer, got {self.seed}")
        if self.chunk < 1:
            raise InputError(f"--chunk: must be at least 1, got {self.chunk}")
        self.summaries = self.summaries or summaries_for(self.grid.base)

    @property
    def columns(self) -> list[Column]:
        cols = []
        for ax in self.grid.axes:
            cols.append(Column(ax.key, "str" if ax.names else "float", ax.si_unit, f"swept: {ax.key} (SI)"))
            if ax.has_own_unit:
                cols.append(Column(ax.label, "float", ax.unit, f"swept: {ax.key} in the unit it was given in"))
        cols.append(Column("n", "int", "", "realisations at this grid point"))
        return cols + [c for s in self.summaries for c in s.columns]

    def spec(self) -> dict[str, Any]:
        """What the output depends on (the checkpoint's identity)."""
        return {
            "pitch": repr(self.grid.base),
            "axes": [(a.key, a.values, a.shown, a.unit) for a in self.grid.axes],
            "n": self.n, "seed": self.seed, "chunk": self.chunk,
            "columns": [c.name for c in self.columns],
        }  # fmt: skip

    @property
    def pitches(self) -> int:
        return len(self.grid) * self.n

    def lead(self, i: int) -> list:
        """A row's first cells: the grid values (SI, then as given), n."""
        out = []
        for ax, si, shown in zip(self.grid.axes, self.grid.values(i), self.grid.shown(i), strict=True):
            out.append(si)
            if ax.has_own_unit:
                out.append(shown)
        return [*out, self.n]


class _Now:
    """The in-process executor's 'future': runs when its result is asked for, in plan order."""

    def __init__(self, fn: Callable, args: tuple):
        self.fn, self.args = fn, args

    def result(self) -> Any:
        return self.fn(*self.args)

    def cancel(self) -> bool:
        return True


def rows(sweep: Sweep, ex: Executors, first: int = 0, on_task: Callable[[Task], None] | None = None
         ) -> Iterator[tuple[int, list]]:  # fmt: skip
    """(point, row) for every grid point from ``first`` on, in grid order."""
    summaries = tuple(sweep.summaries)
    plan = tasks(first, len(sweep.grid), sweep.n, sweep.chunk, any(s.has_point_task for s in summaries))
    window = max(2, 2 * ex.slots + 2)
    pitches: dict[int, Pitch] = {}  # the points with tasks in flight
    pending: deque = deque()
    totals: list[Any] = [None] * len(summaries)
    extra: tuple | None = None  # the head point's point-task result

    def submit(task: Task) -> None:
        if task.point not in pitches:
            pitches[task.point] = sweep.grid.pitch(task.point)
        p = pitches[task.point]
        fn, args = ((chunk_task, (p, task.size, sweep.seed, task.point, task.chunk, summaries)) if task.chunk >= 0
                    else (point_task, (p, summaries)))  # fmt: skip
        pending.append((task, _Now(fn, args) if ex.executor is None else ex.executor.submit(fn, *args)))

    def consume() -> tuple[int, list] | None:
        nonlocal extra
        task, future = pending.popleft()
        result = future.result()
        if task.chunk >= 0:
            for j, s in enumerate(summaries):
                totals[j] = s.merge(totals[j], result[j])
        else:
            extra = result
        if on_task:
            on_task(task)
        if not task.last:
            return None
        p, got = pitches.pop(task.point), extra or (None,) * len(summaries)
        values: dict[str, Any] = {}
        for j, s in enumerate(summaries):
            values.update(s.values(p, totals[j], got[j]))
            totals[j] = None
        extra = None
        return task.point, sweep.lead(task.point) + [_plain(values[c.name]) for s in summaries for c in s.columns]

    try:
        for task in plan:
            submit(task)
            while len(pending) >= window:
                if (done := consume()) is not None:
                    yield done
        while pending:
            if (done := consume()) is not None:
                yield done
    except BrokenProcessPool:  # from result() or from submit(): a worker died
        raise broken("the sweep") from None
    finally:
        for _, f in pending:
            f.cancel()


def _plain(x: Any) -> Any:
    if isinstance(x, (np.floating, float)):
        return float(x)
    if isinstance(x, (np.integer, int)) and not isinstance(x, bool):
        return int(x)
    return x


def warm_up(sweep: Sweep) -> None:
    """Compile (or load) each force law's kernel here first: forked workers start with it, the
    others load it from the kernel cache instead of compiling it at once."""
    first = (0,) * len(sweep.grid.axes)
    probes = [first]
    for j, ax in enumerate(sweep.grid.axes):
        if (ax.section, ax.field) == ("model", "name"):
            probes += [first[:j] + (k,) + first[j + 1 :] for k in range(1, len(ax))]
    for idx in probes:
        run_chunk(sweep.grid.pitch_at(idx), 1, np.random.SeedSequence(0))


@dataclass
class Report:
    points: int
    pitches: int  # run now (resumed ones not counted)
    resumed: int  # points taken from the checkpoint
    seconds: float
    executor: str
    out: Path
    plot_data: dict[str, list] | None = None

    @property
    def rate(self) -> float:
        return self.pitches / self.seconds if self.seconds > 0 else math.nan


def write(sweep: Sweep, out: str | Path, executor: str | Executor = "processes", workers: int | None = None,
          scheduler: str | None = None, dashboard: bool = False, resume: bool = False,
          progress: bool | None = None, plot_columns: tuple[str, ...] = ()) -> Report:  # fmt: skip
    """Run the sweep into ``out`` (.csv or .parquet), checkpointing finished points beside it.
    ``executor``: "processes", "dask" (with ``workers``, or ``scheduler`` for an existing
    cluster), or any ``concurrent.futures.Executor`` (left open)."""
    from tqdm import tqdm

    out = Path(out)
    suffix = check_format(out)
    check_writable(out)
    cp = Checkpoint(out, sweep.spec())
    done = _open_checkpoint(cp, resume, len(sweep.grid))
    plot = {c: [] for c in plot_columns} if plot_columns else None
    names = [c.name for c in sweep.columns]
    where = {c: names.index(c) for c in plot_columns}
    progress = sys.stderr.isatty() if progress is None else progress
    t0 = time.perf_counter()
    description = "checkpoint"
    try:
        with atomic_path(out) as tmp:
            table = open_table(tmp, sweep.columns, suffix)
            try:
                for row in done:
                    table.write(row)
                    for c in plot_columns:
                        plot[c].append(row[where[c]])
                if len(done) < len(sweep.grid):
                    warm_up(sweep)
                    remaining = len(sweep.grid) - len(done)
                    with open_executor(executor, workers, scheduler, dashboard, remaining * -(-sweep.n // sweep.chunk)) as ex, \
                         tqdm(total=sweep.pitches, initial=len(done) * sweep.n, unit="pitch", unit_scale=True,
                              disable=not progress, file=sys.stderr, dynamic_ncols=True) as bar:  # fmt: skip
                        description = ex.description
                        t0 = time.perf_counter()
                        points = len(done)

                        def tick(task: Task) -> None:
                            nonlocal points
                            bar.update(task.size)
                            if task.last:
                                points += 1
                                bar.set_postfix_str(f"points {points}/{len(sweep.grid)}", refresh=False)

                        bar.set_postfix_str(f"points {points}/{len(sweep.grid)}", refresh=False)
                        for _, row in rows(sweep, ex, len(done), tick):
                            table.write(row)
                            cp.add(row)
                            for c in plot_columns:
                                plot[c].append(row[where[c]])
                        t1 = time.perf_counter()  # the last row: shutting the workers down is not counted
            finally:
                table.close()
        seconds = (t1 if len(done) < len(sweep.grid) else time.perf_counter()) - t0
        cp.remove()
    except BaseException:
        if cp.points == 0:  # opened, and nothing finished: nothing worth keeping
            cp.remove()
        raise
    finally:
        cp.close()
    return Report(len(sweep.grid), (len(sweep.grid) - len(done)) * sweep.n, len(done), seconds, description, out, plot)


def _open_checkpoint(cp: Checkpoint, resume: bool, points: int) -> list[list]:
    """The finished rows to replay (with --resume), the checkpoint ready for the next ones."""
    if resume:
        done = cp.resume()
        if len(done) > points:
            raise InputError(f"--resume: {cp.path} holds more points than the grid has; delete it to start over")
        return done
    held, ours = cp.on_disk()
    if held:
        if ours:
            raise InputError(f"{cp.path} holds {held} finished points of this sweep: add --resume to go on from "
                             "there, or delete it to start over")  # fmt: skip
        print(f"ballthrow: replacing {cp.path} (another sweep's checkpoint)", file=sys.stderr)
    cp.start()
    return []
