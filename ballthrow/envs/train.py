"""Training a policy in-repo: CMA-ES (the ``cma`` package) over a trainable policy's few parameters
(:mod:`.policies`), started at the scripted policy (all parameters zero), or, for a policy with a
coarse grid (:attr:`~.policies.Policy.GRID`: the catcher's settle and give), at the grid's best point.

The grid stage (when there is one): every grid point, the scripted policy among them, plays the
seed's first ``grid_batch`` episodes (the same ones: common random numbers); the point of the best
mean fitness (a tie: the earlier point, the scripted one first) is where CMA-ES starts, with a
smaller first step (:data:`SIGMA_AFTER_GRID`).

Then each generation draws ``popsize`` candidates; every candidate plays the same ``batch`` episodes
(common random numbers: the generation's own episodes of the seed, after the grid's, fresh each
generation, so the policy cannot learn a fixed set of pitches), and CMA-ES ranks them by their mean
fitness. CMA-ES's mean and the scripted policy play the same episodes too (not counted in
``episodes``): the learning curve compares them episode for episode. The
fitness is the env's reward, plus for the catcher a small term for how close the pocket was
(0.2 x (1 - miss / 11 cm)) so that near misses rank above wide ones. Training stops when
``episodes`` have been played (the grid's included); the policy kept is CMA-ES's mean at the end (its best estimate,
not the luckiest candidate). The file (``.npz``) holds the parameters, their names, the env and
its arguments, the seed, the method, the grid's scores, the wall time and the learning curve;
:func:`plot_curve` draws it."""

from __future__ import annotations

import itertools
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
SIGMA0, SIGMA_AFTER_GRID = 0.5, 0.25  # CMA-ES's first step (parameter units): from zero; from a grid's point
GRID_BATCH = 48  # episodes per grid point, when the policy has a grid
CATCH_SHAPING, POCKET = 0.2, 0.11  # m: the pocket's half-opening


def fitness(kind: str, row: dict[str, Any]) -> float:
    if kind == "catch" and not row["caught"] and row.get("miss_distance") is not None:
        return row["reward"] + CATCH_SHAPING * max(0.0, 1.0 - row["miss_distance"] / POCKET)
    return row["reward"]


def grid_points(policy: type) -> list[np.ndarray]:
    """The policy's coarse grid (:attr:`Policy.GRID`) as parameter vectors, the rest zero; the first
    point is the scripted policy (every grid starts at 0)."""
    names = list(policy.GRID)
    points = []
    for values in itertools.product(*(policy.GRID[n] for n in names)):
        x = np.zeros(policy.n_params)
        for n, v in zip(names, values, strict=True):
            x[policy.NAMES.index(n)] = v
        points.append(x)
    return points


def train(kind: str, episodes_total: int, seed: int, env_kwargs: dict[str, Any] | None = None, popsize: int = 8,
          batch: int = 8, sigma0: float | None = None, workers: int | None = None,
          log: Callable[[str], None] | None = None, grid_batch: int | None = None) -> dict[str, Any]:  # fmt: skip
    """The grid stage (when the policy has a grid and ``grid_batch`` > 0; None: :data:`GRID_BATCH`),
    then CMA-ES from its best point, ``episodes_total`` episodes in all; returns what :func:`save` writes."""
    import cma  # reason: the optional 'rl' extra, only when training

    policy = POLICIES[kind]
    points = grid_points(policy) if policy.GRID else []
    grid_batch = (GRID_BATCH if grid_batch is None else grid_batch) if points else 0
    if grid_batch < 0:
        raise InputError(f"--grid-batch: must be 0 (no grid) or more, got {grid_batch}")
    if not grid_batch:
        points = []
    grid_episodes = len(points) * grid_batch
    per_gen = popsize * batch
    generations = (episodes_total - grid_episodes) // per_gen
    if generations < 1:
        grid = f" after the grid's {len(points)} points x {grid_batch} episodes = {grid_episodes}" if points else ""
        raise InputError(f"--episodes: {episodes_total} leaves fewer than one generation ({popsize} candidates x {batch} episodes = {per_gen}){grid}")
    if sigma0 is None:
        sigma0 = SIGMA_AFTER_GRID if points else SIGMA0
    workers = workers or os.cpu_count() or 1
    pool = process_pool(workers) if workers > 1 else None  # one pool: each worker keeps its env compiled
    t0 = time.perf_counter()
    curve: dict[str, list[float]] = {"episodes": [], "mean_reward": [], "best_reward": [], "mean_fitness": [],
                                     "policy_reward": [], "scripted_reward": []}  # fmt: skip
    try:
        x0, grid = np.zeros(policy.n_params), []
        if points:
            x0, grid = _grid(kind, policy, points, grid_batch, seed, env_kwargs, pool, curve, t0, log)
        es = cma.CMAEvolutionStrategy(x0, sigma0, {"popsize": popsize, "seed": seed + 1, "verbose": -9, "CMA_diagonal": False})
        _generations(kind, es, generations, batch, grid_batch, grid_episodes, seed, env_kwargs, pool, policy, popsize, curve, t0, log)
    finally:
        if pool is not None:
            pool.shutdown(cancel_futures=True)
    method = "CMA-ES from the scripted policy" if not points else (
        f"grid over {' x '.join(policy.GRID)} ({len(points)} points x the same {grid_batch} episodes), then CMA-ES from its best point")
    return {
        "format": FORMAT, "kind": kind, "params": np.asarray(es.mean, dtype=float), "names": list(policy.NAMES),
        "env_kwargs": env_kwargs or {}, "seed": seed, "episodes": grid_episodes + generations * per_gen, "popsize": popsize,
        "batch": batch, "sigma0": sigma0, "wall_time_s": time.perf_counter() - t0, "curve": curve, "method": method,
        "grid_batch": grid_batch, "grid_episodes": grid_episodes, "grid": grid, "start": x0.tolist(),
    }  # fmt: skip


