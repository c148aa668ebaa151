"""The same inputs and seed give the same bytes, run after run, on any number of workers."""

import hashlib

import imageio_ffmpeg
import numpy as np
import pytest

from ballthrow.cli import main


def _digest(path):
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_simulate_csv_and_json_are_byte_identical_on_rerun(tmp_path, capsys):
    outs = []
    for i in range(2):
        assert main(["simulate", "wild-wind", "--set", "sim.seed=7", "--csv", str(tmp_path / f"{i}.csv"), "--json"]) == 0
        outs.append(capsys.readouterr().out)
    assert _digest(tmp_path / "0.csv") == _digest(tmp_path / "1.csv") and outs[0] == outs[1]
    assert main(["simulate", "wild-wind", "--set", "sim.seed=8", "--csv", str(tmp_path / "2.csv")]) == 0
    assert _digest(tmp_path / "2.csv") != _digest(tmp_path / "0.csv")  # the seed matters


@pytest.mark.parametrize("workers", ["1", "2"])
def test_ensemble_csv_is_byte_identical_for_a_seed_on_any_number_of_workers(tmp_path, capsys, workers):
    common = ["ensemble", "wild-wind", "-n", "20000", "--seed", "11", "--set", "scatter.speed=1 mph"]
    assert main([*common, "--csv", str(tmp_path / "a.csv"), "--workers", "1"]) == 0
    assert main([*common, "--csv", str(tmp_path / "b.csv"), "--workers", workers]) == 0
    capsys.readouterr()
    assert _digest(tmp_path / "a.csv") == _digest(tmp_path / "b.csv")


def test_render_is_byte_identical_on_rerun(tmp_path, capsys):
    args = ["render", "wild-wind", "--size", "160x90", "--quality", "draft", "--fps", "20", "--hold", "0"]
    for name in ("a", "b"):
        assert main([*args, "--out", str(tmp_path / f"{name}.mp4")]) == 0
    capsys.readouterr()
    frames = [list(imageio_ffmpeg.read_frames(str(tmp_path / f"{n}.mp4")))[1:] for n in ("a", "b")]
    assert len(frames[0]) == len(frames[1]) > 10
    assert all(np.array_equal(np.frombuffer(x, np.uint8), np.frombuffer(y, np.uint8)) for x, y in zip(*frames, strict=True))
    assert _digest(tmp_path / "a.mp4") == _digest(tmp_path / "b.mp4")
