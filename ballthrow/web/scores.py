"""High scores: one row per finished round; the top ten by score (earlier first on a tie), in the
game's database (:mod:`.db`: SQLite or PostgreSQL). A row is written in the same transaction as the
round's last move (:meth:`ScoreTable.insert` takes that transaction), so a round's score is kept
exactly once, whatever process wrote it and whenever a server was killed."""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path
from typing import Any

from .db import Conn, Database

SCHEMA = """
CREATE TABLE IF NOT EXISTS scores (
    id {ID},
    name TEXT NOT NULL,
    score INTEGER NOT NULL,
    difficulty TEXT NOT NULL,
    panels INTEGER NOT NULL,
    strikes INTEGER NOT NULL,
    pitches INTEGER NOT NULL,
    created {FLOAT} NOT NULL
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


def open_db(target: Database | str | Path | None) -> Database:
    """The game's database: a given one, a SQLite file, a PostgreSQL URL, or the default file."""
    return target if isinstance(target, Database) else Database(target, default=default_path())


class ScoreTable:
    """One table of finished games in the game's database: ``SCHEMA`` creates it, ``KEYS`` are its
    columns (``id`` first), ``ORDER`` ranks them. Subclasses say what a row is."""

    TABLE: str
    SCHEMA: str
    KEYS: tuple[str, ...]
    ORDER: str

    def __init__(self, db: Database | str | Path | None = None):
        self.db = open_db(db)
        self.path = self.db.path  # the SQLite file (None on PostgreSQL)
        self.db.script(self.SCHEMA)

    def insert(self, con: Conn, **row: Any) -> int:
        """One row (every column but id and created, which is now) in the transaction ``con``; its id."""
        row["created"] = time.time()
        cur = con.execute(f"INSERT INTO {self.TABLE} ({', '.join(row)}) VALUES ({', '.join('?' * len(row))}) "
                          "RETURNING id", tuple(row.values()))  # fmt: skip
        return int(cur.fetchone()[0])

    def _insert(self, **row: Any) -> int:
        with self.db.transaction() as con:
            return self.insert(con, **row)

    def top(self, n: int = TOP) -> list[dict[str, Any]]:
        """The top n rows, ranked from 1."""
        rows = self.db.query(f"SELECT {', '.join(self.KEYS)} FROM {self.TABLE} ORDER BY {self.ORDER}, id ASC LIMIT ?",
                             (n,))  # fmt: skip
        return [{"rank": i + 1, **dict(zip(self.KEYS, r, strict=True))} for i, r in enumerate(rows)]


class HighScores(ScoreTable):
    """The pitcher game's rounds (``scores``): the top ten by score, earlier first on a tie."""

    TABLE, SCHEMA, ORDER = "scores", SCHEMA, "score DESC, created ASC"
    KEYS = ("id", "name", "score", "difficulty", "panels", "strikes", "pitches", "created")

    @staticmethod
    def row(name: str, score: int, difficulty: str, panels: int, strikes: int, pitches: int) -> dict[str, Any]:
        return {"name": name, "score": int(score), "difficulty": difficulty, "panels": int(panels),
                "strikes": int(strikes), "pitches": int(pitches)}  # fmt: skip

    def add(self, name: str, score: int, difficulty: str, panels: int, strikes: int, pitches: int) -> int:
        return self._insert(**self.row(name, score, difficulty, panels, strikes, pitches))
