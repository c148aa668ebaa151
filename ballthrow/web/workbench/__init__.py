"""The BallThrow workbench at ``/workbench``: the paper's section 7 program on one page.

- :mod:`.form`: the parameter panel (every pitch-file key, grouped as the paper groups them),
  the field texts to a pitch file's raw table and back, errors to the field they name, TOML out.
- :mod:`.runner`: what the physics pool runs: validate, throw, judge, the Statcast numbers,
  the noisy fan, CSV.
- :mod:`.shapes`: the field's landmarks for the projections, read from the scene's MJCF.
- :mod:`.routes`: the HTTP API (docs/web.md) and the page's registration.
"""
