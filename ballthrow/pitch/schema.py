"""The pitch: its schema and the validation that turns a TOML-like dict into SI values
(files, presets and ``--set`` overrides: :mod:`loading`).

The schema lives in the dataclasses below: each field's metadata names its SI unit, its
check and its meaning, so the parser, the error messages and ``ballthrow presets --schema``
all read one definition. Every quantity is a plain number (SI) or a string with units."""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..baseball import air
from ..baseball.spin import HANDS, axis_from_tilt, mirror_axis, mirror_point, mirror_spin, parse_tilt, spin_vector
from ..errors import InputError, UnknownNameError
from ..physics.laws import LAWS, NOISE_SCALINGS
from ..physics.noise import NOISE_SPECTRA
from ..scene.registry import ARENAS, BALLS, ROBOTS
from ..soccer.designs import BALL_DESIGNS
from ..soccer.geometry import PANELS, WALL_DISTANCE
from ..units import to_si, vector_to_si

MAX_DURATION = 600.0  # s: longer runs are almost surely a typo
MAX_STEPS = 10_000_000
MIN_TIMESTEP, MAX_TIMESTEP = 1e-6, 1.0  # s (the paper runs K >= 10 steps over 10 s)
# What the models describe: thrown and kicked balls. Outside these the run would still go, but
# what it integrated would not be a ball in air (documented in `ballthrow presets --schema`).
BOUNDS = {
    "ball.mass": (1e-3, 10.0, "kg", "1 g .. 10 kg"),
    "ball.radius": (5e-3, 0.5, "m", "5 mm .. 0.5 m"),
    "release.velocity": (0.0, 150.0, "m/s", "up to 150 m/s (335 mph)"),
    "release.spin": (0.0, 2000.0, "rad/s", "up to 2000 rad/s (19,100 rpm)"),
    "model.noise": (0.0, 100.0, "", "up to 100"),
}

INTEGRATORS = ("RK4", "Euler", "implicit", "implicitfast")
# gamma W: with Wiener scaling the held force is gamma N(0,1)/sqrt(h), so gamma is N s^(1/2); the
# paper's dB = h N(0,1) holds gamma N(0,1) as the force, so gamma is in N
NOISE_UNITS = {"wiener": "N*s^(1/2)", "paper": "N"}
BAND_NOISE_UNITS = {"band": "N"}  # band-limited noise: gamma is the force's stationary std
LIFT_MODELS = ("nathan", "sawicki", "constant", "cross")


def _q(default: Any, unit: str, doc: str, check: str | None = None, kind: str = "scalar") -> Any:
    """A quantity field: ``kind`` is scalar or vector; ``check`` positive, nonnegative or
    fraction (0..1)."""
    return field(default=default, metadata={"unit": unit, "doc": doc, "check": check, "kind": kind})


def _tilt(doc: str) -> Any:
    """A clock position "h:mm" (stored as hours, 0 < h <= 12)."""
    return field(default=None, metadata={"unit": "hh:mm", "doc": doc, "kind": "tilt"})


def _choice(default: str, choices: tuple[str, ...] | Callable[[], list[str]], doc: str) -> Any:
    """A name from a fixed tuple or from a registry (``choices`` is then its ``names``)."""
    return field(default=default, metadata={"kind": "choice", "choices": choices, "doc": doc})


def _names(choices: Callable[[], list[str]], doc: str) -> Any:
    """A list of distinct names from a registry (default: none)."""
    return field(default=(), metadata={"kind": "names", "choices": choices, "doc": doc})


def choices_of(f: dataclasses.Field) -> list[str]:
    c = f.metadata["choices"]
    return list(c() if callable(c) else c)


@dataclass(frozen=True)
class Ball:
    kind: str = _choice("baseball", BALLS.names, "which ball entity (MJCF in models/balls/)")
    mass: float = _q(0.145, "kg", "ball mass", "positive")
    radius: float = _q(0.0369, "m", "ball radius", "positive")
    inertia: float | None = _q(None, "kg*m^2", "moment of inertia I (default 2/5 m r^2)", "positive")

    @property
    def moment_of_inertia(self) -> float:
        return self.inertia if self.inertia is not None else 0.4 * self.mass * self.radius**2

    @property
    def area(self) -> float:
        return math.pi * self.radius**2


