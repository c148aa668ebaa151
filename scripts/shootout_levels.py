"""How often each level's keeper saves, over a fixed grid of kicks: 7 aims across the goal mouth
(3.3 m either side of the middle, 1.1 m apart) x 3 heights (0.4, 1.2, 2.0 m) x two spins (none;
2 rev/s of topspin with 6 of curl), at 100 km/h, one seed per kick (the same on every level). The
figures in the README and docs/web.md come from it; ballthrow.game.penalty.SAVE_TARGET is each level's stated save share,
and the script says whether each level is within ``TOLERANCE`` of it (exit 1 if not).

    python scripts/shootout_levels.py               # a few minutes on 2 busy cores
    python scripts/shootout_levels.py --workers 2 --levels normal
"""

from __future__ import annotations

import argparse
import collections
import itertools
import os
import sys
from concurrent.futures import ProcessPoolExecutor

os.environ.setdefault("MUJOCO_GL", "egl")

XS = (-3.3, -2.2, -1.1, 0.0, 1.1, 2.2, 3.3)
ZS = (2.0, 1.2, 0.4)
SPINS = ((0.0, 0.0), (2.0, 6.0))
SPEED = 100 / 3.6
GRID = list(itertools.product(XS, ZS, SPINS))
TOLERANCE = 0.06  # +- this share of the grid (2.5 kicks of 42)


def one(args: tuple) -> tuple:
    import numpy as np

    from ballthrow.game.penalty import Shot, play

    level, i, (x, z, (top, side)) = args
    r = play(Shot(x, z, SPEED, top, side), level, np.random.SeedSequence(1000 + i))
    return level, x, z, r["outcome"], bool(r["scored"])


def measure(levels: list[str], workers: int) -> dict[str, dict]:
    jobs = [(level, i, kick) for level in levels for i, kick in enumerate(GRID)]
    with ProcessPoolExecutor(workers) as pool:
        rows = list(pool.map(one, jobs, chunksize=3))
    out = {}
    for level in levels:
        mine = [r for r in rows if r[0] == level]
        outcomes = collections.Counter(r[3] for r in mine)
        by_aim = collections.defaultdict(list)
        for _, x, z, outcome, _scored in mine:
            by_aim[(x, z)].append(outcome == "saved")
        out[level] = {"n": len(mine), "saved": outcomes["saved"], "goals": sum(r[4] for r in mine),
                      "outcomes": dict(outcomes), "by_aim": by_aim}  # fmt: skip
    return out


def main() -> int:
    from ballthrow.game.penalty import LEVELS
    from ballthrow.game.penalty import SAVE_TARGET as TARGET

    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--levels", nargs="*", default=list(LEVELS), choices=list(LEVELS))
    ap.add_argument("--workers", type=int, default=2)
    args = ap.parse_args()
    ok = True
    for level, m in measure(args.levels, args.workers).items():
        share, want = m["saved"] / m["n"], TARGET[level]
        met = abs(share - want) <= TOLERANCE
        ok &= met
        print(f"{level}: the keeper saves {m['saved']}/{m['n']} ({100 * share:.0f}%; target {100 * want:.0f}% "
              f"+- {100 * TOLERANCE:.0f}: {'met' if met else 'NOT met'}); {m['goals']}/{m['n']} scored; {m['outcomes']}")
        print("   saved, as the kicker sees the goal (rows: 2.0, 1.2, 0.4 m; columns: his left to his right):")
        for z in ZS:
            print("   " + " ".join(f"{sum(m['by_aim'][(x, z)])}/{len(m['by_aim'][(x, z)])}" for x in reversed(XS)))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
