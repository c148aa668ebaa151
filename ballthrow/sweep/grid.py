"""Sweep grids: axes over pitch keys, typed with units, and the pitch at every grid point.

An axis is ``--grid KEY=START:STOP:COUNT`` (COUNT values from START to STOP, both included,
evenly spaced in the unit START was typed in) or ``--values KEY=A,B,C``. KEY is any quantity of
the pitch schema (``release.spin_rate``, ``model.elevation``, ``zone.top``), one component of a
vector quantity (``model.wind[1]``, ``release.position[2]``, ``release.aim[0]``),
``release.speed`` (an aimed release's speed, the aim kept; else the release velocity's magnitude,
its direction kept) or, with ``--values``, a name (``sim.integrator``, ``model.lift_model``). A
key whose unit depends on another key (``model.noise``: N s^(1/2) under Wiener scaling, N under
the paper's) takes the base pitch's. The grid is the product of its axes, first axis slowest.

A grid point's pitch is the base pitch (file or preset, then ``--set``) with one ``--set``-style
override per key, in SI, applied by :func:`ballthrow.pitch.loading.apply_overrides` and
validated by :func:`ballthrow.pitch.schema.from_dict` like any other pitch."""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
import re
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
import pint

from ..errors import InputError, UnknownNameError
from ..pitch.loading import apply_overrides
from ..pitch.schema import SECTIONS, Pitch, choices_of, from_dict, unit_of
from ..units import registry

MAX_POINTS = 1_000_000  # more needs --force
DERIVED = {("release", "speed"): "m/s"}  # swept as the release speed, aimed or not (the field needs an aim)
VECTOR_KINDS = {"vector": 3, "vector2": 2}  # components of a vector field
_KEY = re.compile(r"^\s*([A-Za-z_]\w*)\.([A-Za-z_]\w*)(?:\[(\d+)\])?\s*$")


@dataclass(frozen=True)
class Axis:
    """One swept key. ``values`` are SI floats (or names); ``shown`` the same values in the unit
    they were typed in (``unit``; equal to ``si_unit`` when typed as plain numbers)."""

    key: str
    section: str
    field: str
    index: int | None  # a vector component, else None
    values: tuple
    shown: tuple
    unit: str
    si_unit: str
    names: bool = False  # values are names, not quantities
    plain: bool = False  # typed as plain numbers: SI in whatever unit the pitch gives the key

    def __len__(self) -> int:
        return len(self.values)

    @property
    def label(self) -> str:
        return f"{self.key} [{self.unit}]" if self.unit and not self.names else self.key

    @property
    def has_own_unit(self) -> bool:
        return not self.names and self.unit != self.si_unit


def _target(key: str, flag: str) -> tuple[str, str, int | None, dataclasses.Field | None]:
    m = _KEY.match(key)
    if not m:
        raise InputError(f"{flag} {key!r}: expected section.key or section.key[i], e.g. release.spin_rate")
    section, name, index = m.group(1), m.group(2), None if m.group(3) is None else int(m.group(3))
    if section not in SECTIONS:
        raise UnknownNameError(f"section for {flag}", section, SECTIONS)
    if (section, name) in DERIVED:
        if index is not None:
            raise InputError(f"{flag} {key}: {section}.{name} is a number, not a vector")
        return section, name, None, None
    fields = {f.name: f for f in dataclasses.fields(SECTIONS[section])}
    if name not in fields:
        valid = list(fields) + [k for s, k in DERIVED if s == section]
        raise UnknownNameError(f"key in [{section}] for {flag}", name, valid)
    f = fields[name]
    kind = f.metadata["kind"]
    if kind == "int":
        what = "the seed is not swept; each grid point gets its own stream from --seed" if name == "seed" else \
            "a whole number is not swept; give it with --set"  # fmt: skip
        raise InputError(f"{flag} {key}: {what}")
    if kind == "names":
        raise InputError(f"{flag} {key}: the sweep's ensemble engine flies balls alone; {key} is not swept")
    if kind == "tilt":
        raise InputError(f"{flag} {key}: a clock tilt; sweep release.spin_axis instead (Statcast's axis in deg: "
                         "12:00 = 180, 30 deg an hour, 1:00 = 210)")  # fmt: skip
    size = VECTOR_KINDS.get(kind)
    if size and index is None:
        raise InputError(f"{flag} {key}: a vector; sweep one component, e.g. {section}.{name}[{size - 1}]")
    if not size and index is not None:
        raise InputError(f"{flag} {key}: {section}.{name} is not a vector, it has no component [{index}]")
    if size and not 0 <= index < size:
        raise InputError(f"{flag} {key}: its components are {', '.join(f'[{i}]' for i in range(size))}")
    return section, name, index, f


