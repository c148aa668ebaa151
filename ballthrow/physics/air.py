"""Air density from the weather, the formula of Nathan's trajectory calculator.

    rho = 1.2929 (273 / (T + 273)) (p exp(-beta h) - 0.3783 RH SVP / 100) / 760   [kg/m^3]
    SVP = 4.5841 exp((18.687 - T / 234.5) T / (257.14 + T))                         [mmHg]

with T in deg C, p the barometric pressure in mmHg as weather reports give it (corrected to
sea level; the factor exp(-beta h), beta = 1.217e-4 per m, takes it to the elevation h in m),
RH the relative humidity in percent and SVP the saturation vapour pressure of water (Buck's
formula). The inputs here are SI (K, Pa, m) and a humidity fraction 0..1.

Sources: A. M. Nathan's trajectory calculator (baseball.physics.illinois.edu), as ported to
pybaseball's ``analysis/trajectories`` (``EnvironmentalParameters``)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

from ..errors import InputError
from ..pitch.fields import quantity
from .laws import ModelParams

MMHG = 101325.0 / 760.0  # Pa per mmHg
BETA = 1.217e-4  # 1/m: decay of the pressure with elevation
CELSIUS_ZERO = 273.15  # K
MIN_TEMPERATURE, MAX_TEMPERATURE = 223.15, 333.15  # K: -50 .. 60 deg C, where the formula holds
MIN_ELEVATION, MAX_ELEVATION = -500.0, 9000.0  # m: the Dead Sea's shore (-430 m) .. over Everest (8849 m)
MAX_DENSITY = 10.0  # kg/m^3: air at some 8 atmospheres; past it the laws' forces overflow, not fly
MAX_COEFFICIENT = 10.0  # a C_D, C_L or lift slope: a ball's are under 1
MAX_WIND = 100.0  # m/s: past a hurricane's gusts
MIN_SPIN_DECAY_TIME = 0.01  # s: a ball's spin lasts seconds; one that stops in a few steps cannot be integrated

SEA_LEVEL_PRESSURE = 101325.0  # Pa (29.92 inHg)
STANDARD_TEMPERATURE = 294.261111  # K (70 deg F), the calculator's default
STANDARD_HUMIDITY = 0.5
DENVER_ELEVATION = 1584.96  # m (5,200 ft, Coors Field)


def saturation_vapour_pressure(temperature: float) -> float:
    """Saturation vapour pressure of water (Pa) at ``temperature`` (K)."""
    t = temperature - CELSIUS_ZERO
    return 4.5841 * math.exp((18.687 - t / 234.5) * t / (257.14 + t)) * MMHG


def density(
    temperature: float = STANDARD_TEMPERATURE,
    pressure: float = SEA_LEVEL_PRESSURE,
    elevation: float = 0.0,
    humidity: float = STANDARD_HUMIDITY,
) -> float:
    """Air density (kg/m^3) from temperature (K), sea-level barometric pressure (Pa),
    elevation (m) and relative humidity (fraction 0..1)."""
    if not MIN_TEMPERATURE <= temperature <= MAX_TEMPERATURE:
        raise InputError(
            f"model.temperature: {temperature:.2f} K is outside {MIN_TEMPERATURE:.2f} K .. {MAX_TEMPERATURE:.2f} K "
            "(plain numbers are kelvin; write e.g. '70 degF' or '21 degC')"
        )
    if not MIN_ELEVATION <= elevation <= MAX_ELEVATION:
        raise InputError(
            f"model.elevation: {elevation:.6g} m is outside {MIN_ELEVATION:g} m .. {MAX_ELEVATION:g} m "
            "(the Dead Sea's shore to above Everest)"
        )
    if not pressure > 0:
        raise InputError(f"model.pressure: must be positive, got {pressure} Pa")
    if not 0.0 <= humidity <= 1.0:
        raise InputError(f"model.humidity: must be a fraction between 0 and 1 (or '50 %'), got {humidity}")
    t_c = temperature - CELSIUS_ZERO
    p = pressure / MMHG
    svp = saturation_vapour_pressure(temperature) / MMHG
    # RH in percent times SVP / 100 is humidity (fraction) times SVP
    rho = 1.2929 * (273.0 / (t_c + 273.0)) * (p * math.exp(-BETA * elevation) - 0.3783 * humidity * svp) / 760.0
    if not rho > 0:
        raise InputError(f"model.elevation: {elevation} m leaves no air (density {rho:.3g} kg/m^3)")
    return rho


def kinematic_viscosity(temperature: float, density: float) -> float:
    """nu = mu / rho (m^2/s), air's dynamic viscosity by Sutherland's law (mu0 = 1.716e-5 Pa s at
    273.15 K, S = 110.4 K), at ``temperature`` (K) and ``density`` (kg/m^3): a ball's Reynolds number
    is its speed times its diameter over nu."""
    mu = 1.716e-5 * (temperature / 273.15) ** 1.5 * (273.15 + 110.4) / (temperature + 110.4)
    return mu / density


@dataclass(frozen=True)
class AirParams(ModelParams):
    """``[model]`` of a law that flies the ball through air: the weather (or the density itself),
    constant coefficients where a law's curves are overridden, the spin's decay and the wind."""

    air_density: float | None = quantity(None, "kg/m^3", "air density (default: from the weather below)", "positive")
    temperature: float = quantity(STANDARD_TEMPERATURE, "K", "air temperature (e.g. '70 degF')", "positive")
    pressure: float = quantity(SEA_LEVEL_PRESSURE, "Pa", "barometric pressure at sea level ('29.92 inHg')", "positive")
    elevation: float = quantity(0.0, "m", "elevation of the ground (e.g. '5200 ft')")
    humidity: float = quantity(STANDARD_HUMIDITY, "", "relative humidity (0.5 or '50 %')", "fraction")
    drag_coefficient: float | None = quantity(None, "", "constant C_D (default: the law's curve)", "nonnegative")
    lift_coefficient: float | None = quantity(None, "", "constant C_L (default: the law's curve)", "nonnegative")
    spin_decay_time: float = quantity(25.0, "s", "spin decay time constant tau", "positive")
    wind: tuple[float, float, float] = quantity((0.0, 0.0, 0.0), "m/s", "constant wind velocity", kind="vector")
    # the dimensionless aerodynamic coefficients, each at most MAX_COEFFICIENT (a law adds its own)
    coefficients: ClassVar[tuple[str, ...]] = ("drag_coefficient", "lift_coefficient")

    @property
    def density(self) -> float:
        """The air density: given, or from the weather."""
        if self.air_density is not None:
            return self.air_density
        return density(self.temperature, self.pressure, self.elevation, self.humidity)

    def check(self, pitch: object) -> None:
        super().check(pitch)
        rho = self.density  # from the weather: checks it
        if rho > MAX_DENSITY:
            given = "model.air_density" if self.air_density is not None else "model.pressure"
            raise InputError(f"{given}: air of {rho:.6g} kg/m^3 is over the {MAX_DENSITY:g} kg/m^3 ballthrow models")
        if self.spin_decay_time < MIN_SPIN_DECAY_TIME:
            raise InputError(f"model.spin_decay_time: {self.spin_decay_time:.6g} s is under {MIN_SPIN_DECAY_TIME:g} s")
        wind = math.hypot(*self.wind)
        if wind > MAX_WIND:
            raise InputError(f"model.wind: magnitude {wind:.6g} m/s is over {MAX_WIND:g} m/s (past a hurricane's gusts)")
        for key in self.coefficients:
            c = getattr(self, key)
            if c is not None and c > MAX_COEFFICIENT:
                raise InputError(f"model.{key}: {c:.6g} is over {MAX_COEFFICIENT:g} (a ball's coefficients are under 1)")
