"""The Gymnasium environments' speed, each figure a ratio against a baseline of the same run.

    python benchmarks/envs.py            # about 2-4 minutes on 2 cores
    python benchmarks/envs.py --quick

1. Env steps per second on one core, for each env, with the scripted policy's actions (recorded
   first, then replayed open-loop, so the policy's own thinking is not in the figure; the replay
   is the same episode, same seed).
2. The env layer's cost: the time of an env step against the time spent inside the ``mj_step``
   calls it contains (every step and sub-step, the force law's callback included), measured in
   the same episodes (target: env / its mj_steps <= 1.30); and against the same episode (seed,
   actions) stepped by the project's stepper alone with the same action controller (no
   observation, no checks): what the Gymnasium layer itself adds.
3. Vector speed-up: env steps per second of ``gymnasium.vector.AsyncVectorEnv`` with 2 envs (2
   processes) against ``SyncVectorEnv`` with 2 envs (one process), zero actions, autoreset.
"""

from __future__ import annotations

import argparse
import os
import time

os.environ.setdefault("MUJOCO_GL", "egl")

import gymnasium as gym  # noqa: E402
import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from common import load, table  # noqa: E402 - benchmarks/common.py, beside this script

from ballthrow.envs.evaluate import env_class  # noqa: E402
from ballthrow.envs.policies import POLICIES  # noqa: E402
from ballthrow.physics.control import controller_rngs  # noqa: E402
from ballthrow.physics.laws import law_for  # noqa: E402
from ballthrow.physics.random import rng_for, sample_seed  # noqa: E402
from ballthrow.physics.stepper import Stepper  # noqa: E402

KINDS = ("catch", "bat", "keeper")


def recorded(env, kind: str, ss) -> list:  # noqa: ANN001
    """The scripted policy's actions over one episode."""
    policy = POLICIES[kind](env)
    obs, _ = env.reset(options={"episode_seed": ss})
    policy.reset()
    actions = []
    while True:
        a = policy(obs)
        actions.append(a)
        obs, _, term, trunc, _ = env.step(a)
        if term or trunc:
            return actions


class Clock:
    """Wraps ``mujoco.mj_step`` (the stepper's every step and sub-step goes through it) to add up
    the time spent inside it: MuJoCo's step, the force law's passive callback included."""

    def __init__(self) -> None:
        self.inside, self.calls, self._step = 0.0, 0, mujoco.mj_step

    def __enter__(self) -> Clock:
        step, clock = self._step, time.perf_counter

        def timed(model, data):  # noqa: ANN001, ANN202
            t0 = clock()
            step(model, data)
            self.inside += clock() - t0
            self.calls += 1

        mujoco.mj_step = timed
        return self

    def __exit__(self, *exc: object) -> None:
        mujoco.mj_step = self._step


def through_env(env, ss, actions) -> tuple[float, float, int]:  # noqa: ANN001
    env.reset(options={"episode_seed": ss})
    with Clock() as clock:
        t0 = time.perf_counter()
        for a in actions:
            env.step(a)
        elapsed = time.perf_counter() - t0
    return elapsed, clock.inside, clock.calls


def through_stepper(env, ss, actions) -> tuple[float, float, int]:  # noqa: ANN001
    """The same episode by the stepper alone: the same pitch and controller (drawn as the env's
    reset draws them), then Stepper.step with each action set directly: no observation, no checks."""
    rng = rng_for(ss)
    p = env._episode_pitch(rng)
    controller = env._controller(controller_rngs(rng, 1, env.scene.streams)[0])
    st = Stepper(env.scene, p, law_for(p), rng, env.judges, [controller])
    with st.forces, Clock() as clock:
        st.start()
        t0 = time.perf_counter()
        stopped = False
        for a in actions:
            controller.action = a
            if stopped := st.step():
                break
        while not stopped and st.k < st.n:  # as the env does: a batted ball flies on by itself, the swing braking
            controller.action = np.zeros_like(actions[-1])
            stopped = st.step()
        elapsed = time.perf_counter() - t0
    return elapsed, clock.inside, clock.calls


def bench_layer(quick: bool) -> None:
    rows = []
    for kind in KINDS:
        env = env_class(kind)()
        t_env = t_st = t_mj = 0.0
        steps = mj = 0
        for i in range(1 if quick else 3):
            ss = sample_seed(1, i)
            actions = recorded(env, kind, ss)
            e = min((through_env(env, ss, actions) for _ in range(2)), key=lambda r: r[0])
            s = min((through_stepper(env, ss, actions) for _ in range(2)), key=lambda r: r[0])
            t_env, t_st, t_mj = t_env + e[0], t_st + s[0], t_mj + e[1]
            steps, mj = steps + len(actions), mj + e[2]
        rows.append((kind, steps, mj, f"{steps / t_env:,.0f}", f"{1e6 * t_env / steps:.0f}", f"{1e6 * t_mj / steps:.0f}",
                     f"{t_env / t_mj:.2f}", f"{t_env / t_st:.2f}"))  # fmt: skip
        env.close()
    table(f"Env step cost, one core (scripted actions replayed; best of 2; load {load()})",
          ("env", "env steps", "mj_steps in them", "env steps/s", "µs per env step", "µs of it in mj_step",
           "env / its mj_steps (target <= 1.30)", "env / stepper alone"), rows)  # fmt: skip


def bench_vector(quick: bool) -> None:
    rows = []
    n = 600 if quick else 2000
    for kind in ("catch", "keeper"):
        cls = env_class(kind)
        rates = {}
        for name, vec in (("sync", gym.vector.SyncVectorEnv), ("async", gym.vector.AsyncVectorEnv)):
            envs = vec([cls for _ in range(2)])
            envs.reset(seed=[1, 2])
            zero = np.zeros(envs.action_space.shape, dtype=envs.action_space.dtype)
            for _ in range(50):
                envs.step(zero)
            t0 = time.perf_counter()
            for _ in range(n):
                envs.step(zero)
            rates[name] = 2 * n / (time.perf_counter() - t0)
            envs.close()
        rows.append((kind, f"{rates['sync']:,.0f}", f"{rates['async']:,.0f}", f"{rates['async'] / rates['sync']:.2f}"))
    table(f"Vector envs, 2 envs, zero actions (env steps/s in all; load {load()})",
          ("env", "SyncVectorEnv (1 process)", "AsyncVectorEnv (2 processes)", "speed-up"), rows)  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--only", nargs="*", default=["layer", "vector"])
    args = ap.parse_args()
    if "layer" in args.only:
        bench_layer(args.quick)
    if "vector" in args.only:
        bench_vector(args.quick)


if __name__ == "__main__":
    main()
