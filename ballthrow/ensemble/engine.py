"""Monte Carlo ensembles: N realisations of a stochastic pitch integrated together.

All balls of a chunk advance one step at a time through the compiled step (:mod:`.compiled`:
numba, the force law's own function, the same held-over-the-step random force as the MuJoCo
path). Chunks get their own child of the one seed (``SeedSequence(seed).spawn``), run on any
``concurrent.futures.Executor`` (default: a process pool), and are reduced in order as they
arrive, so memory does not grow with N and the result does not depend on the executor. Events
follow the MuJoCo path's rules where the umpire judges: plate crossing interpolated on the
step's Hermite path, the ball done wholly behind the plate, and the call by the umpire's
swept-ball check. A ball that reaches the ground bounces off it with the same impulse model
as the MuJoCo path (:mod:`ballthrow.physics.impact`), at its interpolated touchdown, and flies
on; one that lands before the plate is a ball (bounced), its plate crossing still reported. A
ball that comes down slower than a walking pace (rolling) ends there: the engine has no
resting contact."""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Iterator
from concurrent.futures import Executor, Future, ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from ..baseball.zone import PLATE_FRONT_Y
from ..judges import judges_for
from ..physics.impact import IMPACT_SPEED, SURFACES, impact
from ..physics.laws import law_for, noise_force_std
from ..physics.path import hermite, hermite_crossing, touchdown_delay
from ..physics.simulate import rng_for
from ..pitch import Pitch
from ..scene.registry import ARENAS
from . import compiled, kernel
from .stats import Moments, wilson_interval

COLUMNS = ("sample", "t_end", "x", "y", "z", "vx", "vy", "vz", "plate_x", "plate_z", "call")
CALL_NAMES = {1: "strike", 0: "ball", 2: "ball", -1: ""}
CHUNK = 8192
NO_CALL, BALL, STRIKE, BOUNCED = -1, 0, 1, 2  # BOUNCED: a ball (it touched the ground before the plate)


def chunk_seeds(seed: int, n: int, chunk: int = CHUNK) -> list[np.random.SeedSequence]:
    """One child of the seed per chunk: the same seed gives the same samples on any pool."""
    return np.random.SeedSequence(seed).spawn(math.ceil(n / chunk))


