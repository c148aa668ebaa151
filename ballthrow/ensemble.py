"""Monte Carlo ensembles: N realisations of a stochastic pitch integrated together.

All balls of a chunk advance one step at a time through :func:`kernel.step` (numba, the force
laws' own functions, the same held-over-the-step random force as the MuJoCo path). Chunks get
their own child of the one seed (``SeedSequence(seed).spawn``), run on a process pool, and
are reduced as they arrive, so memory does not grow with N. Field-scene events follow the
MuJoCo path's rules: plate crossing interpolated on the step's Hermite path, the ball stops
on the ground or wholly behind the plate, and the call uses the umpire's swept-ball check."""

from __future__ import annotations

import math
import os
import sys
from collections.abc import Iterator
from concurrent.futures import Future, ProcessPoolExecutor
from dataclasses import dataclass, field

import numpy as np

from . import kernel
from .forces import law_for, noise_force_std
from .pitch import Pitch
from .simulate import rng_for, touchdown_delay
from .stats import Moments, wilson_interval
from .zone import PLATE_FRONT_Y, hermite, hermite_crossing

COLUMNS = ("sample", "t_end", "x", "y", "z", "vx", "vy", "vz", "plate_x", "plate_z", "call")
CALL_NAMES = {1: "strike", 0: "ball", -1: ""}
CHUNK = 8192
NO_CALL, BALL, STRIKE = -1, 0, 1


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


def run_chunk(pitch: Pitch, n: int, seed: np.random.SeedSequence) -> np.ndarray:
    """Integrate n balls; one row per ball: t_end, final r, v, plate_x, plate_z, call."""
    rng = rng_for(seed)
    law = law_for(pitch)
    lid, params = kernel.law_id(law.kernel), np.asarray(law.params, dtype=float)
    h, steps = pitch.sim.timestep, pitch.sim.steps
    m, radius, g = pitch.ball.mass, pitch.ball.radius, pitch.model.gravity
    decay = law.torque_coefficient / pitch.ball.moment_of_inertia
    std = noise_force_std(pitch.model.noise, h, pitch.model.noise_scaling)
    field_scene = pitch.scene == "field"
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
    touched = np.zeros(n, dtype=bool)
    r_prev, v_prev = r.copy(), v.copy()
    zb, zt = pitch.zone.bottom, pitch.zone.top
    for k in range(steps):
        flagged = kernel.step(lid, params, r, v, w, rng, std, active, flags, touched, r_prev, v_prev,
                              h, 1.0 / m, g, decay, rk4, field_scene, radius, PLATE_FRONT_Y, zb, zt)  # fmt: skip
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
        passed = np.flatnonzero((flags & kernel.PASSED) & ~(flags & kernel.GROUND))
        out[passed, 0] = t0 + h
        out[passed, 1:4], out[passed, 4:7] = r[passed], v[passed]
        idx = np.flatnonzero(flags & kernel.GROUND)
        if len(idx):  # end on the touchdown itself, as the MuJoCo path does
            acc = (v[idx] - v_prev[idx]) / h  # the step's own: the engine has no contacts to bounce it
            tau = touchdown_delay(r_prev[idx, 2] - radius, v_prev[idx, 2], acc[:, 2], h)[:, None]
            ground_t[idx] = out[idx, 0] = t0 + tau[:, 0]
            out[idx, 1:4] = r_prev[idx] + v_prev[idx] * tau + 0.5 * acc * tau * tau
            out[idx, 4:7] = v_prev[idx] + acc * tau
        active[flags & (kernel.GROUND | kernel.PASSED) > 0] = False
        if not active.any():
            break
    out[active, 1:4], out[active, 4:7] = r[active], v[active]
    reached = np.isfinite(plate_t) & (plate_t < ground_t)
    out[~reached, 7:9] = np.nan
    call = np.where(reached, np.where(touched, STRIKE, BALL), NO_CALL)
    return np.column_stack([out, call])


@dataclass
class Summary:
    """Reduced as chunks arrive; memory is independent of N."""

    n: int = 0
    strikes: int = 0
    balls: int = 0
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
        self.balls += int((call == BALL).sum())
        crossed = call != NO_CALL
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
            "reached_plate": called,
            "strikes": self.strikes,
            "strike_probability": self.strikes / called if called else None,
            "strike_probability_95": [lo, hi] if called else None,
            "plate_mean": self.plate.mean.tolist() if self.plate.n else None,
            "plate_cov": self.plate.cov.tolist() if self.plate.n > 1 else None,
            "final_mean": self.final.mean.tolist(),
            "final_cov": self.final.cov.tolist() if self.final.n > 1 else None,
            "t_end_mean": float(self.t_end.mean[0]),
        }


def run(
    pitch: Pitch, n: int, seed: int | None = None, workers: int | None = None, chunk: int = CHUNK,
    progress: bool | None = None,
) -> Iterator[tuple[int, np.ndarray]]:  # fmt: skip
    """Yield (first sample index, rows) chunk by chunk, in order."""
    from tqdm import tqdm

    seed = pitch.sim.seed if seed is None else seed
    seeds = chunk_seeds(seed, n, chunk)
    sizes = [min(chunk, n - i * chunk) for i in range(len(seeds))]
    workers = max(1, min(workers or os.cpu_count() or 1, len(seeds)))
    progress = sys.stderr.isatty() if progress is None else progress
    run_chunk(pitch, 1, seeds[0])  # compile (or load) the kernel before forking
    with tqdm(total=n, unit="pitch", disable=not progress, file=sys.stderr) as bar:
        if workers == 1:
            start = 0
            for size, ss in zip(sizes, seeds, strict=True):
                rows = run_chunk(pitch, size, ss)
                bar.update(size)
                yield start, rows
                start += size
            return
        with ProcessPoolExecutor(workers) as pool:
            pending: list[Future] = []
            start, nxt = 0, 0
            while nxt < len(seeds) or pending:
                while nxt < len(seeds) and len(pending) < 2 * workers:  # a bounded window
                    pending.append(pool.submit(run_chunk, pitch, sizes[nxt], seeds[nxt]))
                    nxt += 1
                rows = pending.pop(0).result()
                bar.update(len(rows))
                yield start, rows
                start += len(rows)
