"""`ballthrow render` and `ballthrow demo`: pitches to MP4."""

from __future__ import annotations

import argparse

from . import report
from .cli import add_pitch_args, command, pitch_from, size_arg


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
    p.add_argument("--size", type=size_arg, default=(1280, 720), metavar="WxH")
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
