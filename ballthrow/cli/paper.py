"""`ballthrow plot` and `ballthrow paper`: the paper's figures and its reproduction."""

from __future__ import annotations

import argparse
import sys

from ..errors import InputError
from ..outputs import check_folder
from .app import add_pitch_args, command, pitch_from, size_arg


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
    from ..physics.simulate import simulate
    from ..viz import plots

    if not 10 <= args.dpi <= 600:
        raise InputError(f"--dpi: {args.dpi} is outside 10 .. 600")
    pitch = pitch_from(args)
    plots.kinds_for(args.kind, pitch)  # validate before simulating
    if args.kind == "zone" and not plots.has_zone(pitch):
        raise InputError(f"--kind zone: the zone chart needs a scene with an umpire; {pitch.name!r} is in the {pitch.scene!r} scene")
    check_folder(args.out)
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
    p.add_argument("--size", type=size_arg, default=(960, 540), metavar="WxH", help="video size (default 960x540)")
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

    from ..paper.runs import PaperOptions, reproduce

    check_folder(args.out)
    options = PaperOptions(
        out=Path(args.out), size=args.size, fps=args.fps, slowmo=args.slowmo, quality=args.quality, hold=args.hold,
        video=args.video, runs=args.runs, overlay=args.overlay, formats=_formats(args), dpi=args.dpi,
    )  # fmt: skip
    results = reproduce(options, log=lambda s: print(s, file=sys.stderr) if sys.stderr.isatty() else None)
    for path in results.files:
        print(f"wrote {path}")
    return 0
