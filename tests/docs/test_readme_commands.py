"""The README's command table lists every command the installed parser has (sports' and apps'
included), so a new command cannot go unmentioned on the one page a newcomer reads; and it names
no command that no longer exists."""

import re
from pathlib import Path

from ballthrow.cli import app

ROOT = Path(__file__).resolve().parents[2]


def readme_commands() -> list[str]:
    text = (ROOT / "README.md").read_text()
    table = text.split("## Commands", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"^\| `ballthrow ([a-z][\w-]*)", table, re.M)


def parser_commands() -> set[str]:
    parser = app.build_parser(["--help"])
    (sub,) = [a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction"]
    return set(sub.choices)


def test_every_command_is_in_the_readme_table():
    listed = readme_commands()
    assert len(listed) == len(set(listed)), "a command is listed twice"
    commands = parser_commands()
    assert commands - set(listed) == set(), "commands missing from the README's table"
    assert set(listed) - commands == set(), "the README's table names commands the parser does not have"
