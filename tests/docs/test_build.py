"""The docs site builds with ``mkdocs build --strict`` (no broken link, anchor, image or API
reference; no page left out of the navigation), and its generated parts are complete: one CLI page
per command from the parser, every name of ``ballthrow.__all__`` and the plugin API in the API
reference, the envs page exactly where ``ballthrow.envs`` imports, every README section on a page."""

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("mkdocs", reason="mkdocs is not installed (pip install -e '.[docs]')")

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("site")
    env = {**os.environ, "PYTHONPATH": str(ROOT), "NO_MKDOCS_2_WARNING": "1"}
    done = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(out)], cwd=ROOT, env=env,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    assert done.returncode == 0, f"mkdocs build --strict failed:\n{done.stdout[-6000:]}"
    assert "WARNING" not in done.stdout
    return out


def test_one_cli_page_per_command_from_the_parser(site):
    from ballthrow.cli import app

    table = app.command_table()
    assert not (ROOT / "docs/reference/cli").exists() and not (ROOT / "docs/reference/cli.md").exists()  # never by hand
    for name in table:
        html = (site / "reference/cli" / name / "index.html").read_text()
        assert f"ballthrow {name}" in html and "usage: ballthrow " + name in html
    for name, flag in (("simulate", "--json"), ("sweep", "--grid"), ("ensemble", "--seed")):  # straight from the parser
        assert f"<code>{flag}</code>" in (site / "reference/cli" / name / "index.html").read_text()
    index = (site / "reference/cli/index.html").read_text()
    assert all(f'href="{n}/"' in index for n in table)


def test_the_api_reference_has_every_public_name(site):
    import ballthrow

    html = (site / "reference/api/ballthrow/index.html").read_text()
    for name in ballthrow.__all__:
        obj = getattr(ballthrow, name)
        assert f'id="{obj.__module__}.{obj.__qualname__}"' in html, name
    assert "Render ``pitch``" not in html  # docstrings are rendered, not shown raw
    plugins = (site / "reference/api/plugins/index.html").read_text()
    for anchor in ("ballthrow.plugins.Sport", "ballthrow.registry.Registry", "ballthrow.physics.laws.ForceLaw",
                   "ballthrow.judges.base.Judge", "ballthrow.ensemble.rules.EnsembleRule", "ballthrow.scene.arenas.Arena",
                   "ballthrow.scene.entity.Entity", "ballthrow.pitch.fields.Section", "ballthrow.pitch.fields.quantity"):
        assert f'id="{anchor}"' in plugins, anchor


def test_the_envs_page_exists_exactly_where_envs_imports(site):
    import mkdocs_hooks

    assert (site / "reference/api/envs/index.html").exists() == mkdocs_hooks.envs_available()
    if importlib.util.find_spec("ballthrow.envs") is None:
        assert "ballthrow.envs" not in (site / "reference/api/index.html").read_text()


def test_every_readme_section_is_a_page_and_the_pictures_are_served(site):
    import split_readme

    plan = split_readme.plan((ROOT / "README.md").read_text())
    for title, page in plan.placed.items():
        if page:
            html = site / Path(page).relative_to("docs").with_suffix("") / "index.html"
            assert html.exists(), (title, page)
    for png in (ROOT / "renders/showcase").glob("*.png"):
        assert (site / "renders/showcase" / png.name).read_bytes() == png.read_bytes()
    assert (site / "examples/statcast-day.ipynb").exists()
