"""Split README.md into the docs site's pages, and shrink the README to what a newcomer needs.

    python scripts/split_readme.py [--root DIR] [--check]

Each ``## `` section of README.md goes to the docs page :data:`PAGES` names for its title: a new
page (``new``: the section becomes the page, its headings one level up) or an existing page
(``merge``: inserted after that page's title, under ``## In short``). A section whose title is not
in the table goes to ``docs/more/<slug>.md`` and is listed in the output (the site's navigation
shows it under "More" until someone gives it a place). Relative links and images are rewritten to
resolve from their new place, and links to a moved section's anchor follow it to its page.

The README is then rewritten (at most :data:`MAX_README_LINES` lines): its opening (the title,
what it is and the first two commands, exactly as they were), one picture, the command table,
links into the site's pages, and the screenshots of the site. The script is deterministic, and
a README it already rewrote (it carries :data:`MARKER`) is left alone. ``--check`` writes nothing
and prints what it would do. The docs build (scripts/mkdocs_hooks.py) calls :func:`plan` on the
unsplit README so the site shows these pages before the split, from the same code."""

from __future__ import annotations

import argparse
import posixpath
import re
import sys
import unicodedata
from dataclasses import dataclass, field
from pathlib import Path

# README section title -> (docs page, how): "new" makes the section that page; "merge" puts it in
# an existing page (which already says the same at length); "drop" removes it (regenerated).
PAGES: dict[str, tuple[str, str]] = {
    "Contents": ("", "drop"),
    "Commands": ("docs/reference/commands.md", "new"),
    "The pitcher game": ("docs/apps/pitcher-game.md", "new"),
    "The BallThrow workbench": ("docs/apps/workbench.md", "new"),
    "Pitch files": ("docs/guide/pitch-files.md", "new"),
    "The physics": ("docs/physics/model.md", "new"),
    "The umpire and real Statcast pitches": ("docs/sports/umpire-statcast.md", "new"),
    "The bounce": ("docs/bounce.md", "merge"),
    "Video": ("docs/guide/video.md", "new"),
    "Pitch design": ("docs/pitch-design.md", "merge"),
    "Robots: catching and hitting": ("docs/robots.md", "merge"),
    "Robots that learn (Gymnasium)": ("docs/guide/envs.md", "new"),
    "Ensembles": ("docs/guide/ensembles.md", "new"),
    "Sweeps": ("docs/sweep.md", "merge"),
    "Reproducing the paper": ("docs/paper.md", "merge"),
    "Soccer: the penalty kick": ("docs/soccer-model.md", "merge"),
    "Cricket: swing, spin and the umpire's review": ("docs/cricket-model.md", "merge"),
    "Reliability": ("docs/reliability.md", "new"),
    "Python API and architecture": ("docs/guide/python-api.md", "new"),
    "Benchmarks": ("docs/benchmarks.md", "new"),
    "Layout": ("docs/reference/layout.md", "new"),
    "Documentation and its tests": ("docs/reference/docs-site.md", "new"),
}
UNKNOWN_DIR = "docs/more"
MAX_README_LINES = 250
MARKER = "<!-- README shrunk by scripts/split_readme.py; the long form is the docs site (docs/) -->"
PICTURE = ("renders/showcase/pitcher-game.png", "the pitcher game in the browser")
SCREENSHOTS = (("renders/showcase/docs-home.png", "the docs site's home page"),
               ("renders/showcase/docs-api.png", "the docs site's API reference"))  # fmt: skip
# the README's links into the site, in this order (pages from PAGES are added after these)
SITE_LINKS = (
    ("Install", "docs/install.md"), ("Tutorials", "docs/tutorials/index.md"), ("Gallery", "docs/gallery.md"),
    ("Writing your own sport", "docs/plugins.md"), ("The web API", "docs/web.md"), ("Changelog", "docs/changelog.md"),
)  # fmt: skip
FENCE = re.compile(r"^\s*(```|~~~)")
LINK = re.compile(r"(!?\[[^\]]*\]\()([^)\s]+)(\s+\"[^\"]*\")?\)")
HTML_SRC = re.compile(r"""((?:src|href)=")([^"]+)(")""")


@dataclass
class Section:
    title: str
    lines: list[str]  # the heading line first


@dataclass
class Plan:
    pages: dict[str, str] = field(default_factory=dict)  # new page path -> its Markdown
    merges: dict[str, str] = field(default_factory=dict)  # existing page path -> the text to insert
    placed: dict[str, str] = field(default_factory=dict)  # section title -> page path (or "" dropped)
    unknown: list[str] = field(default_factory=list)  # titles not in PAGES
    readme: str = ""


