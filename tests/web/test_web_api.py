"""The game's HTTP API with an in-process client: the contract, every bad input (a 4xx JSON
error naming the field, the game unchanged), unguessable ids, isolated games, high scores."""

import json
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from starlette.testclient import TestClient

from ballthrow.web.app import create_app
from ballthrow.web.pitcher.routes import LABELS
from ballthrow.web.pool import PhysicsPool


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    db = tmp_path_factory.mktemp("db") / "scores.sqlite3"
    app = create_app(db=db, physics=PhysicsPool(executor=ThreadPoolExecutor(2), warm=False), rate_limit=0)  # the limiter: test_web_guard
    with TestClient(app) as c:
        yield c


def new_game(client, **body):
    r = client.post("/api/games", json={"name": "Ann", "difficulty": "calm", **body})
    assert r.status_code == 201, r.text
    return r.json()


def state(client, gid):
    r = client.get(f"/api/games/{gid}")
    assert r.status_code == 200
    return r.json()


def test_create_game(client):
    g = new_game(client, difficulty="windy")
    assert g["panels"] == list(range(1, 10)) and g["pitches_left"] == 12 and g["score"] == 0
    assert g["difficulty"] == "windy" and g["name"] == "Ann" and isinstance(g["game"], str)
    assert state(client, g["game"]) == g


def test_a_pitch_returns_the_contract(client):
    g = new_game(client)
    body = {"pitch": "four-seam", "speed_mph": 92.0, "spin_rpm": 2250.0, "spin_axis_deg": 205.0,
            "aim_x_in": 0.0, "aim_z_in": 30.0}  # fmt: skip
    r = client.post(f"/api/games/{g['game']}/pitches", json=body)
    assert r.status_code == 200, r.text
    p = r.json()
    tr = p["trajectory"]
    assert set(tr) >= {"t", "x", "y", "z"} and len(tr["t"]) == len(tr["x"]) == len(tr["y"]) == len(tr["z"])
    assert np.diff(tr["t"]).max() <= 1 / 120 + 1e-9  # >= 120 Hz
    assert tr["y"][0] > 15 and min(tr["y"]) < 0.4318
    assert p["call"] in ("strike", "ball") and (p["panel"] is None or 1 <= p["panel"] <= 9)
    # calm: no wind, a release scatter of ~1 in at the plate (game/difficulty.py): it crosses
    # within 4 in of the aim, in the zone's heart, a strike
    assert p["plate_x_in"] == pytest.approx(0.0, abs=4.0) and p["plate_z_in"] == pytest.approx(30.0, abs=4.0)
    assert p["call"] == "strike"
    # ... where the served path itself crosses the front of the plate (17 in from its tip)
    y = np.array(tr["y"])
    k = int(np.flatnonzero((y[:-1] >= 17 * 0.0254) & (y[1:] < 17 * 0.0254))[0])
    s = (y[k] - 17 * 0.0254) / (y[k] - y[k + 1])
    at = [(tr[c][k] + s * (tr[c][k + 1] - tr[c][k])) / 0.0254 for c in ("x", "z")]
    assert at == pytest.approx([p["plate_x_in"], p["plate_z_in"]], abs=0.1)
    assert p["pitches_left"] == 11 and isinstance(p["score"], int)
    assert p["speed_mph"] == pytest.approx(92.0, abs=2.0)  # calm: a tight release
    if p["panel"]:
        assert p["panel"] not in p["panels"] and p["score"] == 120
    assert p["aim"]["converged"] and p["aim"]["sims"] <= 8
    after = state(client, g["game"])
    assert after["panels"] == p["panels"] and after["score"] == p["score"] and after["pitches_left"] == 11


def test_missing_fields_come_from_the_preset(client):
    g = new_game(client)
    p = client.post(f"/api/games/{g['game']}/pitches", json={"pitch": "curveball"}).json()
    assert p["speed_mph"] == pytest.approx(80.0, abs=2.0) and p["spin_rpm"] == pytest.approx(2500, abs=150)
    assert p["aim"]["x_in"] == 0.0 and p["aim"]["z_in"] == pytest.approx(30.0)
    p = client.post(f"/api/games/{g['game']}/pitches", json={"pitch": None, "speed_mph": 70}).json()
    assert p["speed_mph"] == pytest.approx(70.0, abs=2.0)  # null: the default preset, four-seam


