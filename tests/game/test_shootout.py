"""The shoot-out's rules: five kicks, goals out of five, the tally, the points."""

import pytest

from ballthrow.game.shootout import KICKS, ShootOut, kick_points


def kick(s, outcome, then=None, panel=None):
    scored = outcome == "goal" or then == "goal"
    return s.apply(outcome, then, panel, scored, 1.0, 1.0, 100.0)


def test_five_kicks_and_the_tally():
    s = ShootOut()
    kick(s, "goal", panel="middle-left")
    kick(s, "saved")
    kick(s, "post", then="goal", panel="low-right")  # off the post and in: a goal
    kick(s, "crossbar", then="over")
    assert not s.finished and s.kicks_left == 1 and s.goals == 2
    kick(s, "wide")
    assert s.finished and s.kicks_left == 0 and KICKS == 5
    assert s.tally() == ["goal", "saved", "goal", "crossbar", "wide"]
    assert s.points == 100 + 0 + (100 + 25) + 0 + 0
    st = s.state()
    assert st["score"] == 2 and st["finished"] and len(st["kicks"]) == 5 and st["kicks"][2]["panel"] == "low-right"
    assert st["kicks"][1]["panel"] is None  # only goals keep their panel
    with pytest.raises(ValueError, match="over"):
        kick(s, "goal", panel="top-left")


def test_points_by_panel_and_the_perfect_bonus():
    assert kick_points(True, "top-left") == kick_points(True, "top-right") == 150
    assert kick_points(True, "low-left") == kick_points(True, "low-right") == 125
    assert kick_points(True, "middle-centre") == kick_points(True, "top-centre") == 100
    assert kick_points(False, "top-left") == 0
    s = ShootOut()
    for _ in range(5):
        kick(s, "goal", panel="top-left")
    assert s.points == 5 * 150 + 100 and s.kicks[-1].points == 250  # the fifth carries the bonus


def test_contradictions_are_refused():
    s = ShootOut()
    with pytest.raises(ValueError, match="contradicts"):
        s.apply("saved", None, None, True, 0.0, 1.0, 90.0)
    with pytest.raises(ValueError, match="outcome"):
        s.apply("offside", None, None, False, 0.0, 1.0, 90.0)
    assert s.kicks == [] and s.points == 0
