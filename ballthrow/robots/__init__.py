"""Robots in the scene: a catcher (a gantry with a mitt) and a batter (a wood bat on a swing
machine), each an MJCF entity in ``models/robots/`` with its controller and its judge.

- :mod:`.entity`: the :class:`Robot` entity (where it attaches, its sensors, its controller);
- :mod:`.tracker`, :mod:`.predict`: what the robots see (a noisy, late ball tracker) and how they
  forecast the ball (Statcast's constant-acceleration fit);
- :mod:`.actuation`: joint-space computed-torque control through motors with force-speed limits;
- :mod:`.catcher`, :mod:`.catch`: the catcher robot and the catch judge;
- :mod:`.batter`, :mod:`.bat`, :mod:`.batting`: the batter robot, the ball-bat impulse, the
  batting judge and the batted ball's Statcast-style numbers;
- :mod:`.flight`: a batted ball alone (``ballthrow hit``); :mod:`.trials`: many catches at once."""
