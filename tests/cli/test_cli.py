"""The command line: exit codes, one-line errors, CSV and JSON outputs."""

import csv
import json
import subprocess
import sys

import pytest

from ballthrow.cli import main


def run(*args, cwd=None):
    return subprocess.run(
        [sys.executable, "-m", "ballthrow.cli", *args], capture_output=True, text=True, cwd=cwd, timeout=300
    )


def test_simulate_csv_header_rows_and_json(tmp_path, capsys):
    out = tmp_path / "traj.csv"
    assert main(["simulate", "paper-fig13", "--csv", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert {"final", "events"} <= summary.keys()
    assert {"t", "position", "velocity", "spin"} <= summary["final"].keys()
    assert summary["events"][-1]["kind"] == "end"
    rows = list(csv.reader(out.open()))
    assert rows[0] == ["t", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz"]
    assert len(rows) == 1 + 101  # K = 100 steps plus the release
    assert float(rows[-1][0]) == pytest.approx(10.0)
    assert [float(x) for x in rows[-1][1:4]] == pytest.approx(summary["final"]["position"])


def test_set_overrides_vector_with_unit(capsys):
    assert main(["simulate", "paper-fig13", "--set", "release.spin=[0, 20, 100] rad/s", "--json"]) == 0
    fig14 = json.loads(capsys.readouterr().out)
    assert main(["simulate", "paper-fig14", "--json"]) == 0
    assert fig14["final"] == json.loads(capsys.readouterr().out)["final"]


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--set", "release.velocity=[0, 150, 0] kg"], "release.velocity[0]"),
        (["--set", "release.velocity=[100, -100, 60]"], "release.velocity: magnitude 153.6"),  # each part under 150 m/s
        (["--set", "ball.mass=-1"], "ball.mass: must be positive"),
        (["--set", "ball.mas=1"], "valid: inertia, kind, mass, radius"),
        (["--set", "ball.radius=nan"], "ball.radius"),
        (["--set", "sim.timestep=10 s"], "sim.timestep"),
        (["--set", "sim.duration=1 year"], "sim.duration"),
        (["--set", "sim.integrator=Verlet"], "valid: Euler, RK4"),
        (["--set", "scene=moon"], "field, free, penalty"),
        (["--set", "model.noise=3 m"], "model.noise"),
        (["no-such-preset"], "valid: changeup, "),
        (["missing.toml"], "cannot read"),
    ],
)
def test_bad_input_one_line_exit_2_nothing_written(tmp_path, args, needle):
    out = tmp_path / "out.csv"
    r = run("simulate", *args, "--csv", str(out), cwd=tmp_path)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("ballthrow: error:"), r.stderr
    assert needle in lines[0]
    assert "Traceback" not in r.stderr
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_bad_toml_file(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text("[ball\nmass = 1")
    r = run("simulate", str(f))
    assert r.returncode == 2 and "not valid TOML" in r.stderr


def test_pitch_file_with_units(tmp_path, capsys):
    f = tmp_path / "p.toml"
    f.write_text(
        'scene = "free"\n[release]\nposition = ["0 ft", "0 ft", "0 ft"]\nvelocity = ["0 mph", "0 mph", "0 mph"]\n'
        'spin = ["0 rpm", "0 rpm", "0 rpm"]\n[sim]\nduration = "2 s"\ntimestep = "10 ms"\n'
    )
    assert main(["simulate", str(f), "--json"]) == 0
    final = json.loads(capsys.readouterr().out)["final"]
    assert final["position"][2] == pytest.approx(-0.5 * 9.81 * 4, abs=1e-9)


def test_presets_lists_the_papers_runs(capsys):
    assert main(["presets"]) == 0
    out = capsys.readouterr().out
    for n in ("paper-fig13", "paper-fig14", "paper-fig15", "paper-fig16", "fastball"):
        assert n in out
    assert main(["presets", "--schema"]) == 0
    assert "noise_scaling" in capsys.readouterr().out


def test_console_script_entry_point():
    r = subprocess.run([sys.executable, "-c", "import ballthrow.cli as c; raise SystemExit(c.main(['presets']))"])
    assert r.returncode == 0
