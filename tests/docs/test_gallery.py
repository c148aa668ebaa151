"""The gallery (scripts/gallery.py's GALLERY, docs/gallery.md written from it): every picture of
renders/showcase/ is in it and exists, the page is current, and every command parses: a
``ballthrow`` one through ballthrow's own parser (what the command would run with), a script's
through the script's file and flags. Running them all is scripts/gallery.py's job (tens of minutes)."""

import contextlib
import io
import shlex
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import gallery  # noqa: E402

COMMANDS = sorted({c for e in gallery.GALLERY for c in e.commands})


def test_every_showcase_picture_is_in_the_gallery_and_exists():
    listed = [e.image for e in gallery.GALLERY]
    assert len(listed) == len(set(listed))
    assert sorted(listed) == sorted(p.name for p in (ROOT / "renders/showcase").glob("*.png"))
    for e in gallery.GALLERY:
        assert e.path.stat().st_size > 10_000, e.image


def test_the_page_is_written_from_the_list():
    assert (ROOT / "docs/gallery.md").read_text() == gallery.page(), "run: python scripts/gallery.py --page"


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_parses(command):
    words = gallery.ballthrow_words(command)
    if words is None:  # python scripts/X.py --flag ...: the script exists and takes those flags
        script, *args = shlex.split(command)[1:]
        source = (ROOT / script).read_text()
        for flag in (a for a in args if a.startswith("--")):
            assert f'"{flag}"' in source, f"{script} has no {flag}"
        return
    from ballthrow.cli import app

    with contextlib.redirect_stderr(io.StringIO()) as err:
        try:
            args = app.build_parser(words).parse_args(words)
        except SystemExit:
            pytest.fail(f"{command!r} does not parse: {err.getvalue()}")
    assert args.command == words[0] and callable(args.func)


def test_stills_come_from_videos_their_commands_write():
    for e in gallery.GALLERY:
        if e.at is not None:
            assert shlex.split(e.commands[-1])[-1].endswith(".mp4") and "render" in e.commands[-1]
