"""The browser games' speed, against a running server (started here unless --url is given).

    python benchmarks/game.py                 # 1, 8 and 32 concurrent games, 1 and 8 shoot-outs, 20 s each, the page
    python benchmarks/game.py --quick         # 8 s each
    python benchmarks/game.py --url http://127.0.0.1:8000 --no-browser
    python benchmarks/game.py --games --no-browser --shootouts 1 8   # the penalty shoot-out alone

1. Pitch latency (p50, p99), pitches/s, failed requests and lost scores (every finished round
   must be in the high-score table once, with its score) with 1, 8 and 32 games pitching back to back, each
   game a client that waits for its pitch before the next (a closed loop: the worst case; a
   player waits ~2 s of animation between pitches). Baseline in the same run: one game pitch
   (aim + MuJoCo flight + judges) called in this process, no server. Target: p50 <= 50 ms at
   8 concurrent games on 2 cores.
2. Kick latency (p50, p99) and kicks/s with 1 and 8 penalty shoot-outs kicking back to back
   (the same closed loop). Baseline in the same run: one shoot-out kick (scatter, aim, MuJoCo
   flight with the keeper's dive, the goal judge, resampling) called in this process. A player
   waits ~1.1 s of run-up before the flight is needed, and the page asks as the run-up starts.
3. Processes and a restart: 32 games at once (28 pitcher games, 4 shoot-outs: a kick costs ~40
   pitches of CPU; each player taking ~2 s between an answer and the next move, as a player
   watching the flight), on a server of 1
   web process and on one of 2 (``--processes``), each killed with SIGKILL halfway through and
   started again on the same database while the players keep playing (each asks again, with the
   same move number, for an answer the kill lost). Failed requests (still refused once the
   server is back), lost and doubled scores (every finished round in its high-score table once,
   with its score), and p50/p99 per pitch and per kick, both servers in the same run.
4. The page's frame rate during a ball's flight in headless Chromium (SwiftShader, software
   WebGL on these 2 cores), at the default quality and at ?quality=low.

    python benchmarks/game.py --games --shootouts --no-browser --restart 1 2   # 3. alone
"""

from __future__ import annotations

import argparse
import asyncio
import os
import random
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("MUJOCO_GL", "egl")

from common import table, tree_cpu  # noqa: E402 - benchmarks/common.py, beside this script

try:  # the test extra's client (Starlette's TestClient uses it too), else the original
    import httpx2 as httpx
except ImportError:
    import httpx


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(workers: int | None) -> tuple[subprocess.Popen, str, str]:
    port = free_port()
    db = tempfile.mkdtemp(prefix="ballthrow-bench-")
    cmd = [sys.executable, "-m", "ballthrow", "play", "--no-browser", "--port", str(port), "--rate-limit", "0",
           "--db", os.path.join(db, "scores.sqlite3")] + (["--workers", str(workers)] if workers else [])  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    url = f"http://127.0.0.1:{port}"
    deadline = time.time() + 180
    while time.time() < deadline:
        if proc.poll() is not None:
            raise SystemExit(f"the server did not start: {proc.stderr.read()}")
        try:
            httpx.get(url + "/api/scores", timeout=2).raise_for_status()
            return proc, url, db
        except httpx.HTTPError:
            time.sleep(0.3)
    proc.kill()
    raise SystemExit("the server did not answer within 180 s")


def bare_ms(play, choice, n: int) -> float:  # noqa: ANN001
    """Median ms of ``play(choice, "normal", seed)`` in this process, after one call that compiles."""
    import numpy as np

    play(choice, "normal", np.random.SeedSequence(0))
    times = []
    for i in range(n):
        t = time.perf_counter()
        play(choice, "normal", np.random.SeedSequence(i))
        times.append(time.perf_counter() - t)
    return 1e3 * statistics.median(times)


def bare_pitch_ms(n: int) -> float:
    from ballthrow.game.pitching import Choice, play
    from ballthrow.units import INCH, MPH

    return bare_ms(play, Choice("four-seam", 94 * MPH, 240.9, 210.0, 0.0, 30 * INCH), n)


