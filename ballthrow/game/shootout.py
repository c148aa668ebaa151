"""A penalty shoot-out of the browser game, and its score.

Five kicks. The score is the goals out of five; the tally is each kick's outcome in order (as a
shoot-out board shows it). A shot scores when it is a goal, or when it hits the woodwork and then
goes in. Points rank the high scores: 100 a goal, 50 more for one of the two top corners (where
no keeper reaches) or 25 for a low corner, and 100 for five out of five. A perfect shoot-out is
5 x 150 + 100 = 850."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

KICKS = 5
POINTS_GOAL = 100
POINTS_TOP_CORNER = 50
POINTS_LOW_CORNER = 25
POINTS_PERFECT = 100
TOP_CORNERS = ("top-left", "top-right")
LOW_CORNERS = ("low-left", "low-right")
OUTCOMES = ("goal", "saved", "post", "crossbar", "wide", "over", "short", "blocked")
RULE_TEXT = (
    f"{KICKS} penalties against the keeper. Every goal counts: {POINTS_GOAL} points, {POINTS_TOP_CORNER} more "
    f"in a top corner, {POINTS_LOW_CORNER} more in a low corner, and {POINTS_PERFECT} for five out of five. "
    "Saved, post, crossbar, wide and over score nothing (off the woodwork and in still counts)."
)


@dataclass(frozen=True)
class KickRecord:
    number: int
    outcome: str
    then: str | None
    panel: str | None
    scored: bool
    x_m: float | None  # where the centre crossed the goal line (None: it never got there)
    z_m: float | None
    speed_kmh: float
    points: int

    def as_dict(self) -> dict[str, Any]:
        return {"number": self.number, "outcome": self.outcome, "then": self.then, "panel": self.panel,
                "scored": self.scored, "x_m": self.x_m, "z_m": self.z_m, "speed_kmh": self.speed_kmh,
                "points": self.points}  # fmt: skip

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> KickRecord:
        return cls(**d)


def kick_points(scored: bool, panel: str | None) -> int:
    if not scored:
        return 0
    return POINTS_GOAL + (POINTS_TOP_CORNER if panel in TOP_CORNERS else POINTS_LOW_CORNER if panel in LOW_CORNERS else 0)


@dataclass
class ShootOut:
    kicks: list[KickRecord] = field(default_factory=list)
    points: int = 0

    @property
    def goals(self) -> int:
        return sum(k.scored for k in self.kicks)

    @property
    def kicks_left(self) -> int:
        return KICKS - len(self.kicks)

    @property
    def finished(self) -> bool:
        return self.kicks_left == 0

    def apply(self, outcome: str, then: str | None, panel: str | None, scored: bool, x_m: float | None,
              z_m: float | None, speed_kmh: float) -> KickRecord:  # fmt: skip
        """Score one kick, as the goal judge ruled it."""
        if self.finished:
            raise ValueError("the shoot-out is over")
        if outcome not in OUTCOMES:
            raise ValueError(f"outcome must be one of {', '.join(OUTCOMES)}, got {outcome!r}")
        if scored != (outcome == "goal" or then == "goal"):
            raise ValueError(f"scored={scored} contradicts outcome {outcome!r} then {then!r}")
        points = kick_points(scored, panel)
        if scored and len(self.kicks) == KICKS - 1 and self.goals == KICKS - 1:
            points += POINTS_PERFECT
        rec = KickRecord(len(self.kicks) + 1, outcome, then, panel if scored else None, scored, x_m, z_m, speed_kmh,
                         points)  # fmt: skip
        self.kicks.append(rec)
        self.points += points
        return rec

    def tally(self) -> list[str]:
        """Each kick's outcome, in order (a goal off the woodwork is a goal)."""
        return ["goal" if k.scored else k.outcome for k in self.kicks]

    def to_dict(self) -> dict[str, Any]:
        """All of it, for the database (``from_dict`` reads it back)."""
        return {"kicks": [k.as_dict() for k in self.kicks], "points": self.points}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> ShootOut:
        return cls([KickRecord.from_dict(k) for k in d["kicks"]], int(d["points"]))

    def state(self) -> dict[str, Any]:
        return {
            "score": self.goals,
            "kicks_taken": len(self.kicks),
            "kicks_left": self.kicks_left,
            "points": self.points,
            "tally": self.tally(),
            "finished": self.finished,
            "kicks": [k.as_dict() for k in self.kicks],
        }