@dataclass(frozen=True)
class Release:
    position: tuple[float, float, float] = _q((0.0, 16.4592, 1.8288), "m", "ball centre at release", kind="vector")
    velocity: tuple[float, float, float] = _q((0.0, -42.4688, -0.8941), "m/s", "velocity at release", kind="vector")
    spin: tuple[float, float, float] = _q(
        (-240.855, 0.0, 0.0), "rad/s", "world-frame angular velocity at release", kind="vector"
    )
    spin_rate: float | None = _q(
        None, "rad/s", "instead of spin: total spin rate (then spin follows from rate, axis, active)", "nonnegative"
    )
    spin_axis: float | None = _q(None, "deg", "with spin_rate: Statcast spin axis, 180 = backspin (default 180)")
    spin_tilt: float | None = _tilt(
        "with spin_rate, instead of spin_axis: tilt as Savant/Trackman/Rapsodo show it, the movement direction "
        "seen from behind the pitcher ('1:00' = a right-hander's four-seamer, 12:00 = backspin)"
    )
    active_spin: float | None = _q(
        None, "", "with spin_rate: spin efficiency, the transverse fraction; the rest is gyro (default 1)", "fraction"
    )
    hand: str = _choice(
        "R", HANDS, "the pitcher's throwing hand: the gyro spin's side; --set release.hand=L mirrors the pitch"
    )
    aim: tuple[float, float] | None = field(default=None, metadata={
        "kind": "vector2", "unit": "m", "check": None,
        "doc": "instead of velocity's direction: [x, z] where the noiseless ball crosses the judge's plane "
               "(the goal line, the front of the plate); velocity is then solved for, the spin vector kept"})  # fmt: skip
    speed: float | None = _q(None, "m/s", "with aim: release speed (default |velocity|)", "positive")

    def __post_init__(self) -> None:
        if self.spin_rate is None:
            for key in ("spin_axis", "spin_tilt", "active_spin"):
                if getattr(self, key) is not None:
                    raise InputError(f"release.{key}: only means something with release.spin_rate, which is not given")
            return
        if self.spin_axis is not None and self.spin_tilt is not None:
            raise InputError("release.spin_axis and release.spin_tilt: give the axis one way, not both")
        axis = self.axis
        active = 1.0 if self.active_spin is None else self.active_spin
        object.__setattr__(self, "spin", spin_vector(self.spin_rate, axis, active, self.velocity, self.hand))

    @property
    def axis(self) -> float:
        """The Statcast spin axis given (from spin_axis or spin_tilt; 180 by default), deg."""
        if self.spin_tilt is not None:
            return axis_from_tilt(self.spin_tilt)
        return 180.0 if self.spin_axis is None else self.spin_axis

    def explicit(self, **changes: Any) -> Release:
        """This release with its spin vector given outright, then ``changes``: the spin rate, axis,
        tilt and efficiency are cleared, so a new velocity (an aim solved, a scatter drawn, a bat's
        launch) leaves the spin as it is and a new ``spin`` stands as given."""
        return dataclasses.replace(self, **{"spin": self.spin, **changes}, spin_rate=None, spin_axis=None,
                                   spin_tilt=None, active_spin=None)  # fmt: skip

    def mirrored(self) -> Release:
        """The same release by the other hand: mirrored across x = 0, exactly."""
        other = HANDS[1 - HANDS.index(self.hand)]
        common = dict(position=mirror_point(self.position), velocity=mirror_point(self.velocity), hand=other)
        if self.aim is not None:
            common["aim"] = (-self.aim[0], self.aim[1])
        if self.spin_rate is None:
            return dataclasses.replace(self, spin=mirror_spin(self.spin), **common)
        axis = None if self.spin_axis is None else mirror_axis(self.spin_axis)
        tilt = None if self.spin_tilt is None else (12.0 if self.spin_tilt == 12.0 else 12.0 - self.spin_tilt)
        return dataclasses.replace(self, spin_axis=axis, spin_tilt=tilt, **common)


