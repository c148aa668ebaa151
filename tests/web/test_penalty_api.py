"""The shoot-out's HTTP API with an in-process client: the contract, every bad input (a 4xx JSON
error naming the field, the shoot-out unchanged), unguessable ids, isolated shoot-outs, the
high scores in their own table of the game's database."""

import json
import sqlite3
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from helpers import goal_outcome
from starlette.testclient import TestClient

from ballthrow.web.app import create_app
from ballthrow.web.penalty.routes import LABELS
from ballthrow.web.pool import PhysicsPool


@pytest.fixture(scope="module")
def db(tmp_path_factory):
    return tmp_path_factory.mktemp("db") / "scores.sqlite3"


@pytest.fixture(scope="module")
def client(db):
    app = create_app(db=db, physics=PhysicsPool(executor=ThreadPoolExecutor(2), warm=False), rate_limit=0)  # the limiter: test_web_guard
    with TestClient(app) as c:
        yield c


def new(client, **body):
    r = client.post("/api/penalties", json={"name": "Kim", "difficulty": "easy", **body})
    assert r.status_code == 201, r.text
    return r.json()


def state(client, sid):
    r = client.get(f"/api/penalties/{sid}")
    assert r.status_code == 200
    return r.json()


def test_create_a_shootout(client):
    s = new(client, difficulty="hard")
    assert s["kicks_left"] == 5 and s["score"] == 0 and s["points"] == 0 and s["tally"] == [] and not s["finished"]
    assert s["difficulty"] == "hard" and s["keeper_dive"] == "read" and s["name"] == "Kim"
    assert new(client, difficulty="easy")["keeper_dive"] == "read"  # every level's keeper reads the kick
    assert state(client, s["shootout"]) == s
    assert client.post("/api/penalties", json={}).json()["difficulty"] == "normal"


def test_a_kick_returns_the_contract(client):
    s = new(client)
    body = {"aim_x_m": -2.5, "aim_z_m": 1.6, "speed_kmh": 100, "topspin_rps": 2, "sidespin_rps": -4}
    r = client.post(f"/api/penalties/{s['shootout']}/kicks", json=body)
    assert r.status_code == 200, r.text
    k = r.json()
    tr = k["trajectory"]
    n = len(tr["t"])
    assert len(tr["x"]) == len(tr["y"]) == len(tr["z"]) == n and len(tr["q"]) == 4 * n
    assert np.diff(tr["t"]).max() <= 1 / 120 + 1e-9  # >= 120 Hz
    assert tr["y"][0] == pytest.approx(11.0, abs=1e-3) and min(tr["y"]) < 0.5
    assert k["keeper"]["plan"] and all(len(v) == 7 * n for v in k["keeper"]["bodies"].values())
    cr = k["crossing"]
    assert (k["outcome"], k["panel"]) == goal_outcome(cr and cr["x_m"], cr and cr["z_m"], k["events"])
    assert k["scored"] == (k["outcome"] == "goal")
    assert (k["panel"] is not None) == k["scored"]
    assert k["asked"] == {"x_m": -2.5, "z_m": 1.6, "speed_kmh": pytest.approx(100), "topspin_rps": 2, "sidespin_rps": -4}
    assert k["speed_kmh"] == pytest.approx(100, abs=3) and k["struck"]["x_m"] == pytest.approx(-2.5, abs=0.5)
    assert k["kick_number"] == 1 and k["kicks_left"] == 4 and k["tally"] == ["goal" if k["scored"] else k["outcome"]]
    assert k["score"] == int(k["scored"]) and k["points"] == k["kick_points"]
    assert {"kind", "t", "position"} <= set(k["events"][0])
    after = state(client, s["shootout"])
    assert after["tally"] == k["tally"] and after["kicks_left"] == 4 and after["kicks"][0]["outcome"] == k["outcome"]


def test_missing_fields_take_the_defaults(client):
    cfg = client.get("/api/penalties/config").json()
    s = new(client)
    k = client.post(f"/api/penalties/{s['shootout']}/kicks", json={"speed_kmh": None}).json()
    d = cfg["defaults"]
    assert k["asked"] == {"x_m": d["aim_x_m"], "z_m": d["aim_z_m"], "speed_kmh": pytest.approx(d["speed_kmh"]),
                          "topspin_rps": d["topspin_rps"], "sidespin_rps": d["sidespin_rps"]}  # fmt: skip


