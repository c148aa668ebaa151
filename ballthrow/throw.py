"""A pitch thrown and judged: the raw trajectory beside the verdicts of the scene's judges."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .judges import Verdict, judge
from .physics.simulate import simulate
from .physics.trajectory import Trajectory
from .pitch import Pitch


@dataclass
class Throw:
    trajectory: Trajectory
    verdicts: dict[str, Verdict]
    extras: dict[str, Any] = field(default_factory=dict)  # analyses added on request (movement, ...)

    @property
    def pitch(self) -> Pitch:
        return self.trajectory.pitch

    def verdict(self, name: str) -> Verdict | None:
        return self.verdicts.get(name)

    def summary(self) -> dict[str, Any]:
        """The JSON summary: the trajectory's, each verdict's fields, the extras."""
        out = self.trajectory.summary()
        for name, v in self.verdicts.items():
            fields = getattr(v, "summary_fields", None)
            out.update(fields() if fields else {name: v.as_dict()})
        out.update(self.extras)
        return out


def throw(
    pitch: Pitch,
    seed: int | np.random.SeedSequence | None = None,
    judges: Iterable[str] | None = None,
    **simulate_options: Any,
) -> Throw:
    """Simulate ``pitch`` (see :func:`ballthrow.simulate`) and have the scene's judges rule
    (or the judges named in ``judges``, whose instruments the scene then carries)."""
    traj = simulate(pitch, seed, judges=judges, **simulate_options)
    return Throw(traj, judge(traj, judges))
