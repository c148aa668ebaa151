"""The ``ballthrow`` command line: the command registry, shared arguments, the entry point.
Every user error is one line on stderr and exit status 2, with no traceback.

A family of commands is one module that registers its commands with :func:`command`: the core's
are listed in :data:`CORE_COMMANDS` (command -> module), a sport's or app's in its plugin
(``Plugin.commands``, :mod:`ballthrow.plugins`). A run imports only the module of the command it
runs, so a command module imports what it needs at its top (``ballthrow --help`` imports them all)."""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Callable, Sequence

from .. import gl, interrupts, plugins
from ..errors import BallthrowError, InputError, RenderError, RunError, Terminated
from ..pitch.loading import load_pitch
from ..workers import BrokenProcessPool, broken

EXIT_USAGE = 2

Command = Callable[[argparse.Namespace], int]
COMMANDS: dict[str, tuple[Callable[[argparse.ArgumentParser], None], Command]] = {}
# the core's commands -> their modules, in help order; the plugins' follow (Plugin.commands)
CORE_COMMANDS = {
    "simulate": "ballthrow.cli.core", "presets": "ballthrow.cli.core", "render": "ballthrow.cli.video",
    "demo": "ballthrow.cli.video", "plot": "ballthrow.cli.plot", "ensemble": "ballthrow.cli.runs",
    "sweep": "ballthrow.cli.sweep",
}  # fmt: skip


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


def add_server_args(p: argparse.ArgumentParser) -> None:
    """The web server's options (every command that serves pages takes them)."""
    p.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1; anything else warns)")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--no-browser", dest="browser", action="store_false", help="do not open a browser")
    p.add_argument("--db", default=None, metavar="FILE|URL",
                   help="the database of the games in play and the high scores: a SQLite file (default: "
                        "scores.sqlite3 in the user's data directory) or a postgresql://user@host/dbname URL")  # fmt: skip
    p.add_argument("--processes", type=int, default=1, metavar="N",
                   help="web processes serving the same database (default 1)")  # fmt: skip
    p.add_argument("--workers", type=int, default=None,
                   help="physics processes per web process (default: the cores shared among the web processes)")
    p.add_argument("--rate-limit", type=float, default=None, metavar="N",
                   help="API writes per second per client address (default 50; 0: no limit)")  # fmt: skip


def check_server_args(args: argparse.Namespace) -> None:
    """The server options' ranges (every command that serves pages takes the same ones)."""
    if args.workers is not None and not 1 <= args.workers <= 64:
        raise InputError(f"--workers {args.workers}: must be 1 .. 64")
    if not 1 <= args.processes <= 64:
        raise InputError(f"--processes {args.processes}: must be 1 .. 64")
    if args.rate_limit is not None and not 0 <= args.rate_limit <= 100_000:
        raise InputError(f"--rate-limit {args.rate_limit:g}: must be 0 .. 100000")


def image_formats(args: argparse.Namespace) -> tuple[str, ...]:
    """--svg: SVG beside each PNG."""
    return ("png", "svg") if args.svg else ("png",)


def size_arg(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT such as 1280x720, got {text!r}") from None
    return w, h


def command_table() -> dict[str, str]:
    """Every command -> the module that defines it: the core's, then each plugin's."""
    table = dict(CORE_COMMANDS)
    for plugin in plugins.plugins():
        for name, module in plugin.commands.items():
            if name in table:
                raise plugins.PluginError(f"plugin {plugin.name!r}: command {name!r} is already {table[name]}'s")
            table[name] = module
    return table


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """The parser; for a run of one command (``argv``'s first word) only that command's module is
    imported, the others stand in by name."""
    table = command_table()
    words = list(sys.argv[1:] if argv is None else argv)
    chosen = words[0] if words and words[0] in table else None
    for module in dict.fromkeys([table[chosen]] if chosen else table.values()):
        importlib.import_module(module)
    parser = argparse.ArgumentParser(prog="ballthrow", description="Thrown-ball simulator on MuJoCo.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in table:
        if name not in COMMANDS:  # another command's, not imported for this run
            sub.add_parser(name)
            continue
        setup, fn = COMMANDS[name]
        p = sub.add_parser(name, help=(fn.__doc__ or "").strip().splitlines()[0] if fn.__doc__ else None)
        setup(p)
        p.set_defaults(func=fn)
    return parser


def _osmesa_retry(argv: Sequence[str] | None) -> int | None:
    """EGL failed and the user did not choose a backend: run again with OSMesa if it exists."""
    import ctypes.util
    import os
    import subprocess


    if not gl.defaulted or os.environ.get("MUJOCO_GL") != "egl" or not ctypes.util.find_library("OSMesa"):
        return None
    env = {**os.environ, "MUJOCO_GL": "osmesa"}
    args = list(sys.argv[1:] if argv is None else argv)
    return subprocess.run([sys.executable, "-m", "ballthrow", *args], env=env).returncode


EXIT_FAILED = 1  # the run could not finish for a reason outside its inputs (a dead worker, a full disk)


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser(argv).parse_args(argv)
    import signal
    import threading


    if threading.current_thread() is threading.main_thread():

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
