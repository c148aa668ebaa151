"""Sweep throughput: pitches/s of one sweep on the process pool vs an embedded Dask cluster, in
the same run, and how the chunk size was chosen.

    python benchmarks/sweep.py            # chunk scan, then a 500-point x 20,000 = 10^7-pitch sweep on each
    python benchmarks/sweep.py --quick    # smaller sizes (a smoke run, not the figures)

Two measures of each run, both from the first task to the last row (starting and stopping the
pool or the cluster are timed apart):
- pitches per second of wall time: what a user sees, and what the target is stated in;
- CPU seconds per million pitches, summed over this process (driver, and with Dask the
  scheduler) and every worker process (from /proc): the work each executor needs. On a shared
  machine the wall rate follows the other users' load; the CPU cost barely does.

1. Chunk scan: an 8-point sweep of 2^15 pitches per point on each executor for several chunk
   sizes. Every chunk is one task. Small chunks pay the per-task cost more often: a scene
   compile for the ground's surfaces, the kernel's per-step dispatch, a Dask round trip. Large
   chunks give a point fewer tasks to spread over the workers, and leave workers idle while the
   last ones finish. A straight-line fit of CPU per pitch against 1 / chunk gives each
   executor's cost per task and per pitch; the pick is the smallest chunk whose per-task cost is
   at most 3% of its task on both.
2. The sweep: --points (rows x columns of the grid) x -n pitches with the default chunk, on
   `processes` and on `dask` (LocalCluster on 127.0.0.1), both with --workers (default: all
   cores), each executor started as `ballthrow sweep --executor ...` starts it. Target: Dask's
   overhead <= 10%.

The pitch is the `fastball` preset (the paper's linear model in the field scene, so the umpire's
summary and each point's noiseless movement run too) with Gaussian wind, swept over the wind's
scale and the release height. The load average is printed with each run: the machine is shared.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

os.environ.setdefault("MUJOCO_GL", "egl")

from common import load, table, tree_cpu  # noqa: E402 - benchmarks/common.py, beside this script

from ballthrow import load_pitch  # noqa: E402
from ballthrow.sweep import CHUNK, Grid, Sweep, parse_grid, write  # noqa: E402
from ballthrow.sweep.executors import open_executor  # noqa: E402

PITCH = ("fastball", ["model.noise=0.15 N*s^(1/2)"])


def axes(rows: int, cols: int) -> list:
    return [parse_grid(f"model.noise=0.05N*s^(1/2):0.25N*s^(1/2):{rows}"), parse_grid(f"release.position[2]=5ft:6.5ft:{cols}")]


def measured(sweep: Sweep, out: Path, ex) -> tuple[float, float, str]:  # noqa: ANN001
    """(pitches/s, CPU s per 10^6 pitches, where) of one sweep on an open executor."""
    c0 = tree_cpu()
    r = write(sweep, out, ex.executor, progress=sys.stderr.isatty())
    cpu = tree_cpu() - c0
    return r.rate, cpu / r.pitches * 1e6, ex.description


def scan(chunks: list[int], points: int, n: int, workers: int, tmp: Path) -> int:
    grid = Grid(load_pitch(*PITCH), axes(points // 2, 2))
    res: dict[tuple[str, int], tuple[float, float]] = {}
    with open_executor("processes", workers) as procs, open_executor("dask", workers) as dask:
        write(Sweep(grid, 1000, 1, 1000), tmp / "warm.csv", dask.executor, progress=False)  # workers load the kernel
        for chunk in chunks:
            for name, ex in (("processes", procs), ("dask", dask)):
                res[name, chunk] = measured(Sweep(grid, n, 1, chunk), tmp / f"scan-{name}-{chunk}.csv", ex)[:2]
    # CPU per pitch = c + a / chunk: a is the per-task cost, c the per-pitch one (least squares over the scan)
    fit = {}
    for e in ("processes", "dask"):
        x = np.array([1.0 / c for c in chunks])
        y = np.array([res[e, c][1] for c in chunks]) * 1e-6  # CPU s per pitch
        a, c0 = np.polyfit(x, y, 1)
        fit[e] = (a, c0)
    share = {c: max(a / (a + c0 * c) for a, c0 in fit.values()) for c in chunks}
    table(f"Chunk scan: {len(grid)} points x {n:,} pitches, {workers} workers, load average {load()}",
          ("chunk", "tasks", "processes: CPU s / 10^6 pitches", "dask: CPU s / 10^6 pitches",
           "per-task cost, fitted (worse of the two)", "processes: pitches/s", "dask: pitches/s"),
          [(f"{c:,}", len(grid) * -(-n // c), f"{res['processes', c][1]:.1f}", f"{res['dask', c][1]:.1f}",
            f"{share[c]:.1%}", f"{res['processes', c][0]:,.0f}", f"{res['dask', c][0]:,.0f}")
           for c in chunks])  # fmt: skip
    for e, (a, c0) in fit.items():
        print(f"\n{e}: {a * 1e3:.1f} ms CPU per task + {c0 * 1e6:.1f} us per pitch", end="")
    pick = next((c for c in chunks if share[c] <= 0.03), None)
    said = f"{pick:,}" if pick else f"none of these (the largest, {chunks[-1]:,}, is the nearest)"
    print(f"\n\nsmallest chunk whose per-task cost is at most 3% of its task on both executors: {said} "
          f"(default CHUNK = {CHUNK:,})")
    pick = pick or chunks[-1]
    return pick


def sweep(rows: int, cols: int, n: int, workers: int, tmp: Path) -> None:
    s = Sweep(Grid(load_pitch(*PITCH), axes(rows, cols)), n, 1, CHUNK)
    out, files = [], {}
    for name in ("processes", "dask"):
        before = load()
        t0 = time.perf_counter()
        with open_executor(name, workers) as ex:
            t1 = time.perf_counter()
            rate, cpu, where = measured(s, tmp / f"sweep-{name}.csv", ex)
            t2 = time.perf_counter()
        start_stop = (t1 - t0) + (time.perf_counter() - t2)
        files[name] = (tmp / f"sweep-{name}.csv").read_bytes()
        out.append((name, where, rate, cpu, start_stop, f"{before} -> {load()}"))
    p, d = out
    table(f"Sweep: {len(s.grid)} points x {n:,} pitches = {s.pitches:,} (chunk {CHUNK:,}, {workers} workers)",
          ("executor", "ran on", "pitches/s", "CPU s / 10^6 pitches", "start + stop", "load average 1/5/15 min"),
          [(e, w, f"{r:,.0f}", f"{c:.1f}", f"{t:.1f} s", ld) for e, w, r, c, t, ld in out])  # fmt: skip
    print(f"\nDask vs processes: {d[2] / p[2]:.1%} of the pitches/s (overhead {1 - d[2] / p[2]:+.1%}; target <= 10%), "
          f"{d[3] / p[3]:.1%} of the CPU per pitch (overhead {d[3] / p[3] - 1:+.1%}); "
          f"same file on both: {files['processes'] == files['dask']}")
    print(f"peak RSS of the driver: {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MiB")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--points", default="20x25", help="grid rows x columns of the big sweep (default 20x25)")
    ap.add_argument("-n", type=int, default=20_000, help="pitches per grid point of the big sweep")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--chunks", default="1024,4096,8192,16384,32768")
    ap.add_argument("--skip-scan", action="store_true")
    ap.add_argument("--skip-sweep", action="store_true")
    args = ap.parse_args()
    rows, cols = (int(x) for x in args.points.lower().split("x"))
    n, scan_n = args.n, 2**15
    if args.quick:
        rows, cols, n, scan_n = 4, 5, 5000, 2**13
    print(f"# ballthrow sweep benchmark ({os.cpu_count()} cores, load average {load()})")
    with tempfile.TemporaryDirectory() as tmp:
        if not args.skip_scan:
            scan([int(c) for c in args.chunks.split(",")], 8, scan_n, args.workers, Path(tmp))
        if not args.skip_sweep:
            sweep(rows, cols, n, args.workers, Path(tmp))


if __name__ == "__main__":
    main()
