"""``ballthrow train ENV --episodes N --out policy.npz`` and ``ballthrow evaluate ENV [POLICY] -n 1000``."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from ..cli.app import command
from ..errors import InputError, UnknownNameError
from ..outputs import atomic_path, check_writable
from ..units import to_si

KINDS = ("catch", "bat", "keeper")  # ballthrow.envs.evaluate.KINDS (not imported here: `ballthrow --help` needs no gymnasium)

MAX_EPISODES = 1_000_000


def _env_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("env", help=f"the environment: {', '.join(KINDS)}")
    p.add_argument("--pitch", default=None, help="catch, bat: the pitch (preset or file; default four-seam); keeper: the kick preset")
    p.add_argument("--difficulty", default=None, help="catch, bat: calm, normal (default), windy, or pitch (the file's own scatter)")
    p.add_argument("--latency", default=None, help="the tracker's latency, e.g. '150 ms' (default: the pitch's, 20 ms; keeper 0)")
    p.add_argument("--seed", type=int, default=0, help="seed of every episode (default 0)")
    p.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")


def env_kwargs(args: argparse.Namespace) -> dict[str, Any]:
    """The env's arguments from the flags (checked by the env itself when it is made)."""
    kw: dict[str, Any] = {}
    if args.pitch is not None:
        kw["pitch"] = args.pitch
    if args.difficulty is not None:
        if args.env == "keeper":
            raise InputError("--difficulty: the keeper's kicks have no difficulty (catch and bat only)")
        kw["difficulty"] = args.difficulty
    if args.latency is not None:
        text = str(args.latency).strip()
        try:
            float(text)
            text += " s"
        except ValueError:
            pass
        kw["tracker_latency"] = to_si(text, "s", "--latency")
    return kw


def _check(args: argparse.Namespace) -> None:
    if args.env not in KINDS:
        raise UnknownNameError("env", args.env, KINDS)
    if args.seed < 0:
        raise InputError(f"--seed: must be a non-negative integer, got {args.seed}")
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers: must be at least 1, got {args.workers}")


def _setup_train(p: argparse.ArgumentParser) -> None:
    _env_args(p)
    p.add_argument("--episodes", type=int, default=1024, help="training episodes in all (default 1024)")
    p.add_argument("--popsize", type=int, default=8, help="CMA-ES candidates per generation (default 8)")
    p.add_argument("--batch", type=int, default=8, help="episodes per candidate per generation (default 8)")
    p.add_argument("--grid-batch", type=int, default=None,
                   help="catch: episodes each point of the settle x give grid plays before CMA-ES (default 48; 0: CMA-ES from the scripted policy)")  # fmt: skip
    p.add_argument("--out", required=True, help="the policy file to write (.npz); its learning curve goes beside it (.png)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")


@command("train", _setup_train)
def cmd_train(args: argparse.Namespace) -> int:
    """Train a policy for an env with CMA-ES (from the scripted one; the catcher: from a grid's best point); write it and its learning curve."""
    from .evaluate import check_count  # reason: gymnasium and cma (the 'rl' extra) only when a command runs
    from .train import plot_curve, save, train  # reason: as above

    _check(args)
    check_count("--episodes", args.episodes, MAX_EPISODES)
    check_count("--popsize", args.popsize, 256)
    check_count("--batch", args.batch, 10_000)
    out = Path(args.out)
    if out.suffix != ".npz":
        raise InputError(f"--out: {str(out)!r} must end in .npz")
    check_writable(out)
    curve = out.with_suffix(".png")
    check_writable(curve)
    kw = env_kwargs(args)
    log = (lambda s: print(s, file=sys.stderr)) if not args.json else None
    result = train(args.env, args.episodes, args.seed, kw, args.popsize, args.batch, workers=args.workers, log=log,
                   grid_batch=args.grid_batch)
    save(result, out)
    plot_curve(result, curve)
    c = result["curve"]
    shown = {"policy": str(out), "curve": str(curve), "env": args.env, "env_kwargs": kw, "seed": args.seed,
             "episodes": result["episodes"], "method": result["method"], "grid": result["grid"], "wall_time_s": result["wall_time_s"],
             "params": dict(zip(result["names"], result["params"].tolist(), strict=True)),
             "first_generation_reward": c["mean_reward"][0], "last_generation_reward": c["mean_reward"][-1]}  # fmt: skip
    if args.json:
        print(json.dumps(shown, indent=2))
        return 0
    print(f"method     {result['method']}")
    print(f"train      {args.env}: {result['episodes']} episodes in {result['wall_time_s']:.0f} s (seed {args.seed}); "
          f"candidates' mean reward {c['mean_reward'][0]:.3f} -> {c['mean_reward'][-1]:.3f}")  # fmt: skip
    print("params     " + ", ".join(f"{k} {v:+.3f}" for k, v in shown["params"].items()))
    print(f"wrote      {out} and {curve}")
    return 0


