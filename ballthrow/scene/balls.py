"""Ball entities. A ball is attached with the prefix ``ball/``; the pitch sets its mass,
inertia and radius (the painted geoms scale with it)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco

from .entity import Entity
from .registry import BALLS

if TYPE_CHECKING:
    from ..pitch.schema import Ball as BallSpec

PREFIX = "ball/"


@dataclass(frozen=True)
class BallEntity(Entity):
    body: str = "ball"  # the free-jointed body
    geom: str = "ball"  # the one collision geom (a sphere)
    drawn_radius: float = 0.0369  # the radius the painted geoms are drawn for

    def fit(self, spec: mujoco.MjSpec, ball: BallSpec) -> None:
        """Give the attached ball the pitch's mass, isotropic inertia and radius."""
        body = spec.body(PREFIX + self.body)
        body.mass = ball.mass
        i = ball.moment_of_inertia
        body.inertia = [i, i, i]
        body.explicitinertial = True
        scale = ball.radius / self.drawn_radius
        for geom in body.geoms:
            if geom.name == PREFIX + self.geom:
                geom.size[0] = ball.radius
            else:
                geom.size[0] *= scale
                geom.pos = [scale * x for x in geom.pos]


BALLS.add("baseball", BallEntity(name="baseball", mjcf="balls/baseball.xml"))
BALLS.add("soccer", BallEntity(name="soccer", mjcf="balls/soccer.xml", drawn_radius=0.11))
