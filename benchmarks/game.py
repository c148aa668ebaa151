"""The pitcher game's speed, against a running server (started here unless --url is given).

    python benchmarks/game.py                 # 1, 8 and 32 concurrent games, 20 s each, and the page
    python benchmarks/game.py --quick         # 8 s each
    python benchmarks/game.py --url http://127.0.0.1:8000 --no-browser

1. Pitch latency (p50, p99) and pitches/s with 1, 8 and 32 games pitching back to back, each
   game a client that waits for its pitch before the next (a closed loop: the worst case; a
   player waits ~2 s of animation between pitches). Baseline in the same run: one game pitch
   (aim + MuJoCo flight + judges) called in this process, no server. Target: p50 <= 50 ms at
   8 concurrent games on 2 cores.
2. The page's frame rate during a ball's flight in headless Chromium (SwiftShader, software
   WebGL on these 2 cores), at the default quality and at ?quality=low.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import random
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time

os.environ.setdefault("MUJOCO_GL", "egl")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(workers: int | None) -> tuple[subprocess.Popen, str, str]:
    port = free_port()
    db = tempfile.mkdtemp(prefix="ballthrow-bench-")
    cmd = [sys.executable, "-m", "ballthrow", "play", "--no-browser", "--port", str(port),
           "--db", os.path.join(db, "scores.sqlite3")] + (["--workers", str(workers)] if workers else [])  # fmt: skip
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    url = f"http://127.0.0.1:{port}"
    import httpx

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


def cpu_seconds(root: int) -> float:
    """CPU time (user + system) of a process and all its descendants so far (Linux /proc)."""
    tick = os.sysconf("SC_CLK_TCK")
    stats = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            stats[int(d)] = (int(fields[1]), (int(fields[11]) + int(fields[12])) / tick)  # ppid, utime + stime
    total, todo = 0.0, [root]
    while todo:
        pid = todo.pop()
        total += stats.get(pid, (0, 0.0))[1]
        todo.extend(c for c, (ppid, _) in stats.items() if ppid == pid)
    return total


def bare_pitch_ms(n: int) -> float:
    import numpy as np

    from ballthrow.game.pitching import Choice, play
    from ballthrow.units import INCH, MPH

    c = Choice("four-seam", 94 * MPH, 240.9, 210.0, 0.0, 30 * INCH)
    play(c, "normal", np.random.SeedSequence(0))  # compile
    times = []
    for i in range(n):
        t = time.perf_counter()
        play(c, "normal", np.random.SeedSequence(i))
        times.append(time.perf_counter() - t)
    return 1e3 * statistics.median(times)


async def load(url: str, games: int, seconds: float) -> tuple[list[float], int]:
    import httpx

    latencies: list[float] = []
    end = time.perf_counter() + seconds
    limits = httpx.Limits(max_connections=games + 4, max_keepalive_connections=games + 4)
    async with httpx.AsyncClient(base_url=url, limits=limits, timeout=120) as client:

        async def player(k: int) -> None:
            rng = random.Random(k)
            gid = None
            while time.perf_counter() < end:
                if gid is None:
                    gid = (await client.post("/api/games", json={"name": f"bench{k}", "difficulty": "normal"})).json()["game"]
                body = {"pitch": rng.choice(["four-seam", "sinker", "curveball", "slider", "changeup"]),
                        "aim_x_in": rng.uniform(-8, 8), "aim_z_in": rng.uniform(20, 40)}  # fmt: skip
                t = time.perf_counter()
                r = await client.post(f"/api/games/{gid}/pitches", json=body)
                dt = time.perf_counter() - t
                r.raise_for_status()
                if time.perf_counter() < end:
                    latencies.append(dt)
                if r.json()["finished"]:
                    gid = None

        t0 = time.perf_counter()
        await asyncio.gather(*(player(k) for k in range(games)))
        elapsed = time.perf_counter() - t0
    return latencies, int(len(latencies) / min(elapsed, seconds) * 1000) / 1000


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


def table(title: str, header: tuple[str, ...], rows: list[tuple]) -> None:
    print(f"\n## {title}\n")
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for r in rows:
        print("| " + " | ".join(str(x) for x in r) + " |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--url", help="a running server (default: start one here)")
    ap.add_argument("--workers", type=int, default=None, help="physics processes of the server started here")
    ap.add_argument("--seconds", type=float, default=20.0, help="per concurrency level")
    ap.add_argument("--games", type=int, nargs="*", default=[1, 8, 32])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--no-browser", dest="browser", action="store_false")
    args = ap.parse_args()
    seconds = 8.0 if args.quick else args.seconds
    bare = bare_pitch_ms(10 if args.quick else 40)
    proc, url, tmp = (None, args.url, None) if args.url else start_server(args.workers)
    try:
        asyncio.run(load(url, 2, 2.0))  # warm the workers and connections
        rows, cpu = [], []
        for games in args.games:
            c0, l0 = (cpu_seconds(proc.pid) if proc else 0.0), os.getloadavg()[0]
            lat, rate = asyncio.run(load(url, games, seconds))
            if proc:
                cpu.append((games, 1e3 * (cpu_seconds(proc.pid) - c0) / max(len(lat), 1), l0, os.getloadavg()[0]))
            lat_ms = sorted(1e3 * x for x in lat)
            p50 = statistics.median(lat_ms)
            p99 = lat_ms[min(len(lat_ms) - 1, int(0.99 * len(lat_ms)))]
            rows.append((games, len(lat_ms), f"{p50:.1f}", f"{p99:.1f}", f"{rate:.1f}", f"{p50 / bare:.2f}x"))
        cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
        table(f"Pitch latency against the server ({cores} cores; one bare pitch in-process: {bare:.1f} ms, median)",
              ("games at once", "pitches", "p50 ms", "p99 ms", "pitches/s", "p50 vs bare pitch"), rows)  # fmt: skip
        eight = next((r for r in rows if r[0] == 8), None)
        if eight:
            print(f"\ntarget p50 <= 50 ms at 8 games: {eight[2]} ms ({'met' if float(eight[2]) <= 50 else 'NOT met'})")
        if cpu:
            # a closed loop of n games on c idle cores waits about n x (CPU per pitch) / c
            table("The server's CPU per pitch (server and workers, from /proc), and the machine's load meanwhile",
                  ("games at once", "CPU ms per pitch", "load average before", "after",
                   f"p50 if the {cores} cores were idle: games x CPU / cores"),
                  [(g, f"{c:.1f}", f"{a:.1f}", f"{b:.1f}", f"{g * c / cores:.0f} ms" if g > 1 else f"{c:.0f} ms")
                   for g, c, a, b in cpu])  # fmt: skip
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
