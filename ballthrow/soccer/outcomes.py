"""The goal judge's rule, one function for the MuJoCo path and the ensemble engine.

A shot is, by what it met first:
- ``blocked``: the wall;
- ``saved``: the keeper, before the ball was wholly over the goal line;
- ``post`` / ``crossbar``: the woodwork, and ``then`` says what followed (``goal``, ``saved``,
  ``wide``, ``over``, or ``short``: back into play);
- otherwise where its centre crossed the plane of the goal line (y = 0): ``goal`` (in one of the
  3 x 3 panels) if that is between the posts' inner faces and under the bar and the ball then went
  wholly over the line (Law 10), ``wide`` outside the posts, ``over`` above the bar, ``short`` if
  it never got there.
A shot scores when it is a goal, or hit the woodwork and then went in."""

from __future__ import annotations

import numpy as np

from . import geometry as geo

OUTCOMES = ("short", "goal", "saved", "post", "crossbar", "wide", "over", "blocked")
SHORT, GOAL, SAVED, POST, CROSSBAR, WIDE, OVER, BLOCKED = range(len(OUTCOMES))
NO_THEN = -1


TOUCH_KINDS = ("keeper", "post", "crossbar", "wall")  # the touch times classify takes, in its order


def classify(
    x: np.ndarray, z: np.ndarray, crossing_t: np.ndarray, over_t: np.ndarray,
    keeper_t: np.ndarray, post_t: np.ndarray, bar_t: np.ndarray, wall_t: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """Outcome codes, what followed the woodwork (NO_THEN elsewhere), and the panel of a goal
    (-1 elsewhere), for arrays of shots (inf: never happened; x, z NaN: never crossed)."""
    x, z, crossing_t, over_t, keeper_t, post_t, bar_t, wall_t = np.broadcast_arrays(
        *(np.asarray(a, dtype=float) for a in (x, z, crossing_t, over_t, keeper_t, post_t, bar_t, wall_t))
    )
    crossed = np.isfinite(crossing_t)
    with np.errstate(invalid="ignore"):
        inside = crossed & (np.abs(x) < geo.HALF_WIDTH) & (z < geo.GOAL_HEIGHT)
        wide = crossed & ~inside & (np.abs(x) >= geo.HALF_WIDTH)
    over = crossed & ~inside & ~wide
    base = np.where(inside & np.isfinite(over_t), GOAL, np.where(wide, WIDE, np.where(over, OVER, SHORT)))
    saved = keeper_t < over_t
    wood_t = np.minimum(post_t, bar_t)
    first = np.minimum(np.minimum(keeper_t, wood_t), wall_t)
    touched = np.isfinite(first)
    code = np.where(
        touched & (wall_t == first), BLOCKED,
        np.where(touched & (keeper_t == first) & saved, SAVED,
                 np.where(touched & (wood_t == first), np.where(post_t <= bar_t, POST, CROSSBAR), base)),
    )  # fmt: skip
    after = np.where(saved, SAVED, base)
    then = np.where((code == POST) | (code == CROSSBAR), after, NO_THEN)
    scored = (code == GOAL) | (then == GOAL)
    panel = np.where(scored, geo.panel_index(np.nan_to_num(x), np.nan_to_num(z)), -1)
    return code.astype(int), then.astype(int), panel.astype(int)


def scored(code: np.ndarray, then: np.ndarray) -> np.ndarray:
    return (np.asarray(code) == GOAL) | (np.asarray(then) == GOAL)
