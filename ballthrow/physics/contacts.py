"""The ball's contacts with solid geoms, read from MuJoCo's contact list after each step."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from ..scene.assemble import Scene


class Contacts:
    def __init__(self, scene: Scene, model: mujoco.MjModel):
        self.scene, self.model = scene, model
        self.ball = scene.ids.ball_geom
        self.event_of = scene.event_of
        self.distance: dict[int, float] = {}
        self.previous: dict[int, float] = {}
        self.normal: dict[int, tuple[float, float, float]] = {}  # geom -> unit normal toward the ball
        self.nearest_geom = -1
        self._vel = np.zeros(6)

    def scan(self, data: mujoco.MjData) -> float:
        """Collide the current state afresh (after a step MuJoCo's contact list describes the
        state the step began from, or an RK4 stage): the distance to the nearest solid geom
        within the look-ahead (inf: none); fills ``distance`` (geom -> distance, < 0 touching)."""
        self.previous, self.distance = self.distance, {}
        self.nearest_geom = -1
        if not data.ncon:
            return math.inf
        mujoco.mj_kinematics(self.model, data)
        mujoco.mj_collision(self.model, data)
        n = data.ncon
        nearest = math.inf
        c = data.contact
        for d, (g1, g2), frame in zip(c.dist[:n].tolist(), c.geom[:n].tolist(), c.frame[:n, :3].tolist(), strict=True):
            other = g2 if g1 == self.ball else (g1 if g2 == self.ball else -1)
            if other >= 0 and self.event_of[other] and d < self.distance.get(other, math.inf):
                self.distance[other] = d
                # MuJoCo's contact normal points from geom1 to geom2
                self.normal[other] = tuple(frame) if g2 == self.ball else tuple(-x for x in frame)
                if d < nearest:
                    nearest, self.nearest_geom = d, other
        return nearest

    def approach_speed(self, data: mujoco.MjData, ball_speed: float) -> float:
        """An upper bound of how fast the ball and the nearest geom close in: the ball's speed,
        plus the geom's own where it is on a moving body (a swinging bat)."""
        g = self.nearest_geom
        if g < 0 or not self.scene.moving or not self.scene.moving[g]:
            return ball_speed
        mujoco.mj_objectVelocity(self.model, data, mujoco.mjtObj.mjOBJ_GEOM, g, self._vel, 0)
        return ball_speed + math.sqrt(sum(x * x for x in self._vel[3:].tolist()))

    def normal_at(self, data: mujoco.MjData, geom: int, p: np.ndarray) -> tuple[float, float, float]:
        """The contact normal with ``geom`` (toward the ball) with the ball's centre at ``p``: on a
        curved surface (a round post) the normal of the penetrated state leans a little."""
        ids = self.scene.ids
        q = data.qpos[ids.qpos : ids.qpos + 3].copy()
        data.qpos[ids.qpos : ids.qpos + 3] = p
        mujoco.mj_kinematics(self.model, data)
        mujoco.mj_collision(self.model, data)
        data.qpos[ids.qpos : ids.qpos + 3] = q
        c = data.contact
        for (g1, g2), frame in zip(c.geom[: data.ncon].tolist(), c.frame[: data.ncon, :3].tolist(), strict=True):
            if {g1, g2} == {geom, self.ball}:
                return tuple(frame) if g2 == self.ball else tuple(-x for x in frame)
        return self.normal[geom]

    def new_touches(self) -> list[tuple[int, float]]:
        """Geoms touched now and not at the previous scan, with the fraction of the step at
        which the ball reached them (distances interpolated linearly)."""
        out = []
        for g, d in self.distance.items():
            before = self.previous.get(g, math.inf)
            if d < 0 <= before:
                out.append((g, before / (before - d) if math.isfinite(before) else 1.0))
        return out
