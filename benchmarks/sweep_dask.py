"""Where Dask's extra CPU goes in a sweep: the same sweep on the process pool and on embedded Dask
clusters set up in different ways, each one's CPU split by process and by kind.

    python benchmarks/sweep_dask.py                 # 8 points x 65,536 pitches (chunk 32,768), every set-up
    python benchmarks/sweep_dask.py --quick         # 4 points x 32,768 (a smoke run)

For each set-up, from the first task to the last row:
- the CPU (user + system, from /proc) of the driver (with Dask: the client, the scheduler and
  the nannies, which run in it) and of the workers, per million pitches;
- the workers' minor page faults per million pitches;
- the CPU the task functions themselves took, on the threads that ran them
  (``getrusage(RUSAGE_THREAD)`` inside each task): what is left of a worker's CPU is its own
  machinery (event loop, heartbeats, the statistical profiler's thread, monitors);
- the bytes each task's arguments and result take pickled (what Dask ships through the scheduler).
Then the CPU each cluster burns idle, per second, over a few seconds with nothing to do.

The set-ups: ``processes`` (the default executor); ``dask 2.7`` (LocalCluster with the nanny's
environment as Dask ships it, which sets ``MALLOC_TRIM_THRESHOLD_=65536``: that pins glibc's
mmap threshold at 128 KiB, so every array of a 32,768-pitch chunk is mmapped and unmapped afresh,
page faults and all); ``dask`` (what ``ballthrow sweep --executor dask`` starts now, see
:func:`ballthrow.sweep.executors.dask_config`); and variants with one change each: the workers'
profiler back on, Dask's own timer intervals, one worker process with two threads.
"""

from __future__ import annotations

import argparse
import contextlib
import os
import pickle
import resource
import sys
import tempfile
import time
from concurrent.futures import Executor
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np  # noqa: E402
from common import descendants, load, processes  # noqa: E402 - benchmarks/common.py, beside this script

from ballthrow import load_pitch  # noqa: E402
from ballthrow.sweep import Grid, Sweep, parse_grid, write  # noqa: E402
from ballthrow.sweep import plan as sweep_plan  # noqa: E402
from ballthrow.sweep.executors import DASK_TIMERS, dask_config, open_executor  # noqa: E402

PITCH = ("fastball", ["model.noise=0.15 N*s^(1/2)"])
SHIPPED = {"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": 65536}  # Dask's default


def tree() -> dict[str, np.ndarray]:
    """(user, system, minor faults) of this process and of its descendants, apart."""
    st = processes()
    me = os.getpid()
    kids = descendants(me, st)
    row = lambda p: np.array(st[p][1:], float)  # noqa: E731
    return {"driver": row(me), "workers": sum((row(p) for p in kids if p in st), np.zeros(3))}


def timed_chunk_task(*args):  # noqa: ANN002, ANN201
    """The sweep's chunk task, with the CPU of the thread that ran it."""
    r0 = resource.getrusage(resource.RUSAGE_THREAD)
    out = sweep_plan.chunk_task(*args)
    r1 = resource.getrusage(resource.RUSAGE_THREAD)
    return out, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


class Timing(Executor):
    """Wraps an executor: chunk tasks report their own CPU; argument and result sizes kept."""

    def __init__(self, ex):  # noqa: ANN001
        self.ex, self.task_cpu, self.arg_bytes, self.out_bytes = ex, 0.0, [], []
        self._client = getattr(ex, "_client", None)  # how many tasks run at once: the wrapped one's
        self._max_workers = getattr(ex, "_max_workers", None)

    def submit(self, fn, *args):  # noqa: ANN001, ANN002, ANN201
        if fn is not sweep_plan.chunk_task:
            return self.ex.submit(fn, *args)
        self.arg_bytes.append(len(pickle.dumps(args)))
        return _Unwrap(self, self.ex.submit(timed_chunk_task, *args))


class _Unwrap:
    def __init__(self, timing: Timing, future):  # noqa: ANN001
        self.timing, self.future = timing, future

    def result(self):  # noqa: ANN201
        out, cpu = self.future.result()
        self.timing.task_cpu += cpu
        self.timing.out_bytes.append(len(pickle.dumps(out)))
        return out

    def cancel(self) -> bool:
        return self.future.cancel()


