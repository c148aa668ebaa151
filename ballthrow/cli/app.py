"""The ``ballthrow`` command line: the command registry, shared arguments, the entry point.
Every user error is one line on stderr and exit status 2, with no traceback.

A family of commands is one module that registers its commands with :func:`command`; the
modules are listed once, in :data:`COMMAND_MODULES`."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable, Sequence

from ..errors import BallthrowError, InputError, RenderError, RunError, Terminated
from ..pitch.loading import load_pitch
from ..workers import BrokenProcessPool, broken

EXIT_USAGE = 2

Command = Callable[[argparse.Namespace], int]
COMMANDS: dict[str, tuple[Callable[[argparse.ArgumentParser], None], Command]] = {}
COMMAND_MODULES = ("core", "video", "runs", "sweep", "paper", "design", "robots", "play", "workbench")  # ballthrow.cli.<name>, in help order


def command(name: str, setup: Callable[[argparse.ArgumentParser], None]) -> Callable[[Command], Command]:
    def register(fn: Command) -> Command:
        COMMANDS[name] = (setup, fn)
        return fn

    return register


def add_pitch_args(p: argparse.ArgumentParser, many: bool = False) -> None:
    if many:
        p.add_argument("pitch", nargs="*", default=[], metavar="PITCH",
                       help="pitch files (.toml) or preset names (default: four-seam)")  # fmt: skip
    else:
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
    name = args.pitch if not isinstance(args.pitch, list) else (args.pitch[0] if args.pitch else None)
    return load_pitch(name, args.overrides)


def check_run_args(args: argparse.Namespace, n_max: int | None = None) -> None:
    """The usual run options, each with its one-line error: -n (1 .. n_max), --seed (>= 0),
    --workers (>= 1), where the command has them."""
    n, seed, workers = getattr(args, "n", None), getattr(args, "seed", None), getattr(args, "workers", None)
    if n_max is not None and n is not None and not 1 <= n <= n_max:
        raise InputError(f"-n: {n} is outside 1 .. {n_max}")
    if seed is not None and seed < 0:
        raise InputError(f"--seed: must be a non-negative integer, got {seed}")
    if workers is not None and workers < 1:
        raise InputError(f"--workers: must be at least 1, got {workers}")


def size_arg(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT such as 1280x720, got {text!r}") from None
    return w, h


def build_parser() -> argparse.ArgumentParser:
    import importlib

    for module in COMMAND_MODULES:
        importlib.import_module(f"{__package__}.{module}")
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

    from .. import gl

    if not gl.defaulted or os.environ.get("MUJOCO_GL") != "egl" or not ctypes.util.find_library("OSMesa"):
        return None
    env = {**os.environ, "MUJOCO_GL": "osmesa"}
    args = list(sys.argv[1:] if argv is None else argv)
    return subprocess.run([sys.executable, "-m", "ballthrow", *args], env=env).returncode


EXIT_FAILED = 1  # the run could not finish for a reason outside its inputs (a dead worker, a full disk)


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    import signal
    import threading

    from .. import interrupts

    if threading.current_thread() is threading.main_thread():
        from ..physics import callback  # noqa: F401 - registers where interrupts are deferred

        interrupts.pending.clear()  # one run's interrupts (main may run more than once in a process)
        signal.signal(signal.SIGTERM, interrupts.handler(Terminated))  # unwind like Ctrl-C: no partial output
        signal.signal(signal.SIGINT, interrupts.handler(KeyboardInterrupt))
    try:
        try:
            return args.func(args)
        except Exception:
            # an interrupt raised inside C code can come out as that code's own error (matplotlib's
            # Agg renderer turns it into "ValueError: Invalid bounding box"): it is still the interrupt
            if interrupts.pending:
                raise interrupts.pending.pop() from None
            raise
    except RenderError as e:
        retried = _osmesa_retry(argv)
        if retried is not None:
            return retried
        print(f"ballthrow: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except RunError as e:
        print(f"ballthrow: error: {e}", file=sys.stderr)
        return EXIT_FAILED
    except BrokenProcessPool:  # any command's pool (the long ones name what died: workers.broken)
        print(f"ballthrow: error: {broken('the command')}", file=sys.stderr)
        return EXIT_FAILED
    except BallthrowError as e:
        print(f"ballthrow: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print("ballthrow: interrupted; no partial output was left", file=sys.stderr)
        return 130
    except Terminated:
        print("ballthrow: terminated; no partial output was left", file=sys.stderr)
        return 143
    except BrokenPipeError:  # e.g. `ballthrow simulate | head`
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except OSError as e:  # a full disk, a vanished directory: one line, and the partial file is gone
        where = f" ({e.filename})" if e.filename else ""
        print(f"ballthrow: error: {e.strerror or e}{where}; no partial output was left", file=sys.stderr)
        return EXIT_FAILED
