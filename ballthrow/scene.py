"""MJCF scenes: find them, set the pitch's ball, zone and options through MjSpec, compile."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco

from .errors import UnknownNameError
from .pitch import INTEGRATORS, Pitch

SCENE_FILES = {"field": "field.xml", "free": "free_space.xml"}
INTEGRATOR_ENUM = {
    "RK4": mujoco.mjtIntegrator.mjINT_RK4,
    "Euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
}
assert set(INTEGRATOR_ENUM) == set(INTEGRATORS)
DEFAULT_BALL_RADIUS = 0.0369  # the radius the seams in ball.xml are drawn for


def models_dir() -> Path:
    """``models/`` of a source checkout, or the copy packed into an installed wheel."""
    here = Path(__file__).resolve().parent
    for candidate in (here / "_models", here.parent / "models"):
        if (candidate / "field.xml").exists():
            return candidate
    raise FileNotFoundError(f"ballthrow's MJCF models are missing (looked in {here / '_models'})")


def scene_path(scene: str) -> Path:
    if scene not in SCENE_FILES:
        raise UnknownNameError("scene", scene, SCENE_FILES)
    return models_dir() / SCENE_FILES[scene]


@dataclass(frozen=True)
class Ids:
    """Named indices into the compiled model."""

    ball_body: int
    ball_geom: int
    qpos: int  # address of the free joint in qpos (3 position + 4 quaternion)
    dof: int  # address in qvel (3 linear, world frame + 3 angular, body frame)
    zone_geom: int  # -1 in scenes without a zone
    ground_geom: int  # the ground plane, -1 in free space
    zone_sensor: int  # address in sensordata, -1 without a zone


def build_spec(pitch: Pitch, zone_sensor: bool = True) -> mujoco.MjSpec:
    """The scene of ``pitch`` with its ball, zone and simulation options applied;
    ``zone_sensor=False`` removes the ball-zone contact pair and its sensor."""
    spec = mujoco.MjSpec.from_file(str(scene_path(pitch.scene)))
    b = pitch.ball
    body = spec.body("ball")
    body.mass = b.mass
    i = b.moment_of_inertia
    body.inertia = [i, i, i]
    body.explicitinertial = True
    scale = b.radius / DEFAULT_BALL_RADIUS
    for geom in body.geoms:
        if geom.type == mujoco.mjtGeom.mjGEOM_SPHERE:
            geom.size[0] = b.radius
        elif geom.type == mujoco.mjtGeom.mjGEOM_CYLINDER:  # seams
            geom.size[0] *= scale
    zone = spec.geom("strike_zone")
    if zone is not None:
        spec.mesh("strike_zone").scale = [1.0, 1.0, pitch.zone.top - pitch.zone.bottom]
        zone.pos = [0.0, 0.0, pitch.zone.bottom]
        if not zone_sensor:
            spec.delete(spec.pair("ball_zone"))
            spec.delete(spec.sensor("zone_contact"))
    opt = spec.option
    opt.timestep = pitch.sim.timestep
    opt.integrator = INTEGRATOR_ENUM[pitch.sim.integrator]
    opt.gravity = [0.0, 0.0, -pitch.model.gravity]
    return spec


def compile_pitch(pitch: Pitch, zone_sensor: bool = True) -> tuple[mujoco.MjModel, Ids]:
    model = build_spec(pitch, zone_sensor).compile()
    return model, ids_of(model)


def ids_of(model: mujoco.MjModel) -> Ids:
    jnt = model.body("ball").jntadr[0]
    zone = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "strike_zone")
    sensor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, "zone_contact")
    return Ids(
        ball_body=model.body("ball").id,
        ball_geom=model.geom("ball").id,
        qpos=int(model.jnt_qposadr[jnt]),
        dof=int(model.jnt_dofadr[jnt]),
        zone_geom=zone,
        ground_geom=mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "ground"),
        zone_sensor=int(model.sensor_adr[sensor]) if sensor >= 0 else -1,
    )
