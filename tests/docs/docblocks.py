"""The docs' examples as the tests run them: every page of the site (docs/, and the README's
sections as scripts/split_readme.py places them), its fenced ``python`` blocks and the
``ballthrow ...`` lines of its shell blocks, in page order.

The conventions (a page says them in HTML comments, which neither GitHub nor the site shows):

- ``<!-- docs-test: not run (REASON) -->`` on the line before a fence: that block is not run; the
  tests report it as skipped with REASON.
- ``<!-- docs-test: needs-module NAME -->``: the blocks after it need NAME importable; where it is
  not, they are skipped with that reason.
- ``<!-- docs-test: parse-only (REASON) -->``: the page's commands are only parsed (the gallery).

Sizes are shrunk, nothing else changes: ``-n N`` to at most :data:`SMALL_N`, grid counts
(``KEY=START:STOP:COUNT``) to at most 2, ``--episodes`` / ``--popsize`` / ``--batch`` / ``--render``
to small numbers, ``render`` / ``demo`` / ``paper`` draw small draft videos in real time (``paper``
with 4 runs per spread), ``train`` runs the catcher's grid on one episode a point; a server command
(``play``, ``workbench``) gets ``--no-browser``, a free port and its own score file, and passes
once its page answers. Everything runs from a scratch folder that links the repository's tests/,
examples/ and models/ and has a copy of data/ (so ``renders/`` there is fresh, and nothing in
renders/showcase or data/ is touched).

Run as a script (``python docblocks.py PAGE.json``) it executes one page's blocks in order in one
namespace, the way a reader follows the page."""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from dataclasses import asdict, dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SMALL_N = 16
SHELL_LANGS = {"sh", "bash", "shell", "console", ""}
SERVERS = {"play": "/", "workbench": "/workbench"}
SMALL_FLAGS = {"-n": SMALL_N, "--episodes": 20, "--popsize": 4, "--batch": 2, "--render": 1, "--runs": 4,
               "--overlay": 2}  # fmt: skip
SMALL_VIDEO = ["--size", "160x90", "--quality", "draft", "--fps", "10", "--slowmo", "1"]
# flags added to a command (after its own, so they win): small draft videos, few realisations
# train: the catcher's grid stage on 1 episode a point (12), leaving one CMA-ES generation of the 20
ADDED = {"render": SMALL_VIDEO, "demo": SMALL_VIDEO, "paper": [*SMALL_VIDEO, "--runs", "4", "--overlay", "2"],
         "train": ["--grid-batch", "1"]}
LINKED = ("tests", "examples", "models")
COPIED = ("data",)  # copied, not linked: a page's command may write there (a policy, an evaluation's rows)
MARK = re.compile(r"^\s*<!--\s*docs-test:\s*(not run|needs-module|parse-only)\s*(.*?)\s*-->")
FENCE = re.compile(r"^(\s*)(```+|~~~+)\s*([\w+-]*)(.*)$")


@dataclass
class Block:
    page: str
    line: int
    lang: str  # "python" or "sh"
    code: str  # python source, or one ballthrow command line
    not_run: str | None = None  # the reason it is not run
    needs: str | None = None  # a module it needs
    parse_only: bool = False


def site_pages() -> dict[str, str]:
    """Every hand-written page of the site (path under docs/ -> Markdown) as the site shows it:
    docs/*.md, with the README's sections where scripts/split_readme.py puts them (before the
    split, from the README; after it, the files it wrote)."""
    sys.path.insert(0, str(ROOT / "scripts"))
    import split_readme

    docs = ROOT / "docs"
    plan = split_readme.plan((ROOT / "README.md").read_text())
    pages = {p.relative_to(docs).as_posix(): p.read_text() for p in sorted(docs.rglob("*.md"))}
    for page, md in plan.pages.items():
        pages.setdefault(str(Path(page).relative_to("docs")), md)
    for page, md in plan.merges.items():
        rel = str(Path(page).relative_to("docs"))
        pages[rel] = split_readme.insert_after_title(pages.get(rel, ""), md)
    return dict(sorted(pages.items()))


def command_lines(code: str) -> list[tuple[int, str]]:
    """(line offset, command) of each ``ballthrow`` command of a shell block, continuations joined."""
    out, buf, start = [], "", 0
    for i, line in enumerate(code.splitlines()):
        if not buf:
            start = i
        buf += line.rstrip()
        if buf.endswith("\\"):
            buf = buf[:-1] + " "
            continue
        text = buf.strip().removeprefix("$ ")
        buf = ""
        if text.startswith("ballthrow "):
            out.append((start, text))
    return out


