"""The game's difficulties: the paper's gusts (its Gaussian random force gamma W, Wiener
scaling, on top of the baseball model) and the scatter of every release (speed, direction,
spin), both drawn afresh for each pitch. The aim solver ignores them: it aims the noiseless
pitch, and the difficulty then acts on top, so the same inputs do not always hit the same
panel (the paper's section 3: that is what makes the game fun).

Spreads at the plate for a 90 mph pitch (one standard deviation, each way), from gamma/m
sqrt(T^3/3) for the gusts (T ~ 0.45 s of flight) and ~16.5 m x the direction scatter:

    calm    no gusts,                    release 0.08 deg / 0.3 mph / 20 rpm: ~1 in
    normal  gamma = 0.03 N s^1/2 (1.4 in), release 0.2 deg / 0.7 mph / 50 rpm: ~2.8 in
    windy   gamma = 0.10 N s^1/2 (4.6 in), release 0.35 deg / 1.2 mph / 100 rpm: ~6.5 in

(the paper's own wild-wind run, gamma = 0.15, spreads a pitch by ~7 in: a panel is 5.7 in
wide and 8 in tall)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import UnknownNameError
from ..pitch.schema import Scatter
from ..units import MPH, RADS_TO_RPM


@dataclass(frozen=True)
class Difficulty:
    name: str
    description: str
    gusts: float  # gamma of the paper's random force (N s^1/2, Wiener scaling)
    scatter: Scatter  # release scatter (standard deviations, SI)

    def as_dict(self) -> dict:
        return {
            "name": self.name,
            "description": self.description,
            "gusts_gamma": self.gusts,
            "scatter": {
                "speed_mph": self.scatter.speed / MPH,
                "direction_deg": math.degrees(self.scatter.direction),
                "spin_rpm": self.scatter.spin * RADS_TO_RPM,
            },
        }


def _scatter(speed_mph: float, direction_deg: float, spin_rpm: float) -> Scatter:
    return Scatter(speed=speed_mph * MPH, direction=math.radians(direction_deg), spin=spin_rpm / RADS_TO_RPM)


DIFFICULTIES: dict[str, Difficulty] = {
    d.name: d
    for d in (
        Difficulty("calm", "no wind, a tight release", 0.0, _scatter(0.3, 0.08, 20)),
        Difficulty("normal", "light gusts, a pitcher's usual scatter", 0.03, _scatter(0.7, 0.2, 50)),
        Difficulty("windy", "the paper's gusts and a wider release scatter", 0.10, _scatter(1.2, 0.35, 100)),
    )
}


def difficulty(name: str) -> Difficulty:
    try:
        return DIFFICULTIES[name]
    except (KeyError, TypeError):
        raise UnknownNameError("difficulty", name, DIFFICULTIES) from None
