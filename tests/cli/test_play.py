"""`ballthrow play`: a local server that prints its URL, warns off 127.0.0.1, stops on Ctrl-C,
and rejects a bad port or database in one line."""

import json
import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request

from ballthrow.cli import main


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_busy_port_and_bad_db_are_one_line_errors(tmp_path, capsys):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        assert main(["play", "--no-browser", "--port", str(port), "--db", str(tmp_path / "s.db")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and f"--port {port}" in err and "in use" in err
    blocker = tmp_path / "file"
    blocker.write_text("x")
    assert main(["play", "--no-browser", "--port", str(free_port()), "--db", str(blocker / "s.db")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--db" in err
    assert main(["play", "--no-browser", "--port", "0", "--db", str(tmp_path / "s.db")]) == 2
    assert main(["play", "--no-browser", "--workers", "0", "--db", str(tmp_path / "s.db")]) == 2


def _start(args, tmp_path):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    return subprocess.Popen([sys.executable, "-m", "ballthrow", "play", "--no-browser", "--workers", "1",
                             "--db", str(tmp_path / "scores.sqlite3"), *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)  # fmt: skip


def _wait_for(url, proc, seconds=120):
    deadline = time.time() + seconds
    while time.time() < deadline:
        assert proc.poll() is None, proc.stderr.read()
        try:
            with urllib.request.urlopen(url, timeout=2) as r:
                return json.loads(r.read())
        except OSError:
            time.sleep(0.3)
    raise AssertionError(f"{url} never answered")


def test_serves_then_stops_cleanly_on_ctrl_c(tmp_path):
    port = free_port()
    proc = _start(["--port", str(port)], tmp_path)
    try:
        cfg = _wait_for(f"http://127.0.0.1:{port}/api/pitcher/config", proc)
        assert "four-seam" in cfg["presets"]
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, err
    assert f"http://127.0.0.1:{port}/" in out and "stopped" in out
    assert "Traceback" not in err and "warning" not in err
    assert (tmp_path / "scores.sqlite3").exists()


def test_other_hosts_are_served_with_a_warning(tmp_path):
    port = free_port()
    proc = _start(["--host", "0.0.0.0", "--port", str(port)], tmp_path)
    try:
        _wait_for(f"http://127.0.0.1:{port}/api/scores", proc)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert "warning" in err and "0.0.0.0" in err and proc.returncode == 0
