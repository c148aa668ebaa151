"""One pitch of the game on the MuJoCo path: the player's choice (a preset, or its speed,
spin rate, spin axis) aimed at a point of the board by the aim solver, then thrown with the
difficulty's release scatter and gusts through ``ballthrow.throw`` in the field scene, judged
by the strike board. Everything here is a plain function of its arguments
and a seed, so it runs on any process of a pool (:mod:`ballthrow.web.pool`)."""

from __future__ import annotations

import dataclasses
import functools
import math
import threading
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..judges import judges_for
from ..physics import hermite
from ..physics.random import rng_for, scattered
from ..physics.trajectory import Trajectory
from ..pitch import Pitch, load_pitch
from ..scene.assemble import Scene, compile_scene
from ..throw import throw
from ..units import INCH, MPS_TO_MPH, RADS_TO_RPM
from . import aim
from . import board as board_layout
from .difficulty import difficulty

PRESETS = ("four-seam", "sinker", "curveball", "slider", "changeup")
DEFAULT_PRESET = "four-seam"  # what a pitch with "pitch": null starts from
JUDGES = ("strike_board",)  # the game's judge: the board (the call, and its stop rule ends the run)
# RK4 at 4 ms: the crossing moves < 0.01 in from 1 ms (tests/game), and it is 250 states a second
TIMESTEP = 0.004
DURATION = 3.0  # s: long enough for a 20 mph lob to arrive
SAMPLE_RATE = 240.0  # Hz: the trajectory the page animates


@dataclass(frozen=True)
class Choice:
    """What the player asked for, in SI (validated by the caller)."""

    preset: str
    speed: float  # m/s at release
    spin_rate: float  # rad/s
    spin_axis: float  # deg, Statcast's convention (180 = backspin)
    aim_x: float  # m, on the plane of the plate's front edge
    aim_z: float


def preset_defaults(name: str) -> dict[str, float]:
    """A game preset's speed (mph), spin (rpm) and spin axis (deg), as the page shows them."""
    p = _preset(name)
    r = p.release
    return {
        "speed_mph": float(np.linalg.norm(r.velocity)) * MPS_TO_MPH,
        "spin_rpm": float(r.spin_rate or np.linalg.norm(r.spin)) * RADS_TO_RPM,
        "spin_axis_deg": float(r.axis),
        "active_spin": float(r.active_spin if r.active_spin is not None else 1.0),
        "release_m": [float(x) for x in r.position],
        "description": p.description,
    }


@functools.cache
def _preset(name: str) -> Pitch:
    return load_pitch(name)  # parsed once per process (a Pitch is immutable)


def base_pitch(choice: Choice) -> Pitch:
    """The preset with the player's speed and spin, at the game's step, noiseless."""
    p = _preset(choice.preset)
    r = p.release
    v = np.asarray(r.velocity, dtype=float)
    velocity = tuple((v / np.linalg.norm(v) * choice.speed).tolist())
    release = dataclasses.replace(r, velocity=velocity, spin_rate=choice.spin_rate, spin_axis=choice.spin_axis,
                                  spin_tilt=None, active_spin=r.active_spin if r.active_spin is not None else 1.0)  # fmt: skip
    sim = dataclasses.replace(p.sim, timestep=TIMESTEP, duration=DURATION)
    return p.replace(release=release, sim=sim, model=dataclasses.replace(p.model, noise=0.0), name=choice.preset)


def sample(traj: Trajectory, rate: float = SAMPLE_RATE) -> dict[str, list[float]]:
    """The path on a uniform grid (plus every event's moment, so a bounce is drawn where it
    happens): position by the step's cubic Hermite, orientation turned by the spin."""
    t_end = float(traj.t[-1])
    grid = np.arange(0.0, t_end, 1.0 / rate)
    times = np.unique(np.concatenate([grid, [t_end], [e.t for e in traj.events if 0 <= e.t <= t_end]]))
    at = hermite.resample(traj.t, traj.position, traj.velocity, times)
    k, pos = at.k, at.position
    quat = _turn(traj.quaternion[k], traj.spin[k], (times - traj.t[k]))
    return {
        "t": np.round(times, 5).tolist(),
        "x": np.round(pos[:, 0], 4).tolist(),
        "y": np.round(pos[:, 1], 4).tolist(),
        "z": np.round(pos[:, 2], 4).tolist(),
        "q": np.round(quat, 4).ravel().tolist(),  # w, x, y, z per sample, flattened
    }


def _turn(q: np.ndarray, w: np.ndarray, dt: np.ndarray) -> np.ndarray:
    """Quaternions q (n, 4) turned by the world-frame spin w (n, 3) for dt (n): dq(w dt) q."""
    rate = np.linalg.norm(w, axis=1)
    half = 0.5 * rate * dt
    axis = w / np.where(rate > 0, rate, 1.0)[:, None]
    dw, dv = np.cos(half), np.sin(half)[:, None] * axis
    qw, qv = q[:, 0], q[:, 1:]
    out_w = dw * qw - (dv * qv).sum(axis=1)
    out_v = dw[:, None] * qv + qw[:, None] * dv + np.cross(dv, qv)
    out = np.column_stack([out_w, out_v])
    return out / np.linalg.norm(out, axis=1)[:, None]


_local = threading.local()


def _scene(pitch: Pitch) -> Scene:
    """This thread's compiled game scene (the field, the ball, the board): every game pitch has
    the same, so it is compiled once per thread, not once per pitch (half a pitch's time)."""
    cache = _local.__dict__.setdefault("scenes", {})
    key = (pitch.scene, pitch.ball, pitch.zone, pitch.robots)
    if key not in cache:
        cache[key] = compile_scene(pitch, judges_for(pitch, JUDGES))
    return cache[key]


