"""Mutation testing: apply known physics faults to a copy of the project and count the tests
that catch each one. Run on a copy, never in CI:

    python scripts/mutate.py                 # every mutation (each one runs the whole suite)
    python scripts/mutate.py --only magnus-sign-paper world-spin
    python scripts/mutate.py --list
    python scripts/mutate.py --only catch-rest-speed --tests tests/robots   # pytest on these alone

Each mutation is one exact text replacement in one file. The script copies the working tree
(tracked and untracked files, not .venv or caches) into a temporary directory, applies the
mutation, runs pytest there with that copy first on the path, and reports the failing tests. A
mutation that no test catches, or that only one test catches, is a hole in the suite. ``--tests``
narrows the run to some test files or node ids (and ``-k`` to an expression): the count is then
of those tests alone, a lower bound on the suite's."""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Mutation:
    name: str
    path: str
    old: str
    new: str
    what: str


MUTATIONS = [
    Mutation("magnus-sign-paper", "ballthrow/physics/paper_law.py",
             "-rho * vx - mu * (vy * wz - vz * wy),\n        -rho * vy - mu * (vz * wx - vx * wz),\n        -rho * vz - mu * (vx * wy - vy * wx),",
             "-rho * vx + mu * (vy * wz - vz * wy),\n        -rho * vy + mu * (vz * wx - vx * wz),\n        -rho * vz + mu * (vx * wy - vy * wx),",
             "the paper's lift -mu v x omega with the wrong sign"),
    Mutation("magnus-sign-baseball", "ballthrow/baseball/aero.py",
             "return (fx + a * cx, fy + a * cy, fz + a * cz)", "return (fx - a * cx, fy - a * cy, fz - a * cz)",
             "the baseball law's Magnus lift with the wrong sign"),
    Mutation("world-spin", "ballthrow/physics/callback.py",
             "            wx = r0 * bx + r1 * by + r2 * bz\n            wy = r3 * bx + r4 * by + r5 * bz\n            wz = r6 * bx + r7 * by + r8 * bz",
             "            wx, wy, wz = bx, by, bz",
             "the free joint's body-frame spin used as world spin in the callback"),
    Mutation("world-spin-native", "ballthrow/physics/passive_kernel.py",
             "    wx = r0 * bx + r1 * by + r2 * bz\n    wy = r3 * bx + r4 * by + r5 * bz\n    wz = r6 * bx + r7 * by + r8 * bz",
             "    wx, wy, wz = bx, by, bz",
             "the free joint's body-frame spin used as world spin in the native callback"),
    Mutation("spin-decay-sign-native", "ballthrow/physics/passive_kernel.py",
             "q[3] -= c * bx", "q[3] += c * bx", "the native callback's spin torque with the wrong sign on one axis"),
    Mutation("noise-scaling", "ballthrow/physics/laws.py",
             "return gamma / math.sqrt(timestep)", "return gamma * math.sqrt(timestep)",
             "the Wiener scaling of the random force: gamma sqrt(h) instead of gamma / sqrt(h)"),
    Mutation("spin-decay-sign", "ballthrow/physics/callback.py",
             "q[3] -= c * bx", "q[3] += c * bx", "the spin torque -nu omega with the wrong sign on one axis"),
    Mutation("restitution", "ballthrow/physics/impact.py",
             "jn = (1.0 + e) * -vn", "jn = (2.0 + e) * -vn", "a bounce with the wrong normal impulse"),
    Mutation("zone-sweep-off", "ballthrow/baseball/zone.py",
             "        if d <= radius and touch is None:", "        if False and d <= radius and touch is None:",
             "the umpire's between-step sweep turned off (only the sensor sees the zone)"),
    Mutation("catch-rest-speed", "ballthrow/robots/catch.py",
             "REST_SPEED = 1.0  #", "REST_SPEED = 100.0  #",
             "the catch judge's rest speed relative to the mitt 100 m/s instead of 1 m/s"),
    Mutation("knuckle-envelope", "ballthrow/soccer/aero.py",
             "math.log(math.sqrt(u2) / p[15]) - q * q)", "math.log(math.sqrt(u2) / p[15]) - q)",
             "the knuckle's spin envelope exp(-Sp / Sp_k) instead of exp(-(Sp / Sp_k)^2)"),
    Mutation("goal-whole-ball", "ballthrow/soccer/goal.py",
             "traj.position[:, 1] < -(r + geo.LINE_HALF_WIDTH))", "traj.position[:, 1] < -geo.LINE_HALF_WIDTH)",
             "the MuJoCo goal judge's 'wholly over the line' without the ball's radius"),
    Mutation("goal-whole-ball-engine", "ballthrow/soccer/goal_rule.py",
             "ev.final[:, 1] < -(self.radius + geo.LINE_HALF_WIDTH))", "ev.final[:, 1] < -geo.LINE_HALF_WIDTH)",
             "the ensemble goal rule's 'wholly over the line' without the ball's radius"),
    Mutation("sweep-one-stream", "ballthrow/sweep/plan.py",
             "SeedSequence(seed, spawn_key=(point, chunk))", "SeedSequence(seed, spawn_key=(point,))",
             "every chunk of a sweep point drawn from the point's first stream"),
    Mutation("keeper-reaction", "ballthrow/soccer/keeper.py",
             "return pitch.keeper.reaction_time if k is None else", "return 0.0 if k is None else",
             "the keeper's dive starting at the kick, not after its reaction time"),
    Mutation("tracker-latency", "ballthrow/robots/tracker.py",
             "t - self.latency + 1e-9", "t + 1e-9", "the catcher's tracker delivering samples without its latency"),
    Mutation("chan-merge", "ballthrow/ensemble/stats.py",
             "np.outer(delta, delta) * (self.n * nb / n)", "np.outer(delta, delta) * (nb / n)",
             "Chan's merge with the wrong weight on the between-chunk term"),
    Mutation("speed-bound", "ballthrow/pitch/schema.py",
             '"release.velocity": (0.0, 150.0, "m/s"', '"release.velocity": (0.0, 1500.0, "m/s"',
             "release speeds up to 1500 m/s accepted"),
    Mutation("rate-limit", "ballthrow/web/guard.py",
             "tokens = min(float(self.burst), tokens + (now - last) * self.rate)", "tokens = float(self.burst)",
             "the API's token bucket refilled at every request (no rate limit)"),
    Mutation("rate-limit-refill", "ballthrow/web/guard.py",
             "tokens + (now - last) * self.rate)", "tokens + (now - last) * self.rate * 10)",
             "the API's token bucket refilling ten times too fast"),
    Mutation("ball-points", "ballthrow/game/rules.py",
             '(POINTS_STRIKE if call == "strike" else 0)', "POINTS_STRIKE",
             "a ball scoring a strike's points"),
    Mutation("strike-points", "ballthrow/game/rules.py",
             "POINTS_STRIKE = 20", "POINTS_STRIKE = 10", "a strike worth 10 points instead of the documented 20"),
]