BAD_PITCHES = [
    ({"pitch": "knuckler"}, 400, "pitch"),
    ({"pitch": 3}, 400, "pitch"),
    ({"speed_mph": 19.9}, 400, "speed_mph"),
    ({"speed_mph": 110.5}, 400, "speed_mph"),
    ({"speed_mph": "fast"}, 400, "speed_mph"),
    ({"speed_mph": True}, 400, "speed_mph"),
    ({"spin_rpm": -1}, 400, "spin_rpm"),
    ({"spin_rpm": 4000.5}, 400, "spin_rpm"),
    ({"spin_axis_deg": 361}, 400, "spin_axis_deg"),
    ({"spin_axis_deg": [1]}, 400, "spin_axis_deg"),
    ({"aim_x_in": 31}, 400, "aim_x_in"),
    ({"aim_z_in": "low"}, 400, "aim_z_in"),
    ({"aim_z_in": {}}, 400, "aim_z_in"),
    ({"curve": 1}, 400, "curve"),
]


@pytest.mark.parametrize(("body", "status", "field"), BAD_PITCHES, ids=[json.dumps(b) for b, _, _ in BAD_PITCHES])
def test_bad_pitch_fields_are_4xx_naming_the_field_and_change_nothing(client, body, status, field):
    g = new_game(client)
    before = state(client, g["game"])
    r = client.post(f"/api/games/{g['game']}/pitches", json=body)
    label = LABELS.get(field)  # the error names the field as the page shows it; the JSON names the key
    assert r.status_code == status and r.json()["field"] == field
    assert r.json()["error"].startswith(f"{label}: ") if label else field in r.json()["error"]
    assert state(client, g["game"]) == before


@pytest.mark.parametrize(
    ("body", "field", "error"),
    [({"speed_mph": 900}, "speed_mph", "speed: 900 mph is outside 20 .. 110 mph"),
     ({"speed_kmh": 900}, "speed_kmh", "speed: 900 km/h is outside 32 .. 177 km/h"),
     ({"speed_kmh": 20}, "speed_kmh", "speed: 20 km/h is outside 32 .. 177 km/h"),
     ({"speed_kmh": "abc"}, "speed_kmh", "speed: expected a number of km/h (32 .. 177), got \"abc\""),
     ({"speed_mph": ""}, "speed_mph", "speed: expected a number of mph (20 .. 110), got \"\""),
     ({"speed_mph": 90, "speed_kmh": 150}, "speed_kmh", "speed: give it in mph (speed_mph) or in km/h (speed_kmh), not both")],
    ids=["900-mph", "900-kmh", "20-kmh", "abc", "empty-string", "both"],
)
def test_the_speed_is_checked_in_the_unit_the_player_chose(client, body, field, error):
    g = new_game(client)
    r = client.post(f"/api/games/{g['game']}/pitches", json={"pitch": "four-seam", **body})
    assert r.status_code == 400 and r.json() == {"error": error, "field": field}
    assert state(client, g["game"]) == g


def test_a_speed_in_kmh_is_the_same_pitch_as_in_mph(client):
    a, b = new_game(client), new_game(client)
    pa = client.post(f"/api/games/{a['game']}/pitches", json={"pitch": "four-seam", "speed_kmh": 150.0}).json()
    pb = client.post(f"/api/games/{b['game']}/pitches", json={"pitch": "four-seam", "speed_mph": 150 / 1.609344}).json()
    assert pa["speed_mph"] == pytest.approx(150 / 1.609344, abs=2.0)  # calm: a tight release about the choice
    assert pa["aim"]["x_in"] == pb["aim"]["x_in"] and pa["aim"]["z_in"] == pb["aim"]["z_in"]
    assert pb["speed_mph"] == pytest.approx(150 / 1.609344, abs=2.0)  # each game its own scatter: the same choice


@pytest.mark.parametrize("raw", [b'{"speed_mph": NaN}', b'{"spin_rpm": Infinity}', b'{"aim_x_in": -Infinity}'])
def test_nan_and_infinity_are_rejected_by_name(client, raw):
    g = new_game(client)
    before = state(client, g["game"])
    r = client.post(f"/api/games/{g['game']}/pitches", content=raw, headers={"content-type": "application/json"})
    field = json.loads(raw.replace(b"NaN", b"0").replace(b"-Infinity", b"0").replace(b"Infinity", b"0")).popitem()[0]
    assert r.status_code == 400 and r.json()["field"] == field and "finite" in r.json()["error"]
    assert state(client, g["game"]) == before