def play(choice: Choice, level: str, seed: np.random.SeedSequence) -> dict[str, Any]:
    """Aim, scatter and throw one pitch; the raw facts the game's rules then score."""
    diff = difficulty(level)
    solved = aim.solve(base_pitch(choice), choice.aim_x, choice.aim_z)
    scatter_seed, gust_seed = seed.spawn(2)
    drawn = scattered(solved.pitch, rng_for(scatter_seed), diff.scatter)
    pitch = drawn.replace(model=dataclasses.replace(drawn.model, noise=diff.gusts))
    thrown = throw(pitch, gust_seed, judges=JUDGES, scene=_scene(pitch))
    traj = thrown.trajectory
    board = thrown.verdicts["strike_board"]
    plate = board.plate
    release_speed = float(np.linalg.norm(pitch.release.velocity))
    return {
        "trajectory": sample(traj),
        "call": board.outcome or "ball",
        "touched": list(board.touched),
        "board_reason": board.reason,
        "plate_x_in": None if plate is None else plate.x / INCH,
        "plate_z_in": None if plate is None else plate.z / INCH,
        "plate_speed_mph": None if plate is None else plate.speed * MPS_TO_MPH,
        "bounced": board.bounced,
        "speed_mph": release_speed * MPS_TO_MPH,
        "spin_rpm": float(np.linalg.norm(pitch.release.spin)) * RADS_TO_RPM,
        "release": list(pitch.release.position),
        "events": [{"kind": e.kind, "t": e.t, "position": list(e.position)} for e in traj.events],
        "miss": miss(choice, solved.pitch, drawn, None if plate is None else (plate.x, plate.z)),
        "aim": {
            "x_in": choice.aim_x / INCH,
            "z_in": choice.aim_z / INCH,
            "sims": solved.sims,
            "error_in": solved.error / INCH if math.isfinite(solved.error) else None,
            "converged": solved.converged,
        },
    }


# what moved the ball off its aim point, in the order the pitch meets them: the aim solver's
# residual, the release scatter (where and how the hand let go), the spin's scatter, the gusts
MISS_TERMS = ("aim", "release", "spin", "gust")
MISS_NAMES = {"aim": "the aim solver", "release": "release scatter", "spin": "spin scatter", "gust": "gust"}
ON_TARGET_IN = 1.0  # a crossing this close to the aim point is on target: no reason is named


def miss(
    choice: Choice, solved: Pitch, drawn: Pitch, crossing: tuple[float, float] | None
) -> dict[str, Any] | None:
    """Why the ball crossed the board where it did rather than at the aim point: the shift (in)
    from each random term, telescoping exactly to the crossing minus the aim point. Each term is
    the change of the crossing when it is added to the ones before (``aim.engine_crossing``, the
    noiseless engine, 1e-9 m from the MuJoCo path): the solved pitch, then the drawn release
    position and velocity with the solved spin, then the drawn spin, then the gusts (the throw's
    own crossing). None if the ball never crossed the board's plane."""
    if crossing is None:
        return None
    release = solved.replace(release=solved.release.explicit(position=drawn.release.position,
                                                             velocity=drawn.release.velocity))  # fmt: skip
    steps = [(choice.aim_x, choice.aim_z), aim.engine_crossing(solved), aim.engine_crossing(release),
             aim.engine_crossing(drawn), crossing]  # fmt: skip
    if any(c is None for c in steps):  # a noiseless stage that never crosses: say only the total
        steps = [steps[0], *([None] * 3), crossing]
    terms = {}
    for name, a, b in zip(MISS_TERMS, steps[:-1], steps[1:], strict=True):
        if a is not None and b is not None:
            terms[name] = [(b[0] - a[0]) / INCH, (b[1] - a[1]) / INCH]
    off = [(crossing[0] - choice.aim_x) / INCH, (crossing[1] - choice.aim_z) / INCH]
    zone = solved.zone
    aimed = board_layout.panel_at(choice.aim_x, choice.aim_z, zone.bottom, zone.top)
    landed = board_layout.panel_at(*crossing, zone.bottom, zone.top)
    main = max(terms, key=lambda k: math.hypot(*terms[k])) if terms else None
    on_target = math.hypot(*off) < ON_TARGET_IN
    return {
        "aim_in": [choice.aim_x / INCH, choice.aim_z / INCH],
        "crossing_in": [crossing[0] / INCH, crossing[1] / INCH],
        "off_in": off,
        "terms_in": terms,
        "main": None if on_target else main,
        "aimed_panel": aimed,
        "landed_panel": landed,
        "summary": miss_summary(aimed, landed, off, None if on_target else main),
    }


def miss_summary(aimed: int | None, landed: int | None, off: list[float], main: str | None) -> str:
    """The call spelled out, e.g. "aimed 5, landed 3: 4.1 in high, 6.0 in right (gust)"; left and right as the catcher sees
    the board (1 2 3 from his left), as its panels are numbered."""
    def where(n: int | None) -> str:
        return f"{n}" if n is not None else "off the board"

    dx, dz = off
    parts = [f"{abs(dz):.1f} in {'high' if dz > 0 else 'low'}" if abs(dz) >= 0.05 else "",
             f"{abs(dx):.1f} in {'right' if dx > 0 else 'left'}" if abs(dx) >= 0.05 else ""]  # fmt: skip
    how = ", ".join(p for p in parts if p) or "dead on"
    if main is None:
        return f"aimed {where(aimed)}, landed {where(landed)}: on target ({how})"
    return f"aimed {where(aimed)}, landed {where(landed)}: {how} ({MISS_NAMES[main]})"
