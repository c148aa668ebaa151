"""What the physics pool runs for the workbench: the pitch validated by the pitch file's own
code, thrown and judged as ``ballthrow simulate`` throws it, the Statcast-style numbers, the
noisy fan, the CSV. Each function takes the raw table (:func:`.form.raw_of`) and returns plain
data; a bad input comes back as ``{"error", "field"}`` (an exception need not survive pickling)."""

from __future__ import annotations

import dataclasses
import io
import math
import time
from typing import Any

import numpy as np

from ...baseball.movement import attach
from ...baseball.plots import has_zone
from ...cli import text as report
from ...errors import BallthrowError, InputError
from ...physics.random import rng_for, sample_seed, scattered
from ...physics.trajectory import CSV_HEADER, Trajectory
from ...pitch import Pitch
from ...pitch.schema import SECTIONS, from_dict
from ...scene.registry import ARENAS
from ...throw import Throw, throw
from ..http import jsonable
from . import form, randomness
from .shapes import field_shapes

MAX_STEPS = 20_000  # per run (the command line takes 10,000,000; a page is for looking at)
MAX_MEMBERS = 50  # realisations in a fan
MAX_FAN_STEPS = 250_000  # members x steps: about half a minute of two workers
FAN_POINTS = 1500  # samples kept of a member's path (every k-th step, the last one always)


class Refused(InputError):
    """A pitch the command line would run but the workbench will not (too long a run)."""


def failure(e: BallthrowError) -> dict[str, Any]:
    msg = str(e)
    return {"error": msg, "field": getattr(e, "field", None) or form.error_field(msg)}


def si_values(p: Pitch) -> dict[str, Any]:
    """Every field's value as the run uses it (SI; spin and velocity solved where given indirectly)."""
    out: dict[str, Any] = {"scene": p.scene, "name": p.name, "description": p.description}
    for s in SECTIONS:
        section = getattr(p, s)
        for f in dataclasses.fields(section):
            v = getattr(section, f.name)
            out[f"{s}.{f.name}"] = jsonable(v if not isinstance(v, tuple) or not v or not isinstance(v[0], str) else list(v))
    out["derived"] = {
        "steps": p.sim.steps, "inertia": p.ball.moment_of_inertia, "speed": float(np.linalg.norm(p.release.velocity)),
        "spin_rate": float(np.linalg.norm(p.release.spin)),
    }  # fmt: skip
    return out


def validated(raw: dict[str, Any], members: int = 0) -> Pitch:
    """The pitch of a raw table, checked as a pitch file is and then against the workbench's limits
    (a key the chosen law does not take gets the command line's message, on its field)."""
    pitch = from_dict(raw, name=str(raw.get("name", "pitch")))
    steps = pitch.sim.steps
    if steps > MAX_STEPS:
        e = Refused(f"sim.duration / sim.timestep: {steps} steps is over the workbench's limit of {MAX_STEPS} "
                    f"(ballthrow simulate runs up to 10,000,000)")  # fmt: skip
        e.field = "sim.timestep"
        raise e
    if members:
        if not is_random(pitch):
            raise _ensemble("this pitch has nothing random (model.noise is 0 and [scatter] is all 0): "
                            "every realisation would be the same run; give it a release scatter or gusts "
                            "(the workbench's Randomness control)")  # fmt: skip
        if members * steps > MAX_FAN_STEPS:
            raise _ensemble(f"{members} realisations x {steps} steps is over the workbench's limit of "
                            f"{MAX_FAN_STEPS:,} steps (fewer realisations, or a longer sim.timestep)")  # fmt: skip
    return pitch


def _ensemble(msg: str) -> Refused:
    e = Refused(f"ensemble: {msg}")
    e.field = "ensemble"
    return e


def is_random(p: Pitch) -> bool:
    sc = p.scatter
    return bool(p.model.noise or sc.speed or sc.direction or sc.spin or sc.position)


def check(raw: dict[str, Any]) -> dict[str, Any]:
    try:
        pitch = validated(raw)
        return {"ok": True, "si": si_values(pitch), "randomness": randomness.describe(pitch)}
    except BallthrowError as e:
        return failure(e)


