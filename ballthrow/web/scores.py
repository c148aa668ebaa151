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


class HighScores:
    def __init__(self, path: str | Path | None = None):
        self.path = Path(path) if path is not None else default_path()
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with self._connect() as db:
                db.executescript(SCHEMA)
        except (OSError, sqlite3.Error) as e:
            raise InputError(f"--db {str(self.path)!r}: cannot open it as a SQLite database ({e})") from None

    def _connect(self) -> sqlite3.Connection:
        return sqlite3.connect(self.path, timeout=5.0)

    def add(self, name: str, score: int, difficulty: str, panels: int, strikes: int, pitches: int) -> int:
        with self._connect() as db:
            cur = db.execute(
                "INSERT INTO scores (name, score, difficulty, panels, strikes, pitches, created) VALUES (?,?,?,?,?,?,?)",
                (name, int(score), difficulty, int(panels), int(strikes), int(pitches), time.time()),
            )
            return int(cur.lastrowid)

    def top(self, n: int = TOP) -> list[dict[str, Any]]:
        with self._connect() as db:
            rows = db.execute(
                "SELECT id, name, score, difficulty, panels, strikes, pitches, created FROM scores "
                "ORDER BY score DESC, created ASC, id ASC LIMIT ?",
                (n,),
            ).fetchall()
        keys = ("id", "name", "score", "difficulty", "panels", "strikes", "pitches", "created")
        return [{"rank": i + 1, **dict(zip(keys, r, strict=True))} for i, r in enumerate(rows)]
