"""High scores in SQLite: one row per finished round; the top ten by score (earlier first on
a tie). A connection per call, so any thread may use it; writes are single statements."""

from __future__ import annotations

import os
import sqlite3
import sys
import time
from pathlib import Path
from typing import Any

from ..errors import InputError

SCHEMA = """
CREATE TABLE IF NOT EXISTS scores (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    name TEXT NOT NULL,
    score INTEGER NOT NULL,
    difficulty TEXT NOT NULL,
    panels INTEGER NOT NULL,
    strikes INTEGER NOT NULL,
    pitches INTEGER NOT NULL,
    created REAL NOT NULL
);
CREATE INDEX IF NOT EXISTS scores_rank ON scores (score DESC, created ASC);
"""
TOP = 10


def default_path() -> Path:
    """``scores.sqlite3`` in the user's data directory (XDG on Linux)."""
    if sys.platform == "win32":
        base = Path(os.environ.get("APPDATA", Path.home() / "AppData" / "Roaming"))
    elif sys.platform == "darwin":
        base = Path.home() / "Library" / "Application Support"
    else:
        base = Path(os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share")
    return base / "ballthrow" / "scores.sqlite3"


class ScoreTable:
    """One table of finished games in the game's SQLite database: ``SCHEMA`` creates it,
    ``KEYS`` are its columns (``id`` first), ``ORDER`` ranks them. Subclasses say what a row is."""

    TABLE: str
    SCHEMA: str
    KEYS: tuple[str, ...]
    ORDER: str

    def __init__(self, path: str | Path | None = None):
        self.path = Path(path) if path is not None else default_path()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with self._connect() as db:
                db.executescript(self.SCHEMA)
        except (OSError, sqlite3.Error) as e:
            raise InputError(f"--db {str(self.path)!r}: cannot open it as a SQLite database ({e})") from None

    def _connect(self) -> sqlite3.Connection:
        return sqlite3.connect(self.path, timeout=5.0)

    def _insert(self, **row: Any) -> int:
        """One row (every column but id and created, which is now); its id."""
        row["created"] = time.time()
        with self._connect() as db:
            cur = db.execute(f"INSERT INTO {self.TABLE} ({', '.join(row)}) VALUES ({', '.join('?' * len(row))})",
                             tuple(row.values()))  # fmt: skip
            return int(cur.lastrowid)

    def top(self, n: int = TOP) -> list[dict[str, Any]]:
        """The top n rows, ranked from 1."""
        with self._connect() as db:
            rows = db.execute(f"SELECT {', '.join(self.KEYS)} FROM {self.TABLE} ORDER BY {self.ORDER}, id ASC LIMIT ?",
                              (n,)).fetchall()  # fmt: skip
        return [{"rank": i + 1, **dict(zip(self.KEYS, r, strict=True))} for i, r in enumerate(rows)]


class HighScores(ScoreTable):
    """The pitcher game's rounds (``scores``): the top ten by score, earlier first on a tie."""

    TABLE, SCHEMA, ORDER = "scores", SCHEMA, "score DESC, created ASC"
    KEYS = ("id", "name", "score", "difficulty", "panels", "strikes", "pitches", "created")

    def add(self, name: str, score: int, difficulty: str, panels: int, strikes: int, pitches: int) -> int:
        return self._insert(name=name, score=int(score), difficulty=difficulty, panels=int(panels),
                            strikes=int(strikes), pitches=int(pitches))  # fmt: skip
