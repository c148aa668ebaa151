"""The MuJoCo path's one stepper: a compiled scene, a force law and a seed in, a trajectory out.

Contacts are stiff (a ball on dirt is in contact for about 2 ms, a ball on a bat for 1 ms), far
shorter than a 1 ms step can resolve (a 40 m/s ball moves 4 cm a step). So the ball looks
ahead: MuJoCo lists every solid geom within a few steps of the ball as an inactive contact
(the ball geom's ``gap``), and a step that starts that close to something solid is taken as
:data:`CONTACT_DT`-long sub-steps. The random force drawn for the step is held over its
sub-steps, so sub-stepping changes no random draw. Every sub-step is recorded.

Each new touch is an event named by the entity touched, placed where the ball reached it
(interpolated within the sub-step). A touch on a playing surface (the ground, the mound) at
more than a walking pace is an impact, resolved there and then as an impulse with the
surface's measured restitution, friction and ploughing (:mod:`.impact`); a touch on a moving
body with an impactor (a bat) is resolved by the impactor, also as an impulse; everything else
(a catcher's mitt, a ball at rest) is MuJoCo's contact. Near a moving body the look-ahead
counts the body's speed too.

Whatever moves in the scene acts through a controller (:mod:`.control`) called before every
step: a robot's brain, or a soccer actor's prescribed motion (a keeper's dive, posed again after
every sub-step, since the ball must not push it). Every one-degree-of-freedom joint is recorded
with the ball, and what a controller reports (the keeper's chosen dive) is kept in the
trajectory's ``controls``. The run ends once every judge has seen all it needs (each judge's stop
rules, on states and on events), else at ``sim.duration``.

:func:`ballthrow.physics.simulate.simulate` builds the scene, the law and the generator and runs
a :class:`Stepper`; the stepper's parts (:meth:`Stepper.start`, :meth:`Stepper.step`, ...) are
the loop written out once."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from ..pitch import Pitch
from ..scene.assemble import Ids, Scene
from .callback import PassiveForces
from .contacts import Contacts
from .control import Controller, controller_rngs
from .health import check_health
from .impact import IMPACT_SPEED, SURFACES, BallProps, impact
from .noise import Held, process_for
from .recorder import Recorder
from .trajectory import Event, Trajectory

if TYPE_CHECKING:
    from ..judges.base import Judge
    from .laws import ForceLaw

CONTACT_DT = 5e-5  # s: the longest sub-step near a contact (about 50 per ball-ground contact)
APPROACH_STEPS = 1.5  # sub-step when something solid is within this many steps' travel


def substeps(timestep: float) -> int:
    """How many sub-steps a step near a contact is cut into."""
    return max(1, math.ceil(timestep / CONTACT_DT - 1e-9))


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


class Stepper:
    """One run of ``pitch`` in a compiled ``scene`` (set up for this pitch: compiled for it, or
    :func:`~ballthrow.physics.simulate.reuse`-d), its ball under ``law``, its random force and
    controllers drawn from ``rng``, stopped by ``judges`` (their stop rules). ``controllers``
    replaces those the scene's robots and actors bring (made here, each on its own stream of
    ``rng``, when None). ``stop_at_events=False`` runs the whole duration; ``orientation`` is
    the ball's attitude at release (:func:`set_release`); ``native`` runs the force law compiled
    in the passive callback or as Python (None: ``BALLTHROW_NATIVE_CALLBACK``, native by default;
    :class:`~.callback.PassiveForces`).

    :meth:`run` is the whole run; its parts, in order, inside ``with stepper.forces:``
    (the law's passive forces, installed for this run's ``MjData``): :meth:`start`, :meth:`step`
    while ``k < n`` and it returns False, :meth:`end`, then :meth:`trajectory`. A stepper runs
    once: make a new one (on the same scene, not at the same time) for the next pitch."""

    def __init__(
        self,
        scene: Scene,
        pitch: Pitch,
        law: ForceLaw,
        rng: np.random.Generator,
        judges: Sequence[Judge],
        controllers: Sequence[Controller] | None = None,
        *,
        stop_at_events: bool = True,
        orientation: np.ndarray | None = None,
        native: bool | None = None,
    ):
        self.scene, self.pitch, self.law, self.rng = scene, pitch, law, rng
        self.model, self.ids = model, ids = scene.model, scene.ids
        self.data = data = mujoco.MjData(model)
        if controllers is None:
            rngs = controller_rngs(rng, len(scene.controllers), scene.streams)
            controllers = [f(scene, r) for f, r in zip(scene.controllers, rngs, strict=True)]
        self.controllers = list(controllers)
        self.followers = [c for c in self.controllers if c.follows]  # kinematic bodies, posed after every (sub-)step
        self.stop_at_events, self.orientation = stop_at_events, orientation
        self.h = pitch.sim.timestep
        self.n = n = pitch.sim.steps  # the run's steps at most
        self.process = process = process_for(pitch)
        self.held = Held(process, rng, n)
        self.noisy = process.std > 0.0  # a random force to draw every step
        self.n_sub = substeps(self.h)
        self.watchers = [w for j in judges if (w := (j.stop_rule(pitch), j.stop_event(pitch))) != (None, None)]
        self.rec = Recorder(model, data, ids, n + 1)
        self.contacts = Contacts(scene, model)
        self.forces = PassiveForces(data, ids.ball_body, ids.dof, law, label=f"pitch {pitch.name!r}", native=native)
        self.gravity = np.array([0.0, 0.0, -pitch.model.gravity])
        radius = pitch.ball.radius
        self.beta = pitch.ball.moment_of_inertia / (pitch.ball.mass * radius * radius)
        self.ball = BallProps(pitch.ball.mass, radius, self.beta)
        self.events: list[Event] = []
        self.touched: set[int] = set()  # geoms touched so far
        self.live = set(range(len(self.watchers)))  # judges still watching
        self.finished: list[tuple[int, str]] = []  # (watcher, event kind) that finished during this step
        self.stopped = False  # every judge has seen all it needs (with stop_at_events)
        self.ball_velocity = data.qvel[ids.dof : ids.dof + 3]  # a view, read every step
        self.warnings = data.warning.number  # MuJoCo's warning counters (a live view): never silently ignored
        self.nearest = math.inf  # distance to the nearest solid geom at the last scan
        self.k = 0  # steps taken

    def run(self) -> Trajectory:
        """The whole run: release, step until the judges have seen all they need or the
        duration is up, and the trajectory."""
        with self.forces:
            self.start()
            step, n = self.step, self.n
            while self.k < n and not step():
                pass
            self.end()
        return self.trajectory()

    def start(self) -> None:
        """The release state, the controllers' stance, state 0 recorded and scanned."""
        model, data = self.model, self.data
        set_release(model, data, self.ids, self.pitch, self.orientation)
        mujoco.mj_forward(model, data)
        if self.controllers:
            for c in self.controllers:
                c.start(model, data)  # a robot may take its stance
            mujoco.mj_forward(model, data)
        self.rec.record()
        self.nearest = self.scan()

    def step(self) -> bool:
        """One step of ``sim.timestep``: the held random force, the controllers, then one MuJoCo
        step, or sub-steps while a solid geom is within reach, each recorded, checked and
        scanned; then the judges' stop rules on the state. True: the run is over."""
        model, data, rec, forces = self.model, self.data, self.rec, self.forces
        if self.noisy:
            forces.noise = self.held.force(self.k)
        for c in self.controllers:
            c.act(model, data)
        h = self.h
        speed = math.sqrt(sum(x * x for x in self.ball_velocity.tolist()))
        near = self.nearest < APPROACH_STEPS * self.contacts.approach_speed(data, speed) * h + 1e-3
        sub = self.n_sub if near else 1  # sub-steps while a solid geom is within reach
        model.opt.timestep = h / sub
        pitch, followers, warnings, scan = self.pitch, self.followers, self.warnings, self.scan
        try:
            for _ in range(sub):
                mujoco.mj_step(model, data)
                forces.check(data.time)
                for c in followers:
                    c.follow(model, data)
                j = rec.record()  # may grow the arrays: index them after
                check_health(pitch, data, rec.state[j], warnings)
                rec.sense()
                nearest = scan()
        finally:
            model.opt.timestep = h
        self.nearest = nearest
        self.k += 1
        s = rec.state[rec.k]
        live, finished, watchers = self.live, self.finished, self.watchers
        for i in sorted(live):
            rule = watchers[i][0]
            kind = rule(rec.t[rec.k], s[0], s[1], s[2], s[7], s[8], s[9]) if rule is not None else None
            if kind is not None:
                finished.append((i, kind))
        if finished:
            self.finish(float(rec.t[rec.k]), s[:3])
            self.stopped = self.stop_at_events and not live
        return self.stopped

    def scan(self) -> float:
        """Look at the ball's contacts now, each new touch taken by :meth:`touch`: the distance
        to the nearest solid geom within the look-ahead (inf: none)."""
        contacts = self.contacts
        nearest = contacts.scan(self.data)
        for g, f in contacts.new_touches():
            self.touch(g, f)
        return nearest

    def touch(self, g: int, f: float) -> None:
        """A new touch of geom ``g``, reached a fraction ``f`` into the last (sub-)step: an event
        where it began (unless a resting ball's contact flickers), the judges' event rules, and
        an impact on a playing surface or an impactor's body resolved there as an impulse."""
        contacts, rec, scene, data = self.contacts, self.rec, self.scene, self.data
        k = rec.k
        # state k may already carry the contact's push: extrapolate from state k - 1 with
        # the free-flight acceleration of the step before it; a ball released touching something
        # (k = 0) touches it at the release itself
        dt = rec.t[k] - rec.t[k - 1] if k >= 1 else 0.0
        t0, tau = rec.t[max(k - 1, 0)], f * dt
        a = rec.state[max(k - 1, 0)]
        acc = (a[7:10] - rec.state[k - 2, 7:10]) / (t0 - rec.t[k - 2]) if k >= 2 else self.gravity
        p = a[:3] + a[7:10] * tau + 0.5 * acc * tau * tau
        v = a[7:10] + acc * tau
        n_ = contacts.normal[g]
        rot = np.empty(9)
        mujoco.mju_quat2Mat(rot, a[3:7])
        rot = rot.reshape(3, 3)
        impactor = scene.impactor_of[g] if scene.impactor_of else None
        hit = impactor.resolve(self.model, data, g, p, v, rot @ a[10:13], np.array(n_), self.ball) if impactor else None
        resting = hit is None and float(v @ n_) > -IMPACT_SPEED
        if not (resting and g in self.touched):  # a rolling ball's contact flickering on and off: one event
            detail = hit.detail if hit is not None else None
            event = Event(scene.event_of[g], float(t0 + tau), tuple(p.tolist()), tuple(v.tolist()), detail)
            self.events.append(event)
            for i in self.live:
                rule = self.watchers[i][1]
                kind = rule(event) if rule is not None else None
                if kind is not None:
                    self.finished.append((i, kind))
        self.touched.add(g)
        if hit is not None:  # the impactor's impulse (a bat)
            self._set_ball(k, p + hit.velocity * (dt - tau), hit.velocity, hit.spin, rot)
            contacts.distance[g] = 0.0
            return
        surface = scene.surface_at(g, p[0], p[1])
        if surface is None or resting:
            return  # MuJoCo's contact: not a playing surface, or resting / rolling on it
        n_ = contacts.normal_at(data, g, p)  # at the touch itself, not the penetrated state
        out = impact(*v, *(rot @ a[10:13]), *n_, self.ball.radius, self.beta, *SURFACES.get(surface).params)
        v_out, w_out = np.array(out[:3]), np.array(out[3:])
        self._set_ball(k, p + v_out * (dt - tau), v_out, w_out, rot)
        contacts.distance[g] = 0.0  # it has left the surface

    def _set_ball(self, k: int, p_out: np.ndarray, v_out: np.ndarray, w_out: np.ndarray, rot: np.ndarray) -> None:
        """Put the ball (and its recorded state k) where an impulse sent it: position, velocity
        and world spin ``w_out`` (stored in the body frame, through ``rot``, overwritten)."""
        data, q, v = self.data, self.ids.qpos, self.ids.dof
        data.qpos[q : q + 3] = p_out
        data.qvel[v : v + 3] = v_out
        mujoco.mju_quat2Mat(rot.reshape(9), data.qpos[q + 3 : q + 7])
        data.qvel[v + 3 : v + 6] = rot.T @ w_out
        self.rec.state[k, :3], self.rec.state[k, 7:13] = p_out, data.qvel[v : v + 6]

    def finish(self, t: float, position: np.ndarray) -> None:
        """The judges that finished during this step stop watching, each with its event (its
        kind, at ``t`` and ``position``) unless it names none."""
        for i, kind in self.finished:
            if i in self.live:
                self.live.discard(i)
                if kind:
                    self.events.append(Event(kind, t, tuple(position.tolist())))
        self.finished.clear()

    def end(self) -> None:
        """After the last step: sense the last state too, and an ``end`` event where no judge
        stopped the run."""
        rec = self.rec
        mujoco.mj_forward(self.model, self.data)
        rec.sensors[rec.k] = self.data.sensordata
        if not self.stopped:
            s = rec.state[rec.k]
            self.events.append(Event("end", float(rec.t[rec.k]), tuple(s[:3].tolist())))

    def trajectory(self) -> Trajectory:
        """The states recorded so far (row 0 the release) with their events, sensors, joints and
        the controllers' reports."""
        rec, scene = self.rec, self.scene
        m = rec.k + 1
        st = rec.state[:m]
        sensors = {name: rec.sensors[:m, scene.sensor(name)].copy() for name in scene.sensor_names()}
        return Trajectory(
            pitch=self.pitch,
            t=rec.t[:m].copy(),
            position=st[:, :3].copy(),
            velocity=st[:, 7:10].copy(),
            spin=world_spin(st[:, 3:7], st[:, 10:13]),
            quaternion=st[:, 3:7].copy(),
            events=self.events,
            sensors=sensors,
            joints=rec.joint_dict(m),
            free=rec.free_dict(m),
            controls={c.name: r for c in self.controllers if c.name and (r := c.report()) is not None},
        )
