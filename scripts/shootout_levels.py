"""How often each level of the penalty shoot-out scores, over a fixed grid of kicks: 7 aims across
the goal mouth (3.3 m either side of the middle, 1.1 m apart) x 3 heights (0.4, 1.2, 2.0 m) x two
spins (none; 2 rev/s of topspin with 6 of curl), at 100 km/h, one seed per kick. The figures in
the README and docs/web.md come from it.

    python scripts/shootout_levels.py           # about 2 minutes on 2 busy cores
"""

from __future__ import annotations

import collections
import itertools
import os

os.environ.setdefault("MUJOCO_GL", "egl")

XS = (-3.3, -2.2, -1.1, 0.0, 1.1, 2.2, 3.3)
ZS = (2.0, 1.2, 0.4)
SPINS = ((0.0, 0.0), (2.0, 6.0))
SPEED = 100 / 3.6


def main() -> None:
    import numpy as np

    from ballthrow.game.penalty import LEVELS, Shot, play

    for level in LEVELS:
        outcomes, by_aim = collections.Counter(), collections.defaultdict(list)
        for i, (x, z, (top, side)) in enumerate(itertools.product(XS, ZS, SPINS)):
            r = play(Shot(x, z, SPEED, top, side), level, np.random.SeedSequence(1000 + i))
            outcomes[r["outcome"]] += 1
            by_aim[(x, z)].append(r["scored"])
        n = sum(outcomes.values())
        goals = sum(sum(v) for v in by_aim.values())
        print(f"{level}: {goals}/{n} scored ({100 * goals / n:.0f}%); {dict(outcomes)}")
        print("   scored, as the kicker sees the goal (rows: 2.0, 1.2, 0.4 m; columns: his left to his right):")
        for z in ZS:
            print("   " + " ".join(f"{np.mean(by_aim[(x, z)]):4.2f}" for x in reversed(XS)))


if __name__ == "__main__":
    main()