@dataclass(frozen=True)
class Model:
    name: str = _choice("paper", LAWS.names, "force model")
    gravity: float = _q(9.81, "m/s^2", "gravitational acceleration g", "nonnegative")
    drag: float = _q(0.0, "kg/s", "linear drag coefficient rho", "nonnegative")
    magnus: float = _q(0.0, "kg/rad", "spin lift coefficient mu (force -mu v x omega)")
    spin_damping: float = _q(0.0, "kg*m^2/s", "spin damping nu (torque -nu omega)", "nonnegative")
    noise: float = field(
        default=0.0,
        metadata={
            "unit": NOISE_UNITS["wiener"], "kind": "scalar", "check": "nonnegative",
            "unit_by": (("noise_spectrum", BAND_NOISE_UNITS), ("noise_scaling", NOISE_UNITS)),
            "doc": "random force scale gamma: N s^(1/2) with noise_scaling = wiener (the default), N with paper; "
                   "with noise_spectrum = band the force's stationary std, in N",
        },
    )  # fmt: skip
    noise_scaling: str = _choice("wiener", NOISE_SCALINGS, "white noise: wiener: dB ~ sqrt(h) N(0,1); paper: dB = h N(0,1)")
    noise_spectrum: str = _choice(
        "white", NOISE_SPECTRA, "white: the paper's; band: band-limited (coloured), stationary std model.noise in N"
    )
    noise_frequency: float = _q(2.5, "Hz", "band noise: natural frequency (a knuckling ball's at 30 m/s)", "positive")
    noise_bandwidth: float = _q(1.5, "Hz", "band noise: half-power bandwidth (less than 2 x noise_frequency)", "positive")
    acceleration: tuple[float, float, float] = _q(
        (0.0, 0.0, -9.81),
        "m/s^2",
        "statcast model: the fit's constant total acceleration (gravity included)",
        kind="vector",
    )
    # the baseball model (see docs/baseball-model.md)
    air_density: float | None = _q(
        None, "kg/m^3", "baseball, soccer: air density (default: from the weather below)", "positive"
    )
    temperature: float = _q(air.STANDARD_TEMPERATURE, "K", "baseball, soccer: air temperature (e.g. '70 degF')", "positive")
    pressure: float = _q(
        air.SEA_LEVEL_PRESSURE, "Pa", "baseball, soccer: barometric pressure at sea level ('29.92 inHg')", "positive"
    )
    elevation: float = _q(0.0, "m", "baseball, soccer: elevation of the ground (e.g. '5200 ft')")
    humidity: float = _q(air.STANDARD_HUMIDITY, "", "baseball, soccer: relative humidity (0.5 or '50 %')", "fraction")
    drag_coefficient: float | None = _q(None, "", "baseball, soccer: constant C_D (default: Nathan's curve; the ball design's crisis)", "nonnegative")
    lift_coefficient: float | None = _q(
        None, "", "baseball, soccer: constant C_L (default: the lift_model curve; the measured C_L(Sp))", "nonnegative"
    )
    lift_model: str = _choice("nathan", LIFT_MODELS, "baseball: C_L(S) curve; constant needs lift_coefficient")
    spin_decay_time: float = _q(25.0, "s", "baseball, soccer: spin decay time constant tau", "positive")
    wind: tuple[float, float, float] = _q((0.0, 0.0, 0.0), "m/s", "baseball, soccer: constant wind velocity", kind="vector")
    # the soccer model (see docs/soccer-model.md)
    ball_design: str = _choice("teamgeist", BALL_DESIGNS.names, "soccer: the ball's drag crisis C_D(Re), from wind-tunnel data")
    lift_slope: float | None = _q(
        None, "", "soccer: C_L = lift_slope * Sp instead of the measured C_L(Sp) (Dupeux et al.'s linear lift)", "nonnegative"
    )
    knuckle_speed: float = _q(30.0, "m/s", "soccer: air speed at which the knuckle (the random force) has its full size", "positive")
    knuckle_exponent: float = _q(2.0, "", "soccer: the knuckle scales as (speed / knuckle_speed)^exponent", "nonnegative")
    knuckle_spin: float = _q(
        0.05, "", "soccer: spin parameter r w / v over which the knuckle fades (x exp(-(Sp / knuckle_spin)^2))", "positive"
    )


