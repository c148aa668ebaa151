"""Sweep throughput: pitches/s of one sweep on the process pool vs an embedded Dask cluster, in
the same run, and how the chunk size was chosen.

    python benchmarks/sweep.py            # chunk scan, then a 500-point x 20,000 = 10^7-pitch sweep on each
    python benchmarks/sweep.py --quick    # smaller sizes (a smoke run, not the figures)

1. Chunk scan: an 8-point sweep of 2^15 pitches per point on each executor for several chunk
   sizes (best of two, interleaved; the Dask workers warmed up first). Every chunk is one task: small chunks pay the per-task cost (a scene compile for the
   ground, a kernel look-up, a Dask round trip) more often; large chunks hold more rows per
   worker at once and leave workers idle while the last chunks of the sweep finish. The pick is
   the smallest chunk within 3% of the best rate on both executors.
2. The sweep: --points (rows x columns of the grid) x -n pitches with the default chunk, on
   `processes` and on `dask` (LocalCluster on 127.0.0.1), both with --workers (default: all
   cores). The rate is pitches over the time from the first task to the last row; the wall time
   also counts starting the pool or the cluster. Target: Dask's overhead <= 10%.

The pitch is the `fastball` preset (the paper's linear model in the field scene, so the umpire's
summary and each point's noiseless movement run too) with Gaussian wind, swept over the wind's
scale and the release height. The load average is printed before and after each run: the
machine is shared.
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

from ballthrow import load_pitch  # noqa: E402
from ballthrow.sweep import CHUNK, Grid, Sweep, parse_grid, write  # noqa: E402
from ballthrow.sweep.executors import open_executor  # noqa: E402

PITCH = ("fastball", ["model.noise=0.15 N"])


def axes(rows: int, cols: int) -> list:
    return [parse_grid(f"model.noise=0.05N:0.25N:{rows}"), parse_grid(f"release.position[2]=5ft:6.5ft:{cols}")]


def load() -> str:
    return "/".join(f"{x:.1f}" for x in os.getloadavg())


def table(title: str, header: tuple[str, ...], rows: list[tuple]) -> None:
    print(f"\n## {title}\n")
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for r in rows:
        print("| " + " | ".join(str(x) for x in r) + " |")
    sys.stdout.flush()


def scan(chunks: list[int], points: int, n: int, workers: int, tmp: Path) -> int:
    base = load_pitch(*PITCH)
    grid = Grid(base, axes(points // 2, 2))
    rates: dict[tuple[str, int], float] = {}
    with open_executor("dask", workers) as dask:
        write(Sweep(grid, 1000, 1, 1000), tmp / "warm.csv", dask.executor, progress=False)  # workers load the kernel
        for _ in range(2):  # best of two, interleaved: the machine is shared
            for chunk in chunks:
                for name, ex in (("processes", "processes"), ("dask", dask.executor)):
                    r = write(Sweep(grid, n, 1, chunk), tmp / f"scan-{name}-{chunk}.csv", ex, workers=workers if
                              name == "processes" else None, progress=False)  # fmt: skip
                    rates[name, chunk] = max(rates.get((name, chunk), 0.0), r.rate)
    best = {e: max(rates[e, c] for c in chunks) for e in ("processes", "dask")}
    score = {c: min(rates[e, c] / best[e] for e in best) for c in chunks}  # the worse of the two, vs its best
    table(f"Chunk scan: {len(grid)} points x {n:,} pitches, {workers} workers (pitches/s, best of 2)",
          ("chunk", "tasks", "processes", "dask", "dask vs processes", "worse of the two vs its best"),
          [(f"{c:,}", len(grid) * -(-n // c), f"{rates['processes', c]:,.0f}", f"{rates['dask', c]:,.0f}",
            f"{rates['dask', c] / rates['processes', c]:.1%}", f"{score[c]:.1%}") for c in chunks])  # fmt: skip
    pick = next((c for c in chunks if score[c] >= 0.97), max(chunks, key=score.get))
    print(f"\nsmallest chunk within 3% of the best rate on both executors: {pick:,} (default CHUNK = {CHUNK:,})")
    return pick


def sweep(rows: int, cols: int, n: int, workers: int, tmp: Path) -> None:
    base = load_pitch(*PITCH)
    grid = Grid(base, axes(rows, cols))
    s = Sweep(grid, n, 1, CHUNK)
    out = []
    files = {}
    for name in ("processes", "dask"):
        before = load()
        t0 = time.perf_counter()
        r = write(s, tmp / f"sweep-{name}.csv", name, workers=workers, progress=sys.stderr.isatty())
        wall = time.perf_counter() - t0
        files[name] = (tmp / f"sweep-{name}.csv").read_bytes()
        out.append((name, r.executor, f"{r.pitches:,}", f"{r.seconds:.1f} s", f"{r.rate:,.0f}", f"{wall:.1f} s",
                    f"{before} -> {load()}"))  # fmt: skip
        out[-1] = (*out[-1], r.rate)
    base_rate = out[0][-1]
    table(f"Sweep: {len(grid)} points x {n:,} pitches = {s.pitches:,} (chunk {CHUNK:,}, {workers} workers)",
          ("executor", "ran on", "pitches", "time", "pitches/s", "wall (with start-up)", "load avg 1/5/15 min",
           "vs processes"),
          [(*r[:-1], f"{r[-1] / base_rate:.1%}") for r in out])  # fmt: skip
    overhead = 1 - out[1][-1] / base_rate
    print(f"\nDask's overhead: {overhead:.1%} (target <= 10%); same file on both: {files['processes'] == files['dask']}")
    print(f"peak RSS of the driver: {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MiB")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--points", default="20x25", help="grid rows x columns of the big sweep (default 20x25)")
    ap.add_argument("-n", type=int, default=20_000, help="pitches per grid point of the big sweep")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--chunks", default="1024,4096,8192,16384,32768")
    ap.add_argument("--skip-scan", action="store_true")
    args = ap.parse_args()
    rows, cols = (int(x) for x in args.points.lower().split("x"))
    n, scan_n = args.n, 2**15
    if args.quick:
        rows, cols, n, scan_n = 4, 5, 5000, 2**13
    print(f"# ballthrow sweep benchmark ({os.cpu_count()} cores, load average {load()})")
    with tempfile.TemporaryDirectory() as tmp:
        if not args.skip_scan:
            scan([int(c) for c in args.chunks.split(",")], 8, scan_n, args.workers, Path(tmp))
        sweep(rows, cols, n, args.workers, Path(tmp))


if __name__ == "__main__":
    main()
