"""Every example in the docs runs: each page's ``python`` blocks and ``ballthrow`` commands, in page
order, in one process per page (docblocks.py has the conventions: sizes shrunk, servers started on
a free port until their page answers). A block the page marks not run, or one that needs a module
that is not installed here, is reported as skipped with its reason, never dropped silently."""

import importlib.util
import os
import subprocess
import sys

import pytest
from docblocks import ROOT, all_blocks, scratch, to_json

BLOCKS = [b for b in all_blocks() if not b.parse_only]


def missing(module):
    try:
        return importlib.util.find_spec(module) is None
    except ModuleNotFoundError:
        return True


def reason(b):
    if b.not_run:
        return b.not_run
    if b.needs and missing(b.needs):
        return f"needs {b.needs}, which is not installed here"
    return None


PAGES = sorted({b.page for b in BLOCKS if reason(b) is None})
SKIPPED = [b for b in BLOCKS if reason(b) is not None]
SLOW = {"tutorials/ensemble-sweep.md", "sweep.md", "soccer-model.md", "cricket-model.md", "robots.md", "paper.md",
        "guide/python-api.md", "tutorials/statcast-day.md", "tutorials/games.md"}


@pytest.mark.parametrize("page", [pytest.param(p, marks=pytest.mark.slow) if p in SLOW else p for p in PAGES])
def test_page_examples_run(page, tmp_path):
    items = [b for b in BLOCKS if b.page == page and reason(b) is None]
    spec = tmp_path / "blocks.json"
    spec.write_text(to_json(items))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep),
           "MPLBACKEND": "Agg", "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")}
    done = subprocess.run([sys.executable, str(ROOT / "tests/docs/docblocks.py"), str(spec)], cwd=scratch(tmp_path / "work"),
                          env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=1200)
    assert done.returncode == 0, f"{page}: an example failed\n{done.stdout[-6000:]}"
    assert done.stdout.count("--- ") == len(items)  # every block ran


@pytest.mark.parametrize("block", SKIPPED, ids=[f"{b.page}:{b.line}" for b in SKIPPED])
def test_examples_not_run_here(block):
    pytest.skip(f"{block.page}:{block.line}: {reason(block)}")


def test_the_examples_are_found():
    pages = {b.page for b in BLOCKS}
    # the tutorials' examples, the README's (as its sections' pages), the model pages'
    assert {"tutorials/first-pitch.md", "tutorials/statcast-day.md", "tutorials/ensemble-sweep.md", "tutorials/games.md",
            "tutorials/own-sport.md", "tutorials/train-catcher.md", "guide/python-api.md"} <= pages
    assert sum(b.lang == "sh" for b in BLOCKS) >= 30 and sum(b.lang == "python" for b in BLOCKS) >= 10
