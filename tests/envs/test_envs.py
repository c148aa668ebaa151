"""The Gymnasium environments: the API contract (check_env), seeding, vector envs, bad input, and
that the scripted controllers played as observation-only policies through an env give exactly the
runs ``simulate`` gives them (so an episode is the project's own pitch, ruled by its own judges)."""

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import ballthrow.envs  # noqa: F401 - registers the ids
from ballthrow.envs.bat import BatEnv
from ballthrow.envs.catch import CatchEnv
from ballthrow.envs.keeper import KeeperEnv
from ballthrow.envs.policies import BatterPolicy, CatcherPolicy, KeeperPolicy
from ballthrow.errors import InputError, UnknownNameError
from ballthrow.judges import judge
from ballthrow.physics.random import rng_for, sample_seed, scattered
from ballthrow.physics.simulate import simulate

IDS = ("ballthrow/Catch-v0", "ballthrow/Bat-v0", "ballthrow/Keeper-v0")


def play(env, policy, ss):
    obs, _ = env.reset(options={"episode_seed": ss})
    policy.reset()
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        if terminated or truncated:
            return reward, info, terminated


@pytest.fixture(scope="module")
def catch_env():
    return CatchEnv("four-seam", "normal")


@pytest.mark.parametrize("env_id", IDS)
def test_each_env_passes_gymnasiums_env_checker_without_a_warning(env_id):
    env = gym.make(env_id)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a warning (e.g. infinite observation bounds) fails the test
        check_env(env.unwrapped, skip_render_check=True)
    env.close()
    box = env.observation_space
    assert np.all(np.isfinite(box.low)) and np.all(np.isfinite(box.high)) and np.all(box.low < box.high)


POLICY = {"ballthrow/Catch-v0": CatcherPolicy, "ballthrow/Bat-v0": BatterPolicy, "ballthrow/Keeper-v0": KeeperPolicy}


@pytest.mark.parametrize("env_id", IDS)
def test_scripted_and_random_episodes_stay_inside_the_observation_bounds(env_id):
    env = gym.make(env_id).unwrapped
    box = env.observation_space
    policy = POLICY[env_id](env)
    env.action_space.seed(5)
    for mode in ("scripted", "random"):
        obs, _ = env.reset(seed=5)
        policy.reset()
        steps = 0
        while True:
            assert box.contains(obs), f"{mode} step {steps}: outside at {np.nonzero((obs < box.low) | (obs > box.high))[0]}"
            obs, _, terminated, truncated, _ = env.step(policy(obs) if mode == "scripted" else env.action_space.sample())
            steps += 1
            if terminated or truncated:
                assert box.contains(obs)
                break
    # the bounds are the robot's own: the joints' ranges and top speeds, not just "large"
    if env_id == "ballthrow/Catch-v0":
        vmax = env.robot_info["vmax"]
        assert np.allclose(box.high[4:7], 3.0 * vmax) and np.all(box.high[1:4] - box.low[1:4] < 3.0)
    env.close()


def test_the_module_form_of_the_id_imports_the_envs_itself():
    env = gym.make("ballthrow.envs:ballthrow/Keeper-v0")
    assert isinstance(env.unwrapped, KeeperEnv)
    env.close()


def test_the_scripted_catcher_as_a_policy_is_exactly_the_scripted_controller(catch_env):
    # the same seed through the env (observations in, velocity targets out) and through simulate()
    # (the catcher's own controller): the same path, the same ruling
    ss = sample_seed(3, 0)
    reward, info, terminated = play(catch_env, CatcherPolicy(catch_env), ss)
    rng = rng_for(ss)
    ref = simulate(scattered(catch_env.pitch, rng), rng=rng)
    got = catch_env.trajectory
    assert terminated and len(got) == len(ref)
    assert np.abs(got.position - ref.position).max() < 1e-9
    verdict = judge(ref)["catch"]
    assert info["reason"] == verdict.reason and reward == float(verdict.caught)
    assert info["miss_distance"] == pytest.approx(verdict.miss_distance, abs=1e-9)


def test_the_scripted_batter_as_a_policy_is_exactly_the_scripted_swing():
    env = BatEnv("four-seam", "calm")
    ss = sample_seed(4, 1)
    reward, info, _ = play(env, BatterPolicy(env), ss)
    rng = rng_for(ss)
    ref = judge(simulate(scattered(env.pitch, rng), rng=rng))["batting"].as_dict()
    assert info["contact"] and ref["contact"]
    assert info["exit_speed_mph"] == pytest.approx(ref["exit_speed_mph"], abs=1e-6)
    assert info["launch_angle_deg"] == pytest.approx(ref["launch_angle_deg"], abs=1e-6)
    assert info["result"] == ref["result"]
    assert reward == pytest.approx(ref["exit_speed_mph"] / 100 + 0.5 * (8 <= ref["launch_angle_deg"] <= 32)
                                   + 1.0 * (ref["result"] == "home_run"), abs=1e-6)  # fmt: skip


def run_fixed(env, seed, steps, action):
    obs, _ = env.reset(seed=seed)
    out = [obs.tobytes()]
    for _ in range(steps):
        obs, r, term, trunc, _ = env.step(action)
        out.append(obs.tobytes())
        if term or trunc:
            break
    return out