async def closed_loop(url: str, clients: int, seconds: float, start: str, key: str, play: str, body,  # noqa: ANN001
                      finished: dict | None = None):  # fmt: skip
    """``clients`` players, each starting a game (POST ``start``, its id the answer's ``key``)
    and playing it (POST ``play`` with ``body(rng)``) back to back until ``seconds`` are up.
    Latencies, requests/s and the count of failed requests; each finished game's name and final
    score go into ``finished`` (checked against the high-score table afterwards)."""
    latencies: list[float] = []
    errors = 0
    end = time.perf_counter() + seconds
    limits = httpx.Limits(max_connections=clients + 4, max_keepalive_connections=clients + 4)
    async with httpx.AsyncClient(base_url=url, limits=limits, timeout=120) as client:

        async def player(k: int) -> None:
            nonlocal errors
            rng = random.Random(k)
            gid, rounds = None, 0
            while time.perf_counter() < end:
                if gid is None:
                    rounds += 1
                    name = f"bench{clients}-{k}-{rounds}"
                    r = await client.post(start, json={"name": name, "difficulty": "normal"})
                    if r.status_code != 201:
                        errors += 1
                        continue
                    gid = r.json()[key]
                t = time.perf_counter()
                r = await client.post(play.format(id=gid), json=body(rng))
                dt = time.perf_counter() - t
                if r.status_code != 200:
                    errors += 1
                    continue
                if time.perf_counter() < end:
                    latencies.append(dt)
                if r.json()["finished"]:
                    if finished is not None:
                        finished[name] = r.json()["score"]
                    gid = None

        t0 = time.perf_counter()
        await asyncio.gather(*(player(k) for k in range(clients)))
        elapsed = time.perf_counter() - t0
    return latencies, int(len(latencies) / min(elapsed, seconds) * 1000) / 1000, errors


def pitch_body(rng: random.Random) -> dict:
    return {"pitch": rng.choice(["four-seam", "sinker", "curveball", "slider", "changeup"]),
            "aim_x_in": rng.uniform(-8, 8), "aim_z_in": rng.uniform(20, 40)}  # fmt: skip


def kick_body(rng: random.Random) -> dict:
    return {"aim_x_m": rng.uniform(-3.3, 3.3), "aim_z_m": rng.uniform(0.2, 2.3), "speed_kmh": rng.uniform(70, 125),
            "topspin_rps": rng.uniform(-3, 5), "sidespin_rps": rng.uniform(-8, 8)}  # fmt: skip


async def load(url: str, games: int, seconds: float, finished: dict | None = None):  # noqa: ANN201
    """Pitcher games pitching back to back."""
    return await closed_loop(url, games, seconds, "/api/games", "game", "/api/games/{id}/pitches", pitch_body, finished)


async def load_kicks(url: str, shootouts: int, seconds: float, finished: dict | None = None):  # noqa: ANN201
    """Shoot-outs kicking back to back (their scores are not in the pitcher's table: ``finished`` stays empty)."""
    return await closed_loop(url, shootouts, seconds, "/api/penalties", "shootout", "/api/penalties/{id}/kicks", kick_body)


def lost_scores(db: str, finished: dict[str, int]) -> int:
    """Finished rounds whose final score is not in the high-score table exactly once."""
    import sqlite3

    with sqlite3.connect(db) as c:
        rows = c.execute("SELECT name, score FROM scores WHERE name LIKE 'bench%'").fetchall()
    seen: dict[str, list[int]] = {}
    for name, score in rows:
        seen.setdefault(name, []).append(score)
    return sum(seen.get(name) != [score] for name, score in finished.items())


def bare_kick_ms(n: int) -> float:
    from ballthrow.game.penalty import Shot, play

    return bare_ms(play, Shot(2.5, 1.5, 27.0, 1.0, 3.0), n)


