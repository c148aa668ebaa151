"""The shoot-out's arena as the page draws it: the compiled scene of the shoot-out's own kick (the
penalty box, the goal, the goal judge's mouth, the soccer ball, the keeper), described by
:func:`ballthrow.web.scene.describe`, with the ball's and the keeper's bodies as moving bodies
(their geoms relative to the body, whose poses the page sets from each kick), and the keeper's
ready pose for the page to stand him in before the first kick."""

from __future__ import annotations

import functools
from typing import Any

import mujoco
import numpy as np

from ...game import penalty
from ...scene.assemble import compile_scene
from ...soccer import geometry as geo
from ...soccer import keeper as keeper_model
from ..scene import describe

KEEPER = keeper_model.KEEPER


def goal() -> dict:
    """The goal as the page draws and aims at it (the config's and the arena's)."""
    return {"width": geo.GOAL_WIDTH, "height": geo.GOAL_HEIGHT, "post_radius": geo.POST_RADIUS,
            "penalty_mark": geo.PENALTY_MARK, "panels": list(geo.PANELS)}  # fmt: skip


def _pose(data: mujoco.MjData, body: int) -> list[float]:
    return np.round(np.concatenate([data.xpos[body], data.xquat[body]]), 5).tolist()


@functools.cache
def arena() -> dict[str, Any]:
    pitch = penalty.base_pitch("normal")  # every level's scene is the same; only the keeper's timing differs
    scene = compile_scene(pitch)
    model = scene.model
    data = mujoco.MjData(model)
    prefix = KEEPER.prefix
    keeper_bodies = [b for b in range(model.nbody) if model.body(b).name.startswith(prefix)]
    out = describe(model, data, moving={scene.ids.ball_body, *keeper_bodies})
    for j, q in zip(keeper_model.JOINTS, keeper_model.READY, strict=True):
        data.qpos[model.jnt_qposadr[model.joint(prefix + j).id]] = q
    mujoco.mj_kinematics(model, data)
    out["ball"] = {"body": model.body(scene.ids.ball_body).name, "radius": float(model.geom_size[scene.ids.ball_geom][0]),
                   "spot": list(pitch.release.position)}  # fmt: skip
    out["keeper"] = {"prefix": prefix, "ready": {model.body(b).name[len(prefix):]: _pose(data, b) for b in keeper_bodies}}
    out["goal"] = {**goal(), "mouth_prefix": "goal/"}
    out["arena"] = pitch.scene
    return out
