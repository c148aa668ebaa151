"""Running a policy over many seeded episodes, and what the episodes come to.

Episode i of a run seeded ``seed`` plays ``SeedSequence(seed, spawn_key=(i,))`` (the i-th sample
of the seed, as ``ballthrow catch`` draws its pitches), so two policies evaluated with the same
seed meet the same pitches, swings' pitches or kicks, on any number of worker processes."""

from __future__ import annotations

import functools
import importlib
import json
import math
import os
from collections import Counter
from collections.abc import Callable, Sequence
from concurrent.futures import Executor
from typing import Any

import numpy as np

from ..ensemble.stats import wilson_interval
from ..errors import InputError, UnknownNameError
from ..physics.random import sample_seed
from ..workers import process_pool
from . import IDS
from .policies import POLICIES, Policy

KINDS = ("catch", "bat", "keeper")
CHUNK = 4  # episodes per task


def env_class(kind: str):  # noqa: ANN201 - a BallEnv subclass
    """The env class of ``kind`` (its module imported only when asked for: each compiles a scene)."""
    if kind not in KINDS:
        raise UnknownNameError("env", kind, KINDS)
    module, _, name = IDS[kind][1].partition(":")
    return getattr(importlib.import_module(module), name)


@functools.lru_cache(maxsize=4)
def _env(kind: str, kwargs_json: str) -> Any:
    """One env per process and configuration (compiled once, reset per episode)."""
    return env_class(kind)(**json.loads(kwargs_json))


def make_env(kind: str, env_kwargs: dict[str, Any] | None = None) -> Any:
    return _env(kind, json.dumps(env_kwargs or {}, sort_keys=True))


def run_episode(env: Any, policy: Policy, episode_seed: np.random.SeedSequence) -> tuple[float, dict[str, Any]]:
    obs, _ = env.reset(options={"episode_seed": episode_seed})
    policy.reset()
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        if terminated or truncated:
            return reward, info


def _chunk(kind: str, kwargs_json: str, params: list[float] | None, seed: int, indices: list[int],
           engine_baseline: bool) -> list[dict[str, Any]]:  # fmt: skip
    env = _env(kind, kwargs_json)
    policy = POLICIES[kind](env, None if params is None else np.asarray(params))
    rows = []
    for i in indices:
        ss = sample_seed(seed, i)
        reward, info = run_episode(env, policy, ss)
        row = {"episode": i, "reward": reward, **{k: _plain(v) for k, v in info.items()}}
        if engine_baseline:
            shot = env.scripted_read(ss)
            row["engine_read_scored"] = bool(shot.scored)
            row["engine_read_outcome"] = shot.outcome
        rows.append(row)
    return rows


def _plain(v: Any) -> Any:
    return float(v) if isinstance(v, np.floating) else bool(v) if isinstance(v, np.bool_) else v


def episodes(kind: str, params: Sequence[float] | None, n: int, seed: int, env_kwargs: dict[str, Any] | None = None,
             workers: int | None = None, engine_baseline: bool = False,
             progress: Callable[[int], None] | None = None, start: int = 0, executor: Executor | None = None) -> list[dict[str, Any]]:  # fmt: skip
    """Episodes ``start .. start + n - 1`` of ``seed`` for the ``kind`` policy with ``params`` (None:
    the scripted one): one row per episode (reward and the env's ``info``), in order."""
    return many(kind, [params], n, seed, env_kwargs, workers, engine_baseline, progress, start, executor)[0]


def many(kind: str, candidates: Sequence[Sequence[float] | None], n: int, seed: int, env_kwargs: dict[str, Any] | None = None,
         workers: int | None = None, engine_baseline: bool = False, progress: Callable[[int], None] | None = None,
         start: int = 0, executor: Executor | None = None) -> list[list[dict[str, Any]]]:  # fmt: skip
    """:func:`episodes` for several parameter vectors on the same episodes, in one pool."""
    if kind not in KINDS:
        raise UnknownNameError("env", kind, KINDS)
    kw = json.dumps(env_kwargs or {}, sort_keys=True)
    _env(kind, kw)  # a bad argument fails here, once, with its own message
    idx = list(range(start, start + n))
    chunks = [idx[i : i + CHUNK] for i in range(0, n, CHUNK)]
    jobs = [(j, None if p is None else [float(x) for x in p], c) for j, p in enumerate(candidates) for c in chunks]
    out: list[list[dict[str, Any]]] = [[] for _ in candidates]
    workers = min(workers or os.cpu_count() or 1, len(jobs))
    if executor is None and workers <= 1:
        for j, p, c in jobs:
            out[j] += _chunk(kind, kw, p, seed, c, engine_baseline)
            if progress:
                progress(len(c))
        return out
    pool = executor or process_pool(workers)
    try:
        futures = [(j, pool.submit(_chunk, kind, kw, p, seed, c, engine_baseline)) for j, p, c in jobs]
        for j, f in futures:  # in order: the rows do not depend on who finished first
            got = f.result()
            out[j] += got
            if progress:
                progress(len(got))
    finally:
        if executor is None:
            pool.shutdown(cancel_futures=True)
    return out


def _rate(k: int, n: int) -> dict[str, Any]:
    lo, hi = wilson_interval(k, n) if n else (math.nan, math.nan)
    return {"k": k, "n": n, "rate": k / n if n else None, "rate_95": [lo, hi]}


