"""A real `ballthrow play` server for the tests that kill it: started as its own process group (so
SIGKILL reaches the web processes and their physics workers at once), its output read line by
line, requests that retry across a restart. Every wait is on state: a line printed, a port that
answers, a process gone."""

from __future__ import annotations

import json
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
START_S = 240.0  # a fresh clone compiles the physics' numba kernels on its first start


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Server:
    def __init__(self, db: str, port: int, processes: int = 1, workers: int = 1):
        env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
               "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl"), "PYTHONUNBUFFERED": "1"}  # fmt: skip
        cmd = [sys.executable, "-m", "ballthrow", "play", "--no-browser", "--port", str(port), "--db", db,
               "--processes", str(processes), "--workers", str(workers), "--rate-limit", "0"]  # fmt: skip
        self.url = f"http://127.0.0.1:{port}"
        self.port = port
        self.lines: list[str] = []
        self._cond = threading.Condition()
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                                     start_new_session=True)  # fmt: skip
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        assert self.proc.stdout is not None
        for line in self.proc.stdout:
            with self._cond:
                self.lines.append(line.rstrip("\n"))
                self._cond.notify_all()
        with self._cond:
            self._cond.notify_all()

    def wait_for(self, pattern: str, count: int = 1, timeout: float = START_S) -> list[re.Match]:
        """The first ``count`` lines matching ``pattern`` (a regex), once printed."""
        deadline = time.monotonic() + timeout
        rx = re.compile(pattern)
        with self._cond:
            while True:
                found = [m for m in (rx.search(x) for x in self.lines) if m]
                if len(found) >= count:
                    return found[:count]
                left = deadline - time.monotonic()
                assert left > 0 and self.proc.poll() is None, f"no {count} x {pattern!r} in:\n" + "\n".join(self.lines)
                self._cond.wait(min(left, 1.0))

    def kill9(self) -> None:
        """SIGKILL to the whole process group (the supervisor, the web processes, the physics workers)."""
        os.killpg(self.proc.pid, signal.SIGKILL)
        self.proc.wait(30)
        deadline = time.monotonic() + 60
        while True:  # every process of the group gone: the port is free again
            try:
                os.killpg(self.proc.pid, 0)
            except ProcessLookupError:
                return
            assert time.monotonic() < deadline, "processes of the killed server are still alive"
            time.sleep(0.05)  # the poll's interval, not a wait for the server

    def stop(self) -> None:
        """Ctrl-C, as a person stops it; then nothing of its process group may be left."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(60)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(30)
        deadline = time.monotonic() + 30
        while True:
            try:
                os.killpg(self.proc.pid, 0)
            except ProcessLookupError:
                return
            if time.monotonic() > deadline:
                os.killpg(self.proc.pid, signal.SIGKILL)
                raise AssertionError("processes of the stopped server were still alive 30 s later")
            time.sleep(0.05)  # the poll's interval, not a wait for the server


def call(url: str, body: dict | None = None, timeout: float = 120.0) -> tuple[int, dict]:
    """One request: (status, JSON); a connection error raises OSError."""
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method="GET" if body is None else "POST",
                                 headers={"content-type": "application/json"})  # fmt: skip
    try:
        with urllib.request.urlopen(req, timeout=timeout) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read() or b"{}")


def call_retrying(url: str, body: dict | None = None, deadline_s: float = START_S) -> tuple[int, dict, int]:
    """A request sent again while the server is down or restarting (connection refused or reset,
    a 502/503): (status, JSON, attempts)."""
    deadline = time.monotonic() + deadline_s
    attempts = 0
    while True:
        attempts += 1
        try:
            status, out = call(url, body)
            if status not in (502, 503):
                return status, out, attempts
        except (OSError, json.JSONDecodeError):
            pass
        assert time.monotonic() < deadline, f"{url} never answered"
        time.sleep(0.05)  # the poll's interval while the server is down


def send_only(port: int, path: str, body: dict) -> socket.socket:
    """A POST written to the server in full, its answer not read: a request in flight."""
    raw = json.dumps(body).encode()
    s = socket.create_connection(("127.0.0.1", port))
    s.sendall(f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
              f"Content-Length: {len(raw)}\r\n\r\n".encode() + raw)  # fmt: skip
    return s