BAD_KICKS = [
    ({"aim_x_m": 4.51}, "aim_x_m"),
    ({"aim_x_m": "left"}, "aim_x_m"),
    ({"aim_z_m": -0.01}, "aim_z_m"),
    ({"aim_z_m": 3.01}, "aim_z_m"),
    ({"speed_kmh": 59.9}, "speed_kmh"),
    ({"speed_kmh": 131}, "speed_kmh"),
    ({"speed_kmh": True}, "speed_kmh"),
    ({"speed_kmh": [100]}, "speed_kmh"),
    ({"topspin_rps": -10.5}, "topspin_rps"),
    ({"topspin_rps": {}}, "topspin_rps"),
    ({"sidespin_rps": 12.5}, "sidespin_rps"),
    ({"sidespin_rps": "curl"}, "sidespin_rps"),
    ({"spin": 3}, "spin"),
    ({"aim_x_m": 1.0, "power": 1}, "power"),
]


@pytest.mark.parametrize(("body", "field"), BAD_KICKS, ids=[json.dumps(b) for b, _ in BAD_KICKS])
def test_bad_kick_fields_are_400_naming_the_field_and_change_nothing(client, body, field):
    s = new(client)
    before = state(client, s["shootout"])
    r = client.post(f"/api/penalties/{s['shootout']}/kicks", json=body)
    label = LABELS.get(field)  # the error names the field as the page shows it; the JSON names the key
    assert r.status_code == 400 and r.json()["field"] == field
    assert r.json()["error"].startswith(f"{label}: ") if label else field in r.json()["error"]
    assert state(client, s["shootout"]) == before


@pytest.mark.parametrize("raw", [b'{"speed_kmh": NaN}', b'{"topspin_rps": Infinity}', b'{"aim_x_m": -Infinity}'])
def test_nan_and_infinity_are_rejected_by_name(client, raw):
    s = new(client)
    before = state(client, s["shootout"])
    r = client.post(f"/api/penalties/{s['shootout']}/kicks", content=raw, headers={"content-type": "application/json"})
    field = raw.split(b'"')[1].decode()
    assert r.status_code == 400 and r.json()["field"] == field and "finite" in r.json()["error"]
    assert state(client, s["shootout"]) == before


@pytest.mark.parametrize(
    ("raw", "status"),
    [(b"{not json", 400), (b"[1, 2]", 400), (b"7", 400), (b"\xff\xfe", 400), (b'{"a": "' + b"x" * 17000 + b'"}', 413)],
    ids=["malformed", "array", "number", "not-utf8", "over-16-KiB"],
)
def test_malformed_and_oversized_bodies(client, raw, status):
    s = new(client)
    before = state(client, s["shootout"])
    r = client.post(f"/api/penalties/{s['shootout']}/kicks", content=raw, headers={"content-type": "application/json"})
    assert r.status_code == status and r.json()["field"] == "body" and r.json()["error"]
    assert state(client, s["shootout"]) == before


@pytest.mark.parametrize(
    ("body", "field"),
    [({"difficulty": "legend"}, "difficulty"), ({"difficulty": 2}, "difficulty"), ({"name": "x" * 25}, "name"),
     ({"name": ["a"]}, "name"), ({"keeper": "read"}, "keeper")],  # fmt: skip
)
def test_bad_new_shootout_fields(client, body, field):
    r = client.post("/api/penalties", json=body)
    assert r.status_code == 400 and r.json()["field"] == field


def test_unknown_shootout_is_404_and_ids_are_unguessable(client):
    ids = {new(client)["shootout"] for _ in range(50)}
    assert len(ids) == 50
    assert all(len(i) >= 22 and all(c.isalnum() or c in "-_" for c in i) for i in ids)  # 128 random bits
    sid = sorted(ids)[0]
    near = sid[:-1] + ("A" if sid[-1] != "A" else "B")
    assert client.get(f"/api/penalties/{near}").json()["field"] == "shootout"
    r = client.post(f"/api/penalties/{near}/kicks", json={})
    assert r.status_code == 404 and r.json()["field"] == "shootout"
    assert client.get("/api/games/" + sid).status_code == 404  # a shoot-out is not a pitcher's game


