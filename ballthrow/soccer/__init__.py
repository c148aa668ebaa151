"""Soccer: the paper's other game, as a second sport on the same engine.

- :mod:`.designs`: the drag crisis of real balls (C_D against Re), :mod:`.aero`: the force law
  ``soccer`` (drag crisis, Magnus lift C_L(Sp), spin decay, the knuckle);
- :mod:`.geometry`: the goal and the penalty spot (IFAB Laws), the 3 x 3 panels;
- :mod:`.goal`: the goal judge (goal, saved, post, crossbar, wide, over, blocked), its ensemble rule
  :mod:`.goal_rule`, both ruling with :mod:`.outcomes`;
- :mod:`.keeper`, :mod:`.wall`: the actors (a diving goalkeeper, a free-kick wall);
- :mod:`.kick`: one kick against the keeper for games (the browser's shoot-out), sampled at a fixed
  rate; :mod:`.heatmap`: scoring probability over aim points.

Nothing here is imported by the engine: the registries find the modules by name."""