def setups(workers: int) -> dict[str, tuple[str, dict, dict]]:
    """name -> (executor, dask config, LocalCluster keywords)."""
    now = dask_config()
    return {
        "processes": ("processes", {}, {}),
        "dask as shipped (MALLOC_TRIM_THRESHOLD_ set)": ("dask", {**now, **SHIPPED}, {}),
        "dask (ballthrow's set-up)": ("dask", now, {}),
        "dask, the profiler on": ("dask", {**now, "distributed.worker.profile.enabled": True}, {}),
        "dask, Dask's timer intervals": ("dask", {**now, **DASK_TIMERS}, {}),
        f"dask, 1 worker x {workers} threads": ("dask", now, {"n_workers": 1, "threads_per_worker": workers}),
    }


def measure(name: str, kind: str, config: dict, cluster: dict, sweep: Sweep, workers: int, tmp: Path,
            idle: float) -> dict:  # fmt: skip
    with open_executor(kind, workers, config=config, cluster=cluster) as ex:
        write(Sweep(sweep.grid, 2000, 99, 1000), tmp / "warm.csv", ex.executor, progress=False)  # kernels loaded
        timing = Timing(ex.executor)
        a, t0 = tree(), time.perf_counter()
        write(sweep, tmp / f"{name}.csv".replace(" ", "_"), timing, progress=False)  # noqa: S108
        b, wall = tree(), time.perf_counter() - t0
        time.sleep(0.5)
        c = tree()
        time.sleep(idle)
        d = tree()
    per = 1e6 / sweep.pitches
    return {
        "name": name, "where": ex.description, "wall": wall, "rate": sweep.pitches / wall,
        "driver": (b["driver"][:2] - a["driver"][:2]) * per, "workers": (b["workers"][:2] - a["workers"][:2]) * per,
        "faults": (b["workers"][2] - a["workers"][2]) * per, "task": timing.task_cpu * per,
        "arg": int(np.mean(timing.arg_bytes)), "out": int(np.mean(timing.out_bytes)),
        "idle": ((d["driver"][:2] - c["driver"][:2]).sum() + (d["workers"][:2] - c["workers"][:2]).sum()) / idle,
        "bytes": (tmp / f"{name}.csv".replace(" ", "_")).read_bytes(),
    }  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--idle", type=float, default=5.0, help="seconds of idle cluster measured")
    ap.add_argument("--only", default="", help="comma-separated set-up numbers to run (default: all)")
    args = ap.parse_args()
    points, n = (4, 2**15) if args.quick else (8, 2**16)
    base = load_pitch(*PITCH)
    grid = Grid(base, [parse_grid(f"model.noise=0.05N*s^(1/2):0.25N*s^(1/2):{points // 2}"),
                       parse_grid("release.position[2]=5ft:6.5ft:2")])  # fmt: skip
    sweep = Sweep(grid, n, 1, 2**15)
    print(f"# Dask overhead probe: {points} points x {n:,} pitches, chunk 32,768, {args.workers} workers "
          f"({os.cpu_count()} cores), load average {load()}\n")
    chosen = setups(args.workers)
    picks = [int(x) for x in args.only.split(",") if x] or range(len(chosen))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for i, (name, (kind, config, cluster)) in enumerate(chosen.items()):
            if i in picks:
                before = load()
                rows.append(measure(name, kind, config, cluster, sweep, args.workers, Path(tmp), args.idle))
                rows[-1]["load"] = f"{before} -> {load()}"
    print("| set-up | pitches/s | driver CPU s / 10^6 (user + sys) | workers CPU s / 10^6 (user + sys) | in the "
          "tasks | total vs processes | workers' minor faults / 10^6 | task args / result (pickled) | idle CPU "
          "(s/s) | load average |")  # fmt: skip
    print("|---|---|---|---|---|---|---|---|---|---|")
    ref = rows[0]["driver"].sum() + rows[0]["workers"].sum()
    for r in rows:
        total = r["driver"].sum() + r["workers"].sum()
        print(f"| {r['name']} | {r['rate']:,.0f} | {r['driver'][0]:.2f} + {r['driver'][1]:.2f} | "
              f"{r['workers'][0]:.2f} + {r['workers'][1]:.2f} | {r['task']:.2f} | {total / ref - 1:+.1%} | "
              f"{r['faults']:,.0f} | {r['arg']:,} B / {r['out']:,} B | {r['idle']:.3f} | {r['load']} |")  # fmt: skip
    same = all(r["bytes"] == rows[0]["bytes"] for r in rows)
    print(f"\nsame file on every set-up: {same}")
    sys.stdout.flush()


if __name__ == "__main__":
    with contextlib.suppress(KeyboardInterrupt):
        main()
