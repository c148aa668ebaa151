"""The server's defences: security headers everywhere, no path out of the static folder, a rate
limit per client, load shedding when the physics queue is full; fuzzed API bodies."""

import asyncio
import json
import math
from concurrent.futures import ThreadPoolExecutor

import pytest
from fuzz.record import record
from hypothesis import given
from hypothesis import strategies as st
from starlette.testclient import TestClient

from ballthrow.web.app import create_app
from ballthrow.web.guard import CSP, TokenBucket
from ballthrow.web.http import ApiError
from ballthrow.web.pool import PhysicsPool


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    db = tmp_path_factory.mktemp("db") / "scores.sqlite3"
    app = create_app(db=db, physics=PhysicsPool(executor=ThreadPoolExecutor(2), warm=False), rate_limit=0)
    with TestClient(app) as c:
        yield c


@pytest.mark.parametrize("path", ["/", "/api/scores", "/api/pages", "/static/nope.js", "/api/games/nope"])
def test_every_response_carries_the_security_headers(client, path):
    r = client.get(path)
    assert r.headers["content-security-policy"] == CSP and "frame-ancestors 'none'" in CSP
    assert r.headers["x-content-type-options"] == "nosniff" and r.headers["x-frame-options"] == "DENY"
    assert r.headers["referrer-policy"] == "no-referrer"


@pytest.mark.parametrize("path", [
    "/static/../app.py", "/static/%2e%2e/app.py", "/static/%2e%2e/%2e%2e/pyproject.toml", "/static/..%2fapp.py",
    "/static//etc/passwd", "/static/%2fetc%2fpasswd", "/static/....//....//etc/passwd", "/../../etc/passwd",
])  # fmt: skip
def test_no_path_leads_out_of_the_static_folder(client, path):
    r = client.get(path)
    assert r.status_code in (400, 404) and "root:" not in r.text and "import" not in r.text


def test_the_rate_limit_refuses_a_flood_with_a_429_and_retry_after(tmp_path):
    app = create_app(db=tmp_path / "s.sqlite3", physics=PhysicsPool(executor=ThreadPoolExecutor(1), warm=False),
                     rate_limit=5)  # burst 10  # fmt: skip
    with TestClient(app) as c:
        codes = [c.post("/api/games", json={"name": "x", "difficulty": "calm"}).status_code for _ in range(12)]
        assert codes[:10] == [201] * 10 and codes[10:] == [429, 429]
        r = c.post("/api/games", json={})
        assert r.status_code == 429 and r.json()["field"] is None and "too many requests" in r.json()["error"]
        assert int(r.headers["retry-after"]) >= 1 and r.headers["x-frame-options"] == "DENY"
        assert c.get("/api/scores").status_code == 200  # reads are not limited


def test_token_bucket_refills_at_its_rate():
    now = [0.0]
    b = TokenBucket(rate=2.0, burst=2, clock=lambda: now[0])
    assert [b.take("a") for _ in range(2)] == [0.0, 0.0] and b.take("a") == pytest.approx(0.5)
    assert b.take("b") == 0.0  # addresses are apart
    now[0] = 0.5
    assert b.take("a") == 0.0 and b.take("a") > 0


def test_a_full_physics_queue_sheds_load_with_a_503():
    pool = PhysicsPool(executor=ThreadPoolExecutor(1), warm=False, max_pending=2)

    async def go():
        import time

        jobs = [asyncio.ensure_future(pool.run(time.sleep, 0.2)) for _ in range(2)]
        while pool.pending < 2:  # both queued (each task runs to its first await)
            await asyncio.sleep(0)
        with pytest.raises(ApiError) as e:
            await pool.run(time.sleep, 0.0)
        await asyncio.gather(*jobs)
        assert pool.pending == 0
        return e.value

    err = asyncio.run(go())
    assert err.status == 503 and "queue is full" in err.message
    pool.close()


JSON = st.recursive(
    st.one_of(st.none(), st.booleans(), st.integers(-10**20, 10**20), st.floats(allow_nan=True), st.text(max_size=30)),
    lambda c: st.one_of(st.lists(c, max_size=4), st.dictionaries(st.text(max_size=12), c, max_size=4)),
    max_leaves=10,
)
PITCH_KEYS = ["pitch", "speed_mph", "spin_rpm", "spin_axis_deg", "aim_x_in", "aim_z_in"]
PITCH_BODY = st.one_of(
    st.fixed_dictionaries({}, optional={k: st.one_of(JSON, st.floats(-1e4, 1e4), st.sampled_from(
        ["four-seam", "curveball", "knuckler", ""])) for k in PITCH_KEYS}),  # fmt: skip
    JSON,
)


@given(body=PITCH_BODY, raw=st.one_of(st.none(), st.binary(max_size=64)))
def test_fuzzed_pitch_bodies_get_a_result_or_a_4xx_naming_the_field_and_change_nothing(client, body, raw):
    gid = client.post("/api/games", json={"name": "fuzz", "difficulty": "normal"}).json()["game"]
    before = client.get(f"/api/games/{gid}").json()
    content = raw if raw is not None else json.dumps(body, allow_nan=True).encode()
    r = client.post(f"/api/games/{gid}/pitches", content=content, headers={"content-type": "application/json"})
    assert r.status_code in (200, 400, 409, 413, 422), (r.status_code, r.text)
    out = r.json()
    if r.status_code == 200:
        assert client.get(f"/api/games/{gid}").json()["pitches_left"] == before["pitches_left"] - 1
        record("game API pitch bodies", "pitched")
    else:
        assert set(out) == {"error", "field"} and "\n" not in out["error"]
        assert client.get(f"/api/games/{gid}").json() == before
        record("game API pitch bodies", f"refused with a {r.status_code} naming the field, state unchanged")


def test_token_bucket_sustains_its_rate_after_its_burst():
    """rate 2/s, burst 3, asked 100 times a second for 10 s: the burst, then 2 a second, 22 in all;
    a refused take says when the next token comes, 1 / rate after the last one at most."""
    now = [0.0]
    b = TokenBucket(rate=2.0, burst=3, clock=lambda: now[0])
    allowed, waits = 0, []
    for k in range(1000):
        now[0] = k * 0.01
        w = b.take("a")
        allowed += w == 0.0
        waits.append(w)
    assert allowed == 3 + math.floor(2.0 * 9.99)  # the burst, then 2 a second over the 9.99 s asked: 22
    assert 0.48 < max(waits) <= 0.5 and min(w for w in waits if w > 0) == pytest.approx(0.01, abs=1e-9)
