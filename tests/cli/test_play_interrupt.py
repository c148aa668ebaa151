"""Ctrl-C in `ballthrow play`'s first seconds: the server answers before its physics workers have
started, so the Ctrl-C reaches workers still importing. They are spawned with SIGINT ignored
(the parent alone handles the shutdown): no worker prints a KeyboardInterrupt traceback, and the
server stops cleanly."""

import os
import signal
import socket
import subprocess
import sys
import threading
import time


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


SIGINT_BIT = 1 << (signal.SIGINT - 1)


def _workers(parent: int) -> dict[int, str]:
    """The parent's spawned workers that have started Python: pid -> how SIGINT is handled there
    ("ignored", "caught": Python's KeyboardInterrupt handler, "default": not yet set up)."""
    out = {}
    for d in os.listdir("/proc"):
        try:
            with open(f"/proc/{d}/cmdline", "rb") as f:
                cmd = f.read()
            with open(f"/proc/{d}/status") as f:
                st = dict(line.split(":\t", 1) for line in f.read().splitlines() if ":\t" in line)
        except (OSError, ValueError):
            continue
        if int(st.get("PPid", "0").strip()) != parent or b"spawn_main" not in cmd:
            continue
        ign, cgt = int(st["SigIgn"], 16), int(st["SigCgt"], 16)
        out[int(d)] = "ignored" if ign & SIGINT_BIT else "caught" if cgt & SIGINT_BIT else "default"
    return out


def test_ctrl_c_right_after_answering_stops_cleanly(tmp_path):
    env = {**os.environ, "PYTHONUNBUFFERED": "1"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "ballthrow", "play", "--no-browser", "--workers", "2", "--port", str(free_port()),
         "--db", str(tmp_path / "s.sqlite3")],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, start_new_session=True,
    )  # fmt: skip
    lines: list[str] = []
    answering = threading.Event()

    def read() -> None:
        for line in iter(proc.stdout.readline, ""):
            lines.append(line)
            if "answering" in line:
                answering.set()

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        deadline = time.time() + 120
        while not answering.wait(0.1):
            assert proc.poll() is None and time.time() < deadline, proc.stderr.read()
        # the workers are spawned before the server answers; Ctrl-C once each has Python running
        # (its SIGINT set up: a KeyboardInterrupt there would print a traceback), still importing
        while len(workers := _workers(proc.pid)) < 2 or "default" in workers.values():
            assert proc.poll() is None and time.time() < deadline, proc.stderr.read()
        warm = [line for line in lines if "physics workers warm" in line]
        os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C in a terminal reaches the whole group, workers too
        proc.wait(timeout=60)
        err = proc.stderr.read()
        reader.join(timeout=10)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    out = "".join(lines)
    assert not warm, f"the workers were already warm: the Ctrl-C came too late to test anything\n{out}"
    assert proc.returncode == 0, (out, err)
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err
    assert "Traceback" not in out and "KeyboardInterrupt" not in out and "stopped" in out, out
    assert set(workers.values()) == {"ignored"}, workers