def slug(title: str) -> str:
    """GitHub's anchor for a heading (what README links use)."""
    t = re.sub(r"[^\w\- ]", "", title.strip().lower())
    return t.replace(" ", "-")


def site_slug(title: str) -> str:
    """Python-Markdown's toc anchor (what the site uses)."""
    t = unicodedata.normalize("NFKD", title).encode("ascii", "ignore").decode()
    t = re.sub(r"[^\w\s-]", "", t).strip().lower()
    return re.sub(r"[-\s]+", "-", t)


def file_slug(title: str) -> str:
    return site_slug(title)[:60].strip("-") or "section"


def split(text: str) -> tuple[list[str], list[Section]]:
    """The README's opening lines and its ``## `` sections (headings inside code blocks are code)."""
    head: list[str] = []
    sections: list[Section] = []
    fenced = False
    for line in text.splitlines():
        if FENCE.match(line):
            fenced = not fenced
        if not fenced and line.startswith("## "):
            sections.append(Section(line[3:].strip(), [line]))
        elif sections:
            sections[-1].lines.append(line)
        else:
            head.append(line)
    return head, sections


def headings(lines: list[str]) -> list[tuple[int, str]]:
    out, fenced = [], False
    for line in lines:
        if FENCE.match(line):
            fenced = not fenced
        m = None if fenced else re.match(r"^(#{1,6})\s+(.*?)\s*#*\s*$", line)
        if m:
            out.append((len(m.group(1)), m.group(2)))
    return out


def _map_lines(lines: list[str], fn) -> list[str]:  # noqa: ANN001 - fn(line) -> line, outside code blocks
    out, fenced = [], False
    for line in lines:
        if FENCE.match(line):
            fenced = not fenced
            out.append(line)
        else:
            out.append(line if fenced else fn(line))
    return out


def rewrite_links(lines: list[str], page: str, anchors: dict[str, tuple[str, str]]) -> list[str]:
    """Relative links written from the repository root (the README's place) rewritten for
    ``page``; ``#anchor`` links to a moved section point at its page."""
    here = posixpath.dirname(page)

    def target(url: str) -> str:
        if re.match(r"^[a-z][a-z0-9+.-]*:", url, re.I) or url.startswith("/"):
            return url  # absolute or another scheme: unchanged
        path, _, frag = url.partition("#")
        if not path:  # an anchor of the README itself
            if frag in anchors:
                dest, new_frag = anchors[frag]
                rel = "" if dest == page else posixpath.relpath(dest, here or ".")
                return f"{rel}#{new_frag}" if new_frag else rel
            return url
        if path in ("README.md", "./README.md") and frag in anchors:
            dest, new_frag = anchors[frag]
            return posixpath.relpath(dest, here or ".") + (f"#{new_frag}" if new_frag else "")
        rel = posixpath.relpath(posixpath.normpath(path), here or ".")
        return rel + (f"#{frag}" if frag else "")

    def fix(line: str) -> str:
        line = LINK.sub(lambda m: f"{m.group(1)}{target(m.group(2))}{m.group(3) or ''})", line)
        return HTML_SRC.sub(lambda m: f"{m.group(1)}{target(m.group(2))}{m.group(3)}", line)

    return _map_lines(lines, fix)


def promote(lines: list[str]) -> list[str]:
    """Headings one level up: the section's ``##`` becomes the page's ``#``."""
    return _map_lines(lines, lambda s: s[1:] if re.match(r"^#{2,6}\s", s) else s)


def placement(title: str) -> tuple[str, str]:
    for known, where in PAGES.items():
        if known.casefold() == title.casefold():
            return where
    return f"{UNKNOWN_DIR}/{file_slug(title)}.md", "new"


def command_rows(sections: list[Section]) -> list[tuple[str, str]]:
    """(command, what it does) from the README's command table: its first column's command name."""
    rows = []
    for s in sections:
        if s.title.casefold() != "commands":
            continue
        for line in s.lines:
            cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]]
            m = re.match(r"^`ballthrow ([a-z][\w-]*)", cells[0]) if len(cells) >= 2 else None
            if m and m.group(1) not in dict(rows):
                rows.append((m.group(1), cells[1]))
    return rows


