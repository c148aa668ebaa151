"""One kick of the browser's penalty shoot-out on the MuJoCo path: the player's aim on the goal
mouth, kick speed and spin, played against the keeper of the shoot-out's difficulty by
:func:`ballthrow.soccer.kick.kick`, with the difficulty's kick-to-kick scatter drawn first.

The levels (:data:`LEVELS`) differ in how the keeper picks his dive and in how well the kicker
executes:

    easy    the keeper reads the kick's line late, 0.28 s after contact, then dives for 0.7 s
    normal  he reads it at 0.12 s and dives in 0.5 s
    hard    he reads it at 0.05 s and dives in 0.38 s

tuned so that each saves a stated share of a fixed grid of kicks (:data:`SAVE_TARGET`: about 10%,
25% and 40%; scripts/shootout_levels.py measures it).

A reading keeper extrapolates a drag-free parabola from what he sees at his reaction time, so a
ball that curls (sidespin) or dips (topspin) late beats his read; the aim solver puts the ball
where it is aimed whatever its spin. The scatter is one draw per kick of the release's direction,
speed and spin (the ensemble engine's kind of spread, applied as a shift of the aim point on the
goal line), its direction part growing with the kick's speed: a harder kick is less accurate
([A]: 0.35 / 0.6 / 0.85 deg at 90 km/h, in proportion to speed). A ball that hardly turns knuckles
(the soccer law's band-limited side force, gamma = 1 N at 30 m/s, within Hong & Asai 2014's
0.6-3.1 N). Everything here is a function of its arguments and a seed, for any process of a pool."""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import InputError
from ..physics.random import rng_for
from ..pitch import Pitch, load_pitch
from ..soccer import geometry as geo
from ..soccer.kick import Kick, kick
from ..units import MPS_TO_KMH

PRESET = "penalty-top-corner"  # the ball, law and arena of every kick (aim, speed, spin are the player's)
SAMPLE_RATE = 240.0  # Hz: the trajectory and the keeper's poses the page animates
REF_SPEED = 25.0  # m/s (90 km/h): where a level's direction scatter is quoted
KNUCKLE = {"noise": 1.0, "noise_spectrum": "band", "noise_frequency": 2.5, "noise_bandwidth": 1.5}
AFTER_CROSSING = 0.6  # s of the ball in the net (or off the keeper) after it gets to the goal line
# the flight's time to the goal line, as a multiple of the straight line's at the kick's speed: drag
# makes it about 1.1 over 11 m; a slow chip needs more, and gets the second (the aim solver's horizon)
FLIGHT_FACTORS = (1.15, 1.6)


@dataclass(frozen=True)
class Level:
    name: str
    description: str
    keeper: str  # the dive rule: random (a guess) or read
    reaction_time: float  # s after contact: when the dive starts (read: when he reads the ball)
    dive_time: float  # s to full stretch
    direction_deg: float  # the kick's direction scatter (SD) at REF_SPEED, in proportion to speed
    speed_sd: float  # m/s
    spin_sd: float  # rev/s, each component

    def as_dict(self) -> dict[str, Any]:
        return {"name": self.name, "description": self.description, "keeper": self.keeper,
                "reaction_time_s": self.reaction_time, "dive_time_s": self.dive_time,
                "scatter": {"direction_deg_at_90_kmh": self.direction_deg, "speed_kmh": self.speed_sd * MPS_TO_KMH,
                            "spin_rps": self.spin_sd}}  # fmt: skip


# Each keeper reads the kick and saves a stated share of a fixed grid of kicks (SAVE_TARGET,
# measured by scripts/shootout_levels.py: 42 kicks across the mouth at 100 km/h, with and without
# spin): the reading time and the dive's speed set it. A keeper who guesses a side (the soccer
# model's ``random``) saves too few to make a level: under 5% of that grid, however early he goes.
SAVE_TARGET = {"easy": 0.10, "normal": 0.25, "hard": 0.40}
LEVELS: dict[str, Level] = {
    lv.name: lv
    for lv in (
        Level("easy", "the keeper reads your kick late (0.28 s) and dives slowly (0.7 s): saves about 1 in 10",
              "read", 0.28, 0.7, 0.35, 0.3, 0.2),
        Level("normal", "the keeper reads your kick at 0.12 s and dives in 0.5 s: saves about 1 in 4",
              "read", 0.12, 0.5, 0.8, 0.5, 0.3),
        Level("hard", "the keeper reads your kick at 0.05 s and dives in 0.38 s: saves about 2 in 5",
              "read", 0.05, 0.38, 1.1, 0.7, 0.4),
    )
}  # fmt: skip


