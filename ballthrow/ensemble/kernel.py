"""The ensemble engine's inner loop: one integrator step for N balls, as plain Python that
:mod:`.compiled` specialises and compiles with numba.

The file is a template: :mod:`.compiled` copies its source into the kernel cache with ``_force``
and ``_shape`` bound to a law's own pure functions (:mod:`ballthrow.physics.laws`: the force and
the shaping of the random draw) and ``_target`` / ``_sweep`` bound to the judge's compiled target
rule (the umpire's zone prism; a stub where the judge has none), under a name that hashes this file
and every module those come from, so an edited law or rule is never served from a stale cache. The
physics and the rules are therefore the ones the MuJoCo path uses. The step mirrors MuJoCo's
integrators on a free sphere: classic RK4 with the random force held over the step, or MuJoCo's
semi-implicit Euler. Spin decays as d(omega)/dt = -(c / I) omega in the world frame.

Per step it also raises the events the host (:mod:`.engine`) resolves: the ground plane, the
crossing of the judge's plane, the ball done behind it, the swept target, and touches of the
scene's capsules and spheres (goal posts, a keeper, a wall), given at the step's end time."""

from __future__ import annotations

import numpy as np

from ballthrow.physics.noise import band_update as _band

_TEMPLATE = "kernel.py is a template: use ballthrow.ensemble.compiled.step_for(law, target)"


def _force(vx: float, vy: float, vz: float, wx: float, wy: float, wz: float, p: np.ndarray):  # noqa: ANN202
    raise NotImplementedError(_TEMPLATE)


def _shape(nx, ny, nz, vx, vy, vz, wx, wy, wz, p):  # noqa: ANN001, ANN202
    raise NotImplementedError(_TEMPLATE)


def _target(x, y, z, a, b):  # noqa: ANN001, ANN202
    raise NotImplementedError(_TEMPLATE)


def _sweep(x0, y0, z0, ux0, uy0, uz0, x1, y1, z1, ux1, uy1, uz1, h, a, b):  # noqa: ANN001, ANN202
    raise NotImplementedError(_TEMPLATE)  # BIND-END


# flags a step sets per ball
CROSSED_PLATE = 1  # the centre crossed the judge's plane y = plane_y this step (going toward -y)
GROUND = 2  # touched the ground plane (z <= r at the end, or its ballistic path did)
PASSED = 4  # done: behind the judge's plane (y < pass_y)
OBSTACLE = 8  # overlaps one of the capsules at the end of the step (``hit`` says which)