@pytest.mark.parametrize(
    ("raw", "status"),
    [(b"{not json", 400), (b"[1, 2]", 400), (b'"x"', 400), (b"\xff\xfe", 400), (b'{"a": "' + b"x" * 17000 + b'"}', 413)],
    ids=["malformed", "array", "string", "not-utf8", "over-16-KiB"],
)
def test_malformed_and_oversized_bodies(client, raw, status):
    g = new_game(client)
    before = state(client, g["game"])
    r = client.post(f"/api/games/{g['game']}/pitches", content=raw, headers={"content-type": "application/json"})
    assert r.status_code == status and r.json()["field"] == "body" and r.json()["error"]
    assert state(client, g["game"]) == before


def test_an_oversized_body_without_a_length_is_cut_off(client):
    g = new_game(client)

    def chunks():
        for _ in range(40):
            yield b" " * 1024

    r = client.post(f"/api/games/{g['game']}/pitches", content=chunks(), headers={"content-type": "application/json"})
    assert r.status_code == 413 and r.json()["field"] == "body"


@pytest.mark.parametrize(
    ("body", "field"),
    [({"difficulty": "hard"}, "difficulty"), ({"name": "x" * 25}, "name"), ({"name": 7}, "name"), ({"level": 1}, "level")],
)
def test_bad_new_game_fields(client, body, field):
    r = client.post("/api/games", json=body)
    assert r.status_code == 400 and r.json()["field"] == field


def test_unknown_game_is_404_and_ids_are_unguessable(client):
    ids = {new_game(client)["game"] for _ in range(50)}
    assert len(ids) == 50
    assert all(len(i) >= 22 and all(c.isalnum() or c in "-_" for c in i) for i in ids)  # 128 random bits
    gid = sorted(ids)[0]
    near = gid[:-1] + ("A" if gid[-1] != "A" else "B")
    for path in (f"/api/games/{near}", f"/api/games/{near}/pitches"):
        r = client.post(path, json={}) if path.endswith("pitches") else client.get(path)
        assert r.status_code == 404 and r.json()["field"] == "game"


def test_other_errors_are_json(client):
    r = client.get("/api/games")
    assert r.status_code == 405 and r.json()["error"]
    r = client.get("/api/nothing-here")
    assert r.status_code == 404 and r.json()["error"]


