"""Soccer balls' drag crisis: C_D against the Reynolds number Re = |u| D / nu, one curve per ball
design, from wind-tunnel measurements of non-spinning balls (docs/soccer-model.md has the sources
and how sure each number is).

Each curve is a logistic step from the subcritical plateau to the supercritical floor,

    C_D(Re) = C_D,super + (C_D,sub - C_D,super) / (1 + exp((Re - Re_c) / w)),

the form Goff & Carre (2010, Eur. J. Phys. 31:775, eq. 3) fitted in speed to wind-tunnel data:
0.155 + 0.346 / (1 + exp((v - 12.19 m/s) / 1.309 m/s)). Every design keeps that fit's plateaus
(0.501, and 0.155 for the 14- and 32-panel balls) and its relative width w / Re_c, written in Re
(speeds times D / nu with D = 0.22 m, nu = 1.5e-5 m^2/s) so that the crisis moves with the air's
viscosity and the ball's size. The critical Reynolds number is each panel count's from Asai & Hong
(2021, Sci. Rep. 11:10664): 14 panels (the Teamgeist, the default) ~3.1e5, not the fit's own
12.19 m/s (1.8e5), which would put a 15-20 m/s kick past the crisis (C_D 0.16-0.20) where the
14-panel balls measured are still subcritical or in the drop. The ordering of the Brazuca's and
the Jabulani's supercritical drag is Goff, Asai & Hong's (2014, Proc. IMechE P)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..registry import Registry

REFERENCE_DIAMETER = 0.22  # m: the diameter the speed fits are converted with
REFERENCE_VISCOSITY = 1.5e-5  # m^2/s: the kinematic viscosity they are converted with
RE_PER_MPS = REFERENCE_DIAMETER / REFERENCE_VISCOSITY  # Re per m/s of air speed at the reference
RELATIVE_WIDTH = 1.309 / 12.19  # the Teamgeist fit's crisis width over its critical speed


@dataclass(frozen=True)
class BallDesign:
    name: str
    panels: int
    cd_sub: float  # subcritical plateau
    cd_super: float  # supercritical floor
    re_critical: float  # midpoint of the drop
    re_width: float  # logistic width
    source: str

    def drag_coefficient(self, re: float | np.ndarray) -> float | np.ndarray:
        """C_D at Reynolds number ``re`` (numpy or float)."""
        x = np.clip((np.asarray(re, dtype=float) - self.re_critical) / self.re_width, -50.0, 50.0)
        out = self.cd_super + (self.cd_sub - self.cd_super) / (1.0 + np.exp(x))
        return float(out) if out.ndim == 0 else out

    def critical_speed(self, nu: float = REFERENCE_VISCOSITY, diameter: float = REFERENCE_DIAMETER) -> float:
        return self.re_critical * nu / diameter

    @property
    def params(self) -> tuple[float, float, float, float]:
        return (self.cd_sub, self.cd_super, self.re_critical, self.re_width)


BALL_DESIGNS: Registry[BallDesign] = Registry("ball design")


def _design(name: str, panels: int, cd_super: float, re_critical: float, source: str) -> None:
    BALL_DESIGNS.add(name, BallDesign(name, panels, 0.501, cd_super, re_critical, RELATIVE_WIDTH * re_critical, source))


_design("teamgeist", 14, 0.155, 3.1e5, "14 panels: Re_c from Asai & Hong 2021; plateaus of Goff & Carre 2010 eq. 3")
_design("classic-32", 32, 0.155, 2.5e5, "32 panels: Re_c from Asai & Hong 2021; plateaus of the Teamgeist fit")
_design("jabulani", 8, 0.13, 3.6e5, "8 panels: Re_c from Asai & Hong 2021; C_D,super below the Brazuca's (Goff et al. 2014)")
_design("brazuca", 6, 0.20, 2.3e5, "6 panels: Re_c from Asai & Hong 2021; C_D,super above the Jabulani's (Goff et al. 2014)")