def step(
    p: np.ndarray, r: np.ndarray, v: np.ndarray, w: np.ndarray, rng: np.random.Generator, noise_std: float,
    band: np.ndarray, coef: np.ndarray, active: np.ndarray, flags: np.ndarray, touched: np.ndarray,
    hit: np.ndarray, plan: np.ndarray, caps: np.ndarray, caps_y: np.ndarray, r_prev: np.ndarray, v_prev: np.ndarray,
    h: float, inv_m: float, g: float, decay: float, rk4: bool, ground: bool, watch: bool, target: bool,
    radius: float, plane_y: float, pass_y: float, ta: float, tb: float, t_lo: float, t_hi: float,
) -> int:  # fmt: skip
    """Advance every active ball one step in place. The random draw is three standard normals per
    ball from ``rng`` (numba's port of numpy's generator: the same stream as
    ``rng.standard_normal((n, 3))``) times ``noise_std``, or, where ``band`` has a row per ball, six
    normals stepping the band-limited process (``coef``: its coefficients this step); it is held
    over the step and shaped by the law. Where events are judged, keep the previous state in
    ``r_prev``/``v_prev`` and set ``flags``; ``touched`` records the swept ball meeting the target
    (``_target`` within ``radius``: the umpire's zone between y = t_lo and t_hi, parameters ta, tb);
    ``hit`` the capsule (rows of ``caps[plan[i]]``: end points, radius; y range in ``caps_y``)
    overlapped at the end of the step. Returns how many balls have flags."""
    flagged = 0
    noisy = noise_std > 0.0
    banded = band.shape[0] > 0
    ncap = caps.shape[1]
    for i in range(r.shape[0]):
        flags[i] = 0
        nx = ny = nz = 0.0
        if noise_std > 0.0:  # drawn for every ball, active or not: ball i's stream stays put
            if banded:
                for a in range(3):
                    n0, n1 = rng.standard_normal(), rng.standard_normal()
                    band[i, 2 * a], band[i, 2 * a + 1] = _band(band[i, 2 * a], band[i, 2 * a + 1], n0, n1, coef)
                nx, ny, nz = band[i, 0] * noise_std, band[i, 2] * noise_std, band[i, 4] * noise_std
            else:
                nx, ny, nz = (
                    rng.standard_normal() * noise_std,
                    rng.standard_normal() * noise_std,
                    rng.standard_normal() * noise_std,
                )
        if not active[i]:
            continue
        x0, y0, z0 = r[i, 0], r[i, 1], r[i, 2]
        vx, vy, vz = v[i, 0], v[i, 1], v[i, 2]
        wx, wy, wz = w[i, 0], w[i, 1], w[i, 2]
        if rk4:
            f1 = _force(vx, vy, vz, wx, wy, wz, p)
            e1 = _shape(nx, ny, nz, vx, vy, vz, wx, wy, wz, p) if noisy else (0.0, 0.0, 0.0)
            a1x, a1y, a1z = (f1[0] + e1[0]) * inv_m, (f1[1] + e1[1]) * inv_m, (f1[2] + e1[2]) * inv_m - g
            k = 0.5 * h
            v2x, v2y, v2z = vx + k * a1x, vy + k * a1y, vz + k * a1z
            s2 = 1.0 - k * decay
            f2 = _force(v2x, v2y, v2z, wx * s2, wy * s2, wz * s2, p)
            e2 = _shape(nx, ny, nz, v2x, v2y, v2z, wx * s2, wy * s2, wz * s2, p) if noisy else (0.0, 0.0, 0.0)
            a2x, a2y, a2z = (f2[0] + e2[0]) * inv_m, (f2[1] + e2[1]) * inv_m, (f2[2] + e2[2]) * inv_m - g
            v3x, v3y, v3z = vx + k * a2x, vy + k * a2y, vz + k * a2z
            s3 = 1.0 - k * decay * s2
            f3 = _force(v3x, v3y, v3z, wx * s3, wy * s3, wz * s3, p)
            e3 = _shape(nx, ny, nz, v3x, v3y, v3z, wx * s3, wy * s3, wz * s3, p) if noisy else (0.0, 0.0, 0.0)
            a3x, a3y, a3z = (f3[0] + e3[0]) * inv_m, (f3[1] + e3[1]) * inv_m, (f3[2] + e3[2]) * inv_m - g
            v4x, v4y, v4z = vx + h * a3x, vy + h * a3y, vz + h * a3z
            s4 = 1.0 - h * decay * s3
            f4 = _force(v4x, v4y, v4z, wx * s4, wy * s4, wz * s4, p)
            e4 = _shape(nx, ny, nz, v4x, v4y, v4z, wx * s4, wy * s4, wz * s4, p) if noisy else (0.0, 0.0, 0.0)
            a4x, a4y, a4z = (f4[0] + e4[0]) * inv_m, (f4[1] + e4[1]) * inv_m, (f4[2] + e4[2]) * inv_m - g
            c = h / 6.0
            r[i, 0] = x0 + c * (vx + 2.0 * v2x + 2.0 * v3x + v4x)
            r[i, 1] = y0 + c * (vy + 2.0 * v2y + 2.0 * v3y + v4y)
            r[i, 2] = z0 + c * (vz + 2.0 * v2z + 2.0 * v3z + v4z)
            v[i, 0] = vx + c * (a1x + 2.0 * a2x + 2.0 * a3x + a4x)
            v[i, 1] = vy + c * (a1y + 2.0 * a2y + 2.0 * a3y + a4y)
            v[i, 2] = vz + c * (a1z + 2.0 * a2z + 2.0 * a3z + a4z)
            sw = 1.0 - c * decay * (1.0 + 2.0 * s2 + 2.0 * s3 + s4)
        else:  # MuJoCo's semi-implicit Euler: velocity first, then position with the new velocity
            f1 = _force(vx, vy, vz, wx, wy, wz, p)
            e1 = _shape(nx, ny, nz, vx, vy, vz, wx, wy, wz, p) if noisy else (0.0, 0.0, 0.0)
            v[i, 0] = vx + h * (f1[0] + e1[0]) * inv_m
            v[i, 1] = vy + h * (f1[1] + e1[1]) * inv_m
            v[i, 2] = vz + h * ((f1[2] + e1[2]) * inv_m - g)
            r[i, 0] = x0 + h * v[i, 0]
            r[i, 1] = y0 + h * v[i, 1]
            r[i, 2] = z0 + h * v[i, 2]
            sw = 1.0 - h * decay
        w[i, 0] = wx * sw
        w[i, 1] = wy * sw
        w[i, 2] = wz * sw
        if not (ground or watch or ncap):
            continue
        r_prev[i, 0], r_prev[i, 1], r_prev[i, 2] = x0, y0, z0
        v_prev[i, 0], v_prev[i, 1], v_prev[i, 2] = vx, vy, vz
        x1, y1, z1 = r[i, 0], r[i, 1], r[i, 2]
        fl = 0
        if ground and (z1 <= radius or z0 + vz * h - 0.5 * g * h * h <= radius):
            fl |= GROUND
        if watch:
            if y0 >= plane_y > y1:
                fl |= CROSSED_PLATE
            if y1 < pass_y:
                fl |= PASSED
        if ncap and caps_y[0] - radius <= y1 <= caps_y[1] + radius:
            q = plan[i]
            for j in range(ncap):
                cap = caps[q, j]
                rr = cap[6] + radius
                if y1 < min(cap[1], cap[4]) - rr or y1 > max(cap[1], cap[4]) + rr:
                    continue
                ex, ey, ez = cap[3] - cap[0], cap[4] - cap[1], cap[5] - cap[2]
                dx, dy, dz = x1 - cap[0], y1 - cap[1], z1 - cap[2]
                ee = ex * ex + ey * ey + ez * ez
                s = (dx * ex + dy * ey + dz * ez) / ee if ee > 0.0 else 0.0
                s = 0.0 if s < 0.0 else (1.0 if s > 1.0 else s)
                dx, dy, dz = dx - s * ex, dy - s * ey, dz - s * ez
                if dx * dx + dy * dy + dz * dz <= rr * rr:
                    fl |= OBSTACLE
                    hit[i] = j
                    break
        flags[i] = fl
        flagged += fl != 0
        if not target:
            continue
        # the target spans t_lo <= y <= t_hi: only steps near it can touch. The distance is
        # 1-Lipschitz along the path; a step's arc is at most its chord plus the Hermite bulge.
        if touched[i] or min(y0, y1) - 2.0 * abs(y1 - y0) - 0.1 > t_hi + radius:
            continue
        chord = ((x1 - x0) ** 2 + (y1 - y0) ** 2 + (z1 - z0) ** 2) ** 0.5
        dv = ((v[i, 0] - vx) ** 2 + (v[i, 1] - vy) ** 2 + (v[i, 2] - vz) ** 2) ** 0.5
        arc = chord + 0.25 * h * dv
        if min(y0, y1) - arc <= t_hi + radius and max(y0, y1) + arc >= t_lo - radius:
            d1 = _target(x1, y1, z1, ta, tb)
            if d1 <= radius:
                touched[i] = True
            elif min(_target(x0, y0, z0, ta, tb), d1) - 0.5 * arc <= radius:
                d = _sweep(x0, y0, z0, vx, vy, vz, x1, y1, z1, v[i, 0], v[i, 1], v[i, 2], h, ta, tb)
                touched[i] = d <= radius
    return flagged