@dataclass(frozen=True)
class Shot:
    """What the player asked for (validated by the caller): aim on the goal line (m), speed
    (m/s), spin (rev/s about the flight: topspin dips the ball, sidespin curls it toward +x)."""

    aim_x: float
    aim_z: float
    speed: float
    topspin: float
    sidespin: float


@functools.cache
def base_pitch(level: str) -> Pitch:
    """The preset with the level's keeper and the knuckle, at its own 1 ms step."""
    lv = LEVELS[level]
    p = load_pitch(PRESET)
    keeper = dataclasses.replace(p.keeper, dive=lv.keeper, reaction_time=lv.reaction_time, dive_time=lv.dive_time)
    return p.replace(keeper=keeper, model=dataclasses.replace(p.model, **KNUCKLE), name=f"shoot-out ({level})")


def duration(speed: float, factor: float = FLIGHT_FACTORS[0]) -> float:
    """Simulated time: the flight to the goal line (``factor`` x the straight-line time at that
    speed) and AFTER_CROSSING more. Short on purpose: a ball bouncing on the turf behind the line
    is stepped in 50 us sub-steps, and would cost more than the kick itself."""
    return min(3.5, factor * (geo.PENALTY_MARK + 0.5) / speed + AFTER_CROSSING)


def scattered(shot: Shot, level: Level, rng: np.random.Generator) -> Shot:
    """One draw of the level's scatter: the direction error as a shift of the aim point (its
    distance from the mark x the angle), speed and spin errors."""
    distance = math.hypot(shot.aim_x, geo.PENALTY_MARK, shot.aim_z - 0.11)
    sd = distance * math.tan(math.radians(level.direction_deg * shot.speed / REF_SPEED))
    dx, dz, dv, dt, ds = rng.standard_normal(5)
    return Shot(
        aim_x=float(np.clip(shot.aim_x + sd * dx, -9.5, 9.5)),
        aim_z=float(np.clip(shot.aim_z + sd * dz, 0.0, 5.5)),
        speed=float(np.clip(shot.speed + level.speed_sd * dv, 5.0, 44.0)),
        topspin=shot.topspin + level.spin_sd * dt,
        sidespin=shot.sidespin + level.spin_sd * ds,
    )


def _flat(a: np.ndarray, digits: int) -> list[float]:
    return np.round(np.asarray(a, dtype=float), digits).ravel().tolist()


def served(k: Kick) -> dict[str, Any]:
    """The kick as the page animates it: the ball (t, x, y, z, q: w x y z per sample) and the
    keeper's bodies (x y z qw qx qy qz per sample), on the same clock."""
    keeper = None
    if k.keeper is not None:
        keeper = {"plan": k.keeper["plan"], "bodies": {n: _flat(np.column_stack([b["pos"], b["quat"]]), 4)
                                                       for n, b in k.keeper["bodies"].items()}}  # fmt: skip
    return {
        "trajectory": {"t": _flat(k.t, 5), "x": _flat(k.position[:, 0], 4), "y": _flat(k.position[:, 1], 4),
                       "z": _flat(k.position[:, 2], 4), "q": _flat(k.quaternion, 4)},  # fmt: skip
        "keeper": keeper,
    }