@dataclass(frozen=True)
class Zone:
    bottom: float = _q(0.4572, "m", "strike zone bottom above the ground", "nonnegative")
    top: float = _q(1.0668, "m", "strike zone top above the ground", "positive")


KEEPER_DIVES = ("random", "read", "stand", "none", *PANELS)


@dataclass(frozen=True)
class Keeper:
    """The goalkeeper of the penalty scene (see docs/soccer-model.md)."""

    dive: str = _choice(
        "random", KEEPER_DIVES,
        "random: a side as keepers choose them (Bar-Eli et al. 2007); read: toward the panel the ball "
        "is heading for, read after reaction_time; stand; none: no keeper; or a panel name",
    )  # fmt: skip
    reaction_time: float = _q(0.2, "s", "when the dive starts after the kick (read: when the keeper reads it)", "nonnegative")
    dive_time: float = _q(0.6, "s", "from the start of the dive to full stretch", "positive")


@dataclass(frozen=True)
class Wall:
    """A free kick's defensive wall: players standing shoulder to shoulder."""

    players: int = field(default=0, metadata={"kind": "int", "doc": "players in the wall (0: none, at most 6)"})
    distance: float = _q(WALL_DISTANCE, "m", "from the ball toward the goal's middle (Law 13: 9.15 m)", "positive")
    offset: float = _q(0.0, "m", "sideways shift of the wall's middle, + toward the keeper's right (+x)")


@dataclass(frozen=True)
class Sim:
    duration: float = _q(1.0, "s", "longest simulated time", "positive")
    timestep: float = _q(0.001, "s", "integration step h", "positive")
    integrator: str = _choice("RK4", INTEGRATORS, "MuJoCo integrator")
    seed: int = field(default=0, metadata={"kind": "int", "doc": "seed of all randomness"})

    @property
    def steps(self) -> int:
        return max(1, round(self.duration / self.timestep))


@dataclass(frozen=True)
class Scatter:
    """Release scatter of an ensemble (Gaussian standard deviations); a single run ignores it."""

    speed: float = _q(0.0, "m/s", "release speed", "nonnegative")
    direction: float = _q(0.0, "rad", "angle of the release velocity off its aim", "nonnegative")
    spin: float = _q(0.0, "rad/s", "spin rate", "nonnegative")
    position: float = _q(0.0, "m", "release point, per coordinate", "nonnegative")


BATTER_SIDES = ("right", "left")  # a right-handed batter stands at -x (the catcher's left)


@dataclass(frozen=True)
class Robots:
    """Robots in the scene (MJCF in models/robots/) and their controllers' settings."""

    use: tuple[str, ...] = _names(ROBOTS.names, "robots attached to the scene, e.g. ['catcher', 'batter']")
    tracker_rate: float = _q(240.0, "Hz", "rate of the ball tracker the robots see through", "positive")
    tracker_noise: float = _q(0.005, "m", "tracker: Gaussian noise of each position coordinate", "nonnegative")
    tracker_latency: float = _q(0.020, "s", "tracker: delay from a sample to the controller", "nonnegative")
    batter_side: str = _choice("right", BATTER_SIDES, "batter: right-handed (stands at -x) or left-handed")
    bat_speed: float = _q(31.2928, "m/s", "batter: speed of the bat's sweet spot at contact (70 mph)", "positive")
    attack_angle: float = _q(10.0, "deg", "batter: the bat's upward angle through the ball (swing plane tilt)")
    undercut: float = _q(0.01905, "m", "batter: how far below the ball's centre the bat's axis passes (0.75 in)")
    swing_aim: float = _q(0.0, "deg", "batter: bat angle at contact past square, + pulls the ball")
    swing_timing: float = _q(0.0, "s", "batter: error of the swing's timing, + late (for studies)")


SECTIONS: dict[str, type] = {
    "ball": Ball, "release": Release, "model": Model, "zone": Zone, "keeper": Keeper, "wall": Wall, "sim": Sim,
    "scatter": Scatter, "robots": Robots,
}  # fmt: skip
TOP_LEVEL = ("scene", "name", "description")