def _si_unit(f: dataclasses.Field | None, section: str, name: str, base: Pitch | None) -> str:
    """The key's SI unit (the base pitch's, where it depends on other keys of the section)."""
    if f is None:
        return DERIVED[(section, name)]
    return unit_of(f, None if base is None else getattr(base, section))


def _quantity(text: str, si_unit: str, where: str) -> tuple[float, pint.Unit | None]:
    """A magnitude and the unit it was typed in (None: a plain number, taken as SI)."""
    text = text.strip()
    try:
        x = float(text)
    except ValueError:
        pass
    else:
        if not math.isfinite(x):
            raise InputError(f"{where}: {text!r} is not a finite number")
        return x, None
    ureg = registry()
    try:
        q = ureg.Quantity(text)
    except Exception:
        raise InputError(f"{where}: cannot read {text!r} as a quantity (e.g. '1.5 {si_unit or 'x'}')") from None
    if not isinstance(q, pint.Quantity):
        return float(q), None
    try:
        q.to(si_unit or "dimensionless")
    except pint.DimensionalityError:
        raise InputError(f"{where}: {text!r} has the wrong dimension; expected something convertible to "
                         f"{si_unit or 'a plain number'}") from None  # fmt: skip
    if not math.isfinite(q.magnitude):
        raise InputError(f"{where}: {text!r} is not a finite number")
    return float(q.magnitude), q.units


def _to_si(mags: np.ndarray, unit: pint.Unit | None, si_unit: str) -> tuple[float, ...]:
    if unit is None:
        return tuple(float(x) for x in mags)
    q = registry().Quantity(np.asarray(mags, float), unit)
    return tuple(float(x) for x in np.atleast_1d(q.to(si_unit or "dimensionless").magnitude))


def _unit_text(unit: pint.Unit | None, si_unit: str) -> str:
    return si_unit if unit is None else f"{unit:~}".replace(" ", "").replace("**", "^") or si_unit


def parse_grid(text: str, base: Pitch | None = None) -> Axis:
    """``KEY=START:STOP:COUNT``; ``base``: the pitch swept (for units that depend on its keys)."""
    key, sep, spec = text.partition("=")
    if not sep:
        raise InputError(f"--grid {text!r}: expected KEY=START:STOP:COUNT, e.g. release.spin_rate=1800rpm:2800rpm:11")
    key = key.strip()
    section, name, index, f = _target(key, "--grid")
    if f is not None and f.metadata["kind"] == "choice":
        raise InputError(f"--grid {key}: takes names ({', '.join(choices_of(f))}); give them with --values {key}=A,B")
    parts = spec.split(":")
    if len(parts) != 3:
        raise InputError(f"--grid {key}: expected START:STOP:COUNT, got {spec!r}")
    try:
        count = int(parts[2])
    except ValueError:
        raise InputError(f"--grid {key}: COUNT must be a whole number, got {parts[2]!r}") from None
    if count < 1:
        raise InputError(f"--grid {key}: COUNT must be at least 1, got {count}")
    si_unit = _si_unit(f, section, name, base)
    a, ua = _quantity(parts[0], si_unit, f"--grid {key} START")
    b, ub = _quantity(parts[1], si_unit, f"--grid {key} STOP")
    unit = ua or ub
    if ua is not None and ub is not None and ua != ub:
        b = float(registry().Quantity(b, ub).to(ua).magnitude)
    mags = np.linspace(a, b, count)
    return Axis(key, section, name, index, _to_si(mags, unit, si_unit), tuple(float(x) for x in mags),
                _unit_text(unit, si_unit), si_unit, plain=unit is None)  # fmt: skip


