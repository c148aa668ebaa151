"""Catch rate against the tracker's latency and noise: the plot in the README.

    python scripts/catch_rate.py [-n 40] [--seed 1] [--out renders/showcase/catch-rate.png]

Runs the `robot-catcher` preset's stochastic pitches (release scatter: 1.5 mph, 1 deg, 150 rpm)
against the catcher robot for every (latency, noise) pair of the grid, the same seed for every
cell (the same pitches), and prints a Markdown table of the catch rate of all pitches and of
those whose path crossed the zone, with 95% Wilson intervals."""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("MUJOCO_GL", "egl")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ballthrow import load_pitch  # noqa: E402
from ballthrow.outputs import atomic_path  # noqa: E402
from ballthrow.robots import trials  # noqa: E402

LATENCIES_MS = (0, 20, 50, 100, 150, 200)
NOISES_MM = (0, 5, 20, 50)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("-n", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--out", default="renders/showcase/catch-rate.png")
    args = ap.parse_args()
    rates: dict[tuple[int, int], dict] = {}
    t0 = time.perf_counter()
    for noise in NOISES_MM:
        for latency in LATENCIES_MS:
            p = load_pitch("robot-catcher", [f"robots.tracker_latency='{latency} ms'", f"robots.tracker_noise='{noise} mm'"])
            rates[latency, noise] = trials.run(p, args.n, args.seed, args.workers).as_dict()
            r = rates[latency, noise]
            print(f"latency {latency:3d} ms, noise {noise:2d} mm: {r['caught']}/{r['n']} caught, "
                  f"in zone {r['in_zone']['caught']}/{r['in_zone']['n']}  ({time.perf_counter() - t0:.0f} s)", flush=True)  # fmt: skip
    fig, ax = plt.subplots(figsize=(7.5, 4.5), dpi=120)
    for noise in NOISES_MM:
        y = [100 * rates[lat, noise]["catch_rate"] for lat in LATENCIES_MS]
        lo = [100 * rates[lat, noise]["catch_rate_95"][0] for lat in LATENCIES_MS]
        hi = [100 * rates[lat, noise]["catch_rate_95"][1] for lat in LATENCIES_MS]
        line = ax.plot(LATENCIES_MS, y, marker="o", label=f"noise {noise} mm")[0]
        ax.fill_between(LATENCIES_MS, lo, hi, color=line.get_color(), alpha=0.12)
    ax.axvline(20, color="0.6", lw=0.8, ls=":")
    ax.axhline(90, color="0.6", lw=0.8, ls="--")
    ax.set_xlabel("tracker latency (ms)")
    ax.set_ylabel("pitches caught (%)")
    ax.set_ylim(0, 102)
    ax.set_title(f"Catcher robot, 240 Hz tracker: {args.n} pitches per point (95% intervals shaded)")
    ax.legend(loc="lower left")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    with atomic_path(args.out) as tmp:
        fig.savefig(tmp, format="png")
    print(f"wrote {args.out}")
    print("\n| latency | " + " | ".join(f"{n} mm" for n in NOISES_MM) + " |")
    print("|---|" + "---|" * len(NOISES_MM))
    for lat in LATENCIES_MS:
        cells = []
        for noise in NOISES_MM:
            r = rates[lat, noise]
            z = r["in_zone"]
            cells.append(f"{100 * r['catch_rate']:.0f}% ({100 * z['catch_rate']:.0f}%)")
        print(f"| {lat} ms | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