def latency_rows(proc, url: str, loads: list[int], seconds: float, run, bare: float,  # noqa: ANN001
                 db: str | None) -> tuple[list, list]:  # fmt: skip
    """Closed-loop latency at each concurrency: (rows, CPU per request from /proc). With the
    server's database ``db``, each finished round's score is looked up in the high-score table."""
    rows, cpu = [], []
    for n in loads:
        c0, l0 = (tree_cpu(proc.pid) if proc else 0.0), os.getloadavg()[0]
        finished: dict[str, int] = {}
        lat, rate, errors = asyncio.run(run(url, n, seconds, finished))
        lost = lost_scores(db, finished) if db and finished else "-"
        if proc:
            cpu.append((n, 1e3 * (tree_cpu(proc.pid) - c0) / max(len(lat), 1), l0, os.getloadavg()[0]))
        lat_ms = sorted(1e3 * x for x in lat)
        p50 = statistics.median(lat_ms)
        p99 = lat_ms[min(len(lat_ms) - 1, int(0.99 * len(lat_ms)))]
        rows.append((n, len(lat_ms), f"{p50:.1f}", f"{p99:.1f}", f"{rate:.1f}", f"{p50 / bare:.2f}x", errors,
                     f"{lost} of {len(finished)}" if finished else "-"))  # fmt: skip
    return rows, cpu


def start_play(port: int, db: str, processes: int) -> subprocess.Popen:
    """`ballthrow play` in a process group of its own (a SIGKILL reaches all of it), answering."""
    cmd = [sys.executable, "-m", "ballthrow", "play", "--no-browser", "--port", str(port), "--rate-limit", "0",
           "--db", db, "--processes", str(processes)]  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 180
    while time.time() < deadline:
        try:
            httpx.get(f"http://127.0.0.1:{port}/api/pitcher/config", timeout=2).raise_for_status()
            return proc
        except httpx.HTTPError:
            time.sleep(0.1)
    os.killpg(proc.pid, signal.SIGKILL)
    raise SystemExit("the server did not answer within 180 s")


def kill9(proc: subprocess.Popen) -> None:
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait(30)
    while True:
        try:
            os.killpg(proc.pid, 0)
        except ProcessLookupError:
            return
        time.sleep(0.05)


async def restart_load(url: str, pitchers: int, shooters: int, seconds: float, restart,  # noqa: ANN001
                       think: float) -> dict:  # fmt: skip
    """``pitchers`` games and ``shooters`` shoot-outs played for ``seconds``, ``think`` s between a
    move's answer and the next (a player watching the flight), each
    move sent with its number and sent again (same number) until the server answers it; after
    half the time ``restart()`` kills the server and starts it again (in a thread: the players
    go on meanwhile). Per kind: latencies, moves, failed requests, requests sent again; the
    finished rounds' names and scores."""
    out = {k: {"lat": [], "failed": 0, "again": 0, "finished": {}} for k in ("pitch", "kick")}
    end = time.perf_counter() + seconds
    limits = httpx.Limits(max_connections=pitchers + shooters + 4, max_keepalive_connections=pitchers + shooters + 4)

    async def send(client, path: str, body: dict, kind: str):  # noqa: ANN001, ANN202
        first = True
        while True:
            try:
                r = await client.post(path, json=body)
                if r.status_code not in (502, 503):
                    return r
            except httpx.TransportError:
                pass
            if first:
                out[kind]["again"] += 1
                first = False
            if time.perf_counter() > end + 180:
                return None
            await asyncio.sleep(0.05)

    async with httpx.AsyncClient(base_url=url, limits=limits, timeout=120) as client:

        async def player(k: int, kind: str) -> None:
            rng = random.Random(k)
            start, key, move, number, body = (
                ("/api/games", "game", "/api/games/{id}/pitches", "pitch_number", pitch_body) if kind == "pitch"
                else ("/api/penalties", "shootout", "/api/penalties/{id}/kicks", "kick_number", kick_body))  # fmt: skip
            gid, rounds, n = None, 0, 0
            while time.perf_counter() < end:
                if gid is None:
                    rounds += 1
                    name = f"restart-{kind}-{k}-{rounds}"
                    r = await send(client, start, {"name": name, "difficulty": "normal"}, kind)
                    if r is None or r.status_code != 201:
                        out[kind]["failed"] += 1
                        return
                    gid, n = r.json()[key], 0
                t = time.perf_counter()
                r = await send(client, move.format(id=gid), {**body(rng), number: n + 1}, kind)
                dt = time.perf_counter() - t
                if r is None or r.status_code != 200:
                    out[kind]["failed"] += 1
                    return
                n += 1
                out[kind]["lat"].append(dt)
                if r.json()["finished"]:
                    out[kind]["finished"][name] = r.json()["score" if kind == "pitch" else "points"]
                    gid = None
                await asyncio.sleep(think * rng.uniform(0.5, 1.5))  # the player's pace, not a wait for state

        async def restarter() -> None:
            await asyncio.sleep(seconds / 2)  # the schedule of the load, not a wait for state
            await asyncio.to_thread(restart)

        await asyncio.gather(*(player(k, "pitch") for k in range(pitchers)),
                             *(player(k, "kick") for k in range(shooters)), restarter())  # fmt: skip
    return out


