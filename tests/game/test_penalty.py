"""One kick of the browser's shoot-out: the levels' scatter (its spread against its definition),
the keeper guessing or reading by level, one seed for every draw, and the served motion being
the one the goal judge ruled on."""

import json
import math

import numpy as np
import pytest
from helpers import goal_outcome

from ballthrow.game.penalty import LEVELS, REF_SPEED, Shot, play, scattered
from ballthrow.soccer import geometry as geo
from ballthrow.soccer.keeper import READY


@pytest.mark.parametrize("level", list(LEVELS))
def test_the_scatter_is_the_levels_and_grows_with_speed(level):
    lv = LEVELS[level]
    rng = np.random.default_rng(7)
    n = 6000
    for speed in (REF_SPEED, 1.4 * REF_SPEED):
        shot = Shot(1.5, 1.2, speed, 2.0, -3.0)
        d = np.array([[s.aim_x - 1.5, s.aim_z - 1.2, s.speed - speed, s.topspin - 2.0, s.sidespin + 3.0]
                      for s in (scattered(shot, lv, rng) for _ in range(n))])  # fmt: skip
        distance = math.hypot(1.5, geo.PENALTY_MARK, 1.2 - 0.11)
        want = distance * math.tan(math.radians(lv.direction_deg * speed / REF_SPEED))
        tol = 4 / math.sqrt(2 * n)  # four standard errors of a standard deviation
        assert d[:, 0].std() == pytest.approx(want, rel=tol) and d[:, 1].std() == pytest.approx(want, rel=tol)
        assert d[:, 2].std() == pytest.approx(lv.speed_sd, rel=tol)
        assert d[:, 3].std() == pytest.approx(lv.spin_sd, rel=tol) and d[:, 4].std() == pytest.approx(lv.spin_sd, rel=tol)
        assert abs(d[:, :2].mean(axis=0)).max() < 4 * want / math.sqrt(n)  # no bias
    assert LEVELS["easy"].direction_deg < LEVELS["normal"].direction_deg < LEVELS["hard"].direction_deg


def test_the_keeper_reads_the_kick_sooner_and_dives_faster_level_by_level():
    low_left = Shot(*geo.panel_centre(6), speed=25.0, topspin=0.0, sidespin=0.0)
    assert geo.PANELS[6] == "low-left"
    for level in LEVELS:
        read = play(low_left, level, np.random.SeedSequence(1))
        assert read["keeper"]["dive"] == "read" and read["keeper"]["start_t"] == LEVELS[level].reaction_time
        assert read["keeper"]["plan"] == geo.PANELS[int(geo.panel_index(read["struck"]["x_m"], read["struck"]["z_m"]))]
    e, n, h = (LEVELS[k] for k in ("easy", "normal", "hard"))
    assert e.reaction_time > n.reaction_time > h.reaction_time and e.dive_time > n.dive_time > h.dive_time


def test_one_seed_gives_the_same_kick_and_the_served_motion_is_the_ruled_one():
    shot = Shot(2.6, 1.7, 28.0, 1.0, 4.0)
    a = play(shot, "normal", np.random.SeedSequence(42, spawn_key=(3,)))
    b = play(shot, "normal", np.random.SeedSequence(42, spawn_key=(3,)))
    c = play(shot, "normal", np.random.SeedSequence(42, spawn_key=(4,)))
    assert json.dumps(a) == json.dumps(b) and a["struck"] != c["struck"]
    assert a["asked"] == {"x_m": 2.6, "z_m": 1.7, "speed_kmh": pytest.approx(100.8), "topspin_rps": 1.0, "sidespin_rps": 4.0}
    tr = a["trajectory"]
    t = np.array(tr["t"])
    assert t[0] == 0 and np.diff(t).max() <= 1 / 120 + 1e-9 and np.allclose(np.diff(t), 1 / 240, atol=2e-5)
    assert [tr["x"][0], tr["y"][0], tr["z"][0]] == pytest.approx([0.0, geo.PENALTY_MARK, 0.11], abs=1e-3)
    cr = a["crossing"]
    assert cr is not None and (a["outcome"], a["panel"]) == goal_outcome(cr["x_m"], cr["z_m"], a["events"])
    assert a["scored"] == (a["outcome"] == "goal")
    # where the drawn path crosses the goal line is where the judge says it did (to 5 mm)
    y = np.array(tr["y"])
    k = int(np.flatnonzero((y[:-1] >= 0) & (y[1:] < 0))[0])
    s = y[k] / (y[k] - y[k + 1])
    assert tr["x"][k] + s * (tr["x"][k + 1] - tr["x"][k]) == pytest.approx(cr["x_m"], abs=5e-3)
    assert tr["z"][k] + s * (tr["z"][k + 1] - tr["z"][k]) == pytest.approx(cr["z_m"], abs=5e-3)
    assert t[k] <= cr["t"] <= t[k + 1]
    # the keeper on the same clock, ready at the kick
    bodies = a["keeper"]["bodies"]
    assert set(bodies) == {"keeper", "arm_left", "arm_right"} and all(len(v) == 7 * len(t) for v in bodies.values())
    assert bodies["keeper"][:3] == pytest.approx([0.0, 0.12, 0.0], abs=1e-4)  # on his line, not yet moving
    half = READY[3] / 2  # the left arm's ready shoulder angle about +y: quaternion (cos, 0, sin, 0) of half of it
    assert bodies["arm_left"][3:7] == pytest.approx([math.cos(half), 0.0, math.sin(half), 0.0], abs=1e-3)