def plan(text: str) -> Plan:
    """What the split does to README ``text``: the pages, the merges and the new README."""
    out = Plan()
    head, sections = split(text)
    if MARKER in text:
        out.readme = text
        return out
    # every README heading's anchor -> its page and the site's anchor there
    anchors: dict[str, tuple[str, str]] = {}
    for s in sections:
        page, how = placement(s.title)
        if how == "drop":
            continue
        anchors[slug(s.title)] = (page, "" if how == "new" else "in-short")
        for _level, h in headings(s.lines)[1:]:
            anchors.setdefault(slug(h), (page, site_slug(h)))
    for s in sections:
        page, how = placement(s.title)
        out.placed[s.title] = page
        if s.title.casefold() not in {k.casefold() for k in PAGES}:
            out.unknown.append(s.title)
        if how == "drop":
            continue
        body = rewrite_links(s.lines, page, anchors)
        if how == "new":
            md = "\n".join(promote(body)).strip() + "\n"
            out.pages[page] = (out.pages[page] + "\n" + md) if page in out.pages else md
        else:
            text_in = "\n".join(["## In short", *body[1:]]).strip() + "\n"
            out.merges[page] = (out.merges.get(page, "") + "\n" + text_in).lstrip("\n")
    out.readme = readme(head, sections, out)
    return out


def readme(head: list[str], sections: list[Section], p: Plan) -> str:
    lines = [*head]
    while lines and not lines[-1].strip():
        lines.pop()
    lines += ["", MARKER, "", f"![{PICTURE[1]}]({PICTURE[0]})", ""]
    rows = command_rows(sections)
    if rows:
        lines += ["## Commands", "", "| command | what it does |", "|---|---|"]
        lines += [f"| `ballthrow {name}` | {what} |" for name, what in rows]
        lines += ["", "Every command's flags: the [command overview](docs/reference/commands.md), the site's CLI "
                      "reference (one page per command, generated from the parser), or `ballthrow COMMAND --help`.", ""]  # fmt: skip
    lines += ["## Documentation", "", "The docs site: `make docs` builds it into `site/`, `make docs-serve` serves it on "
              "http://127.0.0.1:8001. The API reference (from the docstrings) and the CLI reference (from the parser) are "
              "generated there at every build; its other pages are readable here too:", ""]  # fmt: skip
    seen = set()
    for title, path in SITE_LINKS:
        lines.append(f"- [{title}]({path})")
        seen.add(path)
    for title, path in p.placed.items():
        if path and path not in seen:
            lines.append(f"- [{title}]({path})")
            seen.add(path)
    lines += ["", "## The docs site", ""]
    lines += [f"![{alt}]({src})" for src, alt in SCREENSHOTS]
    lines.append("")
    text = "\n".join(lines)
    if len(text.splitlines()) > MAX_README_LINES:  # the opening and the table grew: drop the table's prose
        raise SystemExit(f"split_readme: the new README would be {len(text.splitlines())} lines (> {MAX_README_LINES})")
    return text


def insert_after_title(page_text: str, insert: str) -> str:
    lines = page_text.splitlines()
    at = next((i + 1 for i, s in enumerate(lines) if s.startswith("# ")), 0)
    return "\n".join([*lines[:at], "", insert.rstrip("\n"), *lines[at:]]).rstrip("\n") + "\n"


def apply(root: Path, check: bool = False) -> Plan:
    p = plan((root / "README.md").read_text())
    if check:
        return p
    for page, md in p.pages.items():
        dest = root / page
        if dest.exists():  # a page of that name already exists: merge, do not overwrite
            body = md.splitlines()[1:]  # below the section's own title
            demoted = _map_lines(body, lambda s: "#" + s if re.match(r"^#{1,5}\s", s) else s)
            dest.write_text(insert_after_title(dest.read_text(), "\n".join(["## In short", *demoted])))
            continue
        dest.parent.mkdir(parents=True, exist_ok=True)
        dest.write_text(md)
    for page, md in p.merges.items():
        dest = root / page
        if not dest.exists():
            dest.parent.mkdir(parents=True, exist_ok=True)
            dest.write_text(f"# {Path(page).stem.replace('-', ' ').capitalize()}\n")
        dest.write_text(insert_after_title(dest.read_text(), md))
    (root / "README.md").write_text(p.readme)
    return p


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent, help="the repository")
    ap.add_argument("--check", action="store_true", help="write nothing; print what would be done")
    args = ap.parse_args(argv)
    if MARKER in (args.root / "README.md").read_text():
        print("split_readme: README.md is already split; nothing to do")
        return 0
    p = apply(args.root, check=args.check)
    for title, page in p.placed.items():
        print(f"{title!r:50} -> {page or '(dropped: regenerated)'}{'  [merged]' if page in p.merges else ''}")
    if p.unknown:
        print("sections not in the table (each got its own page under docs/more/; give them a place in PAGES and mkdocs.yml):")
        for t in p.unknown:
            print(f"  {t!r} -> {p.placed[t]}")
    print(f"README.md: {len(p.readme.splitlines())} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())
