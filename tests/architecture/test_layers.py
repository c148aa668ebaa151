"""The architecture's contract: the core never names a sport.

The core (the schema, physics, scene assembly, judges' base, ensemble engine, sweeps, viz, the
CLI and web frameworks) learns what exists from the plugins' registries (ballthrow.plugins). These
tests read the source itself (an AST walk, so an import inside a function counts as much as one at
the top), beside the import-linter contract that ``make test`` also runs (pyproject's
[tool.importlinter])."""

from __future__ import annotations

import ast
import importlib.metadata
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2] / "ballthrow"
MAX_LOCAL_IMPORTS = 15


def package_of(module: str) -> str:
    """The package a plugin's module belongs to: ballthrow.X (ballthrow.web.X under the web root)."""
    parts = module.split(".")
    return ".".join(parts[:3] if parts[:2] == ["ballthrow", "web"] else parts[:2])


def plugin_packages(group: str) -> dict[str, tuple[str, ...]]:
    """Each installed plugin of ``group`` -> the ballthrow packages its modules live in (what it
    provides, its commands, its presets): the built-in sports' and apps', found as a third party's
    would be, so a new sport needs no line here."""
    out = {}
    for ep in importlib.metadata.entry_points(group=group):
        plugin = ep.load()
        modules = [ep.value.partition(":")[0], *(m for ms in plugin.provides.values() for m in ms),
                   *plugin.commands.values(), *plugin.presets]  # fmt: skip
        out[ep.name] = tuple(sorted({package_of(m) for m in modules if m.startswith("ballthrow.")}))
    return out


SPORT_PACKAGES = plugin_packages("ballthrow.sports")
SPORTS = tuple(sorted({p for ps in SPORT_PACKAGES.values() for p in ps}))
APPS = tuple(sorted({p for ps in plugin_packages("ballthrow.apps").values() for p in ps}))


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def under(name: str, packages: tuple[str, ...]) -> bool:
    return any(name == p or name.startswith(p + ".") for p in packages)


def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(ROOT.rglob("*.py"))}


CORE = {m: p for m, p in modules().items() if not under(m, SPORTS + APPS)}


def imports(name: str, path: Path) -> list[tuple[str, int, bool]]:
    """(absolute module imported, line, inside a function) for every ballthrow import."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    local = {id(n) for f in ast.walk(tree) if isinstance(f, (ast.FunctionDef, ast.AsyncFunctionDef))
             for n in ast.walk(f) if isinstance(n, (ast.Import, ast.ImportFrom))}  # fmt: skip
    out = []
    for n in ast.walk(tree):
        if isinstance(n, ast.ImportFrom):
            if n.level:
                base = package.split(".")[: len(package.split(".")) - (n.level - 1)]
                target = ".".join(base + ([n.module] if n.module else []))
            else:
                target = n.module or ""
            if target.startswith("ballthrow"):  # the module, or a submodule of it imported by name
                out += [(target, n.lineno, id(n) in local)] + [(f"{target}.{a.name}", n.lineno, id(n) in local) for a in n.names]
        elif isinstance(n, ast.Import):
            out += [(a.name, n.lineno, id(n) in local) for a in n.names if a.name.startswith("ballthrow")]
    return out


def test_the_sports_and_apps_are_found_through_entry_points():
    sports = {ep.name: ep.value for ep in importlib.metadata.entry_points(group="ballthrow.sports")}
    apps = {ep.name: ep.value for ep in importlib.metadata.entry_points(group="ballthrow.apps")}
    assert {"baseball", "soccer", "cricket"} <= set(sports) and {"games", "paper", "workbench"} <= set(apps)
    # what the plugins own, derived from them: baseball's robots and pitch design, the games' pages
    assert {"ballthrow.baseball", "ballthrow.robots", "ballthrow.design", "ballthrow.soccer", "ballthrow.cricket"} <= set(SPORTS)
    assert {"ballthrow.game", "ballthrow.paper", "ballthrow.web.pitcher", "ballthrow.web.penalty",
            "ballthrow.web.workbench"} <= set(APPS)  # fmt: skip
    assert not set(SPORTS) & set(APPS)


@pytest.mark.parametrize("sport", sorted(SPORT_PACKAGES))
def test_a_sport_imports_no_other_sport(sport):
    """The sports are independent: none imports another's packages (the apps may import them all)."""
    mine = SPORT_PACKAGES[sport]
    others = tuple(p for s, ps in SPORT_PACKAGES.items() if s != sport for p in ps if p not in mine)
    bad = [(m, t, line) for m, path in modules().items() if under(m, mine)
           for t, line, _ in imports(m, path) if under(t, others)]  # fmt: skip
    assert not bad, f"{sport} imports another sport: {bad}"


