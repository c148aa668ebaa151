"""Training a policy in-repo: CMA-ES (the ``cma`` package) over a trainable policy's few parameters
(:mod:`.policies`), started at the scripted policy (all parameters zero).

Each generation draws ``popsize`` candidates; every candidate plays the same ``batch`` episodes
(common random numbers: the generation's own episodes of the seed, fresh each generation, so the
policy cannot learn a fixed set of pitches), and CMA-ES ranks them by their mean fitness. CMA-ES's
mean and the scripted policy play the same episodes too (not counted in ``episodes``): the
learning curve compares them episode for episode. The
fitness is the env's reward, plus for the catcher a small term for how close the pocket was
(0.2 x (1 - miss / 11 cm)) so that near misses rank above wide ones. Training stops when
``episodes`` have been played; the policy kept is CMA-ES's mean at the end (its best estimate,
not the luckiest candidate). The file (``.npz``) holds the parameters, their names, the env and
its arguments, the seed, the wall time and the learning curve; :func:`plot_curve` draws it."""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import InputError
from ..outputs import atomic_path, check_writable
from ..workers import process_pool
from .evaluate import many
from .policies import POLICIES

FORMAT = 1
CATCH_SHAPING, POCKET = 0.2, 0.11  # m: the pocket's half-opening


def fitness(kind: str, row: dict[str, Any]) -> float:
    if kind == "catch" and not row["caught"] and row.get("miss_distance") is not None:
        return row["reward"] + CATCH_SHAPING * max(0.0, 1.0 - row["miss_distance"] / POCKET)
    return row["reward"]


def train(kind: str, episodes_total: int, seed: int, env_kwargs: dict[str, Any] | None = None, popsize: int = 8,
          batch: int = 8, sigma0: float = 0.5, workers: int | None = None,
          log: Callable[[str], None] | None = None) -> dict[str, Any]:  # fmt: skip
    """CMA-ES for ``episodes_total`` episodes; returns what :func:`save` writes."""
    import cma  # reason: the optional 'rl' extra, only when training

    policy = POLICIES[kind]
    per_gen = popsize * batch
    generations = episodes_total // per_gen
    if generations < 1:
        raise InputError(f"--episodes: {episodes_total} is fewer than one generation ({popsize} candidates x {batch} episodes = {per_gen})")
    es = cma.CMAEvolutionStrategy(np.zeros(policy.n_params), sigma0,
                                  {"popsize": popsize, "seed": seed + 1, "verbose": -9, "CMA_diagonal": False})  # fmt: skip
    workers = workers or os.cpu_count() or 1
    pool = process_pool(workers) if workers > 1 else None  # one pool: each worker keeps its env compiled
    try:
        return _generations(kind, es, generations, batch, per_gen, seed, env_kwargs, pool, policy, popsize, sigma0, log)
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)


def _generations(kind, es, generations, batch, per_gen, seed, env_kwargs, pool, policy, popsize, sigma0, log):  # noqa: ANN001, ANN202
    t0 = time.perf_counter()
    curve: dict[str, list[float]] = {"episodes": [], "mean_reward": [], "best_reward": [], "mean_fitness": [],
                                     "policy_reward": [], "scripted_reward": []}  # fmt: skip
    for g in range(generations):
        xs = es.ask()
        start = g * batch
        # the candidates, then CMA-ES's mean and the scripted policy on the same episodes (the curve's reference)
        runs = many(kind, [*xs, es.mean.copy(), np.zeros(policy.n_params)], batch, seed, env_kwargs, start=start,
                    executor=pool, workers=1 if pool is None else None)  # fmt: skip
        rewards = [float(np.mean([r["reward"] for r in rows])) for rows in runs]
        scores = [float(np.mean([fitness(kind, r) for r in rows])) for rows in runs]
        es.tell(xs, [-s for s in scores[:popsize]])
        done = (g + 1) * per_gen
        curve["episodes"].append(done)
        curve["mean_reward"].append(float(np.mean(rewards[:popsize])))
        curve["best_reward"].append(float(np.max(rewards[:popsize])))
        curve["mean_fitness"].append(float(np.mean(scores[:popsize])))
        curve["policy_reward"].append(rewards[popsize])
        curve["scripted_reward"].append(rewards[popsize + 1])
        if log:
            log(f"generation {g + 1}/{generations}: {done} episodes, candidates {np.mean(rewards[:popsize]):.3f} "
                f"(best {np.max(rewards[:popsize]):.3f}), CMA-ES mean {rewards[popsize]:.3f}, scripted {rewards[popsize + 1]:.3f} "
                f"on the same {batch} episodes; sigma {es.sigma:.3f}, {time.perf_counter() - t0:.0f} s")  # fmt: skip
    return {
        "format": FORMAT, "kind": kind, "params": np.asarray(es.mean, dtype=float), "names": list(policy.NAMES),
        "env_kwargs": env_kwargs or {}, "seed": seed, "episodes": generations * per_gen, "popsize": popsize, "batch": batch,
        "sigma0": sigma0, "wall_time_s": time.perf_counter() - t0, "curve": curve,
    }  # fmt: skip


