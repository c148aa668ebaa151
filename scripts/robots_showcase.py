"""Stills (and short draft videos) of the robots for renders/showcase/: a catch and a hit.

    python scripts/robots_showcase.py [--out renders/showcase] [--video]

The catch: the `robot-catcher` preset (a four-seamer into the catcher robot's mitt) from the mitt
camera while the ball is held. The hit: the `robot-batter` preset from the batter's-box camera just
after contact, and from the press box as the ball lands."""

from __future__ import annotations

import argparse
import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

from ballthrow.cli.robots import swing_pitch  # noqa: E402
from PIL import Image  # noqa: E402

from ballthrow import load_pitch, throw  # noqa: E402
from ballthrow.viz.render import FrameMaker, RenderOptions, render_pitch  # noqa: E402


def still(thrown, camera: str, t: float, path: Path, trail: bool = True) -> Path:
    options = RenderOptions(cameras=(camera,), size=(1280, 720), trail=trail, quality="high").validated()
    maker = FrameMaker(thrown.trajectory, camera, options, verdicts=thrown.verdicts)
    try:
        Image.fromarray(maker.frame(t)).save(path, optimize=True)
    finally:
        maker.close()
    print(f"wrote {path}")
    return path


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="renders/showcase")
    ap.add_argument("--video", action="store_true", help="also write short draft MP4s")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    catch = throw(load_pitch("robot-catcher"))
    c = catch.verdicts["catch"]
    print("catch:", c.as_dict())
    t_hold = min((c.t_caught or 0.0) + 0.12, float(catch.trajectory.t[-1]))  # the hold done: the HUD shows it
    still(catch, "mitt_cam", t_hold, out / "catch.png")

    pitch = swing_pitch(load_pitch("robot-batter"))
    hit = throw(pitch)
    s = hit.verdicts["batting"]
    print("swing:", s.as_dict())
    bat = hit.trajectory.event("bat")
    still(hit, "box_cam", bat.t + 0.010, out / "hit.png")
    still(hit, "press_box", float(hit.trajectory.t[-1]), out / "hit-flight.png")
    if args.video:
        opts = RenderOptions(cameras=("mitt_cam",), size=(960, 540), quality="draft", slowmo=8, hold=0.5)
        render_pitch(catch.pitch, out / "catch.mp4", opts, thrown=catch)
        opts = RenderOptions(cameras=("press_box",), size=(960, 540), quality="draft", slowmo=1, hold=0.5)
        render_pitch(pitch, out / "hit-flight.mp4", opts, thrown=hit)
        print("wrote the videos")



if __name__ == "__main__":
    main()
