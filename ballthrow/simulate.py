"""One pitch through MuJoCo: compile the scene, install the passive callback, step, record."""

from __future__ import annotations

import mujoco
import numpy as np

from . import umpire
from .callback import PassiveForces
from .forces import law_for, noise_force_std
from .pitch import Pitch
from .scene import Ids, compile_pitch
from .trajectory import Event, Trajectory

NOISE_CHUNK = 4096  # steps of noise drawn at a time (same numbers as drawing step by step)


def rng_for(seed: int | np.random.SeedSequence) -> np.random.Generator:
    """The one kind of generator every path uses: numpy's SFC64 (17% faster normals than the
    default PCG64, which matters to the ensemble engine) seeded by a SeedSequence."""
    ss = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    return np.random.Generator(np.random.SFC64(ss))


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
    zone_sensor: bool = True,
) -> Trajectory:
    """Simulate ``pitch``. Randomness comes from ``rng`` if given, else from ``seed``
    (default: the pitch's ``sim.seed``). In the field scene the run stops when the ball
    touches the ground, or is wholly behind home plate; else at ``sim.duration``.
    ``zone_sensor=False`` compiles the field without the zone's contact pair and sensor
    (the call then rests on the swept-ball check alone)."""
    model, ids = compile_pitch(pitch, zone_sensor=zone_sensor)
    data = mujoco.MjData(model)
    law = law_for(pitch)
    rng = rng or rng_for(pitch.sim.seed if seed is None else seed)
    h = pitch.sim.timestep
    std = noise_force_std(pitch.model.noise, h, pitch.model.noise_scaling)
    n = pitch.sim.steps
    field_scene = pitch.scene == "field"
    radius = pitch.ball.radius
    half_g_h2 = 0.5 * pitch.model.gravity * h * h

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
            # mj_step senses and collides at the start of the step: what it reports now is state k - 1
            if sensor >= 0:
                zone_hit[k - 1] = data.sensordata[sensor] > 0
            # The ground plane is checked by geometry, not by the contact list (RK4 collides at
            # sub-stages, and a long step can dip into the ground and bounce out between two
            # recorded states): state k is down, or state k-1's ballistic path reached z = r.
            if field_scene and (pos[k, 2] <= radius or pos[k - 1, 2] + vel[k - 1, 2] * h - half_g_h2 <= radius):
                touch, v_touch = _touchdown(t, pos, vel, k, radius, h, pitch.model.gravity)
                events.append(touch)
                if stop_at_events:  # state k may already carry the bounce: end on the touchdown itself
                    t[k], pos[k], vel[k] = touch.t, touch.position, v_touch
                    quat[k], bspin[k] = quat[k - 1], bspin[k - 1]
                    break
            if field_scene and data.ncon and _touching(data, ids) not in (-1, ids.ground_geom):
                events.append(Event("ground", float(t[k]), tuple(pos[k].tolist())))  # the mound
                if stop_at_events:
                    break
            if field_scene and pos[k, 1] < -radius:
                events.append(Event("passed_plate", float(t[k]), tuple(pos[k].tolist())))
                if stop_at_events:
                    break
        if sensor >= 0:  # sense the last state too
            mujoco.mj_forward(model, data)
            zone_hit[k] = data.sensordata[sensor] > 0
    if k == n and not (stop_at_events and events):  # ran out of time rather than stopped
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
    if field_scene:
        umpire.call_pitch(traj)
    return traj


def _touching(data: mujoco.MjData, ids: Ids) -> int:
    """The solid geom (not the inert zone) the ball touches in the last contact list; -1 if none."""
    for i in range(data.ncon):
        c = data.contact[i]
        g1, g2 = int(c.geom[0]), int(c.geom[1])
        if ids.ball_geom in (g1, g2) and ids.zone_geom not in (g1, g2) and c.dist < 0:
            return g2 if g1 == ids.ball_geom else g1
    return -1


def _touchdown(
    t: np.ndarray, pos: np.ndarray, vel: np.ndarray, k: int, r: float, h: float, g: float
) -> tuple[Event, np.ndarray]:
    """The ``ground`` event in step k-1 -> k, when the centre came down to z = r, and the
    velocity then. State k may already carry the bounce, so the touchdown is extrapolated from
    state k-1 with its acceleration (from the step before it; gravity alone at the release)."""
    if k == 0 or pos[k - 1, 2] <= r:
        return Event("ground", float(t[k]), tuple(pos[k].tolist())), vel[k].copy()
    acc = (vel[k - 1] - vel[k - 2]) / h if k >= 2 else np.array([0.0, 0.0, -g])
    tau = float(touchdown_delay(pos[k - 1, 2] - r, vel[k - 1, 2], acc[2], h))
    p = pos[k - 1] + vel[k - 1] * tau + 0.5 * acc * tau * tau
    return Event("ground", float(t[k - 1] + tau), tuple(p.tolist())), vel[k - 1] + acc * tau


def touchdown_delay(z: np.ndarray, vz: np.ndarray, az: np.ndarray, h: float) -> np.ndarray:
    """Time after a state at height z above touchdown, falling at vz with acceleration az, when
    z + vz tau + az tau^2 / 2 = 0 (the first root ahead), clipped to the step [0, h]; h where
    the path does not come down within reach. Floats or arrays: both the MuJoCo path and the
    ensemble engine use it."""
    z, vz, az = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (z, vz, az)))
    disc = vz * vz - 2 * az * z
    with np.errstate(divide="ignore", invalid="ignore"):
        linear = np.where(vz < 0, -z / vz, h)
        root = np.sqrt(np.maximum(disc, 0.0))
        near, far = (-vz - root) / az, (-vz + root) / az
        quadratic = np.where(disc >= 0, np.where(near < 0, far, near), h)
    return np.clip(np.where(np.abs(az) < 1e-12, linear, quadratic), 0.0, h)