def copy_tree(dst: Path) -> None:
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard"], cwd=ROOT, capture_output=True,
                           text=True, check=True).stdout.split()  # fmt: skip
    for f in files:
        src = ROOT / f
        if src.is_file():
            (dst / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst / f)


def run(m: Mutation, python: str, tests: list[str], keyword: str | None = None) -> tuple[list[str], float]:
    with tempfile.TemporaryDirectory(prefix=f"mutant-{m.name}-") as tmp:
        work = Path(tmp)
        copy_tree(work)
        path = work / m.path
        text = path.read_text()
        if text.count(m.old) != 1:
            raise SystemExit(f"mutation {m.name}: the text to replace is not found exactly once in {m.path}")
        path.write_text(text.replace(m.old, m.new))
        env = {**os.environ, "PYTHONPATH": str(work), "BALLTHROW_CACHE_DIR": str(work / ".kernels")}
        t0 = time.perf_counter()
        r = subprocess.run([python, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-rfE", "--tb=no", *tests,
                            *(["-k", keyword] if keyword else [])],
                           cwd=work, env=env, capture_output=True, text=True)  # fmt: skip
        failed = sorted(set(re.findall(r"^(?:FAILED|ERROR) (.+?)(?: - .*)?$", r.stdout, re.M)))
        return failed, time.perf_counter() - t0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", nargs="*", help="mutation names (default: all)")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--python", default=sys.executable)
    ap.add_argument("--tests", nargs="*", default=["tests"], help="test files, folders or node ids (default: tests)")
    ap.add_argument("-k", dest="keyword", help="a pytest -k expression, to narrow the run further")
    args = ap.parse_args()
    chosen = [m for m in MUTATIONS if not args.only or m.name in args.only]
    if args.list or not chosen:
        for m in MUTATIONS:
            print(f"{m.name:<22} {m.what}")
        return 0 if chosen else 2
    print("| mutation | what | tests that catch it |\n|---|---|---|")
    weak = 0
    for m in chosen:
        failed, secs = run(m, args.python, args.tests, args.keyword)
        weak += len(failed) < 2
        shown = ", ".join(f.split("::", 1)[-1] for f in failed[:4]) + (" ..." if len(failed) > 4 else "")
        print(f"| {m.name} | {m.what} | {len(failed)} ({shown}) |", flush=True)
        print(f"<!-- {m.name}: {secs:.0f} s -->", file=sys.stderr)
    return 1 if weak else 0


if __name__ == "__main__":
    sys.exit(main())
