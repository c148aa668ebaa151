"""The MuJoCo passive-force callback: a thin adapter from ``mjData`` to a force law.

``mjcb_passive`` is process-global: :class:`PassiveForces` installs itself on ``__enter__``
and restores what was there before on ``__exit__``. It adds to ``qfrc_passive`` (MuJoCo may
have put joint damping or fluid forces there) and never overwrites it.

With RK4 MuJoCo calls it four times per step; the random force is therefore drawn once per
step by the caller and stored in :attr:`noise` (a world-frame force held over the step)."""

from __future__ import annotations

from typing import Any

import mujoco

from .forces import ForceLaw
from .scene import Ids


class PassiveForces:
    def __init__(self, data: mujoco.MjData, ids: Ids, law: ForceLaw):
        a = ids.dof
        self._data = data
        # memoryviews of MjData's own buffers: item access on them is ~10x cheaper than numpy's
        self._qvel = memoryview(data.qvel[a : a + 6])
        self._qfrc = memoryview(data.qfrc_passive[a : a + 6])
        self._xmat = memoryview(data.xmat[ids.ball_body])
        self._force = law.kernel
        self._params = law.params
        self._c = law.torque_coefficient
        self.noise = (0.0, 0.0, 0.0)
        self._previous: Any = None

    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        if data is not self._data:
            return  # another simulation in this process (e.g. a renderer's scratch data)
        vx, vy, vz, bx, by, bz = self._qvel.tolist()
        r0, r1, r2, r3, r4, r5, r6, r7, r8 = self._xmat.tolist()
        # world-frame spin = R @ body-frame spin
        wx = r0 * bx + r1 * by + r2 * bz
        wy = r3 * bx + r4 * by + r5 * bz
        wz = r6 * bx + r7 * by + r8 * bz
        fx, fy, fz = self._force(vx, vy, vz, wx, wy, wz, self._params)
        nx, ny, nz = self.noise
        c = self._c
        q = self._qfrc
        q[0] += fx + nx
        q[1] += fy + ny
        q[2] += fz + nz
        q[3] -= c * bx  # torque -c omega: isotropic, so the same law in the body frame
        q[4] -= c * by
        q[5] -= c * bz

    def __enter__(self) -> PassiveForces:
        self._previous = mujoco.get_mjcb_passive()
        mujoco.set_mjcb_passive(self)
        return self

    def __exit__(self, *exc: object) -> None:
        mujoco.set_mjcb_passive(self._previous)
