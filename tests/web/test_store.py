"""Games in play kept in the database, on SQLite and on a real PostgreSQL server: a second app over
the same database (another process, or the same server started again) continues a game where the
first left it; a move played from a stale version is refused whole (no score written twice); a
finished round's high score is written exactly once, in the commit of its last move."""

from concurrent.futures import ThreadPoolExecutor

import pytest
from starlette.testclient import TestClient

from ballthrow.web.app import create_app
from ballthrow.web.pool import PhysicsPool


def app_on(db):
    return create_app(db=db, physics=PhysicsPool(executor=ThreadPoolExecutor(1), warm=False), rate_limit=0)


AIMS = [(-5.7 + 5.7 * (i % 3), 38 - 8 * ((i // 3) % 3)) for i in range(12)]


def pitch(client, gid, i):
    x, z = AIMS[i % len(AIMS)]
    return client.post(f"/api/games/{gid}/pitches", json={"pitch": "four-seam", "aim_x_in": x, "aim_z_in": z,
                                                          "pitch_number": i + 1})  # fmt: skip


def test_a_game_continues_on_another_app_over_the_same_database_and_scores_once(any_db):
    with TestClient(app_on(any_db)) as a, TestClient(app_on(any_db)) as b:
        g = a.post("/api/games", json={"name": "Both", "difficulty": "calm"}).json()
        gid = g["game"]
        answers, i = [], 0
        while True:  # alternate the two servers, pitch by pitch
            r = pitch(a if i % 2 == 0 else b, gid, i)
            assert r.status_code == 200, r.text
            answers.append(r.json())
            i += 1
            if r.json()["finished"]:
                break
        last = answers[-1]
        assert [p["pitch_number"] for p in answers] == list(range(1, len(answers) + 1))
        assert a.get(f"/api/games/{gid}").json() == b.get(f"/api/games/{gid}").json()
        assert last["score"] == sum(p["points"] for p in answers)
        again = pitch(b, gid, i - 1)  # the last answer asked for again: the same, no second score
        assert again.status_code == 200 and again.json() == last
        rows = [row for row in b.get("/api/scores").json() if row["name"] == "Both"]
        assert len(rows) == 1 and rows[0]["id"] == last["score_id"] and rows[0]["score"] == last["score"]


def test_a_shootout_continues_on_another_app_and_scores_once(any_db):
    aims = [(2.6, 1.9), (-2.6, 0.4), (2.4, 0.4), (-2.5, 1.9), (2.8, 1.2)]
    with TestClient(app_on(any_db)) as a:
        s = a.post("/api/penalties", json={"name": "Kim", "difficulty": "easy"}).json()
        for n, (x, z) in enumerate(aims[:2], 1):
            assert a.post(f"/api/penalties/{s['shootout']}/kicks",
                          json={"aim_x_m": x, "aim_z_m": z, "kick_number": n}).status_code == 200  # fmt: skip
        before = a.get(f"/api/penalties/{s['shootout']}").json()
    with TestClient(app_on(any_db)) as b:  # the server started again
        assert b.get(f"/api/penalties/{s['shootout']}").json() == before
        for n, (x, z) in enumerate(aims[2:], 3):
            last = b.post(f"/api/penalties/{s['shootout']}/kicks", json={"aim_x_m": x, "aim_z_m": z, "kick_number": n})
            assert last.status_code == 200, last.text
        last = last.json()
        assert last["finished"] and last["kicks"][:2] == before["kicks"]
        rows = [row for row in b.get("/api/penalties/scores").json() if row["name"] == "Kim"]
        assert len(rows) == 1 and rows[0]["points"] == last["points"] and rows[0]["tally"] == last["tally"]


def test_a_move_from_a_stale_version_is_refused_whole(any_db):
    """Two processes read the same game at 11 pitches; both play the 12th: the first to commit
    counts (and writes the one high score), the other is a 409 and writes nothing."""
    with TestClient(app_on(any_db)) as c:
        gid = c.post("/api/games", json={"name": "Race", "difficulty": "calm"}).json()["game"]
        sessions = c.app.state.ctx.state["pitcher"]
        scores = c.app.state.ctx.scores
        for _ in range(11):  # wide of the board: balls, the round goes to its 12th pitch
            r = c.post(f"/api/games/{gid}/pitches", json={"pitch": "four-seam", "aim_x_in": 28, "aim_z_in": 30})
            assert r.status_code == 200 and r.json()["call"] == "ball"
        first, second = sessions.read(gid), sessions.read(gid)
        assert first.version == second.version == 11 and not first.game.round.finished
        for loaded in (first, second):
            loaded.game.round.apply("ball", [], None, None, 80.0)
        sessions.save(first, {"pitch_number": 12}, lambda con: scores.insert(con, **scores.row("Race", 1, "calm", 0, 0, 12)))
        with pytest.raises(Exception) as refused:
            sessions.save(second, {"pitch_number": 12}, lambda con: scores.insert(con, **scores.row("Race", 2, "calm", 0, 0, 12)))
        assert getattr(refused.value, "status", None) == 409
        rows = [row for row in c.get("/api/scores").json() if row["name"] == "Race"]
        assert [row["score"] for row in rows] == [1]  # the first's, once; the second's rolled back
        assert c.get(f"/api/games/{gid}").json()["finished"]


def test_a_bad_postgres_url_is_one_line(tmp_path):
    from ballthrow.errors import InputError

    with pytest.raises(InputError, match=r"--db postgresql://u:\*\*\*@127.0.0.1:1/x: cannot connect"):
        create_app(db="postgresql://u:secret@127.0.0.1:1/x")
