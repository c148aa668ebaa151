"""Why a ball missed its aim, as the API says it (the page spells it out: "aimed 5, landed 3:
4.1 in low (gust)"): the aim point, the crossing, and the shift each random term made, adding
up to the crossing minus the aim point. Checked against the served path's own crossing, the
board's and the goal's geometry, and a level without gusts (its gust term is nothing)."""

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
from starlette.testclient import TestClient

from ballthrow.web.app import create_app
from ballthrow.web.pool import PhysicsPool

PLATE_FRONT_IN = 17.0


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    db = tmp_path_factory.mktemp("db") / "scores.sqlite3"
    app = create_app(db=db, physics=PhysicsPool(executor=ThreadPoolExecutor(2), warm=False), rate_limit=0)
    with TestClient(app) as c:
        yield c


def pitch(client, gid, aim_x, aim_z):
    body = {"pitch": "four-seam", "speed_mph": 90.0, "aim_x_in": aim_x, "aim_z_in": aim_z}
    r = client.post(f"/api/games/{gid}/pitches", json=body)
    assert r.status_code == 200, r.text
    return r.json()


def served_crossing_in(tr):
    """Where the served samples cross y = 17 in, linearly between the two around it (in)."""
    y = np.asarray(tr["y"]) / 0.0254
    k = int(np.nonzero(y < PLATE_FRONT_IN)[0][0])
    s = (y[k - 1] - PLATE_FRONT_IN) / (y[k - 1] - y[k])
    return [((1 - s) * tr[a][k - 1] + s * tr[a][k]) / 0.0254 for a in ("x", "z")]


def board_panel(board, x, z):
    hits = [p["panel"] for p in board if abs(x - p["x_in"]) <= p["half_width_in"] and abs(z - p["z_in"]) <= p["half_height_in"]]
    return hits[0] if hits else None


@pytest.mark.parametrize("level", ["calm", "windy"])
def test_a_pitch_says_where_it_crossed_and_why(client, level):
    board = client.get("/api/pitcher/config").json()["board"]
    gid = client.post("/api/games", json={"name": "Ann", "difficulty": level}).json()["game"]
    seen = set()
    for aim in [(0.0, 30.0), (-5.0, 38.0), (5.0, 22.0), (-14.0, 30.0)]:
        p = pitch(client, gid, *aim)
        m = p["miss"]
        assert m["aim_in"] == pytest.approx(list(aim))
        assert m["crossing_in"] == pytest.approx([p["plate_x_in"], p["plate_z_in"]])
        # the served path crosses the front of the plate there (240 Hz: a chord's error < 0.1 in)
        assert m["crossing_in"] == pytest.approx(served_crossing_in(p["trajectory"]), abs=0.1)
        assert m["off_in"] == pytest.approx([m["crossing_in"][0] - aim[0], m["crossing_in"][1] - aim[1]], abs=1e-9)
        terms = m["terms_in"]
        assert set(terms) == {"aim", "release", "spin", "gust"}
        assert np.sum(list(terms.values()), axis=0) == pytest.approx(m["off_in"], abs=1e-9)
        assert math.hypot(*terms["aim"]) < 0.5  # the aim solver's tolerance
        if level == "calm":  # no gusts: the MuJoCo throw is the noiseless engine's flight (1e-9 m)
            assert math.hypot(*terms["gust"]) < 0.01
        assert m["aimed_panel"] == board_panel(board, *aim)
        assert m["landed_panel"] == board_panel(board, *m["crossing_in"])
        off = math.hypot(*m["off_in"])
        if off < 1.0:
            assert m["main"] is None and "on target" in m["summary"]
        else:
            assert m["main"] == max(terms, key=lambda k: math.hypot(*terms[k]))
            seen.add(m["main"])
        names = {None: "off the board"}
        assert m["summary"].startswith(f"aimed {names.get(m['aimed_panel'], m['aimed_panel'])}, "
                                       f"landed {names.get(m['landed_panel'], m['landed_panel'])}: ")  # fmt: skip
        dz = m["off_in"][1]
        if abs(dz) >= 0.05:
            assert f"{abs(dz):.1f} in {'high' if dz > 0 else 'low'}" in m["summary"]
    if level == "windy":  # the paper's gusts move a 90 mph pitch inches: some pitch is blamed on them
        assert "gust" in seen or "release" in seen


def test_a_kick_says_where_it_crossed_and_why(client):
    sid = client.post("/api/penalties", json={"name": "Kim", "difficulty": "hard"}).json()["shootout"]
    for aim in [(-2.6, 1.9), (2.9, 0.4), (0.0, 2.2)]:
        r = client.post(f"/api/penalties/{sid}/kicks", json={"aim_x_m": aim[0], "aim_z_m": aim[1], "speed_kmh": 110})
        assert r.status_code == 200, r.text
        k = r.json()
        m = k["miss"]
        assert m["aim_m"] == pytest.approx(list(aim)) and m["aim_m"] == pytest.approx([k["asked"]["x_m"], k["asked"]["z_m"]])
        assert m["terms_m"]["scatter"] == pytest.approx([k["struck"]["x_m"] - aim[0], k["struck"]["z_m"] - aim[1]], abs=1e-9)
        touched = [e for e in k["events"] if e["kind"] in ("keeper", "post", "crossbar")]
        if k["crossing"] is None or (touched and touched[0]["t"] <= k["crossing"]["t"]):  # no flight's own crossing
            assert m["crossing_m"] is None and set(m["terms_m"]) == {"scatter"}
        else:
            c = [k["crossing"]["x_m"], k["crossing"]["z_m"]]
            assert m["crossing_m"] == pytest.approx(c)
            assert np.sum(list(m["terms_m"].values()), axis=0) == pytest.approx([c[0] - aim[0], c[1] - aim[1]], abs=1e-9)
            if k["scored"]:
                assert m["landed_panel"] == k["panel"]
        assert m["summary"].startswith(f"aimed {m['aimed_panel'].replace('-', ' ')}, ")
