"""The shoot-out's high scores: their own table (``penalty_scores``) in the game's SQLite database
(the pitcher's ``scores`` beside it, untouched). One row per finished shoot-out; the top ten by
points, then goals (earlier first on a tie). A connection per call, so any thread may use it."""

from __future__ import annotations

import json
import sqlite3
import time
from pathlib import Path
from typing import Any

from ...errors import InputError

SCHEMA = """
CREATE TABLE IF NOT EXISTS penalty_scores (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    name TEXT NOT NULL,
    goals INTEGER NOT NULL,
    points INTEGER NOT NULL,
    difficulty TEXT NOT NULL,
    kicks INTEGER NOT NULL,
    tally TEXT NOT NULL,
    created REAL NOT NULL
);
CREATE INDEX IF NOT EXISTS penalty_scores_rank ON penalty_scores (points DESC, goals DESC, created ASC);
"""
TOP = 10
KEYS = ("id", "name", "goals", "points", "difficulty", "kicks", "tally", "created")


class PenaltyScores:
    def __init__(self, path: str | Path):
        self.path = Path(path)
        try:
            with self._connect() as db:
                db.executescript(SCHEMA)
        except (OSError, sqlite3.Error) as e:
            raise InputError(f"--db {str(self.path)!r}: cannot open it as a SQLite database ({e})") from None

    def _connect(self) -> sqlite3.Connection:
        return sqlite3.connect(self.path, timeout=5.0)

    def add(self, name: str, goals: int, points: int, difficulty: str, tally: list[str]) -> int:
        with self._connect() as db:
            cur = db.execute(
                "INSERT INTO penalty_scores (name, goals, points, difficulty, kicks, tally, created) VALUES (?,?,?,?,?,?,?)",
                (name, int(goals), int(points), difficulty, len(tally), json.dumps(tally), time.time()),
            )
            return int(cur.lastrowid)

    def top(self, n: int = TOP) -> list[dict[str, Any]]:
        with self._connect() as db:
            rows = db.execute(
                f"SELECT {', '.join(KEYS)} FROM penalty_scores ORDER BY points DESC, goals DESC, created ASC, id ASC LIMIT ?",
                (n,),
            ).fetchall()
        out = []
        for i, r in enumerate(rows):
            row = dict(zip(KEYS, r, strict=True))
            row["tally"] = json.loads(row["tally"])
            out.append({"rank": i + 1, **row})
        return out
