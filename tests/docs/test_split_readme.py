"""scripts/split_readme.py on a copy of the repository's README and docs/: the README comes out at
most 250 lines with its opening commands unchanged, every section lands in a page, every relative
link and image of the moved text resolves from its new place, a section it does not know gets a
page of its own, a second run changes nothing, and the split tree still builds strictly."""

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
EXTRA = "## Training robots in Gymnasium\n\nSee [the robots](docs/robots.md) and ![a catch](renders/showcase/catch.png).\n"


def tree(tmp_path, extra=""):
    shutil.copytree(ROOT / "docs", tmp_path / "docs")
    (tmp_path / "README.md").write_text((ROOT / "README.md").read_text() + extra)
    for name in ("renders", "data", "examples", "ballthrow", "models", "tests", "scripts", "mkdocs.yml"):
        (tmp_path / name).symlink_to(ROOT / name)
    return tmp_path


def split(root):
    return subprocess.run([sys.executable, str(ROOT / "scripts/split_readme.py"), "--root", str(root)],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, check=True).stdout  # fmt: skip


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


def test_split_on_the_current_readme(tmp_path):
    root = tree(tmp_path)
    before = (ROOT / "README.md").read_text()
    head, sections = split_readme.split(before)
    out = split(root)
    readme = (root / "README.md").read_text()
    assert len(readme.splitlines()) <= split_readme.MAX_README_LINES
    # the opening is unchanged, the first two commands exactly as they were
    assert readme.startswith("\n".join(head).rstrip("\n"))
    assert "make demo    # set up .venv" in readme and "make test    # set up .venv" in readme
    assert readme.index("make demo") < readme.index("make test") < readme.index("## Commands")
    # every section in a page: its text is there
    plan = split_readme.plan(before)
    for s in sections:
        page = plan.placed[s.title]
        if not page:
            continue
        body = [ln for ln in s.lines[1:] if ln.strip() and not ln.startswith("#") and "](" not in ln]
        assert body[0].strip() in (root / page).read_text(), (s.title, page)
        assert page in out
    # links resolve from their new places, the README's too (screenshots included)
    for page in {*plan.pages, *plan.merges, "README.md"}:
        check_links(root, page)
    for src, _ in split_readme.SCREENSHOTS:
        assert (ROOT / src).exists()
    # a second run: nothing to do
    snapshot = {p: p.read_bytes() for p in (root / "docs").rglob("*.md")}
    assert "already split" in split(root)
    assert snapshot == {p: p.read_bytes() for p in (root / "docs").rglob("*.md")}


def test_an_unknown_section_gets_its_own_page_and_is_listed(tmp_path):
    root = tree(tmp_path, "\n" + EXTRA)
    out = split(root)
    page = root / "docs/more/training-robots-in-gymnasium.md"
    assert page.read_text().startswith("# Training robots in Gymnasium")
    assert "'Training robots in Gymnasium' -> docs/more/training-robots-in-gymnasium.md" in out
    check_links(root, "docs/more/training-robots-in-gymnasium.md")


@pytest.mark.slow
def test_the_split_tree_builds_strictly(tmp_path):
    pytest.importorskip("mkdocs", reason="mkdocs is not installed (pip install -e '.[docs]')")
    root = tree(tmp_path, "\n" + EXTRA)
    split(root)
    env = {**os.environ, "PYTHONPATH": str(root), "NO_MKDOCS_2_WARNING": "1"}
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(tmp_path / "site")], cwd=root,
                          env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-6000:]
    assert (tmp_path / "site/physics/model/index.html").exists()
    assert (tmp_path / "site/more/training-robots-in-gymnasium/index.html").exists()