@dataclass(frozen=True)
class Pitch:
    scene: str = "field"
    name: str = "pitch"
    description: str = ""
    ball: Ball = field(default_factory=Ball)
    release: Release = field(default_factory=Release)
    model: Model = field(default_factory=Model)
    zone: Zone = field(default_factory=Zone)
    keeper: Keeper = field(default_factory=Keeper)
    wall: Wall = field(default_factory=Wall)
    sim: Sim = field(default_factory=Sim)
    scatter: Scatter = field(default_factory=Scatter)
    robots: Robots = field(default_factory=Robots)

    def replace(self, **sections: Any) -> Pitch:
        return dataclasses.replace(self, **sections)

    def thrown_by(self, hand: str) -> Pitch:
        """This pitch thrown by ``hand`` ("R" or "L"): itself, or its exact mirror image."""
        if hand not in HANDS:
            raise UnknownNameError("hand", hand, HANDS)
        return self if hand == self.release.hand else self.replace(release=self.release.mirrored())


# ---------------------------------------------------------------------------------------------
# Parsing and validation


def _unit(f: dataclasses.Field, section: dict[str, Any]) -> str:
    """The field's unit; with ``unit_by`` ((selector, {value: unit}), ...) it depends on other keys
    of the section: the first selector whose value names a unit decides."""
    for selector, units in f.metadata.get("unit_by", ()):
        if section.get(selector, "") in units:
            return units[section[selector]]
    return f.metadata["unit"]


def unit_of(f: dataclasses.Field, section: Any = None) -> str:
    """The SI unit of a quantity field of a section (a section dataclass or its raw dictionary,
    for units that depend on other keys of it, ``unit_by``; None: the field's default unit)."""
    if section is not None and not isinstance(section, dict):
        section = {k: getattr(section, k) for k, _ in f.metadata.get("unit_by", ())}
    return _unit(f, section or {})


def _parse_field(f: dataclasses.Field, value: Any, key: str, section: dict[str, Any] | None = None) -> Any:
    meta = f.metadata
    kind = meta["kind"]
    if kind == "tilt":
        return parse_tilt(value, key)
    if kind == "choice":
        choices = choices_of(f)
        if value not in choices:
            raise UnknownNameError(f"value for {key}", value, choices)
        return value
    if kind == "names":
        if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
            raise InputError(f"{key}: expected a list of names, e.g. ['catcher'], got {value!r}")
        choices = choices_of(f)
        for v in value:
            if v not in choices:
                raise UnknownNameError(f"value in {key}", v, choices)
        if len(set(value)) != len(value):
            raise InputError(f"{key}: {value!r} names a robot twice")
        return tuple(value)
    if kind == "int":
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise InputError(f"{key}: expected a non-negative integer, got {value!r}")
        return value
    if kind == "vector":
        return vector_to_si(value, meta["unit"], key)
    if kind == "vector2":
        return vector_to_si(value, meta["unit"], key, length=2)
    unit = _unit(f, section or {})
    try:
        x = to_si(value, unit, key)
    except InputError as e:
        if "unit_by" in meta and "wrong dimension" in str(e):
            given = ", ".join(f"{sel} is {(section or {}).get(sel)!r}" for sel, _ in meta["unit_by"])
            raise InputError(f"{e} ({meta['doc']}; {given})") from None
        raise
    check = meta.get("check")
    if check == "positive" and not x > 0:
        raise InputError(f"{key}: must be positive, got {value!r}")
    if check == "nonnegative" and x < 0:
        raise InputError(f"{key}: must be zero or positive, got {value!r}")
    if check == "fraction" and not 0 <= x <= 1:
        raise InputError(f"{key}: must be a fraction between 0 and 1 (e.g. 0.5 or '50 %'), got {value!r}")
    return x