def test_cricket_is_named_once_outside_its_package():
    """The third sport proves the core: outside its package (and its tests and docs) the only line
    that names it is its entry point's registration. The docs site's content lists count as docs:
    the gallery's pictures and the README's section titles name every sport, as the pages do."""
    repo = ROOT.parent
    docs_lists = {repo / "scripts/gallery.py", repo / "scripts/split_readme.py"}
    files = [p for p in (*repo.joinpath("ballthrow").rglob("*"), *repo.joinpath("models").rglob("*"),
                         *repo.joinpath("benchmarks").rglob("*"), *repo.joinpath("scripts").rglob("*"),
                         repo / "pyproject.toml", repo / "Makefile", *repo.joinpath(".ci").rglob("*"))
             if p.is_file() and "cricket" not in p.relative_to(repo).parts[:2] and p.suffix != ".pyc"
             and p not in docs_lists]  # fmt: skip
    hits = [(str(p.relative_to(repo)), line) for p in files
            for line in p.read_text(encoding="utf-8", errors="ignore").splitlines() if "cricket" in line.lower()]  # fmt: skip
    assert hits == [("pyproject.toml", 'cricket = "ballthrow.cricket.sport:SPORT"')]


@pytest.mark.parametrize("name", sorted(CORE))
def test_no_core_module_imports_a_sport_or_an_app(name):
    bad = [(t, line) for t, line, _ in imports(name, CORE[name]) if under(t, SPORTS + APPS)]
    assert not bad, f"{name} imports {bad}"


def sport_names() -> set[str]:
    return {ep.name for ep in importlib.metadata.entry_points(group="ballthrow.sports")}


@pytest.mark.parametrize("name", sorted(CORE))
def test_no_core_code_names_a_sport(name):
    """No string in core code is a sport's name or a sport's module (docstrings may mention them)."""
    tree = ast.parse(CORE[name].read_text(encoding="utf-8"))
    docs = {id(n.body[0].value) for n in ast.walk(tree)
            if isinstance(n, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef))
            and n.body and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}  # fmt: skip
    names = sport_names()
    bad = [(n.value, n.lineno) for n in ast.walk(tree)
           if isinstance(n, ast.Constant) and isinstance(n.value, str) and id(n) not in docs
           and (n.value in names or any(n.value.startswith(p) for p in SPORTS + APPS))]  # fmt: skip
    assert not bad, f"{name} names a sport: {bad}"


def test_function_local_imports_are_few_and_each_says_why():
    found = []
    for name, path in modules().items():
        lines = path.read_text(encoding="utf-8").splitlines()
        for target, line, local in imports(name, path):
            if local:
                found.append((name, line, target, lines[line - 1]))
    where = sorted({(n, line) for n, line, _, _ in found})
    assert len(where) <= MAX_LOCAL_IMPORTS, f"{len(where)} function-local imports: {where}"
    unexplained = sorted({(n, line) for n, line, _, text in found if "#" not in text})
    assert not unexplained, f"function-local imports without a one-line reason: {unexplained}"
