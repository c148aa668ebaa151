"""`ballthrow train` and `ballthrow evaluate`: a short CMA-ES run writes a valid policy and its
learning curve, evaluate reads it back and plays the same seeded episodes as the scripted policy,
and bad input is one clear line."""

import argparse
import json

import numpy as np
import pytest

import ballthrow.envs.cli  # noqa: F401 - registers the commands
from ballthrow.cli.app import COMMANDS, main
from ballthrow.envs.evaluate import episodes, summary
from ballthrow.envs.policies import KeeperPolicy
from ballthrow.envs.train import fitness, load
from ballthrow.errors import InputError, UnknownNameError


def run(name, argv):
    setup, fn = COMMANDS[name]
    p = argparse.ArgumentParser()
    setup(p)
    return fn(p.parse_args(argv))


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    out = tmp_path_factory.mktemp("policy") / "keeper.npz"
    assert run("train", ["keeper", "--episodes", "16", "--popsize", "4", "--batch", "2", "--seed", "3",
                         "--workers", "1", "--out", str(out), "--json"]) == 0  # fmt: skip
    return out


def test_train_writes_a_policy_and_its_learning_curve(trained):
    policy = load(trained, "keeper")
    assert policy["kind"] == "keeper" and policy["seed"] == 3 and policy["episodes"] == 16
    assert policy["params"].shape == (KeeperPolicy.n_params,) and np.all(np.isfinite(policy["params"]))
    assert not np.allclose(policy["params"], 0.0)  # CMA-ES moved it off the scripted policy
    assert list(policy["curve"]["episodes"]) == [8.0, 16.0]
    assert np.all((policy["curve"]["mean_reward"] >= 0) & (policy["curve"]["mean_reward"] <= 1))
    assert policy["wall_time_s"] > 0
    png = trained.with_suffix(".png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_evaluate_plays_the_same_kicks_for_the_trained_and_the_scripted_keeper(trained, capsys):
    assert run("evaluate", ["keeper", str(trained), "-n", "3", "--seed", "9", "--workers", "1", "--json"]) == 0
    s = json.loads(capsys.readouterr().out)
    assert s["episodes"] == 3 and s["policy"] == str(trained)
    params = load(trained)["params"]
    mine, scripted = episodes("keeper", params, 3, 9, workers=1), episodes("keeper", None, 3, 9, workers=1)
    assert [r["aim_x"] for r in mine] == [r["aim_x"] for r in scripted]  # the same kicks
    assert summary("keeper", mine)["not_scored"]["k"] == s["not_scored"]["k"]


def test_the_catchers_fitness_ranks_near_misses_above_wide_ones():
    caught = {"reward": 1.0, "caught": True, "miss_distance": 0.01}
    near = {"reward": 0.0, "caught": False, "miss_distance": 0.05}
    wide = {"reward": 0.0, "caught": False, "miss_distance": 0.30}
    assert fitness("catch", caught) > fitness("catch", near) > fitness("catch", wide) == 0.0


def test_bad_policy_files_and_flags_are_refused(trained, tmp_path):
    with pytest.raises(InputError, match="is a 'keeper' policy, not 'catch'"):
        run("evaluate", ["catch", str(trained), "-n", "1"])
    junk = tmp_path / "junk.npz"
    junk.write_bytes(b"not a zip")
    with pytest.raises(InputError, match="is not a ballthrow policy"):
        run("evaluate", ["keeper", str(junk), "-n", "1"])
    with pytest.raises(InputError, match="does not exist"):
        run("evaluate", ["keeper", str(tmp_path / "none.npz"), "-n", "1"])
    with pytest.raises(UnknownNameError, match="unknown env 'golf'; valid: bat, catch, keeper"):
        run("evaluate", ["golf", "-n", "1"])
    with pytest.raises(InputError, match="must end in .npz"):
        run("train", ["keeper", "--out", str(tmp_path / "p.txt")])
    with pytest.raises(InputError, match="fewer than one generation"):
        run("train", ["keeper", "--episodes", "3", "--out", str(tmp_path / "p.npz")])
    assert not (tmp_path / "p.npz").exists() and not (tmp_path / "p.png").exists()
    with pytest.raises(InputError, match="--latency"):
        run("evaluate", ["catch", "-n", "1", "--latency", "fast"])
    with pytest.raises(InputError, match="-n: 0 is outside"):
        run("evaluate", ["catch", "-n", "0"])


def test_the_commands_exit_2_with_one_line(capsys):
    # through the CLI itself (the envs app's entry point, ballthrow.envs.app:APP)
    assert main(["evaluate", "keeper", "-n", "1", "--difficulty", "windy"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--difficulty: the keeper's kicks have no difficulty" in err


def test_a_policy_file_from_before_a_parameter_was_added_reads_as_zeros_there():
    from types import SimpleNamespace

    from ballthrow.envs.policies import CatcherPolicy

    env = SimpleNamespace(unwrapped=SimpleNamespace(robot_info={}))
    old = CatcherPolicy(env, np.ones(CatcherPolicy.n_params - 1))
    assert old.params[-1] == 0.0 and np.all(old.params[:-1] == 1.0)
    assert old.give == 0.0  # the missing trailing parameter: the scripted behaviour
    with pytest.raises(ValueError, match=f"expected {CatcherPolicy.n_params} parameters"):
        CatcherPolicy(env, np.ones(CatcherPolicy.n_params + 1))


def test_mcnemars_exact_test_and_the_sign_test_count_the_discordant_episodes():
    from ballthrow.envs.evaluate import mcnemar, paired, sign_test

    # 1 episode only A caught, 9 only B, 5 both, 5 neither: p = 2 (C(10,0) + C(10,1)) / 2^10
    a = [True] * 1 + [False] * 9 + [True] * 5 + [False] * 5
    b = [False] * 1 + [True] * 9 + [True] * 5 + [False] * 5
    m = mcnemar(a, b)
    assert (m["a_only"], m["b_only"]) == (1, 9) and m["p"] == 22 / 1024
    assert mcnemar(b, a)["p"] == m["p"]
    assert mcnemar([True, False], [False, True])["p"] == 1.0 and mcnemar([True], [True])["p"] == 1.0
    assert mcnemar([False] * 5, [True] * 5)["p"] == 2 / 32  # five of five the same way
    s = sign_test([1.0, 2.0, 3.0, 0.5, 0.5], [2.0, 2.5, 3.0, 0.4, 0.9])
    assert (s["better"], s["worse"], s["ties"]) == (3, 1, 1) and s["p"] == 2 * 5 / 16
    rows = lambda xs: [{"episode": i, "caught": x} for i, x in enumerate(xs)]  # noqa: E731
    pr = paired(rows(a), rows(b), lambda r: r["caught"])
    assert pr["a"]["k"] == 6 and pr["b"]["k"] == 14 and pr["mcnemar"] == m
    with pytest.raises(ValueError, match="same episodes"):
        paired(rows(a), rows(b)[1:], lambda r: r["caught"])


def test_evaluate_writes_each_episodes_row_and_plays_a_later_piece_of_the_same_seed(tmp_path, capsys):
    whole, piece = tmp_path / "whole.json", tmp_path / "piece.json"
    assert run("evaluate", ["keeper", "-n", "3", "--seed", "4", "--workers", "1", "--rows", str(whole), "--json"]) == 0
    assert run("evaluate", ["keeper", "-n", "2", "--first", "1", "--seed", "4", "--workers", "1", "--rows", str(piece)]) == 0
    capsys.readouterr()
    a, b = json.loads(whole.read_text()), json.loads(piece.read_text())
    assert [r["episode"] for r in a["rows"]] == [0, 1, 2] and [r["episode"] for r in b["rows"]] == [1, 2]
    assert b["rows"] == a["rows"][1:]  # the same kicks, the same outcomes
    assert a["summary"]["not_scored"]["k"] == sum(not r["scored"] for r in a["rows"])
    with pytest.raises(InputError, match="--first: -1 is outside"):
        run("evaluate", ["keeper", "-n", "1", "--first", "-1"])


def test_the_catchers_grid_tries_settle_and_give_with_the_scripted_point_first():
    from ballthrow.envs.policies import CatcherPolicy
    from ballthrow.envs.train import grid_points

    points = grid_points(CatcherPolicy)
    assert len(points) == 12 and np.all(points[0] == 0.0)  # 4 settle times x 3 gives; the first is the scripted policy
    s, g = CatcherPolicy.NAMES.index("settle"), CatcherPolicy.NAMES.index("give")
    others = np.delete(np.array(points), [s, g], axis=1)
    assert np.all(others == 0.0)
    ms = sorted({round(p[s] * CatcherPolicy.SCALE[s] * 1000, 6) for p in points})
    assert ms == [0.0, 20.0, 40.0, 60.0]  # ms
    assert sorted({p[g] * CatcherPolicy.SCALE[g] for p in points}) == [0.0, 0.5, 1.0]


def test_training_with_a_grid_starts_cma_es_at_the_grids_best_point(monkeypatch):
    from ballthrow.envs.train import train

    # the keeper's episodes are cheap: give it a two-point grid over its read time for this test
    monkeypatch.setattr(KeeperPolicy, "GRID", {"read_time": (0.0, -1.0)})
    r = train("keeper", 2 * 2 + 2 * 1, seed=5, popsize=2, batch=1, workers=1, grid_batch=2)
    assert r["grid_episodes"] == 4 and r["episodes"] == 6 and len(r["grid"]) == 2
    best = max(range(2), key=lambda i: (r["grid"][i]["fitness"], -i))
    assert r["start"][0] == r["grid"][best]["read_time"] and r["start"][1:] == [0.0] * 4
    assert r["sigma0"] == 0.25 and r["method"].startswith("grid over read_time (2 points x the same 2 episodes)")
    assert list(r["curve"]["episodes"]) == [4, 6]
    assert r["curve"]["scripted_reward"][0] == r["grid"][0]["reward"]  # the grid's first point is the scripted policy
