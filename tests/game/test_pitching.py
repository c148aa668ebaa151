"""One game pitch on the MuJoCo path: deterministic per seed, sampled at 240 Hz, aimed where
asked, and scattered by the difficulty as much as its physics says."""

import math

import numpy as np
import pytest

from ballthrow.game import pitching
from ballthrow.game.difficulty import DIFFICULTIES, difficulty
from ballthrow.units import INCH, MPH

AIM_Z = 30.0


def choice(preset="four-seam", **kw):
    d = pitching.preset_defaults(preset)
    base = dict(preset=preset, speed=d["speed_mph"] * MPH, spin_rate=d["spin_rpm"] * math.pi / 30,
                spin_axis=d["spin_axis_deg"], aim_x=0.0, aim_z=AIM_Z * INCH)  # fmt: skip
    return pitching.Choice(**{**base, **kw})


def test_same_seed_same_pitch_and_240_hz():
    a = pitching.play(choice(), "windy", np.random.SeedSequence(5))
    b = pitching.play(choice(), "windy", np.random.SeedSequence(5))
    c = pitching.play(choice(), "windy", np.random.SeedSequence(6))
    assert a == b and a["plate_x_in"] != c["plate_x_in"]
    t = np.array(a["trajectory"]["t"])
    assert t[0] == 0 and np.diff(t).max() <= 1 / 120 and len(a["trajectory"]["q"]) == 4 * len(t)
    assert a["aim"]["converged"] and a["aim"]["sims"] <= 8


def test_calm_hits_where_it_aims():
    r = pitching.play(choice(aim_x=-5.7 * INCH, aim_z=30 * INCH), "calm", np.random.SeedSequence(1))
    assert abs(r["plate_x_in"] + 5.7) < 3 and abs(r["plate_z_in"] - 30) < 3
    assert r["call"] == "strike" and r["touched"][0] == 4  # the middle row's left panel


def test_the_difficulties_spread_as_their_physics_says():
    """Calm ~1 in, windy ~6.5 in (gusts gamma/m sqrt(T^3/3) and the release scatter, in
    quadrature; see ballthrow.game.difficulty): the measured spread of 30 pitches each lies
    within their sampling error (about 13%) of it, with a margin for the estimate itself."""
    spread = {}
    for level in ("calm", "windy"):
        d = difficulty(level)
        xs = np.array([pitching.play(choice(), level, np.random.SeedSequence([7, i]))["plate_x_in"] for i in range(30)])
        spread[level] = xs.std(ddof=1)
        t, m, dist = 0.43, 0.145, 16.1
        gust = d.gusts / m * math.sqrt(t**3 / 3) / INCH
        aimv = math.tan(d.scatter.direction) * dist / INCH
        expected = math.hypot(gust, aimv)
        assert 0.6 * expected < spread[level] < 1.5 * expected, (level, spread[level], expected)
    assert spread["windy"] > 3 * spread["calm"]
    assert set(DIFFICULTIES) == {"calm", "normal", "windy"}


def test_a_slow_lob_bounces_and_is_a_ball():
    r = pitching.play(choice(speed=25 * MPH), "calm", np.random.SeedSequence(0))
    assert r["call"] == "ball" and r["bounced"]
    assert any(e["kind"] == "ground" for e in r["events"])


def test_preset_defaults_are_the_presets():
    d = pitching.preset_defaults("curveball")
    assert d["speed_mph"] == pytest.approx(80.0, abs=0.01) and d["spin_rpm"] == pytest.approx(2500)
    assert d["spin_axis_deg"] == 30.0 and len(d["release_m"]) == 3
