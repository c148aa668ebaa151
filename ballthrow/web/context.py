"""What every page and API group gets: the physics pool, the database and its high scores, per-group state."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .db import Database
from .pool import PhysicsPool
from .scores import HighScores


@dataclass
class Context:
    physics: PhysicsPool
    scores: HighScores
    db: Database  # the games in play (sessions), the high scores
    state: dict[str, Any] = field(default_factory=dict)  # API group name -> its own state
