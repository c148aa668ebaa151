"""The docs build's hooks (mkdocs.yml ``hooks:``): the pages that are generated, never written by hand.

- the CLI reference: one page per ``ballthrow`` command, from its argparse parser (the core's
  commands and every installed plugin's), and an index;
- the API reference pages: ``ballthrow`` (every name in ``ballthrow.__all__``), the plugin API,
  and ``ballthrow.envs`` only where that module imports (no reference to a missing module);
- the README's long sections as pages, through scripts/split_readme.py's :func:`plan`, while the
  README is not split yet (after the split they are real files and win);
- files of the repository outside docs/ that a page links to (renders/showcase/*.png, the
  notebooks in examples/): served at their repository path, and a page's relative link to them
  (``../renders/showcase/x.png``, right on GitHub) rewritten to that place on the site.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import importlib.util
import io
import os
import posixpath
import re
import sys
from pathlib import Path

from mkdocs.structure.files import File, Files

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
sys.path.insert(0, str(ROOT))  # this checkout's ballthrow, not another installed one

import split_readme  # noqa: E402

SERVED = ("renders/showcase", "examples")  # repository folders the site serves at their own path
CLI_DIR = "reference/cli"
API_DIR = "reference/api"
ENVS_MODULE = "ballthrow.envs"
# the plugin API: what a sport's package uses (docs/plugins.md walks through them)
PLUGIN_API = (
    ("Plugins", ("ballthrow.plugins.Plugin", "ballthrow.plugins.Sport", "ballthrow.plugins.App",
                 "ballthrow.plugins.KEYS", "ballthrow.plugins.PluginError")),
    ("Registries", ("ballthrow.registry.Registry", "ballthrow.physics.laws.LAWS", "ballthrow.scene.registry",
                    "ballthrow.judges.base.JUDGES", "ballthrow.sweep.summary.SUMMARIES")),
    ("Force laws", ("ballthrow.physics.laws.ForceLaw", "ballthrow.physics.laws.ModelParams")),
    ("Judges", ("ballthrow.judges.base.Judge", "ballthrow.judges.base.Verdict")),
    ("Ensemble rules", ("ballthrow.ensemble.rules.EnsembleRule", "ballthrow.ensemble.rules.Target",
                        "ballthrow.ensemble.rules.Events", "ballthrow.ensemble.rules.NoRule")),
    ("Arenas and entities", ("ballthrow.scene.entity.Entity", "ballthrow.scene.arenas.Arena",
                             "ballthrow.scene.arenas.Part", "ballthrow.scene.arenas.Fence")),
    ("Pitch-file sections and their fields", ("ballthrow.pitch.fields.Section", "ballthrow.pitch.fields.quantity",
                                              "ballthrow.pitch.fields.choice", "ballthrow.pitch.fields.integer",
                                              "ballthrow.pitch.fields.names", "ballthrow.pitch.fields.tilt",
                                              "ballthrow.pitch.schema.SECTION_TYPES")),
    ("Sweep summaries", ("ballthrow.sweep.summary.PointSummary", "ballthrow.sweep.summary.RuleSummary",
                         "ballthrow.sweep.summary.Column", "ballthrow.sweep.summary.HeatMap")),
)  # fmt: skip


def envs_available() -> bool:
    """Whether ``ballthrow.envs`` is there and imports (its page and nav entry exist only then)."""
    try:
        if importlib.util.find_spec(ENVS_MODULE) is None:
            return False
        importlib.import_module(ENVS_MODULE)
    except Exception:  # noqa: BLE001 - absent or broken: the page is left out, not half made
        return False
    return True


# ---- the CLI reference ------------------------------------------------------------------------


def command_parsers() -> dict[str, object]:
    """Every command -> its argparse parser, as ``ballthrow COMMAND --help`` builds it."""
    from ballthrow.cli import app

    parser = app.build_parser(["--help"])  # not a command: every command's module is imported
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    return {name: sub.choices[name] for name in app.command_table()}


def _escape(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def command_page(name: str, parser) -> str:  # noqa: ANN001 - argparse.ArgumentParser
    old = os.environ.get("COLUMNS")
    os.environ["COLUMNS"] = "100"  # the usage lines wrap the same on every machine
    try:
        usage = parser.format_usage().strip()
    finally:
        if old is None:
            os.environ.pop("COLUMNS")
        else:
            os.environ["COLUMNS"] = old
    fn = parser.get_default("func")
    doc = (fn.__doc__ or "").strip() if fn else ""
    rows = []
    for a in parser._actions:
        if a.__class__.__name__ == "_HelpAction":
            continue
        flags = ", ".join(f"`{o}`" for o in a.option_strings) or f"`{a.metavar or a.dest}`"
        if a.metavar and a.option_strings:
            flags += f" `{a.metavar}`"
        default = "" if a.default in (None, [], False, True) or a.default is argparse.SUPPRESS else f"`{a.default}`"
        choices = f" (one of: {', '.join(map(str, a.choices))})" if a.choices else ""
        rows.append(f"| {flags} | {_escape((a.help or '') % vars_of(a) if a.help else '')}{_escape(choices)} | {_escape(default)} |")
    lines = [f"# ballthrow {name}", "", "<!-- generated by scripts/mkdocs_hooks.py from the argparse parser -->", ""]
    if doc:
        lines += [doc, ""]
    lines += ["```text", usage, "```", ""]
    if rows:
        lines += ["| argument | what it does | default |", "|---|---|---|", *rows, ""]
    return "\n".join(lines)


def vars_of(action) -> dict:  # noqa: ANN001 - an argparse action's %(default)s and the like
    return {**vars(action), "prog": "ballthrow"}


def cli_pages() -> dict[str, str]:
    parsers = command_parsers()
    pages = {f"{CLI_DIR}/{n}.md": command_page(n, p) for n, p in parsers.items()}
    index = ["# CLI reference", "", "Generated from the parser at every docs build (`ballthrow COMMAND --help` "
             "says the same). Commands come from the core and from every installed plugin.", "",
             "| command | what it does |", "|---|---|"]  # fmt: skip
    for n, p in parsers.items():
        fn = p.get_default("func")
        first = (fn.__doc__ or "").strip().splitlines()[0] if fn and fn.__doc__ else ""
        index.append(f"| [`ballthrow {n}`](cli/{n}.md) | {_escape(first)} |")
    pages["reference/cli.md"] = "\n".join(index) + "\n"
    return pages


# ---- the API reference ------------------------------------------------------------------------


def api_pages(envs: bool) -> dict[str, str]:
    import ballthrow

    top = ["# `ballthrow`", "", "Every public name of the package (`ballthrow.__all__`), from its docstrings.", ""]
    for name in ballthrow.__all__:
        obj = getattr(ballthrow, name)  # where it is defined: `ballthrow.throw` is a module and a function
        where = f"{obj.__module__}.{obj.__qualname__}" if hasattr(obj, "__qualname__") else f"ballthrow.{name}"
        top += [f"::: {where}", "    options:", "      show_root_heading: true", "      show_root_full_path: false", ""]
    plug = ["# The plugin API", "", "What a sport's package uses: [Writing your own sport](../../plugins.md) walks "
            "through them with the example sport (`tests/example_sport`).", ""]  # fmt: skip
    for title, names in PLUGIN_API:
        plug += [f"## {title}", ""]
        for n in names:
            plug += [f"::: {n}", "    options:", "      show_root_heading: true", "      heading_level: 3", ""]
    pages = {f"{API_DIR}/ballthrow.md": "\n".join(top), f"{API_DIR}/plugins.md": "\n".join(plug)}
    index = ["# API reference", "", "Generated by mkdocstrings from the docstrings at every build.", "",
             "- [`ballthrow`](ballthrow.md): the package's public names (`ballthrow.__all__`)",
             "- [The plugin API](plugins.md): plugins, registries, force laws, judges, ensemble rules, arenas, sections"]  # fmt: skip
    if envs:
        pages[f"{API_DIR}/envs.md"] = "\n".join(["# `ballthrow.envs`", "", f"::: {ENVS_MODULE}", ""])
        index.append("- [`ballthrow.envs`](envs.md): the Gymnasium environments")
    pages[f"{API_DIR}/index.md"] = "\n".join(index) + "\n"
    return pages


# ---- hooks ------------------------------------------------------------------------------------

_state: dict = {}


def root() -> Path:
    """The repository being built: mkdocs.yml's folder (not this file's, which may be a link)."""
    return _state.get("root", ROOT)


def _readme_plan() -> split_readme.Plan:
    return split_readme.plan((root() / "README.md").read_text())


def on_config(config, **kwargs):  # noqa: ANN001, ANN201
    """The generated parts of the navigation: one entry per command, the envs page where it
    exists, the README's sections that have no place yet ("More")."""
    _state["root"] = Path(config.config_file_path).parent
    with contextlib.redirect_stdout(io.StringIO()):
        commands = list(command_parsers())
    _state["envs"] = envs = envs_available()
    docs = Path(config["docs_dir"])
    _state["plan"] = plan = _readme_plan()
    more = {p for p in plan.pages if p.startswith(split_readme.UNKNOWN_DIR + "/")}
    more |= {f"docs/more/{f.name}" for f in (docs / "more").glob("*.md")}
    more = sorted(more)
    nav = config["nav"]

    def walk(items):  # noqa: ANN001, ANN202
        for i, item in enumerate(items):
            if not isinstance(item, dict):
                continue
            (title, value), = item.items()
            if value == "reference/cli.md":
                items[i] = {title: [value, *({n: f"{CLI_DIR}/{n}.md"} for n in commands)]}
            elif isinstance(value, list):
                if title == "API" and envs:
                    value.append({"ballthrow.envs": f"{API_DIR}/envs.md"})
                walk(value)

    walk(nav)
    if more:
        nav.append({"More": [str(Path(p).relative_to("docs")) for p in more]})
    return config


