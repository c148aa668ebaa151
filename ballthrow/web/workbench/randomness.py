"""The workbench's Randomness control: the pitcher game's levels (:mod:`ballthrow.game.difficulty`,
read through its public table) as field texts, and what a pitch's randomness is, in words.

A level brings two things the pitch file already has keys for: the release scatter
(``[scatter]`` speed, direction, spin: each fan member's own draw; a single run ignores it) and
the gusts (``model.noise``, the paper's random force gamma). The normal and windy levels' gamma
(0.03 and 0.10) are the paper's figs. 15 and 16 in the paper's own scaling (N), and the game's in
the Wiener scaling (N s^1/2): the control writes the number in the unit the pitch's
``model.noise_scaling`` reads it in, so on a paper preset "gusts 'normal'" is fig. 15's noise."""

from __future__ import annotations

import math
from typing import Any

from ...game.difficulty import DIFFICULTIES
from ...pitch import Pitch
from ...units import MPH, RADS_TO_RPM

DEFAULT_LEVEL = "normal"
SCATTER_KEYS = ("scatter.speed", "scatter.direction", "scatter.spin", "scatter.position")


def _g(x: float) -> str:
    return f"{x:.4g}"


def levels() -> list[dict[str, Any]]:
    """Each level as the page's control writes it: the scatter's field texts and gamma (SI)."""
    out = []
    for d in DIFFICULTIES.values():
        sc = d.scatter
        out.append({
            "name": d.name, "description": d.description, "gusts": d.gusts,
            "scatter": {"scatter.speed": f"{_g(sc.speed / MPH)} mph", "scatter.direction": f"{_g(math.degrees(sc.direction))} deg",
                        "scatter.spin": f"{_g(sc.spin * RADS_TO_RPM)} rpm", "scatter.position": ""},
        })  # fmt: skip
    return out


def config() -> dict[str, Any]:
    return {"levels": levels(), "default": DEFAULT_LEVEL}


def _close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-12)


def scatter_level(p: Pitch) -> str | None:
    """The level whose release scatter the pitch has, "custom" for another, None for none."""
    sc = p.scatter
    if not (sc.speed or sc.direction or sc.spin or sc.position):
        return None
    for d in DIFFICULTIES.values():
        ds = d.scatter
        if not sc.position and _close(sc.speed, ds.speed) and _close(sc.direction, ds.direction) and _close(sc.spin, ds.spin):
            return d.name
    return "custom"


def gust_level(p: Pitch) -> str | None:
    """The level whose gusts (gamma) the pitch has, "custom" for another, None for no gusts."""
    m = p.model
    if not m.noise:
        return None
    if m.noise_spectrum == "white":
        for d in DIFFICULTIES.values():
            if d.gusts and _close(m.noise, d.gusts):
                return d.name
    return "custom"


def gust_text(p: Pitch) -> str:
    m = p.model
    if m.noise_spectrum == "band":
        return f"band noise {_g(m.noise)} N at {_g(m.noise_frequency)} Hz"
    unit = "N" if m.noise_scaling == "paper" else "N s^1/2"
    return f"γ = {_g(m.noise)} {unit}"


def describe(p: Pitch) -> dict[str, Any]:
    """What is random in the pitch: ``scatter`` and ``gusts`` (a level's name, "custom" or None),
    ``random`` (anything at all), ``single`` (whether one run, not only a fan, shows it) and
    ``text``: "release scatter 'normal' and gusts 'windy' (γ = 0.1 N s^1/2)", "nothing random"."""
    s, g = scatter_level(p), gust_level(p)
    parts = []
    if s:
        sc = p.scatter
        parts.append(f"release scatter '{s}'" if s != "custom" else
                     f"release scatter (σ {_g(sc.speed / MPH)} mph, {_g(math.degrees(sc.direction))} deg, "
                     f"{_g(sc.spin * RADS_TO_RPM)} rpm, {_g(sc.position * 100)} cm)")  # fmt: skip
    if g:
        parts.append(f"gusts '{g}' ({gust_text(p)})" if g != "custom" else f"gusts {gust_text(p)}")
    return {"scatter": s, "gusts": g, "random": bool(s or g), "single": bool(g),
            "text": " and ".join(parts) if parts else "nothing random"}  # fmt: skip


def fan_label(p: Pitch, n: int) -> str:
    """How a fan is labelled on the page: "fan of 16, release scatter 'normal', seed 1234"."""
    return f"fan of {n}, {describe(p)['text']}, seed {p.sim.seed}"