def score_errors(db: str, table_: str, column: str, finished: dict[str, int]) -> tuple[int, int]:
    """(lost, doubled): finished rounds not in the table with their score, rounds in it twice or more."""
    import sqlite3

    with sqlite3.connect(db) as c:
        rows = c.execute(f"SELECT name, {column} FROM {table_} WHERE name LIKE 'restart-%'").fetchall()
    seen: dict[str, list[int]] = {}
    for name, score in rows:
        seen.setdefault(name, []).append(score)
    lost = sum(score not in seen.get(name, []) for name, score in finished.items())
    return lost, sum(len(v) > 1 for v in seen.values())


def restart_run(procs: int, pitchers: int, shooters: int, seconds: float, think: float) -> list[tuple]:
    """One server of ``procs`` web processes under ``games`` at once, killed and started again halfway."""
    tmp = tempfile.mkdtemp(prefix="ballthrow-bench-restart-")
    db, port = os.path.join(tmp, "scores.sqlite3"), free_port()
    server = [start_play(port, db, procs)]
    down: list[float] = []

    def restart() -> None:
        t = time.perf_counter()
        kill9(server[0])
        server[0] = start_play(port, db, procs)
        down.append(time.perf_counter() - t)

    try:
        asyncio.run(load(f"http://127.0.0.1:{port}", 2, 2.0))  # warm the workers and connections
        res = asyncio.run(restart_load(f"http://127.0.0.1:{port}", pitchers, shooters, seconds, restart, think))
    finally:
        kill9(server[0])
    rows = []
    for kind, table_, column in (("pitch", "scores", "score"), ("kick", "penalty_scores", "points")):
        r = res[kind]
        lat = sorted(1e3 * x for x in r["lat"])
        lost, doubled = score_errors(db, table_, column, r["finished"])
        p50 = statistics.median(lat) if lat else float("nan")
        p99 = lat[min(len(lat) - 1, int(0.99 * len(lat)))] if lat else float("nan")
        rows.append((procs, kind, len(lat), f"{p50:.1f}", f"{p99:.1f}", r["again"], r["failed"],
                     f"{lost} of {len(r['finished'])}", doubled, f"{down[0]:.1f} s" if down else "-"))  # fmt: skip
    shutil.rmtree(tmp, ignore_errors=True)
    return rows


def restart_rows(processes: list[int], pitchers: int, shooters: int, seconds: float, think: float) -> list[tuple]:
    return [row for procs in processes for row in restart_run(procs, pitchers, shooters, seconds, think)]


