"""Judges: they read a simulated path and rule on it (the umpire; later the game's strike
board, the catcher's glove, the soccer goal). See :mod:`.base`."""

from .base import JUDGES, EventRule, Judge, StopRule, Verdict, judge, judges_for

__all__ = ["JUDGES", "EventRule", "Judge", "StopRule", "Verdict", "judge", "judges_for"]