def parse_values(text: str, base: Pitch | None = None) -> Axis:
    """``KEY=A,B,C``: quantities (each with its own unit or none) or names."""
    key, sep, spec = text.partition("=")
    if not sep or not spec.strip():
        raise InputError(f"--values {text!r}: expected KEY=A,B,C, e.g. sim.integrator=RK4,Euler")
    key = key.strip()
    section, name, index, f = _target(key, "--values")
    items = [v.strip().strip("'\"") for v in spec.split(",")]
    if any(not v for v in items):
        raise InputError(f"--values {key}: an empty value in {spec!r}")
    if f is not None and f.metadata["kind"] == "choice":
        choices = choices_of(f)
        for v in items:
            if v not in choices:
                raise UnknownNameError(f"value for --values {key}", v, choices)
        return Axis(key, section, name, None, tuple(items), tuple(items), "", "", names=True)
    si_unit = _si_unit(f, section, name, base)
    parsed = [_quantity(v, si_unit, f"--values {key}") for v in items]
    unit = next((u for _, u in parsed if u is not None), None)
    si = tuple(_to_si(np.array([m]), u, si_unit)[0] for m, u in parsed)
    if unit is None:
        shown = si
    else:
        shown = tuple(float(registry().Quantity(x, si_unit or "dimensionless").to(unit).magnitude) for x in si)
        # keep exactly what was typed where it was typed in the shown unit
        shown = tuple(m if u == unit else s for (m, u), s in zip(parsed, shown, strict=True))
    return Axis(key, section, name, index, si, shown, _unit_text(unit, si_unit), si_unit, plain=unit is None)


def si_raw(pitch: Pitch) -> dict[str, Any]:
    """The pitch as a raw dictionary of SI values that :func:`from_dict` turns back into it."""
    raw: dict[str, Any] = {"scene": pitch.scene, "name": pitch.name, "description": pitch.description}
    for s in SECTIONS:
        section = getattr(pitch, s)
        d = {f.name: getattr(section, f.name) for f in dataclasses.fields(section)}
        d = {k: (list(v) if isinstance(v, tuple) else v) for k, v in d.items() if v is not None}
        if s == "release" and "spin_rate" in d:
            del d["spin"]  # derived from spin_rate, spin_axis and active_spin
        raw[s] = d
    return raw


def _toml(value: Any) -> str:
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(repr(float(x)) for x in value) + "]"
    return repr(float(value))


