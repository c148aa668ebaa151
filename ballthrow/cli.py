"""The ``ballthrow`` command line. Every user error is one line on stderr and exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence

from . import report
from .errors import BallthrowError, InputError, RenderError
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


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT such as 1280x720, got {text!r}") from None
    return w, h


def _setup_render(p: argparse.ArgumentParser) -> None:
    add_pitch_args(p)
    p.add_argument("--camera", action="append", default=[], metavar="NAME",
                   help="camera (repeatable): field: catcher, side, pitcher, overhead, ball_track; free: overview")  # fmt: skip
    p.add_argument("--layout", default="separate", help="several cameras: separate (one file each) or side-by-side")
    p.add_argument("--out", default=None, metavar="FILE.mp4", help="output (default renders/<pitch>.mp4)")
    p.add_argument("--fps", type=int, default=60)
    p.add_argument(
        "--slowmo", type=float, default=None, help="slow motion factor (default 8 in the field, 1 in free space)"
    )
    p.add_argument("--size", type=_size, default=(1280, 720), metavar="WxH")
    p.add_argument("--trail", action=argparse.BooleanOptionalAction, default=True, help="draw the path so far")
    p.add_argument("--hud", action=argparse.BooleanOptionalAction, default=True, help="draw the overlay")
    p.add_argument("--quality", default="high", help="draft (no shadows/reflections, fast) or high")
    p.add_argument("--hold", type=float, default=1.0, help="seconds to hold the last frame")


def _render(args: argparse.Namespace) -> tuple[object, list]:
    from .movement import attach
    from .render import RenderOptions, render_pitch
    from .simulate import simulate

    pitch = pitch_from(args)
    options = RenderOptions(
        cameras=tuple(args.camera), fps=args.fps, slowmo=args.slowmo, size=args.size, trail=args.trail,
        quality=args.quality, layout=args.layout, hud=args.hud, hold=args.hold,
    ).validated()  # fmt: skip
    out = args.out or f"renders/{pitch.name}.mp4"
    traj = simulate(pitch)
    attach(traj)
    return traj, render_pitch(pitch, out, options, traj=traj)


@command("render", _setup_render)
def cmd_render(args: argparse.Namespace) -> int:
    """Simulate a pitch and render it offscreen to MP4."""
    traj, paths = _render(args)
    for path in paths:
        print(f"wrote {path}")
    print(report.text(traj))
    return 0


@command("demo", _setup_render)
def cmd_demo(args: argparse.Namespace) -> int:
    """Render the default pitch (or the one given) to renders/ and print where and the call."""
    traj, paths = _render(args)
    print(report.text(traj))
    for path in paths:
        print(f"video: {path}")
    if traj.call is not None:
        print(f"call: {(traj.call.call or 'none').upper()} ({traj.call.reason})")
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


def _setup_ensemble(p: argparse.ArgumentParser) -> None:
    add_pitch_args(p)
    p.add_argument("-n", type=int, required=True, help="number of realisations")
    p.add_argument("--seed", type=int, default=None, help="seed of all randomness (default: the pitch's sim.seed)")
    p.add_argument(
        "--csv", metavar="OUT.csv", help="one row per realisation (SI; empty plate fields if it never crossed)"
    )
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--plot", metavar="DIR", help="write the zone chart with the crossings and covariance ellipses")
    p.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")


@command("ensemble", _setup_ensemble)
def cmd_ensemble(args: argparse.Namespace) -> int:
    """Run N stochastic realisations of a pitch at once; summarise where they cross the plate."""
    import csv
    import math
    import time
    from contextlib import nullcontext

    from . import ensemble
    from .outputs import atomic_text, check_writable

    pitch = pitch_from(args)
    if not 1 <= args.n <= 100_000_000:
        raise InputError(f"-n: {args.n} is outside 1 .. 100000000")
    if args.seed is not None and args.seed < 0:
        raise InputError(f"--seed: must be a non-negative integer, got {args.seed}")
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers: must be at least 1, got {args.workers}")
    if pitch.sim.integrator not in ("RK4", "Euler"):
        raise InputError(f"sim.integrator: the ensemble engine runs RK4 or Euler, not {pitch.sim.integrator}")
    if args.csv:
        check_writable(args.csv)
    summary = ensemble.Summary()
    t0 = time.perf_counter()
    with atomic_text(args.csv) if args.csv else nullcontext() as f:
        writer = csv.writer(f) if f else None
        if writer:
            writer.writerow(ensemble.COLUMNS)
        for start, rows in ensemble.run(pitch, args.n, args.seed, args.workers):
            summary.add(rows)
            if writer:
                for i, row in enumerate(rows):
                    vals = ["" if math.isnan(x) else repr(float(x)) for x in row[:9]]
                    writer.writerow([start + i, *vals, ensemble.CALL_NAMES[int(row[9])]])
    seconds = time.perf_counter() - t0
    out = summary.as_dict() | {"seconds": seconds, "pitches_per_second": args.n / seconds}
    if args.plot:
        from pathlib import Path

        from .ensemble_plot import zone_chart

        out["plot"] = str(zone_chart(pitch, summary, Path(args.plot) / f"{pitch.name}-ensemble.png"))
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(report.ensemble_text(pitch, out))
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


# --- plots and the paper's section 8 -----------------------------------------------------------


def _formats(args: argparse.Namespace) -> tuple[str, ...]:
    return ("png", "svg") if args.svg else ("png",)


def _setup_plot(p: argparse.ArgumentParser) -> None:
    add_pitch_args(p)
    p.add_argument("--out", default="renders", metavar="DIR", help="directory for <pitch>-<kind>.png (default renders)")
    p.add_argument("--kind", default="all", help="time, projections, zone (field scene) or all (default)")
    p.add_argument("--svg", action="store_true", help="write SVG beside each PNG")
    p.add_argument("--dpi", type=int, default=100, help="PNG resolution (default 100)")


@command("plot", _setup_plot)
def cmd_plot(args: argparse.Namespace) -> int:
    """Plot a pitch: time curves, projections (equal scales) and the catcher's zone chart."""
    from . import plots
    from .simulate import simulate

    if not 10 <= args.dpi <= 600:
        raise InputError(f"--dpi: {args.dpi} is outside 10 .. 600")
    pitch = pitch_from(args)
    plots.kinds_for(args.kind, pitch)  # validate before simulating
    if args.kind == "zone" and pitch.scene != "field":
        raise InputError(f"--kind zone: the zone chart needs the field scene; {pitch.name!r} is in free space")
    for path in plots.plot_pitch(simulate(pitch), args.out, args.kind, _formats(args), args.dpi):
        print(f"wrote {path}")
    return 0


