"""A round of the pitcher game, and its score.

A round is 12 pitches to knock out the nine panels. A pitch that touches the board is a
strike; it knocks out one panel, the standing one it touched nearest to where the ball's
centre crossed the board (a pitch through a hole left by a fallen panel is still a strike,
but knocks nothing out). Anything else is a ball. The round ends after the 12th pitch or
when the last panel falls.

Score: 100 points a panel knocked out, 20 a strike, 50 a line completed (a row, a column or
a diagonal of the 3 x 3 board whose three panels are all out; eight lines in all).
A perfect round: 9 x 100 + 9 x 20 + 8 x 50 = 1,480 (nine strikes, nine panels)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

PITCHES = 12
POINTS_PANEL = 100
POINTS_STRIKE = 20
POINTS_LINE = 50
LINES: tuple[tuple[int, int, int], ...] = (
    (1, 2, 3), (4, 5, 6), (7, 8, 9),  # rows
    (1, 4, 7), (2, 5, 8), (3, 6, 9),  # columns
    (1, 5, 9), (3, 5, 7),  # diagonals
)  # fmt: skip
RULE_TEXT = (
    f"{PITCHES} pitches to knock out the nine panels. A pitch through a standing panel knocks it out: "
    f"{POINTS_PANEL} points. Every strike (a pitch that touches the board): {POINTS_STRIKE}. Every row, "
    f"column or diagonal of three panels out: {POINTS_LINE}. Outside the board it is a ball."
)


@dataclass(frozen=True)
class PitchRecord:
    number: int
    call: str
    panel: int | None  # the panel this pitch knocked out
    plate_x_in: float | None
    plate_z_in: float | None
    speed_mph: float
    points: int
    lines: tuple[tuple[int, int, int], ...]  # lines this pitch completed

    def as_dict(self) -> dict[str, Any]:
        return {
            "number": self.number,
            "call": self.call,
            "panel": self.panel,
            "plate_x_in": self.plate_x_in,
            "plate_z_in": self.plate_z_in,
            "speed_mph": self.speed_mph,
            "points": self.points,
            "lines": [list(x) for x in self.lines],
        }

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> PitchRecord:
        return cls(d["number"], d["call"], d["panel"], d["plate_x_in"], d["plate_z_in"], d["speed_mph"], d["points"],
                   tuple(tuple(x) for x in d["lines"]))  # fmt: skip


@dataclass
class Round:
    standing: set[int] = field(default_factory=lambda: set(range(1, 10)))
    pitches: list[PitchRecord] = field(default_factory=list)
    score: int = 0

    @property
    def pitches_left(self) -> int:
        return 0 if not self.standing else PITCHES - len(self.pitches)

    @property
    def finished(self) -> bool:
        return self.pitches_left == 0

    @property
    def knocked(self) -> set[int]:
        return set(range(1, 10)) - self.standing

    def lines(self) -> list[tuple[int, int, int]]:
        out = self.knocked
        return [line for line in LINES if set(line) <= out]

    def apply(self, call: str, touched: list[int], plate_x_in: float | None, plate_z_in: float | None,
              speed_mph: float) -> PitchRecord:  # fmt: skip
        """Score one pitch: ``touched`` is the board's list, nearest first."""
        if self.finished:
            raise ValueError("the round is over")
        if call not in ("strike", "ball"):
            raise ValueError(f"call must be strike or ball, got {call!r}")
        before = set(self.lines())
        panel = next((p for p in touched if p in self.standing), None) if call == "strike" else None
        if panel is not None:
            self.standing.discard(panel)
        new = tuple(line for line in self.lines() if line not in before)
        points = (POINTS_STRIKE if call == "strike" else 0) + (POINTS_PANEL if panel else 0) + POINTS_LINE * len(new)
        self.score += points
        rec = PitchRecord(len(self.pitches) + 1, call, panel, plate_x_in, plate_z_in, speed_mph, points, new)
        self.pitches.append(rec)
        return rec

    def stats(self) -> dict[str, Any]:
        n = len(self.pitches)
        strikes = sum(p.call == "strike" for p in self.pitches)
        return {
            "pitches": n,
            "strikes": strikes,
            "balls": n - strikes,
            "strike_pct": 100.0 * strikes / n if n else 0.0,
            "avg_speed_mph": sum(p.speed_mph for p in self.pitches) / n if n else 0.0,
            "panels_out": 9 - len(self.standing),
            "lines": len(self.lines()),
            "locations": [[p.plate_x_in, p.plate_z_in, p.call] for p in self.pitches],
        }

    def to_dict(self) -> dict[str, Any]:
        """All of it, for the database (``from_dict`` reads it back)."""
        return {"standing": sorted(self.standing), "pitches": [p.as_dict() for p in self.pitches], "score": self.score}

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Round:
        return cls(set(d["standing"]), [PitchRecord.from_dict(p) for p in d["pitches"]], int(d["score"]))

    def state(self) -> dict[str, Any]:
        return {
            "panels": sorted(self.standing),
            "pitches_left": self.pitches_left,
            "score": self.score,
            "finished": self.finished,
            "stats": self.stats(),
            "lines": [list(x) for x in self.lines()],
        }
