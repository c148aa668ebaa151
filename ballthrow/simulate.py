"""One pitch through MuJoCo: compile the scene, install the passive callback, step, record."""

from __future__ import annotations

import mujoco
import numpy as np

from .callback import PassiveForces
from .forces import law_for, noise_force_std
from .pitch import Pitch
from .scene import Ids, compile_pitch
from .trajectory import Event, Trajectory

NOISE_CHUNK = 4096  # steps of noise drawn at a time (same numbers as drawing step by step)


def rng_for(seed: int | np.random.SeedSequence) -> np.random.Generator:
    ss = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    return np.random.default_rng(ss)


def set_release(
    model: mujoco.MjModel, data: mujoco.MjData, ids: Ids, pitch: Pitch, orientation: np.ndarray | None = None
) -> None:
    """Put the ball at its release state. ``orientation`` (w, x, y, z; default identity) is
    the ball's initial attitude; MuJoCo stores the spin in the body frame, R^T omega."""
    mujoco.mj_resetData(model, data)
    r = pitch.release
    quat = np.array([1.0, 0.0, 0.0, 0.0] if orientation is None else orientation, dtype=float)
    quat /= np.linalg.norm(quat)
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, quat)
    data.qpos[ids.qpos : ids.qpos + 3] = r.position
    data.qpos[ids.qpos + 3 : ids.qpos + 7] = quat
    data.qvel[ids.dof : ids.dof + 3] = r.velocity
    data.qvel[ids.dof + 3 : ids.dof + 6] = rot.reshape(3, 3).T @ np.asarray(r.spin)


def world_spin(quaternion: np.ndarray, body_spin: np.ndarray) -> np.ndarray:
    """Rotate body-frame angular velocities into the world frame, row by row."""
    w, x, y, z = (quaternion[..., i : i + 1] for i in range(4))
    q_vec = np.concatenate([x, y, z], axis=-1)
    t = 2.0 * np.cross(q_vec, body_spin)
    return body_spin + w * t + np.cross(q_vec, t)


def simulate(
    pitch: Pitch,
    seed: int | np.random.SeedSequence | None = None,
    *,
    rng: np.random.Generator | None = None,
    stop_at_events: bool = True,
    orientation: np.ndarray | None = None,
) -> Trajectory:
    """Simulate ``pitch``. Randomness comes from ``rng`` if given, else from ``seed``
    (default: the pitch's ``sim.seed``). In the field scene the run stops when the ball
    touches the ground, or is wholly behind home plate; else at ``sim.duration``."""
    model, ids = compile_pitch(pitch)
    data = mujoco.MjData(model)
    law = law_for(pitch)
    rng = rng or rng_for(pitch.sim.seed if seed is None else seed)
    h = pitch.sim.timestep
    std = noise_force_std(pitch.model.noise, h, pitch.model.noise_scaling)
    n = pitch.sim.steps
    field_scene = pitch.scene == "field"
    radius = pitch.ball.radius

    t = np.empty(n + 1)
    pos = np.empty((n + 1, 3))
    vel = np.empty((n + 1, 3))
    quat = np.empty((n + 1, 4))
    bspin = np.empty((n + 1, 3))
    zone_hit = np.zeros(n + 1, dtype=bool)
    qp, dv = ids.qpos, ids.dof
    sensor = ids.zone_sensor
    events: list[Event] = []

    def record(k: int) -> None:
        t[k] = data.time
        pos[k] = data.qpos[qp : qp + 3]
        quat[k] = data.qpos[qp + 3 : qp + 7]
        vel[k] = data.qvel[dv : dv + 3]
        bspin[k] = data.qvel[dv + 3 : dv + 6]
        if sensor >= 0:
            zone_hit[k] = data.sensordata[sensor] > 0

    set_release(model, data, ids, pitch, orientation)
    with PassiveForces(data, ids, law) as cb:
        mujoco.mj_forward(model, data)
        record(0)
        k = 0
        noise = None
        while k < n:
            if std > 0.0:
                j = k % NOISE_CHUNK
                if j == 0:
                    noise = rng.standard_normal((min(NOISE_CHUNK, n - k), 3)) * std
                cb.noise = tuple(noise[j].tolist())
            mujoco.mj_step(model, data)
            k += 1
            record(k)
            if field_scene and data.ncon and _touches_solid(data, ids):
                events.append(Event("ground", float(t[k]), tuple(pos[k].tolist())))
                if stop_at_events:
                    break
            if field_scene and pos[k, 1] < -radius:
                events.append(Event("passed_plate", float(t[k]), tuple(pos[k].tolist())))
                if stop_at_events:
                    break
    if k == n:
        events.append(Event("end", float(t[k]), tuple(pos[k].tolist())))
    s = slice(0, k + 1)
    traj = Trajectory(
        pitch=pitch,
        t=t[s].copy(),
        position=pos[s].copy(),
        velocity=vel[s].copy(),
        spin=world_spin(quat[s], bspin[s]),
        quaternion=quat[s].copy(),
        events=events,
        zone_contact=zone_hit[s].copy() if sensor >= 0 else None,
    )
    return traj


def _touches_solid(data: mujoco.MjData, ids: Ids) -> bool:
    """Any contact of the ball with something other than the (inert) strike zone."""
    for i in range(data.ncon):
        c = data.contact[i]
        g1, g2 = int(c.geom[0]), int(c.geom[1])
        if ids.ball_geom in (g1, g2) and ids.zone_geom not in (g1, g2):
            return True
    return False
