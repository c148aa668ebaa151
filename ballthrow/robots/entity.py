"""A robot: an MJCF entity that attaches itself at one of the arena's sites, adds its sensors,
and brings a controller (:class:`ballthrow.physics.control.Controller`) and a judge.

Robots are listed in ``scene.registry.ROBOTS``; a pitch names the ones in its scene in
``[robots] use``, and :func:`ballthrow.scene.assemble.build_spec` attaches each through
:meth:`Robot.attach`. Robot geoms have ``contype`` 2 and ``conaffinity`` 0: they meet the ball
(``conaffinity`` 3) and nothing else, so a robot standing on the ground costs no contacts."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from ..scene.entity import Entity

if TYPE_CHECKING:
    from ..physics.control import Controller
    from ..pitch import Pitch
    from ..scene.assemble import Builder, Scene


@dataclass(frozen=True)
class Robot(Entity):
    prefix: str = ""  # attached with this prefix ("catcher/")
    judge: str | None = None  # the judge (judges.JUDGES) that rules on what it does
    pocket: tuple[str, ...] = ()  # geoms (unprefixed) with a contact sensor against the ball

    def placement(self, pitch: Pitch) -> tuple[str, float]:
        """The arena site it attaches at, and a turn about z (deg)."""
        raise NotImplementedError

    def attach(self, builder: Builder, pitch: Pitch) -> None:
        site, yaw = self.placement(pitch)
        frame = builder.attach(self, self.prefix, site=site)
        if yaw:
            half = math.radians(yaw) / 2
            frame.quat = [math.cos(half), 0.0, 0.0, math.sin(half)]
        for geom in self.pocket:
            add_contact_sensor(builder, self.prefix + geom, self.prefix + geom)
        builder.add_controller(lambda scene, rng: self.controller(scene, pitch, rng))

    def controller(self, scene: Scene, pitch: Pitch, rng: np.random.Generator) -> Controller:
        raise NotImplementedError


def add_contact_sensor(builder: Builder, name: str, geom: str) -> None:
    """A contact sensor between the ball and ``geom``: (found, distance) of the nearest contact.
    MuJoCo lists contacts within the ball's look-ahead too, so touching is distance < 0."""
    s = builder.spec.add_sensor(name=name, type=mujoco.mjtSensor.mjSENS_CONTACT)
    s.objtype, s.objname = mujoco.mjtObj.mjOBJ_GEOM, builder.ball_geom()
    s.reftype, s.refname = mujoco.mjtObj.mjOBJ_GEOM, geom
    s.intprm = [9, 1, 1]  # data "found dist", reduce "mindist", num 1