def columns(traj: Trajectory, index: Any = slice(None)) -> dict[str, list[float]]:
    """The CSV's columns (``t,x,y,z,vx,vy,vz,wx,wy,wz``, SI), each a list."""
    rows = traj.rows()[index]
    return {name: rows[:, i].tolist() for i, name in enumerate(CSV_HEADER)}


def verdicts(thrown: Throw) -> dict[str, str | None]:
    return {name: getattr(v, "outcome", None) for name, v in thrown.verdicts.items()}


def run(raw: dict[str, Any], members: int = 0) -> dict[str, Any]:
    """One run as ``ballthrow simulate`` makes it: the CLI's JSON summary and table, every
    step's state, the events, the field's shapes; with ``members``, the noiseless run too
    (the fan's own members come from :func:`fan`, spread over the pool)."""
    started = time.perf_counter()
    try:
        pitch = validated(raw, members)
        thrown = throw(pitch)
        attach(thrown)
    except BallthrowError as e:
        return failure(e)
    traj = thrown.trajectory
    out: dict[str, Any] = {
        "name": pitch.name, "scene": pitch.scene, "model": pitch.model.name, "description": pitch.description,
        "columns": columns(traj), "quaternion": traj.quaternion.ravel().tolist(),
        "events": [e.as_dict() for e in traj.events], "summary": jsonable(thrown.summary()), "text": report.text(thrown),
        "verdicts": verdicts(thrown), "si": si_values(pitch), "shapes": field_shapes(pitch),
        "has_zone": has_zone(pitch), "ground": ARENAS.get(pitch.scene).ground, "ball_radius": pitch.ball.radius,
        "slowmo": ARENAS.get(pitch.scene).slowmo, "ball_scale": ARENAS.get(pitch.scene).ball_scale,
        "seed": pitch.sim.seed, "pitch": pitch, "randomness": randomness.describe(pitch),
    }  # fmt: skip
    if members:
        quiet = pitch.replace(model=dataclasses.replace(pitch.model, noise=0.0))
        out["noiseless"] = columns(throw(quiet).trajectory)
        out["fan_label"] = randomness.fan_label(pitch, members)
    out["seconds"] = time.perf_counter() - started
    return out


def member_seed(seed: int, i: int) -> np.random.SeedSequence:
    """Realisation ``i`` of a fan seeded ``seed``: its own child of the one seed."""
    return sample_seed(seed, i)


def fan(pitch: Pitch, indices: list[int]) -> list[dict[str, Any]]:
    """Realisations ``indices`` of the fan: each its own draw of the release scatter and of the
    random force (from :func:`member_seed`), on the MuJoCo path; every k-th step kept."""
    out = []
    for i in indices:
        rng = rng_for(member_seed(pitch.sim.seed, i))
        thrown = throw(scattered(pitch, rng), rng=rng)
        traj = thrown.trajectory
        n = len(traj)
        keep = np.unique(np.r_[np.arange(0, n, max(1, math.ceil(n / FAN_POINTS))), n - 1])
        out.append({"member": i, "columns": columns(traj, keep), "verdicts": verdicts(thrown),
                    "end": traj.position[-1].tolist()})  # fmt: skip
    return out


def fan_stats(members: list[dict[str, Any]]) -> dict[str, Any]:
    """The spread of the members' end points, and how the judges ruled them."""
    ends = np.array([m["end"] for m in members])
    std = ends.std(axis=0, ddof=1) if len(ends) > 1 else np.zeros(3)
    outcomes: dict[str, dict[str, int]] = {}
    for m in members:
        for judge, outcome in m["verdicts"].items():
            counts = outcomes.setdefault(judge, {})
            counts[str(outcome)] = counts.get(str(outcome), 0) + 1
    return {"n": len(members), "end_mean": ends.mean(axis=0).tolist(), "end_std": std.tolist(), "outcomes": outcomes}


def csv_text(raw: dict[str, Any]) -> dict[str, Any]:
    """The run's CSV, byte for byte what ``ballthrow simulate --csv`` writes."""
    try:
        thrown = throw(validated(raw))
    except BallthrowError as e:
        return failure(e)
    buf = io.StringIO(newline="")
    thrown.trajectory.write_csv(buf)
    return {"csv": buf.getvalue(), "name": thrown.pitch.name}