def on_files(files: Files, config, **kwargs):  # noqa: ANN001, ANN201
    generated: dict[str, str] = {}
    generated.update(cli_pages())
    generated.update(api_pages(_state.get("envs", False)))
    for page, md in _readme_plan().pages.items():  # before the split: the README's sections, from the README
        rel = str(Path(page).relative_to("docs"))
        if not (Path(config["docs_dir"]) / rel).exists():
            generated[rel] = md
    for uri, text in generated.items():
        files.append(File.generated(config, uri, content=text))
    for folder in SERVED:
        for path in sorted((root() / folder).glob("*")):
            if path.is_file() and not path.name.startswith("."):
                uri = str(path.relative_to(root()))
                files.append(File(uri, src_dir=str(root()), dest_dir=config["site_dir"], use_directory_urls=False))
    return files


LINK = re.compile(r"(!?\[[^\]]*\]\()([^)\s]+)((?:\s+\"[^\"]*\")?\))")
HTML = re.compile(r"""((?:src|href)=")([^"]+)(")""")


def on_page_markdown(markdown: str, page, config, files: Files, **kwargs):  # noqa: ANN001, ANN201
    """A relative link out of docs/ to a served repository file points at its place on the site."""
    here = posixpath.dirname(page.file.src_uri)
    merge = _state.setdefault("plan", _readme_plan()).merges.get(f"docs/{page.file.src_uri}")
    if merge:  # before the split: the README's section that goes into this page, as the split puts it
        markdown = split_readme.insert_after_title(markdown, merge)
    docs_rel = Path(config["docs_dir"]).relative_to(root()).as_posix()

    def fix(url: str) -> str:
        if re.match(r"^[a-z][a-z0-9+.-]*:", url, re.I) or url.startswith(("/", "#")):
            return url
        path, sep, frag = url.partition("#")
        repo_path = posixpath.normpath(posixpath.join(docs_rel, here, path))
        if repo_path.startswith(docs_rel + "/") or files.get_file_from_path(repo_path) is None:
            return url  # inside docs/, or not served: mkdocs checks it as it is
        return posixpath.relpath(repo_path, here or ".") + sep + frag

    out, fenced = [], False
    for line in markdown.splitlines():
        if split_readme.FENCE.match(line):
            fenced = not fenced
        elif not fenced:
            line = LINK.sub(lambda m: m.group(1) + fix(m.group(2)) + m.group(3), line)
            line = HTML.sub(lambda m: m.group(1) + fix(m.group(2)) + m.group(3), line)
        out.append(line)
    return "\n".join(out)