def release_states(pitch: Pitch, n: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Release position, velocity and spin of n balls, with the pitch's Gaussian scatter.
    Without scatter nothing is drawn, so sample noise streams match the MuJoCo path's."""
    r = np.tile(np.asarray(pitch.release.position, float), (n, 1))
    v = np.tile(np.asarray(pitch.release.velocity, float), (n, 1))
    w = np.tile(np.asarray(pitch.release.spin, float), (n, 1))
    sc = pitch.scatter
    if sc.position:
        r += rng.standard_normal((n, 3)) * sc.position
    if sc.direction:
        speed = np.linalg.norm(v[0])
        u = v[0] / speed
        e1 = np.cross(u, [0.0, 0.0, 1.0] if abs(u[2]) < 0.9 else [1.0, 0.0, 0.0])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(u, e1)
        a, b = (rng.standard_normal(n) * sc.direction for _ in range(2))
        theta = np.hypot(a, b)
        off = (a[:, None] * e1 + b[:, None] * e2) / np.where(theta > 0, theta, 1.0)[:, None]
        v = speed * (np.cos(theta)[:, None] * u + np.sin(theta)[:, None] * off)
    if sc.speed:
        s = np.linalg.norm(v, axis=1)
        v *= ((s + rng.standard_normal(n) * sc.speed) / s)[:, None]
    if sc.spin:
        rate = np.linalg.norm(w, axis=1)
        w *= np.where(rate > 0, (rate + rng.standard_normal(n) * sc.spin) / np.where(rate > 0, rate, 1), 0.0)[:, None]
    return r, v, w


_GROUNDS: dict[tuple[str, str], tuple] = {}


def ground_surfaces(pitch: Pitch) -> tuple[tuple[float, float, float] | None, list[tuple[float, float, float, tuple]]]:
    """The arena's ground: its own surface's (e, mu, kappa) and its patches (x, y, radius, params).
    They depend on the arena alone, so the scene is compiled once per arena and ball, not per chunk."""
    from ..scene.assemble import compile_scene

    key = (pitch.scene, pitch.ball.kind)
    if key not in _GROUNDS:
        scene = compile_scene(pitch, instruments=False)
        own = scene.surface_of[scene.ground_geom] if scene.ground_geom >= 0 else None
        params = SURFACES.get(own).params if own else None
        _GROUNDS[key] = (params, [(x, y, r, SURFACES.get(sf).params) for sf, x, y, r in scene.patches])
    return _GROUNDS[key]


def run_chunk(pitch: Pitch, n: int, seed: np.random.SeedSequence) -> np.ndarray:
    """Integrate n balls; one row per ball: t_end, final r, v, plate_x, plate_z, call."""
    rng = rng_for(seed)
    law = law_for(pitch)
    step, params = compiled.step_for(law), np.asarray(law.params, dtype=float)
    h, steps = pitch.sim.timestep, pitch.sim.steps
    m, radius, g = pitch.ball.mass, pitch.ball.radius, pitch.model.gravity
    beta = pitch.ball.moment_of_inertia / (m * radius * radius)
    decay = law.torque_coefficient / pitch.ball.moment_of_inertia
    std = noise_force_std(pitch.model.noise, h, pitch.model.noise_scaling)
    ground = ARENAS.get(pitch.scene).ground
    if ground:
        ground_params, patches = ground_surfaces(pitch)
    umpire = any(j.name == "umpire" for j in judges_for(pitch))
    rk4 = pitch.sim.integrator == "RK4"
    if pitch.sim.integrator not in ("RK4", "Euler"):
        raise NotImplementedError("the ensemble engine integrates with RK4 or Euler")

    r, v, w = release_states(pitch, n, rng)
    active = np.ones(n, dtype=bool)
    flags = np.zeros(n, dtype=np.int64)
    out = np.full((n, 9), np.nan)
    out[:, 0] = steps * h
    plate_t = np.full(n, np.inf)
    ground_t = np.full(n, np.inf)
    touched = np.zeros(n, dtype=np.int8)  # 1: the swept ball met the zone in flight; 2: landed first
    r_prev, v_prev = r.copy(), v.copy()
    zb, zt = pitch.zone.bottom, pitch.zone.top
    for k in range(steps):
        flagged = step(params, r, v, w, rng, std, active, flags, touched, r_prev, v_prev,
                       h, 1.0 / m, g, decay, rk4, ground, umpire, radius, PLATE_FRONT_Y, zb, zt)  # fmt: skip
        if not flagged:
            continue
        t0 = k * h
        idx = np.flatnonzero(flags & kernel.CROSSED_PLATE)
        if len(idx):
            s = hermite_crossing(r_prev[idx], v_prev[idx], r[idx], v[idx], h, 1, PLATE_FRONT_Y)
            p = hermite(r_prev[idx], v_prev[idx], r[idx], v[idx], h, s[:, None])[:, 0]
            first = np.isinf(plate_t[idx])
            plate_t[idx[first]] = t0 + s[first] * h
            out[idx[first], 7] = p[first, 0]
            out[idx[first], 8] = p[first, 2]
        idx = np.flatnonzero(flags & kernel.GROUND)
        if len(idx):  # bounce at the touchdown itself, as the MuJoCo path does
            acc = (v[idx] - v_prev[idx]) / h  # the step's own
            tau = touchdown_delay(r_prev[idx, 2] - radius, v_prev[idx, 2], acc[:, 2], h)[:, None]
            p_touch = r_prev[idx] + v_prev[idx] * tau + 0.5 * acc * tau * tau
            v_touch = v_prev[idx] + acc * tau
            first = np.isinf(ground_t[idx])
            ground_t[idx[first]] = t0 + tau[first, 0]
            touched[idx[touched[idx] == 0]] = 2  # landed before touching the zone: no strike now
            for j, i in enumerate(idx.tolist()):
                if v_touch[j, 2] > -IMPACT_SPEED:  # resting or rolling: the engine ends it there
                    active[i] = False
                    out[i, 0], out[i, 1:4], out[i, 4:7] = t0 + tau[j, 0], p_touch[j], v_touch[j]
                    continue
                x, y = p_touch[j, 0], p_touch[j, 1]
                e_mu_k = next((pp for px, py, pr, pp in patches if (x - px) ** 2 + (y - py) ** 2 <= pr * pr), ground_params)
                o = impact(*v_touch[j], *w[i], 0.0, 0.0, 1.0, radius, beta, *e_mu_k)
                rest = h - tau[j, 0]
                v[i] = np.array(o[:3]) + acc[j] * rest
                r[i] = p_touch[j] + np.array(o[:3]) * rest + 0.5 * acc[j] * rest * rest
                w[i] = o[3:]
        passed = np.flatnonzero(flags & kernel.PASSED)
        out[passed, 0] = t0 + h
        out[passed, 1:4], out[passed, 4:7] = r[passed], v[passed]
        active[passed] = False
        if not active.any():
            break
    out[active, 1:4], out[active, 4:7] = r[active], v[active]
    crossed = np.isfinite(plate_t)
    bounced = ground_t < plate_t  # in the dirt before the plate: a ball, as the umpire rules
    call = np.where(touched == 1, STRIKE, np.where(bounced & umpire, BOUNCED, np.where(crossed, BALL, NO_CALL)))
    return np.column_stack([out, call])


@dataclass
class Summary:
    """Reduced as chunks arrive; memory is independent of N."""

    n: int = 0
    strikes: int = 0
    balls: int = 0  # bounced ones included
    bounced: int = 0
    plate: Moments = field(default_factory=lambda: Moments(2))
    final: Moments = field(default_factory=lambda: Moments(6))
    t_end: Moments = field(default_factory=lambda: Moments(1))
    plot_points: list[np.ndarray] = field(default_factory=list)  # plate crossings, capped
    plot_calls: list[np.ndarray] = field(default_factory=list)
    plot_cap: int = 20000

    def add(self, rows: np.ndarray) -> None:
        self.n += len(rows)
        call = rows[:, 9]
        self.strikes += int((call == STRIKE).sum())
        self.bounced += int((call == BOUNCED).sum())
        self.balls += int((call == BALL).sum()) + int((call == BOUNCED).sum())
        crossed = np.isfinite(rows[:, 7])
        self.plate.add(rows[crossed][:, 7:9])
        self.final.add(rows[:, 1:7])
        self.t_end.add(rows[:, 0:1])
        have = sum(len(p) for p in self.plot_points)
        if have < self.plot_cap:
            self.plot_points.append(rows[crossed][: self.plot_cap - have, 7:9])
            self.plot_calls.append(call[crossed][: self.plot_cap - have])

    def as_dict(self) -> dict:
        called = self.strikes + self.balls
        lo, hi = wilson_interval(self.strikes, called)
        return {
            "n": self.n,
            "called": called,
            "reached_plate": self.plate.n,
            "bounced": self.bounced,
            "strikes": self.strikes,
            "strike_probability": self.strikes / called if called else None,
            "strike_probability_95": [lo, hi] if called else None,
            # where the pitches that reached the plate in the air crossed it
            "plate_mean": self.plate.mean.tolist() if self.plate.n else None,
            "plate_cov": self.plate.cov.tolist() if self.plate.n > 1 else None,
            "final_mean": self.final.mean.tolist(),
            "final_cov": self.final.cov.tolist() if self.final.n > 1 else None,
            "t_end_mean": float(self.t_end.mean[0]),
        }


def run(
    pitch: Pitch, n: int, seed: int | None = None, workers: int | None = None, chunk: int = CHUNK,
    progress: bool | None = None, executor: Executor | None = None,
) -> Iterator[tuple[int, np.ndarray]]:  # fmt: skip
    """Yield (first sample index, rows) chunk by chunk, in order. Chunks run on ``executor``
    (any ``concurrent.futures.Executor``: threads, processes, a Dask client's), else on a
    process pool of ``workers`` (default: all cores; 1: in this process). The samples depend
    on the seed alone, never on the executor or the number of workers."""
    from tqdm import tqdm

    seed = pitch.sim.seed if seed is None else seed
    seeds = chunk_seeds(seed, n, chunk)
    sizes = [min(chunk, n - i * chunk) for i in range(len(seeds))]
    progress = sys.stderr.isatty() if progress is None else progress
    run_chunk(pitch, 1, seeds[0])  # compile (or load) the kernel here first: workers fork with it
    with tqdm(total=n, unit="pitch", disable=not progress, file=sys.stderr) as bar:
        if executor is None:
            workers = max(1, min(workers or os.cpu_count() or 1, len(seeds)))
            if workers == 1:
                start = 0
                for size, ss in zip(sizes, seeds, strict=True):
                    rows = run_chunk(pitch, size, ss)
                    bar.update(size)
                    yield start, rows
                    start += size
                return
            with ProcessPoolExecutor(workers) as pool:
                yield from _in_order(pool, pitch, sizes, seeds, bar, 2 * workers)
        else:
            yield from _in_order(executor, pitch, sizes, seeds, bar, 2 * max(1, os.cpu_count() or 1))


def _in_order(
    executor: Executor, pitch: Pitch, sizes: list[int], seeds: list[np.random.SeedSequence], bar, window: int  # noqa: ANN001
) -> Iterator[tuple[int, np.ndarray]]:
    """Submit chunks with a bounded window of pending ones; yield their rows in chunk order."""
    pending: list[Future] = []
    start, nxt = 0, 0
    try:
        while nxt < len(seeds) or pending:
            while nxt < len(seeds) and len(pending) < window:
                pending.append(executor.submit(run_chunk, pitch, sizes[nxt], seeds[nxt]))
                nxt += 1
            rows = pending.pop(0).result()
            bar.update(len(rows))
            yield start, rows
            start += len(rows)
    finally:
        for f in pending:
            f.cancel()