class Grid:
    """The axes, the base pitch, and the pitch of every point (by flat index, C order)."""

    def __init__(self, base: Pitch, axes: list[Axis], force: bool = False):
        if not axes:
            raise InputError("sweep: give at least one --grid KEY=START:STOP:COUNT or --values KEY=A,B")
        seen: list[tuple[str, str, int | None, str]] = []
        for ax in axes:
            field, index = ("velocity", None) if (ax.section, ax.field) == ("release", "speed") else (ax.field, ax.index)
            for s, f, i, key in seen:
                if (s, f) == (ax.section, field) and (i is None or index is None or i == index):
                    raise InputError(f"sweep: {ax.key} and {key} both change {s}.{f}; sweep it once")
            seen.append((ax.section, field, index, ax.key))
        axes = [_bind_unit(ax, base, axes) for ax in axes]
        self.base, self.axes = base, axes
        self.shape = tuple(len(a) for a in axes)
        self.size = math.prod(self.shape)
        if self.size > MAX_POINTS and not force:
            raise InputError(f"sweep: {self.size:,} grid points is over {MAX_POINTS:,}; pass --force to run it anyway")
        self._raw = si_raw(base)

    def __len__(self) -> int:
        return self.size

    @cached_property
    def _base_speed(self) -> tuple[float, np.ndarray]:
        v = np.asarray(self.base.release.velocity, float)
        s = float(np.linalg.norm(v))
        return s, v / s if s > 0 else v

    def index(self, i: int) -> tuple[int, ...]:
        return tuple(int(k) for k in np.unravel_index(i, self.shape))

    def overrides(self, idx: tuple[int, ...]) -> list[str]:
        """The ``--set`` overrides (SI) of the point with these axis indices."""
        vectors: dict[tuple[str, str], list[float]] = {}
        out = []
        for ax, k in zip(self.axes, idx, strict=True):
            value = ax.values[k]
            if (ax.section, ax.field) == ("release", "speed") and self.base.release.aim is not None:
                out.append(f"release.speed={_toml(value)}")  # aimed: the aim solves the direction again
            elif (ax.section, ax.field) == ("release", "speed"):
                speed, u = self._base_speed
                if speed == 0:
                    raise InputError("release.speed: the pitch's release velocity is zero, so it has no direction")
                vectors[("release", "velocity")] = [float(x) for x in u * value]
            elif ax.index is not None:
                given = getattr(getattr(self.base, ax.section), ax.field)
                if given is None:
                    raise InputError(f"{ax.key}: the pitch gives no {ax.section}.{ax.field} to change a component of; "
                                     f"--set {ax.section}.{ax.field}=[...] first")  # fmt: skip
                vec = vectors.setdefault((ax.section, ax.field), list(given))
                vec[ax.index] = value
            else:
                out.append(f"{ax.section}.{ax.field}={_toml(value)}")
        out += [f"{s}.{f}={_toml(v)}" for (s, f), v in vectors.items()]
        return out

    def pitch(self, i: int) -> Pitch:
        """The validated pitch of grid point i."""
        return self.pitch_at(self.index(i))

    def pitch_at(self, idx: tuple[int, ...]) -> Pitch:
        p = from_dict(apply_overrides(self._raw, self.overrides(idx)), name=self.base.name)
        if p.scene != self.base.scene:
            raise InputError("sweep: the scene cannot change across the grid")
        return p

    def shown(self, i: int) -> list:
        return [ax.shown[k] for ax, k in zip(self.axes, self.index(i), strict=True)]

    def values(self, i: int) -> list:
        return [ax.values[k] for ax, k in zip(self.axes, self.index(i), strict=True)]

    def check(self, check_pitch=None, limit: int = 4096) -> None:  # noqa: ANN001 - Pitch -> None
        """Validate before running: every axis value on its own (a linear axis's two ends), then
        every combination of those (up to ``limit`` of them). Each point is validated again
        when it is built."""
        ends = [sorted({0, len(a) - 1}) if not a.names and len(a) > 2 and self._linear(a) else range(len(a))
                for a in self.axes]  # fmt: skip
        for j, ax in enumerate(self.axes):
            for k in ends[j]:
                idx = tuple(k if jj == j else None for jj in range(len(self.axes)))
                self._check_one(idx, ax, check_pitch)
        if math.prod(len(e) for e in ends) <= limit:
            for idx in itertools.product(*ends):
                self._check_one(idx, None, check_pitch)

    @staticmethod
    def _linear(ax: Axis) -> bool:
        d = np.diff(ax.shown)
        return bool(np.all(d >= 0) or np.all(d <= 0))

    def _check_one(self, idx: tuple, ax: Axis | None, check_pitch) -> None:  # noqa: ANN001
        axes = [a for a, k in zip(self.axes, idx, strict=True) if k is not None]
        full = Grid.__new__(Grid)
        full.base, full.axes, full._raw = self.base, axes, self._raw
        try:
            p = full.pitch_at(tuple(k for k in idx if k is not None))
            if check_pitch is not None:
                check_pitch(p)
        except InputError as e:
            pairs = [(ax, next(k for k in idx if k is not None))] if ax is not None else zip(self.axes, idx, strict=True)
            raise InputError(f"sweep: at {', '.join(_setting(a, k) for a, k in pairs)}: {e}") from None


def _bind_unit(ax: Axis, base: Pitch, axes: list[Axis]) -> Axis:
    """An axis of a key whose unit depends on others (``unit_by``) in the base pitch's unit:
    plain numbers take it, quantities must have been read in it (``parse_grid(text, base)``);
    those other keys are not swept with it."""
    f = next((f for f in dataclasses.fields(SECTIONS[ax.section]) if f.name == ax.field), None)
    if f is None or ax.names or "unit_by" not in f.metadata:
        return ax
    selectors = tuple(sel for sel, _ in f.metadata["unit_by"])
    for other in axes:
        if other.section == ax.section and other.field in selectors:
            raise InputError(f"sweep: {ax.key}'s unit depends on {other.key}; sweep them in separate sweeps")
    unit = unit_of(f, getattr(base, ax.section))
    if unit == ax.si_unit:
        return ax
    if ax.plain:
        return dataclasses.replace(ax, unit=unit, si_unit=unit)
    given = ", ".join(f"{sel} is {getattr(getattr(base, ax.section), sel)!r}" for sel in selectors)
    raise InputError(f"{ax.key}: this pitch's {ax.key} is in {unit} ({given}), not {ax.si_unit}; parse the axis "
                     "with the pitch (parse_grid(text, base))")  # fmt: skip


def _setting(ax: Axis, k: int) -> str:
    return f"{ax.key}={ax.shown[k]}" if ax.names else f"{ax.key}={ax.shown[k]:g} {ax.unit}".rstrip()
