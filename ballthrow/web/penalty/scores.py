"""The shoot-out's high scores: their own table (``penalty_scores``) in the game's database
(the pitcher's ``scores`` beside it, untouched). One row per finished shoot-out; the top ten by
points, then goals (earlier first on a tie). A connection per call, so any thread may use it."""

from __future__ import annotations

import json
from typing import Any

from ..scores import TOP, ScoreTable

SCHEMA = """
CREATE TABLE IF NOT EXISTS penalty_scores (
    id {ID},
    name TEXT NOT NULL,
    goals INTEGER NOT NULL,
    points INTEGER NOT NULL,
    difficulty TEXT NOT NULL,
    kicks INTEGER NOT NULL,
    tally TEXT NOT NULL,
    created {FLOAT} NOT NULL
);
CREATE INDEX IF NOT EXISTS penalty_scores_rank ON penalty_scores (points DESC, goals DESC, created ASC);
"""
KEYS = ("id", "name", "goals", "points", "difficulty", "kicks", "tally", "created")


class PenaltyScores(ScoreTable):
    TABLE, SCHEMA, KEYS, ORDER = "penalty_scores", SCHEMA, KEYS, "points DESC, goals DESC, created ASC"

    @staticmethod
    def row(name: str, goals: int, points: int, difficulty: str, tally: list[str]) -> dict[str, Any]:
        return {"name": name, "goals": int(goals), "points": int(points), "difficulty": difficulty, "kicks": len(tally),
                "tally": json.dumps(tally)}  # fmt: skip

    def add(self, name: str, goals: int, points: int, difficulty: str, tally: list[str]) -> int:
        return self._insert(**self.row(name, goals, points, difficulty, tally))

    def top(self, n: int = TOP) -> list[dict[str, Any]]:
        return [{**row, "tally": json.loads(row["tally"])} for row in super().top(n)]
