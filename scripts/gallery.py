"""The gallery: every picture in renders/showcase/, the exact command that makes it, regenerated here.

    python scripts/gallery.py                 # regenerate every picture (long: tens of minutes on 2 cores)
    python scripts/gallery.py --only NAME ... # just these (file names without .png)
    python scripts/gallery.py --page          # only rewrite docs/gallery.md from GALLERY

:data:`GALLERY` is the one list: docs/gallery.md is written from it (tests/docs checks the page is
current, every entry's commands parse with ballthrow's own parser and every picture exists).
An entry is made by ``ballthrow`` commands (the last one writes the picture, or ``copy`` names the
file it wrote), by a still of a video a ``render`` command wrote (the frame at ``at`` seconds of
the video; ``-1``: the last), or by a script of scripts/.
"""

from __future__ import annotations

import argparse
import shlex
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SHOWCASE = "renders/showcase"
PAGE = ROOT / "docs" / "gallery.md"
DUFFY = " ".join(f"renders/arsenal/danny-duffy-{t}.toml" for t in ("ff", "ch", "sl", "cu", "si"))


@dataclass(frozen=True)
class Entry:
    image: str  # the file in renders/showcase/
    caption: str
    commands: tuple[str, ...]  # shell commands, run from the repository's root, in order
    copy: str | None = None  # the file the last command wrote, copied to the picture
    at: float | None = None  # a still: the video's time (s) whose frame becomes the picture; -1: the last

    @property
    def path(self) -> Path:
        return ROOT / SHOWCASE / self.image


def still(name: str, render: str, caption: str, at: float = -1.0) -> Entry:
    return Entry(name, caption, (f"{render} --size 1280x720 --out renders/gallery/{Path(name).stem}.mp4",), at=at)


GALLERY: tuple[Entry, ...] = (
    still("four-seam-catcher.png", "ballthrow render four-seam --camera catcher",
          "The default four-seamer from the catcher's camera, with its trail and the call"),
    Entry("wild-wind-ensemble.png", "10,000 realisations of the wild-wind pitch on the umpire's zone chart",
          ("ballthrow ensemble wild-wind -n 10000 --seed 1 --plot renders/showcase",)),
    Entry("four-seam-sweep.png", "Strike probability over spin rate and spin axis (a sweep)",
          ('ballthrow sweep four-seam --set "model.noise=0.15 N*s^(1/2)" --set "scatter.direction=0.5 deg" '
           "--grid release.spin_rate=1600rpm:3000rpm:8 --grid release.spin_axis=150deg:240deg:10 "
           "-n 4000 --out renders/four-seam-sweep.csv --plot renders/showcase",)),
    Entry("paper-fig14-projections.png", "The paper's fig. 14 run, its trajectory in three projections",
          ("ballthrow plot paper-fig14 --kind projections --out renders/showcase",)),
    Entry("paper-fig16-time.png", "The paper's fig. 16 run against time",
          ("ballthrow plot paper-fig16 --kind time --out renders/showcase",)),
    Entry("duffy-movement-chart.png", "Danny Duffy's arsenal on 2020-09-03, measured and simulated, on the movement chart",
          ('ballthrow arsenal data/statcast/small_request.csv --pitcher "Danny Duffy" --out renders/arsenal',),
          copy="renders/arsenal/movement.png"),
    Entry("duffy-overlay-catcher.png", "His five pitches released together, from the catcher",
          ('ballthrow arsenal data/statcast/small_request.csv --pitcher "Danny Duffy" --out renders/arsenal',
           f"ballthrow render {DUFFY} --overlay --camera catcher --size 1280x720 --out renders/gallery/duffy-overlay.mp4"),
          at=-1.0),
    Entry("catch.png", "The catcher robot holding a four-seamer (the mitt camera)",
          ("python scripts/robots_showcase.py --out renders/showcase",)),
    Entry("hit.png", "The batter robot just after contact", ("python scripts/robots_showcase.py --out renders/showcase",)),
    Entry("hit-flight.png", "The batted ball landing, from the press box",
          ("python scripts/robots_showcase.py --out renders/showcase",)),
    Entry("catch-rate.png", "Catch rate against the tracker's latency and noise",
          ("python scripts/catch_rate.py --out renders/showcase/catch-rate.png",)),
    still("penalty-top-corner-behind.png", "ballthrow render penalty-top-corner --camera behind",
          "A penalty to the top corner, from behind the kicker"),
    still("free-kick-curl-broadcast.png", "ballthrow render free-kick-curl --camera broadcast",
          "A curled free kick over the wall, the broadcast camera"),
    Entry("penalty-top-corner-ensemble.png", "Scoring probability over aim points (100,000 kicks)",
          ("ballthrow ensemble penalty-top-corner -n 100000 --seed 1 --plot renders/showcase",)),
    Entry("penalty-top-corner-sweep.png", "Scoring probability over kick speed and aim (a sweep)",
          ('ballthrow sweep penalty-top-corner --grid release.speed=70km/h:120km/h:6 --grid "release.aim[0]=0m:4m:9" '
           "-n 2000 --out renders/penalty-sweep.csv --plot renders/showcase",)),
    Entry("penalty-shootout.png", "The penalty shoot-out in the browser, as the ball goes in",
          ("python scripts/shootout_showcase.py --out renders/showcase/penalty-shootout.png",)),
    still("cricket-inswinger-lbw.png", "ballthrow render cricket-inswinger --camera hawkeye",
          "An inswinger ruled LBW, with the tracker's predicted path"),
    still("cricket-reverse-yorker-bowled.png", "ballthrow render cricket-reverse-yorker --camera stumps",
          "A reverse-swinging yorker, bowled"),
    Entry("cricket-offbreak-ensemble.png", "P(out) over the off-break's pitching spot",
          ("ballthrow ensemble cricket-offbreak -n 4000 --seed 1 --plot renders/showcase",)),
    Entry("learn-keeper.png", "The keeper's learning curve (CMA-ES, 1,920 kicks)",
          ("ballthrow train keeper --seed 1 --episodes 1920 --batch 40 --out renders/policies/keeper.npz",),
          copy="renders/policies/keeper.png"),
    Entry("learn-bat.png", "The batter's learning curve (CMA-ES, 288 pitches)",
          ("ballthrow train bat --seed 1 --episodes 288 --popsize 6 --batch 8 --out renders/policies/bat.npz",),
          copy="renders/policies/bat.png"),
    Entry("learn-catch-150ms.png", "The catcher's learning curve at 150 ms tracker latency (a grid, then CMA-ES)",
          ('ballthrow train catch --latency "150 ms" --episodes 960 --popsize 8 --batch 16 --seed 1 --workers 2 '
           "--out renders/policies/catch-150ms.npz",),
          copy="renders/policies/catch-150ms.png"),
    Entry("workbench-fig14.png", "The workbench (the paper's BallThrow program) on fig. 14",
          ("python scripts/workbench_screenshot.py --out renders/showcase/workbench-fig14.png",)),
    Entry("pitcher-game-start.png", "The pitcher game's start screen",
          ("python scripts/docs_screenshots.py --game --out renders/showcase",)),
    Entry("pitcher-game.png", "The pitcher game: a strike knocking out a panel",
          ("python scripts/docs_screenshots.py --game --out renders/showcase",)),
    Entry("docs-home.png", "This site's home page", ("python scripts/docs_screenshots.py --out renders/showcase",)),
    Entry("docs-api.png", "This site's API reference", ("python scripts/docs_screenshots.py --out renders/showcase",)),
)


