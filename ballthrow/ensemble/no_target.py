"""The target rule of a judge that has no swept target (the soccer goal judges the crossing of
its plane and the touches instead): nothing is ever within reach."""

from __future__ import annotations

import numba


@numba.njit(cache=True)
def distance(x: float, y: float, z: float, a: float, b: float) -> float:
    return 1e300


@numba.njit(cache=True)
def sweep(
    x0: float, y0: float, z0: float, ux0: float, uy0: float, uz0: float,
    x1: float, y1: float, z1: float, ux1: float, uy1: float, uz1: float, h: float, a: float, b: float,
) -> float:  # fmt: skip
    return 1e300