def blocks(page: str, markdown: str) -> list[Block]:
    out: list[Block] = []
    lines = markdown.splitlines()
    needs, parse_only, pending_skip = None, False, None
    i = 0
    while i < len(lines):
        m = MARK.search(lines[i])
        if m:
            kind, arg = m.group(1), m.group(2).strip("() ")
            if kind == "not run":
                pending_skip = arg or "marked not run"
            elif kind == "needs-module":
                needs = arg
            else:
                parse_only = True
        f = FENCE.match(lines[i])
        if not f:
            if lines[i].strip():
                pending_skip = pending_skip if MARK.search(lines[i]) else None
            i += 1
            continue
        fence, lang, start = f.group(2), f.group(3).lower(), i
        j = i + 1
        while j < len(lines) and not lines[j].strip().startswith(fence):
            j += 1
        code = "\n".join(lines[i + 1 : j])
        if lang == "python":
            out.append(Block(page, start + 1, "python", code, pending_skip, needs, parse_only))
        elif lang in SHELL_LANGS:
            for off, cmd in command_lines(code):
                outline = "an outline: `...` stands for arguments" if re.search(r"\s\.\.\.(\s|$)", cmd) else None
                out.append(Block(page, start + 2 + off, "sh", cmd, pending_skip or outline, needs, parse_only))
        pending_skip = None
        i = j + 1
    return out


def all_blocks() -> list[Block]:
    return [b for page, md in site_pages().items() for b in blocks(page, md)]


def small(words: list[str]) -> list[str]:
    """A command's words with its sizes shrunk (the docs convention above)."""
    out = list(words)
    for k, w in enumerate(out[:-1]):
        if w in SMALL_FLAGS and re.fullmatch(r"[\d_]+", out[k + 1]):
            out[k + 1] = str(min(int(out[k + 1].replace("_", "")), SMALL_FLAGS[w]))
        if w == "--grid":
            m = re.fullmatch(r"(.*:)(\d+)", out[k + 1])
            if m:
                out[k + 1] = m.group(1) + str(min(int(m.group(2)), 2))
    if out and out[0] in ADDED:
        out += ADDED[out[0]]
    return out


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_command(command: str, cwd: Path, timeout: float = 600) -> None:
    words = small(shlex.split(command, comments=True)[1:])
    argv = [sys.executable, "-m", "ballthrow", *words]
    print(f"$ {shlex.join(['ballthrow', *words])}", flush=True)
    if words[0] in SERVERS:
        port = free_port()
        argv += ["--no-browser", "--port", str(port), "--db", str(cwd / "scores.sqlite3"), "--workers", "1"]
        proc = subprocess.Popen(argv, cwd=cwd)
        url = f"http://127.0.0.1:{port}{SERVERS[words[0]]}"
        try:
            deadline = time.monotonic() + timeout
            while True:  # wait on the server's state: its page answering
                try:
                    with urllib.request.urlopen(url, timeout=30) as r:
                        assert r.status == 200, f"{url}: HTTP {r.status}"
                        assert b"<html" in r.read(4096).lower(), f"{url}: not a page"
                    break
                except OSError:
                    if proc.poll() is not None:
                        raise AssertionError(f"{command!r}: the server exited ({proc.returncode}) before {url} answered") from None
                    if time.monotonic() > deadline:
                        raise
                    time.sleep(0.2)  # the poll's interval
        finally:
            proc.terminate()
            proc.wait(60)
        return
    # in this process, as `ballthrow` would run it (its own exit status, its own output), without a
    # fresh interpreter's imports for each of a page's commands
    from ballthrow.cli.app import main as ballthrow_main

    try:
        status = ballthrow_main(words)
    except SystemExit as e:  # argparse's usage errors
        status = e.code
    sys.stdout.flush()
    if status not in (0, None):
        raise AssertionError(f"{command!r} exited {status}")


def scratch(path: Path) -> Path:
    """A working folder that looks like the repository's root for the examples."""
    path.mkdir(parents=True, exist_ok=True)
    for name in LINKED:
        if (ROOT / name).exists() and not (path / name).exists():
            (path / name).symlink_to(ROOT / name)
    for name in COPIED:
        if (ROOT / name).exists() and not (path / name).exists():
            shutil.copytree(ROOT / name, path / name)
    (path / "renders").mkdir(exist_ok=True)
    return path


def main(spec: str) -> int:
    """Run one page's blocks (a JSON list of Block) in order, here (the working folder)."""
    items = [Block(**b) for b in json.loads(Path(spec).read_text())]
    namespace: dict = {"__name__": "__main__"}
    os.environ.setdefault("MPLBACKEND", "Agg")
    for b in items:
        where = f"{b.page}:{b.line}"
        print(f"--- {where} ({b.lang})", flush=True)
        try:
            if b.lang == "python":
                exec(compile(b.code, where, "exec"), namespace)  # noqa: S102 - the docs' own examples
            else:
                run_command(b.code, Path.cwd())
        except BaseException:
            print(f"FAILED: the example at {where}", flush=True)
            raise
    return 0


def to_json(items: list[Block]) -> str:
    return json.dumps([asdict(b) for b in items])


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