def page_fps(url: str) -> list[tuple]:
    from playwright.sync_api import sync_playwright

    chromium = shutil.which("chromium") or "/usr/bin/chromium"
    rows = []
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=chromium, headless=True,
                              args=["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"])  # fmt: skip
        for quality, size in (("high", (1280, 720)), ("low", (1280, 720)), ("low", (800, 450))):
            page = b.new_context(viewport={"width": size[0], "height": size[1]}, bypass_csp=True).new_page()
            page.goto(f"{url}/?quality={quality}")
            page.wait_for_function("window.ballthrow && window.ballthrow.ready", timeout=120_000)
            page.keyboard.press("Enter")
            page.wait_for_function("window.ballthrow.state.game")
            flights = []
            for i in range(3):
                page.keyboard.press("Space")
                page.wait_for_function(f"window.ballthrow.flights.length === {i + 1} && !window.ballthrow.state.busy",
                                       timeout=300_000)  # fmt: skip
            flights = page.evaluate("window.ballthrow.flights")
            fps = [f["frames"] / (f["ms"] / 1000) for f in flights]
            rows.append((quality, f"{size[0]}x{size[1]}", len(flights), f"{statistics.median(fps):.1f}",
                         f"{statistics.median(f['ms'] for f in flights):.0f}"))  # fmt: skip
            page.close()
        b.close()
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--url", help="a running server (default: start one here)")
    ap.add_argument("--workers", type=int, default=None, help="physics processes of the server started here")
    ap.add_argument("--seconds", type=float, default=20.0, help="per concurrency level")
    ap.add_argument("--games", type=int, nargs="*", default=[1, 8, 32], help="pitcher games at once (none: skip)")
    ap.add_argument("--shootouts", type=int, nargs="*", default=[1, 8], help="shoot-outs at once (none: skip)")
    ap.add_argument("--restart", type=int, nargs="*", default=[1, 2],
                    help="web processes of the restart benchmark's servers (none: skip)")
    ap.add_argument("--restart-games", type=int, nargs=2, default=[28, 4], metavar=("PITCHERS", "SHOOTOUTS"),
                    help="pitcher games and shoot-outs at once in the restart benchmark (default 28 4: 32 games)")
    ap.add_argument("--restart-seconds", type=float, default=120.0, help="per server of the restart benchmark")
    ap.add_argument("--think", type=float, default=2.0,
                    help="seconds a player of the restart benchmark waits between an answer and the next move")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--no-browser", dest="browser", action="store_false")
    args = ap.parse_args()
    seconds = 8.0 if args.quick else args.seconds
    proc, url, tmp = (None, args.url, None) if args.url else start_server(args.workers)
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    try:
        asyncio.run(load(url, 2, 2.0))  # warm the workers and connections
        for title, what, loads, run, bare_fn, target in (
            ("Pitch", "games", args.games, load, bare_pitch_ms, "target p50 <= 50 ms at 8 games"),
            ("Kick", "shoot-outs", args.shootouts, load_kicks, bare_kick_ms, None),
        ):
            if not loads:
                continue
            bare = bare_fn(10 if args.quick else 40)
            rows, cpu = latency_rows(proc, url, loads, seconds, run, bare, os.path.join(tmp, "scores.sqlite3") if tmp else None)
            unit = title.lower() + "es" if title == "Pitch" else title.lower() + "s"
            table(f"{title} latency against the server ({cores} cores; one bare {title.lower()} in-process: {bare:.1f} ms, median)",
                  (f"{what} at once", unit, "p50 ms", "p99 ms", f"{unit}/s", f"p50 vs bare {title.lower()}",
                   "failed requests", "scores lost (of rounds finished)"), rows)  # fmt: skip
            eight = next((r for r in rows if r[0] == 8), None)
            if eight and target:
                print(f"\n{target}: {eight[2]} ms ({'met' if float(eight[2]) <= 50 else 'NOT met'})")
            if cpu:
                # a closed loop of n clients on c idle cores waits about n x (CPU per request) / c
                table(f"The server's CPU per {title.lower()} (server and workers, from /proc), and the machine's load meanwhile",
                      (f"{what} at once", f"CPU ms per {title.lower()}", "load average before", "after",
                       f"p50 if the {cores} cores were idle: n x CPU / cores"),
                      [(g, f"{c:.1f}", f"{a:.1f}", f"{b:.1f}", f"{g * c / cores:.0f} ms" if g > 1 else f"{c:.0f} ms")
                       for g, c, a, b in cpu])  # fmt: skip
        if args.restart:
            (pitchers, shooters), rs = args.restart_games, 30.0 if args.quick else args.restart_seconds
            table(f"{pitchers + shooters} games at once ({pitchers} pitcher games, {shooters} shoot-outs, a player "
                  f"{args.think:g} s between moves), the server killed with SIGKILL at {rs / 2:.0f} s and started "
                  f"again ({cores} cores, {rs:.0f} s a server; load average before: {os.getloadavg()[0]:.1f})",
                  ("web processes", "moves", "count", "p50 ms", "p99 ms", "sent again across the restart",
                   "failed requests", "scores lost (of rounds finished)", "scores doubled", "kill to answering"),
                  restart_rows(args.restart, pitchers, shooters, rs, args.think))  # fmt: skip
        if args.browser:
            table("The page's frame rate during a flight (headless Chromium, SwiftShader)",
                  ("quality", "viewport", "flights", "frames/s (median)", "flight ms"), page_fps(url))  # fmt: skip
    finally:
        if proc is not None:
            proc.terminate()
            proc.wait(60)
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