def _setup_evaluate(p: argparse.ArgumentParser) -> None:
    _env_args(p)
    p.add_argument("policy", nargs="?", default=None, help="a policy file from `ballthrow train` (default: the scripted policy)")
    p.add_argument("-n", type=int, default=1000, help="episodes (default 1000)")
    p.add_argument("--first", type=int, default=0,
                   help="index of the first episode (default 0): -n 250 --first 250 plays episodes 250..499 of the seed, "
                        "so a long evaluation can run in pieces")  # fmt: skip
    p.add_argument("--engine-baseline", action="store_true",
                   help="keeper: also play each kick against the engine's own reading keeper (true state)")  # fmt: skip
    p.add_argument("--rows", default=None,
                   help="also write every episode's row (its index, reward and the env's info) to this JSON file, for paired comparisons")  # fmt: skip
    p.add_argument("--json", action="store_true", help="print the summary as JSON")


@command("evaluate", _setup_evaluate)
def cmd_evaluate(args: argparse.Namespace) -> int:
    """Play N seeded episodes of an env with a trained policy (or the scripted one); report its success."""
    from tqdm import tqdm

    from .evaluate import check_count, episodes, headline, summary  # reason: as in train (the 'rl' extra)
    from .train import load  # reason: as above

    _check(args)
    check_count("-n", args.n, MAX_EPISODES)
    if not 0 <= args.first <= MAX_EPISODES:
        raise InputError(f"--first: {args.first} is outside 0 .. {MAX_EPISODES}")
    if args.engine_baseline and args.env != "keeper":
        raise InputError("--engine-baseline: only the keeper env has an engine baseline")
    params, kw, source = None, env_kwargs(args), "scripted"
    if args.policy is not None:
        trained = load(args.policy, args.env)
        params, source = trained["params"], args.policy
        kw = {**trained["env_kwargs"], **kw}  # the env it was trained in, unless a flag says otherwise
    if args.rows is not None:
        check_writable(args.rows)
    t0 = time.perf_counter()
    with tqdm(total=args.n, unit="episode", disable=not sys.stderr.isatty(), file=sys.stderr) as bar:
        rows = episodes(args.env, params, args.n, args.seed, kw, args.workers, args.engine_baseline, progress=bar.update,
                        start=args.first)
    s = summary(args.env, rows) | {"policy": source, "env_kwargs": kw, "seed": args.seed, "first": args.first,
                                   "seconds": time.perf_counter() - t0}
    if args.rows is not None:
        with atomic_path(args.rows) as tmp:
            Path(tmp).write_text(json.dumps({"summary": s, "rows": rows}, indent=1))
    if args.json:
        print(json.dumps(s, indent=2))
        return 0
    print(f"evaluate   {args.env} ({source}; {json.dumps(kw) if kw else 'defaults'}; seed {args.seed}): {headline(s)}")
    print(f"in         {s['seconds']:.1f} s")
    return 0