def test_shootouts_are_isolated_even_when_kicked_at_once(client):
    a, b = new(client), new(client)
    b_before = state(client, b["shootout"])
    codes = []

    def take():
        codes.append(client.post(f"/api/penalties/{a['shootout']}/kicks", json={"aim_x_m": 2.0}).status_code)

    threads = [threading.Thread(target=take) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert codes == [200, 200, 200]
    after = state(client, a["shootout"])
    assert after["kicks_left"] == 2 and [k["number"] for k in after["kicks"]] == [1, 2, 3]  # none lost, none doubled
    assert len({json.dumps(k) for k in after["kicks"]}) == 3  # each kick drew its own scatter
    assert state(client, b["shootout"]) == b_before


def test_a_shootout_ends_and_the_high_score_is_kept_in_its_own_table(client, db):
    s = new(client, name="Finisher")
    aims = [(2.6, 1.9), (-2.6, 0.4), (2.4, 0.4), (-2.5, 1.9), (2.8, 1.2)]
    for i, (x, z) in enumerate(aims):
        r = client.post(f"/api/penalties/{s['shootout']}/kicks", json={"aim_x_m": x, "aim_z_m": z, "sidespin_rps": 2})
        assert r.status_code == 200
        last = r.json()
        assert last["finished"] == (i == 4)
    assert last["kicks_left"] == 0 and len(last["tally"]) == 5 and last["score"] == last["tally"].count("goal")
    assert last["points"] == sum(k["points"] for k in last["kicks"])
    before = state(client, s["shootout"])
    r = client.post(f"/api/penalties/{s['shootout']}/kicks", json={"aim_x_m": 1.0})
    assert r.status_code == 409 and r.json()["field"] == "shootout"
    assert state(client, s["shootout"]) == before
    top = client.get("/api/penalties/scores").json()
    mine = [row for row in top if row["id"] == last["score_id"]]
    assert mine and mine[0]["name"] == "Finisher" and mine[0]["tally"] == last["tally"] and mine[0]["goals"] == last["score"]
    assert [row["rank"] for row in top] == list(range(1, len(top) + 1))
    with sqlite3.connect(db) as con:  # the game's database: the pitcher's table beside the shoot-out's
        tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        assert {"scores", "penalty_scores"} <= tables
        assert con.execute("SELECT COUNT(*) FROM scores").fetchone()[0] == 0
    assert client.get("/api/scores").json() == []  # the pitcher's high scores do not list shoot-outs


def test_scores_rank_by_points_then_goals(tmp_path):
    from ballthrow.web.penalty.scores import PenaltyScores

    hs = PenaltyScores(tmp_path / "s.sqlite3")
    hs.add("a", 3, 300, "easy", ["goal", "goal", "goal", "saved", "wide"])
    hs.add("b", 4, 450, "hard", ["goal"] * 4 + ["post"])
    hs.add("c", 3, 350, "normal", ["goal"] * 3 + ["saved", "over"])
    top = hs.top()
    assert [r["name"] for r in top] == ["b", "c", "a"] and top[0]["tally"][-1] == "post" and top[0]["kicks"] == 5


def test_config_scene_and_kicker(client):
    cfg = client.get("/api/penalties/config").json()
    assert cfg["kicks"] == 5 and set(cfg["difficulties"]) == {"easy", "normal", "hard"}
    assert cfg["goal"]["width"] == 7.32 and len(cfg["goal"]["panels"]) == 9 and "5 penalties" in cfg["rules"]
    assert cfg["limits"]["speed_kmh"] == [60.0, 130.0]
    scene = client.get("/api/penalties/scene").json()
    names = {g["name"] for g in scene["geoms"]}
    assert {"post_left", "post_right", "crossbar", "net_back", "penalty_mark"} <= names
    assert {f"goal/{p}" for p in cfg["goal"]["panels"]} <= names  # the goal judge's mouth
    moving = {g["body"] for g in scene["geoms"] if g["body"]}
    assert moving == {scene["ball"]["body"], "keeper/keeper", "keeper/arm_left", "keeper/arm_right"}
    assert {g["name"] for g in scene["geoms"] if g["body"] == "ball/ball"} >= {"ball/ball", "ball/patch_00"}
    assert set(scene["keeper"]["ready"]) == {"keeper", "arm_left", "arm_right"} and "shootout" in scene["cameras"]
    assert scene["ball"]["radius"] == pytest.approx(0.11) and scene["ball"]["spot"] == [0.0, 11.0, 0.11]
    a = client.get("/api/props/kicker").json()["animation"]
    assert 0.5 < a["release_t"] < a["duration"] and a["release_hand"][2] < 0.3  # the boot meets the ball low
    assert all(len(v) == 7 * a["frames"] for v in a["bodies"].values())
    page = client.get("/penalty")
    assert page.status_code == 200 and "penalty.js" in page.text and "default-src 'self'" in page.headers["content-security-policy"]
    assert {"name": "penalty", "path": "/penalty", "title": "The penalty shoot-out"} in client.get("/api/pages").json()


def test_the_real_process_pool_kicks(tmp_path):
    """The default server: the kick on spawned worker processes, warmed up by the group's own kick."""
    app = create_app(db=tmp_path / "s.sqlite3", workers=1)
    with TestClient(app) as c:
        s = c.post("/api/penalties", json={"name": "Pool"}).json()
        r = c.post(f"/api/penalties/{s['shootout']}/kicks", json={"aim_x_m": -2.0, "aim_z_m": 0.5})
        assert r.status_code == 200 and r.json()["kicks_left"] == 4


def test_a_kick_that_cannot_reach_its_aim_is_422_and_changes_nothing(client, monkeypatch):
    """The aim solver's refusal (a chip too slow for its height, after the scatter) plays no kick."""
    from ballthrow.errors import InputError
    from ballthrow.game import penalty

    def unreachable(*args):
        raise InputError("release.aim: at 15.00 m/s the ball does not reach the plane y = 0 m within sim.duration")

    s = new(client)
    before = state(client, s["shootout"])
    monkeypatch.setattr(penalty, "play", unreachable)
    r = client.post(f"/api/penalties/{s['shootout']}/kicks", json={"speed_kmh": 60, "aim_z_m": 3.0})
    assert r.status_code == 422 and r.json()["field"] == "speed_kmh" and "kick harder or aim lower" in r.json()["error"]
    assert state(client, s["shootout"]) == before


@pytest.mark.parametrize("raw", [b"", b"{}", b'{"kick_number": 1}'], ids=["no-bytes", "empty-object", "number-only"])
def test_an_empty_kick_is_a_400_and_uses_up_no_kick(client, raw):
    s = new(client)
    r = client.post(f"/api/penalties/{s['shootout']}/kicks", content=raw, headers={"content-type": "application/json"})
    assert r.status_code == 400 and r.json()["field"] == "body" and "empty" in r.json()["error"]
    assert state(client, s["shootout"])["kicks_left"] == 5


def test_a_kick_asked_again_by_number_is_answered_again_not_kicked_twice(client):
    s = new(client)
    url = f"/api/penalties/{s['shootout']}/kicks"
    first = client.post(url, json={"aim_x_m": 2.0, "aim_z_m": 0.5, "kick_number": 1})
    assert first.status_code == 200 and first.json()["kick_number"] == 1
    again = client.post(url, json={"aim_x_m": -2.0, "aim_z_m": 1.5, "kick_number": 1})  # the answer was lost: ask again
    assert again.status_code == 200 and again.json() == first.json()
    assert state(client, s["shootout"])["kicks_taken"] == 1
    skip = client.post(url, json={"aim_x_m": 1.0, "kick_number": 3})
    assert skip.status_code == 409 and skip.json()["field"] == "kick_number" and "at 2" in skip.json()["error"]
    assert client.post(url, json={"aim_x_m": 1.0, "kick_number": 2}).json()["kicks_taken"] == 2
