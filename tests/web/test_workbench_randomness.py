"""The workbench's Randomness control, server side: its levels are the pitcher game's
(ballthrow.game.difficulty) as field texts, a noiseless preset refuses a fan until it has some
randomness and then runs one with the level's scatter, the paper's gusts on fig. 13 are fig. 15,
and every run says what is random in it; a fan is labelled as a fan (size, randomness, seed)."""

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from starlette.testclient import TestClient

from ballthrow.game.difficulty import DIFFICULTIES
from ballthrow.pitch.loading import load_pitch
from ballthrow.pitch.schema import from_dict
from ballthrow.web.app import create_app
from ballthrow.web.pool import PhysicsPool
from ballthrow.web.workbench import form, randomness


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    app = create_app(db=tmp_path_factory.mktemp("db") / "s.sqlite3",
                     physics=PhysicsPool(executor=ThreadPoolExecutor(2), warm=False), rate_limit=0)  # fmt: skip
    with TestClient(app) as c:
        yield c


@pytest.fixture(scope="module")
def config(client):
    return client.get("/api/workbench/config").json()


def texts_of(config, name):
    return next(p["texts"] for p in config["presets"] if p["name"] == name)


def level(config, name):
    return next(lv for lv in config["randomness"]["levels"] if lv["name"] == name)


def post(client, path, body, status=200):
    r = client.post(path, json=body)
    assert r.status_code == status, r.text
    return r.json()


def test_the_levels_are_the_pitcher_games_difficulties(config):
    got = config["randomness"]
    assert [lv["name"] for lv in got["levels"]] == list(DIFFICULTIES) and got["default"] in DIFFICULTIES
    for lv in got["levels"]:
        d = DIFFICULTIES[lv["name"]]
        assert lv["gusts"] == d.gusts
        texts = {k: v for k, v in lv["scatter"].items() if v}
        sc = from_dict(form.raw_of(texts), name="x").scatter  # the texts read back through the pitch file's code
        assert sc.speed == pytest.approx(d.scatter.speed, rel=1e-9)
        assert sc.direction == pytest.approx(d.scatter.direction, rel=1e-9)
        assert sc.spin == pytest.approx(d.scatter.spin, rel=1e-9)
        assert sc.position == 0


def test_a_noiseless_preset_refuses_a_fan_until_given_the_games_release_scatter(client, config):
    four = texts_of(config, "four-seam")
    err = post(client, "/api/workbench/run", {"pitch": four, "ensemble": 16}, 400)
    assert err["field"] == "ensemble" and "nothing random" in err["error"] and "Randomness" in err["error"]
    check = post(client, "/api/workbench/check", {"pitch": four})
    assert check["randomness"] == {"scatter": None, "gusts": None, "random": False, "single": False, "text": "nothing random"}
    normal = {**four, **{k: v for k, v in level(config, "normal")["scatter"].items() if v}, "sim.seed": "1234"}
    out = post(client, "/api/workbench/run", {"pitch": normal, "ensemble": 16})
    assert out["randomness"]["scatter"] == "normal" and out["randomness"]["gusts"] is None
    assert out["randomness"]["single"] is False  # a single run ignores the release scatter
    assert out["ensemble"]["label"] == "fan of 16, release scatter 'normal', seed 1234"
    d = DIFFICULTIES["normal"].scatter
    members = out["ensemble"]["members"]
    speeds = np.array([math.hypot(m["columns"]["vx"][0], m["columns"]["vy"][0], m["columns"]["vz"][0]) for m in members])
    # 16 draws of N(v0, 0.7 mph): the sample's std within the chi distribution's 99.9 % band (0.46 .. 1.6 sigma)
    assert 0.46 * d.speed < speeds.std(ddof=1) < 1.6 * d.speed
    assert abs(speeds.mean() - np.linalg.norm(load_pitch("four-seam").release.velocity)) < 4 * d.speed / 4
    assert out["noiseless"] == post(client, "/api/workbench/run", {"pitch": four})["columns"]
    assert sum(out["ensemble"]["outcomes"]["umpire"].values()) == 16


def test_the_paper_levels_gusts_on_fig13_are_fig15(client, config):
    """gamma of the 'normal' level in the paper's scaling (N) is fig. 15's 3,000 dyn: the same run, step for step."""
    fig13 = texts_of(config, "paper-fig13")
    gusty = {**fig13, "model.noise": f"{level(config, 'normal')['gusts']} N"}
    out = post(client, "/api/workbench/run", {"pitch": gusty, "ensemble": 4})
    fig15 = post(client, "/api/workbench/run", {"pitch": texts_of(config, "paper-fig15"), "ensemble": 4})
    # 0.03 N is typed, 3000 dyn is 0.03 N to the last bit or two: the same paths, to round-off
    pairs = [(out["columns"], fig15["columns"])] + [(a["columns"], b["columns"]) for a, b in
                                                    zip(out["ensemble"]["members"], fig15["ensemble"]["members"], strict=True)]  # fmt: skip
    for mine, theirs in pairs:
        for k in theirs:
            np.testing.assert_allclose(mine[k], theirs[k], rtol=1e-9, atol=1e-9)
    assert out["randomness"]["gusts"] == "normal" and out["randomness"]["single"] is True
    assert out["ensemble"]["label"] == "fan of 4, gusts 'normal' (γ = 0.03 N), seed 0"
    assert fig15["ensemble"]["label"] == out["ensemble"]["label"]


@pytest.mark.parametrize(("name", "scatter", "gusts", "text"), [
    ("paper-fig16", None, "windy", "gusts 'windy' (γ = 0.1 N)"),
    ("wild-wind", None, "custom", "gusts γ = 0.15 N s^1/2"),
    ("robot-catcher", "custom", None, "release scatter (σ 1.5 mph, 1 deg, 150 rpm, 0 cm)"),
    ("curveball", None, None, "nothing random"),
])  # fmt: skip
def test_every_pitch_says_what_is_random_in_it(name, scatter, gusts, text):
    got = randomness.describe(load_pitch(name))
    assert (got["scatter"], got["gusts"], got["text"]) == (scatter, gusts, text)
    assert got["random"] == bool(scatter or gusts)