def _setup_paper(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", default="renders/paper", metavar="DIR", help="output directory (default renders/paper)")
    p.add_argument("--runs", type=int, default=200, help="seeded realisations per noise-spread estimate (default 200)")
    p.add_argument("--overlay", type=int, default=8, help="realisations drawn over the noiseless run (default 8)")
    p.add_argument("--svg", action="store_true", help="write SVG beside each PNG")
    p.add_argument("--dpi", type=int, default=100, help="PNG resolution (default 100)")
    p.add_argument("--video", action=argparse.BooleanOptionalAction, default=True, help="render the MP4s")
    p.add_argument("--size", type=_size, default=(960, 540), metavar="WxH", help="video size (default 960x540)")
    p.add_argument("--fps", type=int, default=30, help="video frame rate (default 30)")
    p.add_argument(
        "--slowmo",
        type=float,
        default=1.0,
        help="video slow motion factor (default 1: real time; 0.1 plays the 10 s runs in 1 s)",
    )
    p.add_argument("--quality", default="high", help="video: draft or high (default)")
    p.add_argument("--hold", type=float, default=1.0, help="seconds to hold the last frame")


@command("paper", _setup_paper)
def cmd_paper(args: argparse.Namespace) -> int:
    """Reproduce the paper's figs. 13-16: plots, videos with the trail, and report.md."""
    from pathlib import Path

    from .paper import PaperOptions, reproduce

    options = PaperOptions(
        out=Path(args.out), size=args.size, fps=args.fps, slowmo=args.slowmo, quality=args.quality, hold=args.hold,
        video=args.video, runs=args.runs, overlay=args.overlay, formats=_formats(args), dpi=args.dpi,
    )  # fmt: skip
    results = reproduce(options, log=lambda s: print(s, file=sys.stderr) if sys.stderr.isatty() else None)
    for path in results.files:
        print(f"wrote {path}")
    return 0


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


if __name__ == "__main__":
    sys.exit(main())
