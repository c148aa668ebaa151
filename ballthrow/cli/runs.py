"""`ballthrow statcast` and `ballthrow ensemble`: many pitches at once."""

from __future__ import annotations

import argparse
import json

from ..errors import InputError
from ..outputs import check_folder
from . import text as report
from .app import add_pitch_args, check_run_args, command, pitch_from


def _setup_statcast(p: argparse.ArgumentParser) -> None:
    p.add_argument("csv", help="a Statcast CSV as pybaseball / Baseball Savant write it")
    p.add_argument("--out", metavar="CALLS.csv", help="write one row per input pitch with our plate location and call")
    p.add_argument("--workers", type=int, default=None, help="processes to use (default: all cores)")
    p.add_argument("--render", type=int, default=0, metavar="N", help="also render the first N replayed pitches to MP4")
    p.add_argument("--render-dir", default="renders/statcast", help="where --render writes (default renders/statcast)")


@command("statcast", _setup_statcast)
def cmd_statcast(args: argparse.Namespace) -> int:
    """Replay real Statcast pitches through the field scene and the contact-sensor umpire."""
    import time

    from ..baseball import statcast

    check_run_args(args)
    if args.render < 0:
        raise InputError(f"--render: must be 0 or more, got {args.render}")
    if args.render:
        check_folder(args.render_dir, "--render-dir")
    t0 = time.perf_counter()
    summary = statcast.run(args.csv, args.out, args.workers)
    print(summary.text(time.perf_counter() - t0))
    if args.out:
        print(f"wrote {args.out}")
    if args.render:
        for path in statcast.render_first(args.csv, args.render, args.render_dir):
            print(f"wrote {path}")
    return 0


def _setup_ensemble(p: argparse.ArgumentParser) -> None:
    add_pitch_args(p)
    p.add_argument("-n", type=int, required=True, help="number of realisations")
    p.add_argument("--seed", type=int, default=None, help="seed of all randomness (default: the pitch's sim.seed)")
    p.add_argument(
        "--csv", metavar="OUT.csv", help="one row per realisation (SI; empty plate fields if it never crossed)"
    )
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--plot", metavar="DIR", help="write the judge's chart: the zone chart (umpire), the scoring heat map (goal)")
    p.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")


@command("ensemble", _setup_ensemble)
def cmd_ensemble(args: argparse.Namespace) -> int:
    """Run N stochastic realisations of a pitch at once; summarise how the scene's judge rules them."""
    import csv
    import math
    import time
    from contextlib import nullcontext

    from ..ensemble import engine as ensemble
    from ..ensemble.rules import rule_for
    from ..outputs import atomic_text, check_writable

    pitch = pitch_from(args)
    check_run_args(args, 100_000_000)
    ensemble.check_engine(pitch)
    if args.csv:
        check_writable(args.csv)
    if args.plot:
        check_folder(args.plot, "--plot")
    rule = rule_for(pitch)
    summary = ensemble.Summary(rule)
    t0 = time.perf_counter()
    with atomic_text(args.csv) if args.csv else nullcontext() as f:
        writer = csv.writer(f) if f else None
        if writer:
            writer.writerow(ensemble.columns_for(rule))
        for start, rows in ensemble.run(pitch, args.n, args.seed, args.workers):
            summary.add(rows)
            if writer:
                names = rule.extra_columns
                for i, row in enumerate(rows):
                    vals = ["" if math.isnan(x) else repr(float(x)) for x in row[:9]]
                    extra = [rule.extra_text(c, row[11 + j]) for j, c in enumerate(names)]
                    writer.writerow([start + i, *vals, rule.outcome_names.get(int(row[9]), ""), *extra])
    seconds = time.perf_counter() - t0
    out = summary.as_dict() | {"seconds": seconds, "pitches_per_second": args.n / seconds}
    if args.plot:
        path = rule.plot(pitch, summary, args.plot, n=args.n, seed=args.seed, workers=args.workers)
        if path is not None:
            out["plot"] = str(path)
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(report.ensemble_text(pitch, out))
    return 0