def save(result: dict[str, Any], out: str | Path) -> Path:
    """Write the trained policy (atomically: a failed write leaves nothing)."""
    meta = {k: v for k, v in result.items() if k not in ("params", "curve")}
    with atomic_path(out) as tmp, open(tmp, "wb") as f:
        np.savez(f, params=result["params"], meta=np.array(json.dumps(meta)),
                 **{f"curve_{k}": np.asarray(v, dtype=float) for k, v in result["curve"].items()})  # fmt: skip
    return Path(out)


def load(path: str | Path, kind: str | None = None) -> dict[str, Any]:
    """A trained policy file, checked: what :func:`train` returned (the curve as arrays)."""
    p = Path(path)
    if not p.is_file():
        raise InputError(f"policy file: {str(p)!r} does not exist")
    try:
        with np.load(p, allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            params = np.asarray(z["params"], dtype=float)
            curve = {k[len("curve_"):]: z[k].copy() for k in z.files if k.startswith("curve_")}
    except (OSError, ValueError, KeyError, json.JSONDecodeError) as e:
        raise InputError(f"policy file: {str(p)!r} is not a ballthrow policy ({e.__class__.__name__}: {str(e)[:80]})") from None
    if meta.get("format") != FORMAT or meta.get("kind") not in POLICIES:
        raise InputError(f"policy file: {str(p)!r} is not a ballthrow policy of format {FORMAT}")
    if kind is not None and meta["kind"] != kind:
        raise InputError(f"policy file: {str(p)!r} is a {meta['kind']!r} policy, not {kind!r}")
    n = POLICIES[meta["kind"]].n_params
    if params.ndim != 1 or not 1 <= len(params) <= n or not np.all(np.isfinite(params)):
        raise InputError(f"policy file: {str(p)!r} has parameters of shape {params.shape}; a {meta['kind']} policy has {n} finite ones")
    return {**meta, "params": params, "curve": curve}


def plot_curve(result: dict[str, Any], path: str | Path, title: str | None = None) -> Path:
    """The learning curve: per generation, the reward of CMA-ES's mean, of the candidates, and of
    the scripted policy on the same episodes (each generation plays fresh ones), by episodes played."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    check_writable(path)
    c = result["curve"]
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=110)
    if "policy_reward" in c:
        ax.plot(c["episodes"], c["policy_reward"], marker="o", label="CMA-ES mean (the policy)")
    ax.plot(c["episodes"], c["mean_reward"], marker=".", ls="--", label="candidates' mean")
    if "scripted_reward" in c:
        ax.plot(c["episodes"], c["scripted_reward"], marker="s", ls=":", color="gray", label="scripted, same episodes")
    ax.set_xlabel("training episodes")
    ax.set_ylabel("mean reward per episode")
    mins = result["wall_time_s"] / 60
    ax.set_title(title or f"{result['kind']}: CMA-ES, seed {result['seed']}, {result['episodes']} episodes, {mins:.1f} min")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    return Path(path)