def parse_section(cls: type, raw: Any, section: str) -> Any:
    if not isinstance(raw, dict):
        raise InputError(f"[{section}] must be a table of keys, got {raw!r}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    for key in raw:
        if key not in fields:
            raise UnknownNameError(f"key in [{section}]", key, fields)
    # a unit that depends on another key of the section sees that key's value or its default
    values = {f.name: f.default for f in fields.values() if f.default is not dataclasses.MISSING} | raw
    return cls(**{k: _parse_field(fields[k], v, f"{section}.{k}", values) for k, v in raw.items()})


def _check_bounds(p: Pitch) -> None:
    values = {
        "ball.mass": p.ball.mass,
        "ball.radius": p.ball.radius,
        "release.velocity": math.sqrt(sum(v * v for v in p.release.velocity)),
        "release.spin": math.sqrt(sum(w * w for w in p.release.spin)),
        "model.noise": p.model.noise,
    }
    for key, x in values.items():
        lo, hi, unit, allowed = BOUNDS[key]
        if not lo <= x <= hi:
            size = "magnitude " if key.startswith("release.") else ""
            raise InputError(f"{key}: {size}{x:.6g} {unit} is outside what ballthrow models ({allowed})".replace("  ", " "))


def validated(p: Pitch) -> Pitch:
    """``p`` if it passes every check a pitch file's must (a Pitch built in code, e.g. from a CSV row)."""
    return _validate(p)


def _validate(p: Pitch) -> Pitch:
    if p.scene not in ARENAS:
        raise UnknownNameError("scene", p.scene, ARENAS.names())
    _check_bounds(p)
    s = p.sim
    if not MIN_TIMESTEP <= s.timestep <= MAX_TIMESTEP:
        raise InputError(f"sim.timestep: {s.timestep} s is outside {MIN_TIMESTEP:g} s .. {MAX_TIMESTEP:g} s")
    if s.duration > MAX_DURATION:
        raise InputError(f"sim.duration: {s.duration} s is over the limit of {MAX_DURATION:g} s")
    if s.duration / s.timestep > MAX_STEPS:
        raise InputError(f"sim.duration / sim.timestep: {s.duration / s.timestep:.0f} steps is over {MAX_STEPS}")
    if p.zone.top <= p.zone.bottom:
        raise InputError(f"zone.top ({p.zone.top} m) must be above zone.bottom ({p.zone.bottom} m)")
    m = p.model
    if m.noise_spectrum == "band" and not m.noise_bandwidth < 2 * m.noise_frequency:
        raise InputError(
            f"model.noise_bandwidth: {m.noise_bandwidth} Hz must be below 2 x model.noise_frequency "
            f"({2 * m.noise_frequency} Hz): the band process is an underdamped oscillator"
        )
    if p.wall.players > 6:
        raise InputError(f"wall.players: at most 6, got {p.wall.players}")
    if m.name in ("baseball", "soccer"):
        if m.lift_model == "constant" and m.lift_coefficient is None:
            raise InputError("model.lift_model: 'constant' needs model.lift_coefficient (a number)")
        if m.air_density is None:
            air.density(m.temperature, m.pressure, m.elevation, m.humidity)  # checks the weather
    return p


def _resolve(p: Pitch) -> Pitch:
    """Solve what the pitch gives indirectly: a release aimed at a point."""
    if p.release.aim is None:
        if p.release.speed is not None:
            raise InputError("release.speed: only means something with release.aim, which is not given")
        return p
    from ..physics.aim import resolve_aim

    return resolve_aim(p)


def from_dict(raw: dict[str, Any], name: str = "pitch") -> Pitch:
    """Build a validated :class:`Pitch` from a TOML-like dictionary."""
    for key in raw:
        if key not in SECTIONS and key not in TOP_LEVEL:
            raise UnknownNameError("top-level key", key, [*TOP_LEVEL, *SECTIONS])
    for key in TOP_LEVEL:
        if key in raw and not isinstance(raw[key], str):
            raise InputError(f"{key}: expected a string, got {raw[key]!r}")
    release = raw.get("release")
    if isinstance(release, dict) and "spin" in release and "spin_rate" in release:
        raise InputError("release.spin and release.spin_rate: give the spin one way, not both")
    sections = {s: parse_section(cls, raw.get(s, {}), s) for s, cls in SECTIONS.items()}
    return _resolve(
        _validate(
            Pitch(
                scene=raw.get("scene", "field"),
                name=raw.get("name", name),
                description=raw.get("description", ""),
                **sections,
            )
        )
    )