def test_games_are_isolated_even_when_pitched_at_once(client):
    a, b = new_game(client), new_game(client)
    b_before = state(client, b["game"])
    results = []

    def pitch(gid):
        results.append(client.post(f"/api/games/{gid}/pitches", json={"pitch": "sinker"}).status_code)

    threads = [threading.Thread(target=pitch, args=(a["game"],)) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [200, 200, 200]
    assert state(client, a["game"])["pitches_left"] == 9  # one at a time: none lost, none doubled
    assert state(client, b["game"]) == b_before


def test_a_round_ends_and_the_high_score_is_kept(client):
    g = new_game(client, name="Finisher")
    last = None
    for i in range(12):
        r = client.post(f"/api/games/{g['game']}/pitches", json={"pitch": "four-seam", "aim_x_in": -5.7 + 5.7 * (i % 3),
                                                                 "aim_z_in": 38 - 8 * ((i // 3) % 3)})  # fmt: skip
        assert r.status_code == 200
        last = r.json()
        if last["finished"]:
            break
    assert last["finished"] and last["pitches_left"] == 0
    s = last["stats"]
    assert s["pitches"] == len(s["locations"]) and s["strikes"] + s["balls"] == s["pitches"]
    assert last["score"] == 100 * s["panels_out"] + 20 * s["strikes"] + 50 * len(last["lines"])
    before = state(client, g["game"])
    r = client.post(f"/api/games/{g['game']}/pitches", json={"pitch": "sinker"})
    assert r.status_code == 409 and r.json()["field"] == "game"
    assert state(client, g["game"]) == before
    top = client.get("/api/scores").json()
    assert any(row["id"] == last["score_id"] and row["name"] == "Finisher" for row in top)
    assert [row["score"] for row in top] == sorted((row["score"] for row in top), reverse=True)
    assert [row["rank"] for row in top] == list(range(1, len(top) + 1)) and len(top) <= 10


@pytest.mark.parametrize("raw", [b"", b"{}", b" ", b'{"pitch_number": 1}'], ids=["no-bytes", "empty-object", "blank", "number-only"])
def test_an_empty_pitch_is_a_400_and_uses_up_no_pitch(client, raw):
    g = new_game(client)
    r = client.post(f"/api/games/{g['game']}/pitches", content=raw, headers={"content-type": "application/json"})
    assert r.status_code == 400 and r.json()["field"] == "body" and "empty" in r.json()["error"]
    assert state(client, g["game"]) == g


def test_a_pitch_asked_again_by_number_is_answered_again_not_played_twice(client):
    g = new_game(client)
    url = f"/api/games/{g['game']}/pitches"
    first = client.post(url, json={"pitch": "sinker", "pitch_number": 1})
    assert first.status_code == 200 and first.json()["pitch_number"] == 1
    again = client.post(url, json={"pitch": "curveball", "pitch_number": 1})  # the answer was lost: ask again
    assert again.status_code == 200 and again.json() == first.json()
    assert state(client, g["game"])["pitches_left"] == 11
    for n, why in ((3, "at 2"), (0, "outside"), (1.5, "whole number")):
        r = client.post(url, json={"pitch": "sinker", "pitch_number": n})
        assert r.status_code in (400, 409) and r.json()["field"] == "pitch_number" and why in r.json()["error"], r.text
    assert client.post(url, json={"pitch": "sinker", "pitch_number": 2}).json()["pitches_left"] == 10


def test_scores_are_the_top_ten(tmp_path):
    from ballthrow.web.scores import HighScores

    hs = HighScores(tmp_path / "s.sqlite3")
    for i in range(15):
        hs.add(f"p{i}", (i * 37) % 100, "calm", 3, 5, 12)
    top = hs.top()
    assert len(top) == 10 and [r["score"] for r in top] == sorted(((i * 37) % 100 for i in range(15)), reverse=True)[:10]
    assert HighScores(tmp_path / "s.sqlite3").top()[0] == top[0]  # it is a file: a new connection sees it


def test_config_and_scene(client):
    cfg = client.get("/api/pitcher/config").json()
    assert set(cfg["presets"]) == {"four-seam", "sinker", "curveball", "slider", "changeup"}
    assert set(cfg["difficulties"]) == {"calm", "normal", "windy"} and len(cfg["board"]) == 9
    assert "12 pitches" in cfg["rules"]
    scene = client.get("/api/scene/field?judges=strike_board").json()
    names = {g["name"] for g in scene["geoms"]}
    assert {f"board/p{i}" for i in range(1, 10)} <= names and "ground" in names and "mound" in names
    assert "zone/zone" not in names  # only the instruments asked for
    assert {"broadcast", "catcher", "pitcher", "side"} <= set(scene["cameras"])
    ball = [g for g in scene["geoms"] if g["body"] == scene["ball"]["body"]]
    assert {g["name"] for g in ball} == {"ball/ball", "ball/seam_a", "ball/seam_b"}
    assert client.get("/api/scene/moon").status_code == 404
    assert client.get("/api/scene/field?judges=referee").json()["field"] == "judges"
    prop = client.get("/api/props/pitcher").json()
    a = prop["animation"]
    assert a["frames"] > 60 and 0 < a["release_t"] < a["duration"]
    assert all(len(v) == 7 * a["frames"] for v in a["bodies"].values())
    assert {"path": "/", "name": "pitcher", "title": "The pitcher game"} in client.get("/api/pages").json()
    page = client.get("/")
    assert page.status_code == 200 and "game.js" in page.text and "default-src 'self'" in page.headers["content-security-policy"]
    js = client.get("/static/vendor/three/three.module.js")
    assert js.status_code == 200 and "three.core.js" in js.text
    assert client.get("/static/vendor/three/LICENSE").text.startswith("The MIT License")


def test_the_real_process_pool(tmp_path):
    """The default server: physics on spawned, warmed worker processes."""
    app = create_app(db=tmp_path / "s.sqlite3", workers=1)
    with TestClient(app) as c:
        g = c.post("/api/games", json={"name": "Pool"}).json()
        r = c.post(f"/api/games/{g['game']}/pitches", json={"pitch": "changeup"})
        assert r.status_code == 200 and r.json()["pitches_left"] == 11
