"""The passive force of one ball, natively: what :class:`ballthrow.physics.callback.PassiveForces`
does in Python, as a numba ``cfunc`` that MuJoCo's ``mjcb_passive`` reaches without the GIL.

The file is a template, like the ensemble engine's kernel: :mod:`.native` copies its source into
the kernel cache with ``_force`` and ``_shape`` bound to one law's own pure functions (the very
ones the Python callback calls, compiled with numba), ``_ATTITUDE`` to whether the law reads the
attitude and ``_SHAPED`` to whether it shapes the random draw, under a file name that hashes this
file, :mod:`.native` and every module the law's kernels come from, and compiles :func:`apply`.

:func:`apply` reads the simulation's block (:mod:`.native`'s layout: the addresses of the ball's
``qvel``, ``qfrc_passive``, ``xmat`` and ``xquat`` rows, the torque coefficient, the held random
draw, the law's parameters) and adds the force and the torque to ``qfrc_passive`` with the same
arithmetic, in the same order, as the Python callback: the same bits. A law that raises (numba
keeps Python's ``ZeroDivisionError``) or gives a non-finite force adds nothing and leaves a flag
and the state it was called in, which the caller turns into the Python path's error."""

from __future__ import annotations

import math

import numba
import numpy as np

from ballthrow.physics.native import (
    ATTITUDE_LENGTH,
    ERROR,
    ERROR_FORCE,
    ERROR_NON_FINITE,
    ERROR_SHAPE,
    HEADER,
    INPUTS,
    NOISE,
    NPARAMS,
    OUTPUTS,
    QFRC,
    QVEL,
    XMAT,
    XQUAT,
    C,
)
from ballthrow.physics.native_jit import pointer

_TEMPLATE = "passive_kernel.py is a template: use ballthrow.physics.native.compiled_for(law)"
_ATTITUDE = False  # whether the bound law reads the attitude
_SHAPED = False  # whether the bound law shapes the held random draw (a noise_kernel)


def _force(vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, p):  # noqa: ANN001, ANN202
    raise NotImplementedError(_TEMPLATE)


def _shape(nx, ny, nz, vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, p):  # noqa: ANN001, ANN202
    raise NotImplementedError(_TEMPLATE)  # BIND-END


@numba.njit(inline="always")
def _flag(b, kind, vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, nx, ny, nz):  # noqa: ANN001, ANN202
    """Keep the first failure of the run: its kind and the state the law was called in (True:
    this is the first)."""
    if b[ERROR] != 0.0:
        return False
    b[ERROR] = kind
    b[INPUTS], b[INPUTS + 1], b[INPUTS + 2] = vx, vy, vz
    b[INPUTS + 3], b[INPUTS + 4], b[INPUTS + 5] = wx, wy, wz
    b[INPUTS + 6], b[INPUTS + 7], b[INPUTS + 8], b[INPUTS + 9] = qw, qx, qy, qz
    b[INPUTS + 10], b[INPUTS + 11], b[INPUTS + 12] = nx, ny, nz
    return True


def apply(m, d, block):  # noqa: ANN001, ANN201 - cfunc void(void*, void*, void*)
    """Add the law's force and the spin torque to the ball's rows of ``qfrc_passive``."""
    head = numba.carray(block, HEADER, dtype=np.int64)
    b = numba.carray(block, HEADER + head[NPARAMS], dtype=np.float64)
    p = b[HEADER:]
    qvel = numba.carray(pointer(head[QVEL]), 6, dtype=np.float64)
    xmat = numba.carray(pointer(head[XMAT]), 9, dtype=np.float64)
    vx, vy, vz, bx, by, bz = qvel[0], qvel[1], qvel[2], qvel[3], qvel[4], qvel[5]
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = xmat[0], xmat[1], xmat[2], xmat[3], xmat[4], xmat[5], xmat[6], xmat[7], xmat[8]
    # world-frame spin = R @ body-frame spin
    wx = r0 * bx + r1 * by + r2 * bz
    wy = r3 * bx + r4 * by + r5 * bz
    wz = r6 * bx + r7 * by + r8 * bz
    qw, qx, qy, qz = 1.0, 0.0, 0.0, 0.0
    if _ATTITUDE:
        xquat = numba.carray(pointer(head[XQUAT]), ATTITUDE_LENGTH, dtype=np.float64)
        qw, qx, qy, qz = xquat[0], xquat[1], xquat[2], xquat[3]
    nx, ny, nz = b[NOISE], b[NOISE + 1], b[NOISE + 2]
    try:
        fx, fy, fz = _force(vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, p)
    except Exception:  # noqa: BLE001 - kept for check(), as the Python callback keeps it
        _flag(b, ERROR_FORCE, vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, nx, ny, nz)
        return
    if _SHAPED and (nx != 0.0 or ny != 0.0 or nz != 0.0):
        try:
            nx, ny, nz = _shape(nx, ny, nz, vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, p)
        except Exception:  # noqa: BLE001
            _flag(b, ERROR_SHAPE, vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, b[NOISE], b[NOISE + 1], b[NOISE + 2])
            return
    if not (math.isfinite(fx) and math.isfinite(fy) and math.isfinite(fz)
            and math.isfinite(nx) and math.isfinite(ny) and math.isfinite(nz)):  # fmt: skip
        if _flag(b, ERROR_NON_FINITE, vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, b[NOISE], b[NOISE + 1], b[NOISE + 2]):
            b[OUTPUTS], b[OUTPUTS + 1], b[OUTPUTS + 2] = fx + nx, fy + ny, fz + nz
        return
    c = b[C]
    q = numba.carray(pointer(head[QFRC]), 6, dtype=np.float64)
    q[0] += fx + nx
    q[1] += fy + ny
    q[2] += fz + nz
    q[3] -= c * bx  # torque -c omega: isotropic, so the same law in the body frame
    q[4] -= c * by
    q[5] -= c * bz
