"""The README after scripts/split_readme.py shrank it, and the script itself on a small README.

The committed README is the split one: at most 250 lines, its opening commands first, every link
and picture in it resolving. The script, run on a scratch copy with a small README of known,
merged and unknown sections, puts every section in its page with links rewritten to resolve from
there, lists a section it does not know (which gets a page under docs/more/ that the site shows
under "More"), keeps the opening and the command table, and leaves a split README alone."""

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
import split_readme  # noqa: E402

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
HEAD = """# ballthrow

Thrown balls in MuJoCo.

```sh
make demo    # set up .venv, simulate the default pitch
make test    # set up .venv with the test extras, run the tests
```
"""
SMALL = HEAD + """
## Contents

- [Commands](#commands)

## Commands

| command | what it does |
|---|---|
| `ballthrow simulate [PITCH] [--json]` | one pitch: its summary |
| `ballthrow render [PITCH] [--out F.mp4]` | MP4 video |

## Pitch files

A pitch is a TOML file; see [the bounce](#the-bounce), [its model](docs/bounce.md) and
![a catch](renders/showcase/catch.png).

### Keys

Every key has a unit.

## The bounce

The ball leaves the dirt slower than it came.

## Training robots in Gymnasium

See [the robots](docs/robots.md) and [the keys](#keys).
"""


def links(md):
    out, fenced = [], False
    for line in md.splitlines():
        if split_readme.FENCE.match(line):
            fenced = not fenced
        elif not fenced:
            out += [u for u in LINK.findall(line) if not re.match(r"^[a-z]+:", u)]
    return out


def anchors(md):
    return {split_readme.site_slug(h) for _, h in split_readme.headings(md.splitlines())}


def check_links(root, page):
    md = (root / page).read_text()
    for url in links(md):
        path, _, frag = url.partition("#")
        target = (root / page).parent / path if path else root / page
        assert target.exists(), f"{page}: {url} does not resolve"
        if frag and target.suffix == ".md" and page != "README.md":
            assert frag in anchors(target.read_text()), f"{page}: {url}: no such anchor"


def scratch(tmp_path, readme):
    (tmp_path / "docs").mkdir()
    for page in ("bounce.md", "robots.md"):
        shutil.copy(ROOT / "docs" / page, tmp_path / "docs" / page)
    (tmp_path / "README.md").write_text(readme)
    (tmp_path / "renders").symlink_to(ROOT / "renders")
    return tmp_path


def split(root):
    return subprocess.run([sys.executable, str(ROOT / "scripts/split_readme.py"), "--root", str(root)],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=True).stdout  # fmt: skip


def test_the_readme_is_split():
    readme = (ROOT / "README.md").read_text()
    assert split_readme.MARKER in readme
    assert len(readme.splitlines()) <= split_readme.MAX_README_LINES
    assert readme.index("make demo    # set up .venv") < readme.index("make test    # set up .venv") < readme.index("## Commands")
    check_links(ROOT, "README.md")
    for src, _ in (split_readme.PICTURE, *split_readme.SCREENSHOTS):
        assert f"]({src})" in readme and (ROOT / src).stat().st_size > 10_000
    for _, page in split_readme.SITE_LINKS:
        assert f"]({page})" in readme


def test_split_on_a_small_readme(tmp_path):
    root = scratch(tmp_path, SMALL)
    before_bounce = (root / "docs/bounce.md").read_text()
    out = split(root)
    readme = (root / "README.md").read_text()
    assert readme.startswith(HEAD.rstrip("\n")) and split_readme.MARKER in readme
    assert "| `ballthrow simulate` | one pitch: its summary |" in readme
    assert "| `ballthrow render` | MP4 video |" in readme
    assert "## Contents" not in readme  # regenerated, dropped
    assert "- [Pitch files](docs/guide/pitch-files.md)" in readme  # the README links to the new page
    # a new page: the section, its headings one level up, links rewritten from docs/guide/
    page = (root / "docs/guide/pitch-files.md").read_text()
    assert page.startswith("# Pitch files\n") and "\n## Keys\n" in page
    assert "(../bounce.md#in-short)" in page and "(../bounce.md)" in page and "(../../renders/showcase/catch.png)" in page
    # a merged page: under "In short", after its title, its own text kept
    bounce = (root / "docs/bounce.md").read_text()
    assert "## In short\n\nThe ball leaves the dirt slower than it came." in bounce
    assert before_bounce.split("\n", 1)[1].strip() in bounce
    # the unknown section: its own page, listed; its link to another section's heading follows it
    more = (root / "docs/more/training-robots-in-gymnasium.md").read_text()
    assert more.startswith("# Training robots in Gymnasium")
    assert "(../guide/pitch-files.md#keys)" in more
    assert "'Training robots in Gymnasium' -> docs/more/training-robots-in-gymnasium.md" in out
    for p in ("docs/guide/pitch-files.md", "docs/bounce.md", "docs/more/training-robots-in-gymnasium.md"):
        check_links(root, p)
    # a second run: nothing to do
    snapshot = {p: p.read_bytes() for p in root.rglob("*.md")}
    assert "already split" in split(root)
    assert snapshot == {p: p.read_bytes() for p in root.rglob("*.md")}


def test_a_readme_too_long_for_one_screen_or_two_is_refused(tmp_path):
    rows = "".join(f"| `ballthrow c{i}` | command {i} |\n" for i in range(300))
    small = SMALL.replace("| `ballthrow simulate", rows + "| `ballthrow simulate")
    root = scratch(tmp_path, small)
    done = subprocess.run([sys.executable, str(ROOT / "scripts/split_readme.py"), "--root", str(root)],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)  # fmt: skip
    assert done.returncode != 0 and "> 250" in done.stdout
    assert (root / "README.md").read_text() == small  # nothing written


@pytest.mark.slow
def test_an_unknown_section_shows_under_more_in_a_strict_build(tmp_path):
    pytest.importorskip("mkdocs", reason="mkdocs is not installed (pip install -e '.[docs]')")
    shutil.copytree(ROOT / "docs", tmp_path / "docs")
    for name in ("renders", "data", "examples", "ballthrow", "models", "tests", "scripts", "mkdocs.yml"):
        (tmp_path / name).symlink_to(ROOT / name)
    extra = "## Training robots in Gymnasium\n\nSee [the robots](docs/robots.md).\n"
    (tmp_path / "README.md").write_text(HEAD + "\n" + extra)
    split(tmp_path)
    env = {**os.environ, "PYTHONPATH": str(tmp_path), "NO_MKDOCS_2_WARNING": "1"}
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(tmp_path / "site")], cwd=tmp_path,
                          env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-6000:]
    assert (tmp_path / "site/more/training-robots-in-gymnasium/index.html").exists()
