"""`ballthrow workbench`: the same server as `play`, the workbench's link printed (with the pitch
and --set given), every page listed, a clean stop on Ctrl-C to the whole terminal group."""

import json
import os
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.request
from urllib.parse import parse_qsl, urlsplit


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_serves_the_workbench_and_prints_its_link(tmp_path):
    port = free_port()
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "ballthrow", "workbench", "paper-fig14", "--set", "model.magnus=3 g/rad", "--no-browser",
         "--workers", "1", "--port", str(port), "--db", str(tmp_path / "s.sqlite3")],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, start_new_session=True,
    )  # fmt: skip
    lines: list[str] = []
    reader = threading.Thread(target=lambda: lines.extend(iter(proc.stdout.readline, "")), daemon=True)
    reader.start()
    try:
        deadline = time.time() + 120
        while True:
            assert proc.poll() is None and time.time() < deadline, proc.stderr.read()
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/workbench", timeout=2) as r:
                    html, csp = r.read().decode(), r.headers["Content-Security-Policy"]
                break
            except OSError:
                time.sleep(0.3)
        assert "/static/workbench/app.js" in html and "default-src 'self'" in csp
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/pages", timeout=5) as r:
            assert {p["path"] for p in json.loads(r.read())} >= {"/", "/workbench"}
        # the page answers before its physics has warmed (in the background): Ctrl-C once it has
        while not any("physics workers warm: 1/1" in line for line in list(lines)):
            assert proc.poll() is None and time.time() < deadline, proc.stderr.read()
            time.sleep(0.1)
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C in a terminal reaches the workers too
        proc.wait(timeout=60)
        err = proc.stderr.read()
        reader.join(timeout=10)  # it ends at the end of stdout
        out = "".join(lines)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0 and "Traceback" not in err, err
    url = next(line.split()[-1] for line in out.splitlines() if line.startswith("ballthrow: open "))
    q = urlsplit(url)
    assert q.path == "/workbench" and dict(parse_qsl(q.query)) == {"preset": "paper-fig14", "model.magnus": "3 g/rad"}
    assert f"http://127.0.0.1:{port}/\n" in out and f"http://127.0.0.1:{port}/workbench\n" in out and "stopped" in out
