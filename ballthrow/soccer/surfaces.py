"""How a soccer ball bounces off what it meets on a pitch (the impulse model of
:mod:`ballthrow.physics.impact`; docs/soccer-model.md has the sources and grades).

- ``turf``: e from FIFA's vertical ball rebound test (a ball dropped from 2 m rises 0.60-0.85 m on
  a FIFA Quality Pro surface: e = sqrt(h / 2) = 0.55-0.65; 0.60 here); kappa fitted, with mu = 0.5
  assumed, to FIFA's angle-ball test (50 km/h at 15 degrees, no spin: the ball keeps 45-60% of its
  horizontal speed): 0.60 keeps 52.8%.
- ``goalpost``: a rigid post: e from FIFA's ball rebound test (dropped from 2 m onto steel, a FIFA
  Quality Pro ball rises 1.35-1.55 m: e = 0.82-0.88; 0.85 here); a smooth painted post, mu = 0.3
  assumed, no ploughing.
- ``net``: a slack net takes nearly all the speed (e 0.05, mu 0.6, kappa 0.9: a modelling choice,
  no measurement; the ball drops into the goal)."""

from __future__ import annotations

from ..physics.impact import SURFACES, Surface

SURFACES.add("turf", Surface("turf", restitution=0.60, friction=0.5, plough=0.60,
                             source="FIFA Quality Pro vertical rebound and angle-ball tests (fit)"))  # fmt: skip
SURFACES.add("goalpost", Surface("goalpost", restitution=0.85, friction=0.3, plough=0.0,
                                 source="FIFA Quality Pro ball rebound on steel"))  # fmt: skip
SURFACES.add("net", Surface("net", restitution=0.05, friction=0.6, plough=0.9, source="assumed: a net stops the ball"))