def _grid(kind, policy, points, grid_batch, seed, env_kwargs, pool, curve, t0, log):  # noqa: ANN001, ANN202
    """Every grid point on the seed's first ``grid_batch`` episodes; the best by mean fitness (ties:
    the earlier point, so the scripted one wins a tie)."""
    runs = many(kind, points, grid_batch, seed, env_kwargs, executor=pool, workers=1 if pool is None else None)
    rewards = [float(np.mean([r["reward"] for r in rows])) for rows in runs]
    scores = [float(np.mean([fitness(kind, r) for r in rows])) for rows in runs]
    best = int(np.argmax(scores))
    curve["episodes"].append(len(points) * grid_batch)
    curve["mean_reward"].append(float(np.mean(rewards)))
    curve["best_reward"].append(float(np.max(rewards)))
    curve["mean_fitness"].append(float(np.mean(scores)))
    curve["policy_reward"].append(rewards[best])
    curve["scripted_reward"].append(rewards[0])
    names = list(policy.GRID)
    grid = [{**{n: float(x[policy.NAMES.index(n)]) for n in names}, "reward": r, "fitness": f}
            for x, r, f in zip(points, rewards, scores, strict=True)]  # fmt: skip
    if log:
        for g in grid:
            log("grid " + ", ".join(f"{n} {g[n]:.3f}" for n in names) + f": reward {g['reward']:.3f}, fitness {g['fitness']:.3f}")
        log(f"grid: best {', '.join(f'{n} {grid[best][n]:.3f}' for n in names)} ({rewards[best]:.3f} against the scripted "
            f"{rewards[0]:.3f} on the same {grid_batch} episodes), {time.perf_counter() - t0:.0f} s")  # fmt: skip
    return points[best].copy(), grid


def _generations(kind, es, generations, batch, first, done0, seed, env_kwargs, pool, policy, popsize, curve, t0, log):  # noqa: ANN001, ANN202
    per_gen = popsize * batch
    for g in range(generations):
        xs = es.ask()
        start = first + g * batch
        # the candidates, then CMA-ES's mean and the scripted policy on the same episodes (the curve's reference)
        runs = many(kind, [*xs, es.mean.copy(), np.zeros(policy.n_params)], batch, seed, env_kwargs, start=start,
                    executor=pool, workers=1 if pool is None else None)  # fmt: skip
        rewards = [float(np.mean([r["reward"] for r in rows])) for rows in runs]
        scores = [float(np.mean([fitness(kind, r) for r in rows])) for rows in runs]
        es.tell(xs, [-s for s in scores[:popsize]])
        done = done0 + (g + 1) * per_gen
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
    if result.get("grid_episodes"):
        ge = result["grid_episodes"]
        ax.axvspan(0, ge, color="tab:green", alpha=0.08, label=f"grid stage ({len(result['grid'])} points)")
    if "policy_reward" in c:
        ax.plot(c["episodes"], c["policy_reward"], marker="o", label="the policy (grid's best, then CMA-ES mean)"
                if result.get("grid_episodes") else "CMA-ES mean (the policy)")  # fmt: skip
    ax.plot(c["episodes"], c["mean_reward"], marker=".", ls="--", label="candidates' mean")
    if "scripted_reward" in c:
        ax.plot(c["episodes"], c["scripted_reward"], marker="s", ls=":", color="gray", label="scripted, same episodes")
    ax.set_xlabel("training episodes")
    ax.set_ylabel("mean reward per episode")
    mins = result["wall_time_s"] / 60
    how = "grid, then CMA-ES" if result.get("grid_episodes") else "CMA-ES"
    ax.set_title(title or f"{result['kind']}: {how}, seed {result['seed']}, {result['episodes']} episodes, {mins:.1f} min")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    return Path(path)