def play(shot: Shot, level: str, seed: np.random.SeedSequence) -> dict[str, Any]:
    """Scatter and kick one shot; the raw facts the shoot-out's rules then score."""
    lv = LEVELS[level]
    scatter_seed, kick_seed = seed.spawn(2)
    struck = scattered(shot, lv, rng_for(scatter_seed))
    for factor in FLIGHT_FACTORS:  # the aim solver needs the flight within the duration: a chip may need longer
        try:
            k = kick(base_pitch(level), aim=(struck.aim_x, struck.aim_z), speed=struck.speed, topspin=struck.topspin,
                     sidespin=struck.sidespin, seed=kick_seed, rate=SAMPLE_RATE, duration=duration(struck.speed, factor))  # fmt: skip
            break
        except InputError:  # raised before anything was simulated or drawn: the retry is the same kick
            if factor == FLIGHT_FACTORS[-1]:
                raise
    crossing = k.crossing
    out = {
        "outcome": k.outcome, "then": k.then, "panel": k.panel, "scored": bool(k.scored), "reason": k.reason,
        "crossing": None if crossing is None else {"x_m": crossing["x"], "z_m": crossing["z"], "t": crossing["t"],
                                                   "speed_kmh": crossing["speed_kmh"]},
        "asked": {"x_m": shot.aim_x, "z_m": shot.aim_z, "speed_kmh": shot.speed * MPS_TO_KMH,
                  "topspin_rps": shot.topspin, "sidespin_rps": shot.sidespin},
        "struck": {"x_m": struck.aim_x, "z_m": struck.aim_z, "speed_kmh": struck.speed * MPS_TO_KMH,
                   "topspin_rps": struck.topspin, "sidespin_rps": struck.sidespin},
        "miss": miss(shot, struck, None if crossing is None or _deflected(k.events, crossing["t"])
                     else (crossing["x"], crossing["z"])),  # fmt: skip
        "speed_kmh": struck.speed * MPS_TO_KMH,
        "release": list(k.pitch.release.position) if k.pitch else [0.0, geo.PENALTY_MARK, 0.11],
        "events": [{"kind": e["kind"], "t": e["t"], "position": e["position"]} for e in k.events],
        **served(k),
    }  # fmt: skip
    if out["keeper"] is not None:
        out["keeper"]["dive"] = lv.keeper
        out["keeper"]["start_t"] = lv.reaction_time
    return out


# what moved the ball off its aim point: the kick's scatter (the direction error, a shift of the
# aim point; its speed and spin errors the aim solver absorbs), then the flight (the knuckling
# side force, and the solver's residual)
MISS_NAMES = {"scatter": "kick scatter", "flight": "knuckle in flight"}
ON_TARGET_M = 0.1  # a crossing this close to the aim point is on target: no reason is named


DEFLECTORS = ("keeper", "post", "crossbar")


def _deflected(events: list[dict[str, Any]], t: float) -> bool:
    """Whether the keeper or the woodwork touched the ball before it crossed the line at t: its
    crossing is then no longer where the flight would have taken it."""
    return any(e["kind"] in DEFLECTORS and e["t"] <= t for e in events)


def _panel(x: float, z: float) -> str | None:
    i = int(geo.panel_index(x, z))
    return geo.PANELS[i] if i >= 0 else None


def miss(shot: Shot, struck: Shot, crossing: tuple[float, float] | None) -> dict[str, Any]:
    """Why the ball crossed the goal line where it did rather than at the aim point: the shift (m)
    of each random term, adding up exactly to the crossing minus the aim point. With no crossing
    of its own (saved, short, or off the keeper or the woodwork) only the scatter is known: where
    the kick was struck at."""
    aim, at = (shot.aim_x, shot.aim_z), (struck.aim_x, struck.aim_z)
    terms = {"scatter": [at[0] - aim[0], at[1] - aim[1]]}
    if crossing is not None:
        terms["flight"] = [crossing[0] - at[0], crossing[1] - at[1]]
    end = crossing if crossing is not None else at
    off = [end[0] - aim[0], end[1] - aim[1]]
    on_target = math.hypot(*off) < ON_TARGET_M
    main = None if on_target else max(terms, key=lambda k: math.hypot(*terms[k]))
    aimed, landed = _panel(*aim), _panel(*end)
    dx, dz = off
    parts = [f"{abs(dz):.2f} m {'high' if dz > 0 else 'low'}" if abs(dz) >= 0.005 else "",
             f"{abs(dx):.2f} m {'left' if dx > 0 else 'right'}" if abs(dx) >= 0.005 else ""]  # fmt: skip
    how = ", ".join(p for p in parts if p) or "dead on"
    verb = "landed" if crossing is not None else "struck at"
    name = lambda p: (p or "outside the goal").replace("-", " ")  # noqa: E731
    summary = f"aimed {name(aimed)}, {verb} {name(landed)}: " + (f"on target ({how})" if main is None else f"{how} ({MISS_NAMES[main]})")
    return {"aim_m": list(aim), "crossing_m": None if crossing is None else list(crossing), "off_m": off,
            "terms_m": terms, "main": main, "aimed_panel": aimed, "landed_panel": landed, "summary": summary}  # fmt: skip
