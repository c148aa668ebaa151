"""The ``ballthrow`` command line. Every user error is one line on stderr and exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence

from . import report
from .errors import BallthrowError, InputError
from .pitch import load_pitch, preset_names, read_raw, schema

EXIT_USAGE = 2

Command = Callable[[argparse.Namespace], int]
COMMANDS: dict[str, tuple[Callable[[argparse.ArgumentParser], None], Command]] = {}


def command(name: str, setup: Callable[[argparse.ArgumentParser], None]) -> Callable[[Command], Command]:
    def register(fn: Command) -> Command:
        COMMANDS[name] = (setup, fn)
        return fn

    return register


def add_pitch_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("pitch", nargs="?", default=None, help="pitch file (.toml) or preset name (default: fastball)")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a key, e.g. --set release.spin='[0, 20, 100] rad/s' --set sim.integrator=Euler",
    )


def pitch_from(args: argparse.Namespace):  # noqa: ANN201 - Pitch
    return load_pitch(args.pitch, args.overrides)


def _setup_simulate(p: argparse.ArgumentParser) -> None:
    add_pitch_args(p)
    p.add_argument("--csv", metavar="OUT.csv", help="write one row per step: t,x,y,z,vx,vy,vz,wx,wy,wz (SI)")
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of the table")


@command("simulate", _setup_simulate)
def cmd_simulate(args: argparse.Namespace) -> int:
    from .movement import attach
    from .outputs import check_writable
    from .simulate import simulate

    pitch = pitch_from(args)
    if args.csv:
        check_writable(args.csv)
    traj = simulate(pitch)
    attach(traj)  # release/plate speed, flight time, IVB, HB: one more run, without spin
    if args.csv:
        traj.to_csv(args.csv)
    if args.json:
        print(json.dumps(report.summary(traj), indent=2))
    else:
        print(report.text(traj))
        if args.csv:
            print(f"wrote {args.csv} ({len(traj)} rows)")
    return 0


def _setup_demo(p: argparse.ArgumentParser) -> None:
    add_pitch_args(p)


@command("demo", _setup_demo)
def cmd_demo(args: argparse.Namespace) -> int:
    """Simulate the default pitch (or the one given) and print its summary."""
    from .movement import attach
    from .simulate import simulate

    traj = simulate(pitch_from(args))
    attach(traj)
    print(report.text(traj))
    return 0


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

    from . import statcast

    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers: must be at least 1, got {args.workers}")
    if args.render < 0:
        raise InputError(f"--render: must be 0 or more, got {args.render}")
    t0 = time.perf_counter()
    summary, _ = statcast.run(args.csv, args.out, args.workers)
    print(summary.text(time.perf_counter() - t0))
    if args.out:
        print(f"wrote {args.out}")
    if args.render:
        for path in statcast.render_first(args.csv, args.render, args.render_dir):
            print(f"wrote {path}")
    return 0


def _setup_presets(p: argparse.ArgumentParser) -> None:
    p.add_argument("--schema", action="store_true", help="list every pitch-file key with its unit and default")
    p.add_argument("--show", metavar="NAME", help="print one preset's TOML")


@command("presets", _setup_presets)
def cmd_presets(args: argparse.Namespace) -> int:
    if args.schema:
        for section, keys in schema().items():
            print(f"[{section}]")
            for key, info in keys.items():
                extra = f" one of {', '.join(info['choices'])}" if "choices" in info else ""
                print(f"  {key:<16} {info['unit'] or '-':<10} default {info['default']!r:<28} {info['doc']}{extra}")
        return 0
    if args.show:
        from importlib import resources

        read_raw(args.show)  # validates the name
        print(resources.files("ballthrow.presets").joinpath(f"{args.show}.toml").read_text(encoding="utf-8"))
        return 0
    for name in preset_names():
        print(f"{name:<17} {load_pitch(name).description}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="ballthrow", description="Thrown-ball simulator on MuJoCo.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (setup, fn) in COMMANDS.items():
        p = sub.add_parser(name, help=(fn.__doc__ or "").strip().splitlines()[0] if fn.__doc__ else None)
        setup(p)
        p.set_defaults(func=fn)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except BallthrowError as e:
        print(f"ballthrow: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("ballthrow: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
