"""Driving a robot's joints: computed-torque control through motors with force-speed limits.

Every robot motor here is a MuJoCo ``general`` actuator with a straight force-speed line,
force = F_stall (u - qdot / v_max), u in [-1, 1] (a DC or linear motor with its back EMF): the
stall force is the force limit and v_max the speed it cannot exceed. A controller asks for joint
accelerations; :meth:`Drive.command` turns them into forces with the robot's own mass matrix
and bias forces (gravity, Coriolis, the joints' damping), then into the motor inputs, clipped
to [-1, 1]: what the motors cannot give, the robot does not get.

:func:`servo` is the time-optimal approach to a target under an acceleration and a speed limit
(the braking curve sqrt(2 a d)), with a linear zone near the target."""

from __future__ import annotations

import math

import mujoco
import numpy as np


class Drive:
    """A robot's joints (by full name) and the motor driving each (actuator of the same name)."""

    def __init__(self, model: mujoco.MjModel, names: list[str]):
        self.names = names
        jnt = [model.joint(n).id for n in names]
        self.qadr = np.array([model.jnt_qposadr[j] for j in jnt])
        self.dof = np.array([model.jnt_dofadr[j] for j in jnt])
        self.act = np.array([model.actuator(n).id for n in names])
        self.stall = model.actuator_gainprm[self.act, 0].copy()
        self.back_emf = -model.actuator_biasprm[self.act, 2].copy()  # F_stall / v_max
        self.vmax = self.stall / self.back_emf
        self.damping = model.dof_damping[self.dof].copy()
        self.range = model.jnt_range[jnt].copy()
        self._mass = np.zeros((model.nv, model.nv))
        self._block = np.ix_(self.dof, self.dof)

    def q(self, data: mujoco.MjData) -> np.ndarray:
        return data.qpos[self.qadr].copy()

    def qd(self, data: mujoco.MjData) -> np.ndarray:
        return data.qvel[self.dof].copy()

    def command(self, model: mujoco.MjModel, data: mujoco.MjData, qdd: np.ndarray) -> np.ndarray:
        """Ask for joint accelerations ``qdd``; returns the motor inputs written to ``data.ctrl``.
        The mass matrix and bias forces are the last step's (one controller tick old)."""
        mujoco.mj_fullM(model, data, self._mass)
        m = self._mass[self._block]
        qd = data.qvel[self.dof]
        force = m @ qdd + data.qfrc_bias[self.dof] + self.damping * qd
        u = np.minimum(np.maximum((force + self.back_emf * qd) / self.stall, -1.0), 1.0)
        data.ctrl[self.act] = u
        return u


def servo(error: float, velocity: float, accel: float, vmax: float, gain: float = 40.0, kv: float = 60.0) -> float:
    """Acceleration that brings a joint to rest at ``error`` ahead of it as fast as ``accel`` and
    ``vmax`` allow: follow the braking curve, the linear zone ``gain * error`` near the target,
    with a velocity loop of gain ``kv``."""
    want = math.copysign(min(vmax, math.sqrt(2.0 * accel * abs(error)), gain * abs(error)), error)
    return max(-accel, min(accel, kv * (want - velocity)))
