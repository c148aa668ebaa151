"""`ballthrow play` killed with SIGKILL mid-round and started again continues every round where it
stopped, with no score lost or doubled; `--processes 2` serves the same games from two web
processes over one database, and one of them killed mid-run loses nothing. Real servers (the
CLI, its process pool), on SQLite and on PostgreSQL."""

import concurrent.futures
import os
import signal
import threading

import pytest
from servers import Server, call, call_retrying, free_port, send_only

AIMS = [(-5.7 + 5.7 * (i % 3), 38 - 8 * ((i // 3) % 3)) for i in range(12)]
KICKS = [(2.6, 1.9), (-2.6, 0.4), (2.4, 0.4), (-2.5, 1.9), (2.8, 1.2)]


def pitch_body(i: int) -> dict:
    x, z = AIMS[i % 12]
    return {"pitch": "four-seam", "aim_x_in": x, "aim_z_in": z, "pitch_number": i + 1}


def kick_body(i: int) -> dict:
    x, z = KICKS[i]
    return {"aim_x_m": x, "aim_z_m": z, "kick_number": i + 1}


def rows_named(url: str, path: str, name: str) -> list[dict]:
    status, top = call(url + path)
    assert status == 200
    return [row for row in top if row["name"] == name]


@pytest.fixture
def started():
    servers = []

    def start(*args, **kw):
        servers.append(Server(*args, **kw))
        return servers[-1]

    yield start
    for s in servers:
        s.stop()


def test_killed_mid_round_and_started_again_every_round_continues(any_db, started):
    port = free_port()
    srv = started(any_db, port)
    srv.wait_for(r"ballthrow: serving ")
    url = srv.url
    status, game = call(url + "/api/games", {"name": "Restart", "difficulty": "calm"})
    assert status == 201
    status, match = call(url + "/api/penalties", {"name": "Restart", "difficulty": "easy"})
    assert status == 201
    g, m = f"{url}/api/games/{game['game']}", f"{url}/api/penalties/{match['shootout']}"
    for i in range(4):
        assert call(g + "/pitches", pitch_body(i))[0] == 200
    for i in range(2):
        assert call(m + "/kicks", kick_body(i))[0] == 200
    before_g, before_m = call(g)[1], call(m)[1]

    # kill -9 with the 5th pitch and the 3rd kick sent, their answers not read
    in_flight = [send_only(port, f"/api/games/{game['game']}/pitches", pitch_body(4)),
                 send_only(port, f"/api/penalties/{match['shootout']}/kicks", kick_body(2))]  # fmt: skip
    srv.kill9()
    for s in in_flight:
        s.close()
    srv = started(any_db, port)
    srv.wait_for(r"ballthrow: serving ")

    after_g, after_m = call(g)[1], call(m)[1]  # where they stopped: the 5th pitch played or not, never half
    assert after_g["stats"]["pitches"] in (4, 5) and after_g["stats"]["locations"][:4] == before_g["stats"]["locations"]
    assert after_m["kicks"][:2] == before_m["kicks"] and after_m["kicks_taken"] in (2, 3)
    status, fifth, _ = call_retrying(g + "/pitches", pitch_body(4))  # the client asks again for the answer it lost
    assert status == 200 and fifth["pitch_number"] == 5 and fifth["stats"]["pitches"] == 5
    status, third, _ = call_retrying(m + "/kicks", kick_body(2))
    assert status == 200 and third["kick_number"] == 3 and third["kicks_taken"] == 3

    last = fifth
    for i in range(5, 12):
        if last["finished"]:
            break
        status, last = call(g + "/pitches", pitch_body(i))
        assert status == 200
    assert call(m + "/kicks", kick_body(3))[0] == 200

    # the last kick in flight at a second kill: its high score written once, whatever the instant
    s = send_only(port, f"/api/penalties/{match['shootout']}/kicks", kick_body(4))
    srv.kill9()
    s.close()
    srv = started(any_db, port)
    srv.wait_for(r"ballthrow: serving ")
    status, final_m, _ = call_retrying(m + "/kicks", kick_body(4))
    assert status == 200 and final_m["finished"] and final_m["kicks_taken"] == 5

    state_g = call(g)[1]
    assert state_g["finished"] and state_g["score"] == last["score"]
    pitched = rows_named(url, "/api/scores", "Restart")
    assert len(pitched) == 1 and pitched[0]["score"] == state_g["score"] and pitched[0]["id"] == last["score_id"]
    kicked = rows_named(url, "/api/penalties/scores", "Restart")
    assert len(kicked) == 1 and kicked[0]["points"] == final_m["points"] and kicked[0]["tally"] == final_m["tally"]
    assert final_m["points"] == sum(k["points"] for k in final_m["kicks"])


def test_two_web_processes_one_killed_mid_run_lose_nothing(any_db, started):
    port = free_port()
    srv = started(any_db, port, processes=2)
    pids = {int(x.group(1)) for x in srv.wait_for(r"web process (\d+): answering", count=2)}
    assert len(pids) == 2
    url = srv.url
    games = []
    for k in range(6):
        status, game = call(url + "/api/games", {"name": f"Multi{k}", "difficulty": "calm"})
        assert status == 201
        games.append(game["game"])
    answered = threading.Semaphore(0)
    retried = []

    def play(gid: str) -> list[dict]:
        out = []
        for i in range(12):
            status, p, attempts = call_retrying(f"{url}/api/games/{gid}/pitches", pitch_body(i))
            assert status == 200, p
            retried.append(attempts > 1)
            out.append(p)
            answered.release()
            if p["finished"]:
                break
        return out

    with concurrent.futures.ThreadPoolExecutor(len(games)) as pool:
        futures = [pool.submit(play, gid) for gid in games]
        for _ in range(12):  # a dozen pitches answered, then one web process is killed mid-run
            answered.acquire(timeout=300)
        os.kill(min(pids), signal.SIGKILL)
        results = [f.result(timeout=600) for f in futures]
    # the supervisor started a third web process in place of the killed one
    assert int(srv.wait_for(r"web process (\d+): answering", count=3)[2].group(1)) not in pids

    for gid, answers in zip(games, results, strict=True):
        state = call(f"{url}/api/games/{gid}")[1]
        assert state["finished"] and [a["pitch_number"] for a in answers] == list(range(1, len(answers) + 1))
        assert state["stats"]["pitches"] == len(answers) and state["score"] == sum(a["points"] for a in answers)
    for k, gid in enumerate(games):
        rows = rows_named(url, "/api/scores", f"Multi{k}")
        assert len(rows) == 1 and rows[0]["score"] == call(f"{url}/api/games/{gid}")[1]["score"]
