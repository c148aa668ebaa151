"""The goal and the penalty spot (IFAB Laws of the Game, Laws 1, 13, 14), in the penalty arena's
frame: origin on the ground at the middle of the goal line, +y out of the goal toward the penalty
mark, +z up, +x to the keeper's right (the kicker's left). The posts' axes stand on y = 0.

models/arenas/penalty.xml draws the same numbers; tests/soccer/test_arena.py reads them back."""

from __future__ import annotations

import numpy as np

GOAL_WIDTH = 7.32  # m, between the inner faces of the posts
GOAL_HEIGHT = 2.44  # m, ground to the underside of the crossbar
POST_RADIUS = 0.06  # m: posts and bar 12 cm thick (Law 1's maximum), round
HALF_WIDTH = GOAL_WIDTH / 2
LINE_HALF_WIDTH = POST_RADIUS  # the goal line is as wide as the posts
PENALTY_MARK = 11.0  # m from the goal line (Law 14)
WALL_DISTANCE = 9.15  # m: defenders at a free kick (Law 13)
NET_DEPTH = 2.0  # m behind the goal line at the ground
DONE_DEPTH = 0.5  # m behind the goal line: the judge has seen all it needs

ROWS = ("top", "middle", "low")
COLUMNS = ("left", "centre", "right")  # as the kicker sees them: left is +x
PANELS = tuple(f"{r}-{c}" for r in ROWS for c in COLUMNS)


def panel_index(x: np.ndarray | float, z: np.ndarray | float) -> np.ndarray:
    """The 3 x 3 panel (index into PANELS) of goal-mouth points; -1 outside the mouth."""
    x, z = np.asarray(x, dtype=float), np.asarray(z, dtype=float)
    col = np.clip(((HALF_WIDTH - x) / (GOAL_WIDTH / 3)).astype(int), 0, 2)  # kicker's left (+x) first
    row = np.clip(((GOAL_HEIGHT - z) / (GOAL_HEIGHT / 3)).astype(int), 0, 2)
    inside = (np.abs(x) < HALF_WIDTH) & (z < GOAL_HEIGHT) & (z >= 0)
    return np.where(inside, 3 * row + col, -1)


def panel_centre(index: int) -> tuple[float, float]:
    row, col = divmod(index, 3)
    return (HALF_WIDTH - (col + 0.5) * GOAL_WIDTH / 3, GOAL_HEIGHT - (row + 0.5) * GOAL_HEIGHT / 3)