def ballthrow_words(command: str) -> list[str] | None:
    """A ``ballthrow ...`` command's arguments (None for another program)."""
    words = shlex.split(command)
    return words[1:] if words and words[0] == "ballthrow" else None


def page() -> str:
    lines = ["# Gallery", "", "<!-- written by scripts/gallery.py from its GALLERY list: edit that, then run "
             "`python scripts/gallery.py --page` -->",
             "<!-- docs-test: parse-only (tests/docs/test_gallery.py parses every command; scripts/gallery.py runs them) -->",
             "",
             "Every picture in `renders/showcase/`, with the exact commands that made it, run from the "
             "repository's root. `python scripts/gallery.py` makes them all again "
             "(`--only NAME` for some); a still is the frame of the video at the time given.", ""]  # fmt: skip
    for e in GALLERY:
        lines += [f"## {e.caption}", "", f"![{e.caption}](../{SHOWCASE}/{e.image})", "", "```sh", *e.commands, "```", ""]
        if e.copy:
            lines += [f"then `{e.copy}` is copied to `{SHOWCASE}/{e.image}`.", ""]
        if e.at is not None:
            when = "the last frame" if e.at < 0 else f"the frame at {e.at:g} s"
            lines += [f"The picture is {when} of the video.", ""]
    return "\n".join(lines).rstrip("\n") + "\n"


def frame_of(video: Path, at: float, out: Path) -> None:
    import mediapy
    from PIL import Image

    frames = mediapy.read_video(str(video))
    i = len(frames) - 1 if at < 0 else min(len(frames) - 1, int(round(at * frames.metadata.fps)))
    out.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(frames[i]).save(out, optimize=True)


def make(e: Entry, done: set[str]) -> None:
    for command in e.commands:
        if command in done:  # one run of a script makes several pictures
            continue
        words = ballthrow_words(command)
        argv = [sys.executable, "-m", "ballthrow", *words] if words is not None else [sys.executable, *shlex.split(command)[1:]]
        print(f"$ {command}", flush=True)
        subprocess.run(argv, cwd=ROOT, check=True)
        done.add(command)
    if e.copy:
        shutil.copyfile(ROOT / e.copy, e.path)
    if e.at is not None:
        video = next(w for w in reversed(shlex.split(e.commands[-1])) if w.endswith(".mp4"))
        frame_of(ROOT / video, e.at, e.path)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="+", default=None, metavar="NAME", help="just these pictures (names without .png)")
    ap.add_argument("--page", action="store_true", help="only rewrite docs/gallery.md")
    args = ap.parse_args(argv)
    PAGE.write_text(page())
    if args.page:
        return 0
    names = {e.path.stem for e in GALLERY}
    unknown = set(args.only or ()) - names
    if unknown:
        ap.error(f"--only: unknown {sorted(unknown)} (known: {', '.join(sorted(names))})")
    done: set[str] = set()
    for e in GALLERY:
        if args.only is None or e.path.stem in args.only:
            make(e, done)
    return 0


if __name__ == "__main__":
    sys.exit(main())