def summary(kind: str, rows: list[dict[str, Any]]) -> dict[str, Any]:
    """What the episodes come to: catch rate (and why not), hit quality, save rate."""
    n = len(rows)
    out: dict[str, Any] = {"env": kind, "episodes": n, "mean_reward": float(np.mean([r["reward"] for r in rows])) if n else None}
    if kind == "catch":
        out["caught"] = _rate(sum(r["caught"] for r in rows), n)
        out["by_reason"] = dict(Counter(r["reason"] for r in rows))
    elif kind == "bat":
        contact = [r for r in rows if r["contact"]]
        fair = [r for r in contact if r["result"] != "foul"]
        out["contact"] = _rate(len(contact), n)
        out["fair"] = _rate(len(fair), n)
        out["home_run"] = _rate(sum(r["result"] == "home_run" for r in rows), n)
        out["mean_exit_speed_mph"] = float(np.mean([r["exit_speed_mph"] for r in contact])) if contact else None
        out["mean_launch_angle_deg"] = float(np.mean([r["launch_angle_deg"] for r in contact])) if contact else None
        out["by_result"] = dict(Counter(r["result"] for r in rows))
    else:
        out["not_scored"] = _rate(sum(not r["scored"] for r in rows), n)
        out["saved"] = _rate(sum(r["saved"] for r in rows), n)
        out["by_outcome"] = dict(Counter(r["outcome"] for r in rows))
        if rows and "engine_read_scored" in rows[0]:
            out["engine_read_not_scored"] = _rate(sum(not r["engine_read_scored"] for r in rows), n)
            out["engine_read_saved"] = _rate(sum(r["engine_read_outcome"] == "saved" for r in rows), n)
    return out


def headline(s: dict[str, Any]) -> str:
    """One line: the env's success measure with its 95% interval."""
    key = {"catch": "caught", "bat": "home_run", "keeper": "not_scored"}[s["env"]]
    r = s[key]
    lo, hi = r["rate_95"]
    label = {"caught": "caught", "home_run": "home runs", "not_scored": "kept out"}[key]
    text = f"{label} {r['k']} of {r['n']} ({100 * r['rate']:.1f}%, 95% {100 * lo:.1f} .. {100 * hi:.1f}%), mean reward {s['mean_reward']:.3f}"
    if s["env"] == "keeper":
        text += f", saves {s['saved']['k']}"
        if "engine_read_not_scored" in s:
            e = s["engine_read_not_scored"]
            text += f"; engine's read keeper on the same kicks: kept out {e['k']} ({100 * e['rate']:.1f}%), saves {s['engine_read_saved']['k']}"
    if s["env"] == "bat" and s["mean_exit_speed_mph"] is not None:
        text += f", contact {s['contact']['k']}, fair {s['fair']['k']}, mean exit {s['mean_exit_speed_mph']:.1f} mph at {s['mean_launch_angle_deg']:.1f} deg"
    return text


def check_kind(kind: str) -> str:
    if kind not in KINDS:
        raise UnknownNameError("env", kind, KINDS)
    return kind


def check_count(flag: str, n: int, hi: int) -> int:
    if not 1 <= n <= hi:
        raise InputError(f"{flag}: {n} is outside 1 .. {hi}")
    return n


def _binomial_two_sided(k: int, n: int) -> float:
    """The exact two-sided p-value of k or fewer (or as many the other way) of n fair coin flips:
    min(1, 2 P(X <= min(k, n - k))), X ~ Binomial(n, 1/2)."""
    if n == 0:
        return 1.0
    m = min(k, n - k)
    tail = sum(math.comb(n, i) for i in range(m + 1)) / 2**n
    return min(1.0, 2.0 * tail)


def mcnemar(a: Sequence[bool], b: Sequence[bool]) -> dict[str, Any]:
    """McNemar's exact test on paired successes (the same episodes for two policies): only the
    discordant episodes count; under "no difference" each is a fair coin. ``a_only``: episodes A
    won and B lost; ``b_only``: the other way; ``p``: the two-sided exact p-value."""
    if len(a) != len(b):
        raise ValueError(f"mcnemar: {len(a)} and {len(b)} outcomes; paired episodes must match")
    a_only = sum(bool(x) and not bool(y) for x, y in zip(a, b, strict=True))
    b_only = sum(bool(y) and not bool(x) for x, y in zip(a, b, strict=True))
    return {"a_only": a_only, "b_only": b_only, "p": _binomial_two_sided(a_only, a_only + b_only)}


def sign_test(a: Sequence[float], b: Sequence[float]) -> dict[str, Any]:
    """The exact sign test on paired values (B against A, episode by episode): how many episodes
    B did better, worse, the same, and the two-sided p-value over those that differ."""
    if len(a) != len(b):
        raise ValueError(f"sign_test: {len(a)} and {len(b)} values; paired episodes must match")
    better = sum(y > x for x, y in zip(a, b, strict=True))
    worse = sum(y < x for x, y in zip(a, b, strict=True))
    return {"better": better, "worse": worse, "ties": len(a) - better - worse, "p": _binomial_two_sided(better, better + worse)}


def paired(rows_a: list[dict[str, Any]], rows_b: list[dict[str, Any]], success: Callable[[dict[str, Any]], bool]) -> dict[str, Any]:
    """Two policies' rows of the same episodes (checked by their indices): each one's successes
    with its Wilson interval, and McNemar's exact test between them."""
    if [r["episode"] for r in rows_a] != [r["episode"] for r in rows_b]:
        raise ValueError("paired: the two runs did not play the same episodes")
    sa, sb = [success(r) for r in rows_a], [success(r) for r in rows_b]
    return {"a": _rate(sum(sa), len(sa)), "b": _rate(sum(sb), len(sb)), "mcnemar": mcnemar(sa, sb)}