def test_reset_with_a_seed_gives_the_same_episode_bytes(catch_env):
    a = run_fixed(catch_env, 11, 200, np.array([0.2, -0.1, 0.0]))
    b = run_fixed(catch_env, 11, 200, np.array([0.2, -0.1, 0.0]))
    c = run_fixed(catch_env, 12, 200, np.array([0.2, -0.1, 0.0]))
    assert a == b
    assert a != c  # another seed: another pitch, other tracker noise


def test_the_observation_holds_no_true_ball_state(catch_env):
    # the tracker's samples are noisy and late: none equals the ball's true position at any state
    obs, _ = catch_env.reset(seed=5)
    for _ in range(150):
        obs, *_ = catch_env.step(np.zeros(3))
    n = int(obs[10])
    assert n > 10
    rows = obs[11:].reshape(-1, 4)[:n]
    t_now = obs[0]
    assert rows[0, 0] >= catch_env.pitch.robots.tracker_latency - 1e-9  # the newest sample is at least the latency old
    truth = catch_env._stepper.rec.state[: catch_env._stepper.rec.k + 1, :3]
    d = np.min(np.linalg.norm(truth[None, :, :] - rows[:, None, 1:], axis=2), axis=1)
    assert np.all(d > 1e-6) and np.median(d) > 1e-3  # 5 mm per coordinate: samples sit millimetres off the path
    assert t_now == pytest.approx(0.150)


@pytest.mark.parametrize("vector_cls", [gym.vector.SyncVectorEnv, gym.vector.AsyncVectorEnv])
def test_vector_envs_step_the_same_episodes_as_single_ones(vector_cls):
    envs = vector_cls([lambda: KeeperEnv() for _ in range(2)])
    try:
        obs, _ = envs.reset(seed=[7, 8])
        got = [obs]
        for k in range(120):
            obs, reward, term, trunc, info = envs.step(np.array([0, 1 + k % 9 if k == 100 else 0]))
            got.append(obs)
    finally:
        envs.close()
    single = KeeperEnv()
    for i, seed in enumerate((7, 8)):
        o, _ = single.reset(seed=seed)
        assert np.array_equal(o, got[0][i])
        for k in range(120):
            o, *_ = single.step(1 + k % 9 if (k == 100 and i == 1) else 0)
            assert np.array_equal(o, got[k + 1][i])


def test_bad_arguments_say_what_is_allowed(catch_env):
    with pytest.raises(UnknownNameError, match="four-seam"):
        CatchEnv("no-such-pitch")
    with pytest.raises(UnknownNameError, match="difficulty 'brutal'.*calm, normal, pitch, windy"):
        CatchEnv("four-seam", "brutal")
    with pytest.raises(InputError, match="penalty scene"):
        KeeperEnv("four-seam")
    with pytest.raises(InputError, match="tracker_latency"):
        CatchEnv("four-seam", tracker_latency=-0.1)
    catch_env.reset(seed=1)
    with pytest.raises(InputError, match=r"expected shape \(3,\) \(x, z, y\), got shape \(2,\)"):
        catch_env.step([0.0, 0.0])
    with pytest.raises(InputError, match=r"z=1\.5 outside -1 \.\. 1"):
        catch_env.step([0.0, 1.5, 0.0])
    with pytest.raises(InputError, match="not finite"):
        catch_env.step([np.nan, 0.0, 0.0])
    with pytest.raises(InputError, match="unknown .*allowed: episode_seed"):
        catch_env.reset(options={"pitch": "x"})
    keeper = KeeperEnv()
    keeper.reset(seed=1)
    with pytest.raises(InputError, match=r"0 \(wait\) or 1 \.\. 9 \(dive toward 1 top-left"):
        keeper.step(10)
    with pytest.raises(InputError, match="not allowed"):
        keeper.step(1.5)


def test_a_finished_episode_asks_for_reset():
    env = KeeperEnv()
    env.reset(seed=2)
    done = False
    while not done:
        _, _, term, trunc, info = env.step(0)
        done = term or trunc
    assert info["outcome"] in ("goal", "saved", "post", "crossbar", "wide", "over", "short")
    with pytest.raises(InputError, match="call reset"):
        env.step(0)


def test_the_scripted_keeper_dives_where_the_kick_is_heading():
    # a kick at the middle-left panel, no scatter, no spin: the reading keeper reads it and dives there
    env = KeeperEnv(tracker_noise=0.0)
    policy = KeeperPolicy(env)
    seen = {}
    for i in range(6):
        _, info, _ = play(env, policy, sample_seed(21, i))
        plan = env.trajectory.controls["keeper"]["plan"]
        x, z = info["aim_x"], info["aim_z"]
        seen[i] = (plan, x, z)
        # the dive is toward the side the kick was aimed at (the kick curls, but not across the goal)
        if abs(x) > 1.6:
            assert plan.endswith("left" if x > 0 else "right"), seen[i]


def test_render_gives_frames_from_the_render_pipeline():
    env = gym.make("ballthrow/Keeper-v0", render_mode="rgb_array")
    env.reset(seed=3)
    for _ in range(50):
        env.step(0)
    frame = env.render()
    env.close()
    assert frame.shape == (480, 640, 3) and frame.dtype == np.uint8
    assert frame.std() > 5  # a scene, not a blank frame
