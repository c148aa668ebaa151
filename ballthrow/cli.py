"""The ``ballthrow`` command line. Every user error is one line on stderr and exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence

from . import report
from .errors import BallthrowError, RenderError
from .loading import load_pitch, preset_names, read_raw, schema

EXIT_USAGE = 2

Command = Callable[[argparse.Namespace], int]
COMMANDS: dict[str, tuple[Callable[[argparse.ArgumentParser], None], Command]] = {}


def command(name: str, setup: Callable[[argparse.ArgumentParser], None]) -> Callable[[Command], Command]:
    def register(fn: Command) -> Command:
        COMMANDS[name] = (setup, fn)
        return fn

    return register


def add_pitch_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("pitch", nargs="?", default=None, help="pitch file (.toml) or preset name (default: four-seam)")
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


def size_arg(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT such as 1280x720, got {text!r}") from None
    return w, h


def _setup_simulate(p: argparse.ArgumentParser) -> None:
    add_pitch_args(p)
    p.add_argument("--csv", metavar="OUT.csv", help="write one row per step: t,x,y,z,vx,vy,vz,wx,wy,wz (SI)")
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of the table")


@command("simulate", _setup_simulate)
def cmd_simulate(args: argparse.Namespace) -> int:
    """Simulate one pitch: summary table (or --json), per-step CSV."""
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
        print(json.dumps(traj.summary(), indent=2))
    else:
        print(report.text(traj))
        if args.csv:
            print(f"wrote {args.csv} ({len(traj)} rows)")
    return 0


def _setup_presets(p: argparse.ArgumentParser) -> None:
    p.add_argument("--schema", action="store_true", help="list every pitch-file key with its unit and default")
    p.add_argument("--show", metavar="NAME", help="print one preset's TOML")


@command("presets", _setup_presets)
def cmd_presets(args: argparse.Namespace) -> int:
    """List the built-in pitches, one preset's TOML, or every pitch-file key."""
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


# --- plots and the paper's section 8 -----------------------------------------------------------


# the other commands register themselves on import
from . import cli_paper, cli_runs, cli_video  # noqa: E402, F401


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="ballthrow", description="Thrown-ball simulator on MuJoCo.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (setup, fn) in COMMANDS.items():
        p = sub.add_parser(name, help=(fn.__doc__ or "").strip().splitlines()[0] if fn.__doc__ else None)
        setup(p)
        p.set_defaults(func=fn)
    return parser


def _osmesa_retry(argv: Sequence[str] | None) -> int | None:
    """EGL failed and the user did not choose a backend: run again with OSMesa if it exists."""
    import ctypes.util
    import os
    import subprocess

    from . import gl

    if not gl.defaulted or os.environ.get("MUJOCO_GL") != "egl" or not ctypes.util.find_library("OSMesa"):
        return None
    env = {**os.environ, "MUJOCO_GL": "osmesa"}
    args = list(sys.argv[1:] if argv is None else argv)
    return subprocess.run([sys.executable, "-m", "ballthrow.cli", *args], env=env).returncode


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except RenderError as e:
        retried = _osmesa_retry(argv)
        if retried is not None:
            return retried
        print(f"ballthrow: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except BallthrowError as e:
        print(f"ballthrow: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("ballthrow: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `ballthrow simulate | head`
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":  # `python -m ballthrow.cli`: run the imported module, where commands registered
    from ballthrow.cli import main as _main

    sys.exit(_main())
