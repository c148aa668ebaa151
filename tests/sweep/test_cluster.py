"""A sweep on a real Dask cluster: a `dask scheduler` and two `dask worker` processes on
127.0.0.1, started here, bounded in time and always stopped, give the same file as processes."""

import json
import os
import signal
import subprocess
import sys
import time

from ballthrow import load_pitch
from ballthrow.cli import main
from ballthrow.sweep import Grid, Sweep, parse_grid, parse_values, write

AXES = ["release.spin_axis=150deg:210deg:3"]
VALUES = ["model.elevation=0ft,5200ft"]
PITCH = ["four-seam", "--set", "model.noise=0.1 N*s^(1/2)", "--set", "scatter.speed=1 mph"]
N, CHUNK, SEED = 1200, 500, 3


def start(args, log, cwd):
    return subprocess.Popen([sys.executable, "-m", "dask", *args], stdout=log, stderr=subprocess.STDOUT, cwd=cwd,
                            start_new_session=True)  # fmt: skip


def stop(procs):
    for p in procs:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGTERM)
    for p in procs:
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()


def test_sweep_on_a_dask_scheduler_with_two_workers_is_the_same_file(tmp_path, capsys):
    from distributed import Client

    procs = []
    logs = tmp_path / "logs"
    logs.mkdir()
    scheduler_file = tmp_path / "scheduler.json"
    try:
        with open(logs / "scheduler.log", "w") as log:
            procs.append(start(["scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                "--scheduler-file", str(scheduler_file)], log, tmp_path))  # fmt: skip
        address, deadline = None, time.monotonic() + 60
        while address is None and time.monotonic() < deadline and procs[0].poll() is None:
            try:
                address = json.loads(scheduler_file.read_text())["address"]
            except (OSError, ValueError, KeyError):
                time.sleep(0.1)
        assert address, (logs / "scheduler.log").read_text()
        assert address.startswith("tcp://127.0.0.1:")
        for i in range(2):
            with open(logs / f"worker{i}.log", "w") as log:
                procs.append(start(["worker", address, "--nworkers", "1", "--nthreads", "1", "--no-dashboard",
                                    "--host", "127.0.0.1", "--name", f"w{i}", "--local-directory", str(tmp_path / f"w{i}")],
                                   log, tmp_path))  # fmt: skip
        with Client(address, timeout="30s") as client:
            client.wait_for_workers(2, timeout=60)
            assert len(client.scheduler_info()["workers"]) == 2
        out = tmp_path / "cluster.csv"
        argv = ["sweep", *PITCH, *sum((["--grid", g] for g in AXES), []), *sum((["--values", v] for v in VALUES), []),
                "-n", str(N), "--chunk", str(CHUNK), "--seed", str(SEED), "--out", str(out),
                "--executor", "dask", "--scheduler", address]  # fmt: skip
        assert main(argv) == 0
        assert f"on the Dask cluster at {address} (2 worker threads)" in capsys.readouterr().out
    finally:
        stop(procs)
    assert all(p.returncode is not None for p in procs)
    base = load_pitch(PITCH[0], [PITCH[2], PITCH[4]])
    axes = [parse_grid(g) for g in AXES] + [parse_values(v) for v in VALUES]
    for workers in (1, 2):
        ref = tmp_path / f"processes{workers}.csv"
        write(Sweep(Grid(base, axes), N, SEED, CHUNK), ref, workers=workers)
        assert out.read_bytes() == ref.read_bytes()
    assert len(out.read_text().splitlines()) == 1 + 6
