"""`ballthrow sweep`: bad grids and missing extras are one line and exit 2 with nothing
written; Ctrl-C leaves no output, and --resume finishes the same file."""

import os
import signal
import subprocess
import sys
import time

import pytest

from ballthrow import load_pitch
from ballthrow.cli import main
from ballthrow.sweep import Grid, Sweep, parse_grid, write

SWEEP = ["four-seam", "--set", "model.noise=0.1 N*s^(1/2)", "-n", "600", "--chunk", "300"]


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--grid", "release.spinrate=1800rpm:2800rpm:3"], "unknown key in [release] for --grid 'spinrate'; valid:"),
        (["--grid", "release.spin_rate=1800ft:2800ft:3"], "wrong dimension; expected something convertible to rad/s"),
        (["--grid", "release.spin_rate=1800rpm:2800rpm:0"], "COUNT must be at least 1"),
        (["--grid", "model.drag=0:1:1001", "--grid", "model.noise=0:1:1000"], "pass --force"),
        (["--grid", "model.wind=0:1:2"], "sweep one component, e.g. model.wind[2]"),
        (["--values", "sim.integrator=RK4,implicit"], "at sim.integrator=implicit: sim.integrator: the ensemble engine"),
        (["--grid", "ball.mass=-1kg:1kg:3"], "at ball.mass=-1 kg: ball.mass: must be positive"),
        ([], "give at least one --grid"),
        (["--grid", "model.drag=0:1:2", "--out", "x.txt"], "must end in .csv or .parquet"),
        (["--grid", "model.drag=0:1:2", "--scheduler", "tcp://127.0.0.1:1"], "needs --executor dask"),
        (["--grid", "model.drag=0:1:2", "--executor", "dask", "--scheduler", "127.0.0.1"], "expected tcp://HOST:PORT"),
        (["--grid", "model.drag=0:1:2", "--workers", "0"], "--workers: must be at least 1"),
        (["--grid", "model.drag=0:1:2", "-n", "0"], "-n: 0 is outside"),
        (["--grid", "model.drag=0:1:2", "--grid", "model.noise=0:1:2", "--grid", "zone.top=1:2:2", "--plot", "d"],
         "--plot: draws grids with one or two varying keys; this one has 3"),
    ],
)
def test_bad_grids_exit_2_with_one_line_and_write_nothing(tmp_path, capsys, args, needle):
    out = tmp_path / "out.csv"
    argv = ["sweep", *SWEEP, "--out", str(out), *args]
    if "--out" in args:
        argv = ["sweep", *SWEEP, *args]
    os.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0], err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "module, args, needle",
    [
        ("distributed", ["--executor", "dask"], "--executor dask needs Dask: pip install 'ballthrow[dask]'"),
        ("pyarrow", ["--out", "out.parquet"], "--out FILE.parquet needs pyarrow: pip install 'ballthrow[parquet]'"),
    ],
)
def test_a_missing_extra_is_one_line(tmp_path, capsys, monkeypatch, module, args, needle):
    monkeypatch.setitem(sys.modules, module, None)  # import fails as if not installed
    os.chdir(tmp_path)
    argv = ["sweep", *SWEEP, "--grid", "model.drag=0:1:2", *(args if "--out" in args else ["--out", "o.csv", *args])]
    assert main(argv) == 2
    assert capsys.readouterr().err.strip() == f"ballthrow: error: {needle}"
    assert list(tmp_path.iterdir()) == []


def test_sweep_writes_the_table_and_the_heat_map(tmp_path, capsys):
    out = tmp_path / "s.csv"
    assert main(["sweep", *SWEEP, "--grid", "release.spin_rate=1800rpm:2800rpm:2", "--values",
                 "release.spin_axis=180deg,210deg", "--out", str(out), "--plot", str(tmp_path), "--workers", "1"]) == 0
    said = capsys.readouterr().out
    assert "swept 4 points x 600 pitches" in said and f"wrote {out}" in said
    assert (tmp_path / "four-seam-sweep.png").stat().st_size > 10_000
    assert len(out.read_text().splitlines()) == 1 + 4
    assert sorted(p.name for p in tmp_path.iterdir()) == ["four-seam-sweep.png", "s.csv"]


INTERRUPT_AXES = ["model.noise=0.05N*s^(1/2):0.2N*s^(1/2):4", "release.spin_rate=1800rpm:2600rpm:4"]


@pytest.mark.parametrize("executor", ["processes", "dask"])
def test_ctrl_c_leaves_no_output_and_resume_finishes_the_same_file(tmp_path, executor):
    out = tmp_path / "int.csv"
    cp = tmp_path / "int.csv.checkpoint"
    argv = [sys.executable, "-m", "ballthrow", "sweep", *SWEEP, *sum((["--grid", g] for g in INTERRUPT_AXES), []),
            "--out", str(out), "--executor", executor, "--workers", "2"]  # fmt: skip
    proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and proc.poll() is None:
            if cp.exists() and len(cp.read_text().splitlines()) >= 1 + 2:
                break
            time.sleep(0.02)
        assert proc.poll() is None, "the sweep ended before it could be interrupted"
        os.killpg(proc.pid, signal.SIGINT)  # what Ctrl-C sends: the whole process group
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == 130, err
    assert "interrupted; no output written" in err and "--resume" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["int.csv.checkpoint"]  # no output, no partial file
    done = len(cp.read_text().splitlines()) - 1
    assert 2 <= done < 16
    r = subprocess.run([*argv[:-4], "--workers", "1", "--resume"], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"{done} from the checkpoint" in r.stdout
    reference = tmp_path / "ref.csv"
    base = load_pitch("four-seam", ["model.noise=0.1 N*s^(1/2)"])
    write(Sweep(Grid(base, [parse_grid(g) for g in INTERRUPT_AXES]), 600, 0, 300), reference, workers=2)
    assert out.read_bytes() == reference.read_bytes()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["int.csv", "ref.csv"]
