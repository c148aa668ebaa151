"""Policies for the environments: the scripted controllers rewritten as functions of the
observation alone, and their trainable versions.

A policy is made for an env (it reads what the robot knows of itself, ``env.unwrapped.robot_info``:
its joints' limits, its tracker's rate and noise; never the ball), :meth:`reset` at each episode's
start, then called with each observation for the action. With ``params`` all zero each trainable
policy *is* the scripted one; CMA-ES (:mod:`.train`) moves the parameters.

- :class:`CatcherPolicy`: :class:`ballthrow.robots.catcher.CatcherController`'s logic (fit the
  tracker's track with Statcast's constant-acceleration model, servo the pocket to where the ball
  crosses its plane, hold once it is due). Parameters: the fit's prior on the acceleration (its mean
  beyond gravity, 3, and the log of its spread), an aim offset of the pocket (x, z), how fast
  the fit forgets old samples, and how long before the ball is due the target stops moving (at a
  long latency the last corrections come late and the mitt meets the ball still moving: moving
  up, it drops it).
- :class:`BatterPolicy`: :class:`ballthrow.robots.batter.SwingController`'s plan. Parameters: the
  swing's timing, the undercut, the attack angle and the swing's aim.
- :class:`KeeperPolicy`: the reading keeper (read the kick's line at the reaction time, dive to the
  panel a drag-free parabola points at). Parameters: when it reads, and a shift of the point it
  dives for (x, z) plus a gain on the predicted x (dive further to the side than the ball reads)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from ..robots.actuation import servo
from ..robots.predict import ACCELERATION_PRIOR_SD, MIN_NOISE, Forecast
from ..soccer import geometry as geo
from .base import TRACK, TRACK_COLUMNS, samples_of

CATCH_HOME_HEIGHT = 0.76  # the scripted catcher's (robots.catcher.HOME_HEIGHT)


def fit_track(t: np.ndarray, p: np.ndarray, noise: float, gravity: float, prior_mean: np.ndarray | None = None,
              prior_sd: float = ACCELERATION_PRIOR_SD, recency: float = 0.0) -> Forecast | None:  # fmt: skip
    """:func:`ballthrow.robots.predict.fit` with the acceleration prior's mean (beyond gravity)
    and spread as parameters, and the samples weighed down by exp(-recency * age) (1/s) so the fit
    follows an acceleration that changes along the flight (the defaults give exactly that fit)."""
    if len(t) < 3:
        return None
    t0 = float(t[-1])
    tau = t - t0
    design = np.column_stack([np.ones_like(tau), tau, 0.5 * tau * tau])
    w = 1.0 / max(noise, MIN_NOISE) ** 2
    if recency > 0.0:
        weights = w * np.exp(recency * tau)
        normal = (design * weights[:, None]).T @ design
        rhs = (design * weights[:, None]).T @ p
    else:
        normal, rhs = w * design.T @ design, w * design.T @ p
    normal[2, 2] += 1.0 / prior_sd**2
    prior = np.zeros((3, 3))
    mean = np.array([0.0, 0.0, -gravity]) + (0.0 if prior_mean is None else prior_mean)
    prior[2] = mean / prior_sd**2
    theta = np.linalg.solve(normal, rhs + prior)
    return Forecast(t0, theta[0], theta[1], theta[2])


class Policy:
    """A policy for one env: ``reset()`` at each episode's start, ``policy(obs) -> action``."""

    kind = ""
    n_params = 0
    GRID: dict[str, tuple[float, ...]] = {}  # parameters a coarse grid tries before CMA-ES (none: CMA-ES from zero)

    def __init__(self, env: Any, params: np.ndarray | None = None):
        self.info = env.unwrapped.robot_info
        p = np.zeros(self.n_params) if params is None else np.asarray(params, dtype=float)
        if p.ndim != 1 or len(p) > self.n_params:
            raise ValueError(f"{self.kind} policy: expected {self.n_params} parameters, got shape {p.shape}")
        # a file from before a parameter was added: the missing trailing ones are zero (the scripted behaviour)
        self.params = np.concatenate([p, np.zeros(self.n_params - len(p))])
        self.reset()

    def reset(self) -> None:  # noqa: B027 - policies without a state need nothing
        pass

    def __call__(self, obs: np.ndarray) -> Any:
        raise NotImplementedError


class CatcherPolicy(Policy):
    kind = "catch"
    n_params = 9
    # what one unit of each parameter means: prior mean accel (m/s^2, x y z), log prior sd, aim (m, x z),
    # recency of the fit's weights (1/s, clipped at 0), settle: the target is frozen this long before
    # the forecast arrival (s, clipped at 0) so the mitt is at rest when the ball comes; give: from the
    # settle window on and for GIVE s after the arrival the mitt moves with this fraction of the
    # ball's forecast velocity across the plane (x, z), as a catcher's hand gives with the ball
    SCALE = np.array([5.0, 5.0, 5.0, 1.0, 0.03, 0.03, 5.0, 0.03, 0.5])
    NAMES = ("prior_ax", "prior_ay", "prior_az", "log_prior_sd", "aim_dx", "aim_dz", "recency", "settle", "give")
    GIVE = 0.05  # s
    # `ballthrow train catch` first tries this coarse grid (in parameter units: settle 0, 20, 40,
    # 60 ms; give 0, 0.5, 1 of the ball's velocity), every point on the same episodes, then starts
    # CMA-ES at the best point: at a long latency the gain is in settle and give together, a ridge
    # too narrow for CMA-ES from zero to find through the noise of small batches
    GRID = {"settle": (0.0, 2 / 3, 4 / 3, 2.0), "give": (0.0, 1.0, 2.0)}

    def reset(self) -> None:
        self.target: np.ndarray | None = None
        self.forecast_point: np.ndarray | None = None
        self.arrived = False
        self._fitted = 0
        v = self.params * self.SCALE
        self.prior_mean, self.prior_sd, self.aim = v[:3], ACCELERATION_PRIOR_SD * math.exp(v[3]), v[4:6]
        self.recency, self.settle = max(0.0, float(v[6])), max(0.0, float(v[7]))
        self.give = float(v[8])
        self.ball_v = np.zeros(2)  # the forecast ball velocity (x, z) at the crossing
        self.t_arrived = math.inf

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        info = self.info
        t = float(obs[0])
        q, pocket = obs[1:4], obs[7:10]
        if self.target is None:  # the first observation: the stance, as the scripted controller's start()
            self.offset = np.array([pocket[0] - q[0], pocket[2] - q[1], pocket[1] - q[2]])
            self.plane_y = float(pocket[1])
            self.target = np.clip(np.array([0.0, CATCH_HOME_HEIGHT - self.offset[1], 0.0]), info["lo"], info["hi"])
        n = int(obs[10])
        fp = self.forecast_point
        if fp is not None and not self.arrived and t >= fp[2] - 0.002:
            self.arrived, self.t_arrived = True, t
        settled = fp is not None and t >= fp[2] - self.settle  # (settle 0: never before arrival)
        giving = self.give != 0.0 and settled and t < self.t_arrived + self.GIVE
        if giving:  # follow a reference moving with the ball (x, z), from the target at the crossing time
            ff = np.array([self.give * self.ball_v[0], self.give * self.ball_v[1], 0.0])
            if not self.arrived:
                ref = self.target + ff * (t - fp[2])
            else:
                ref = self.target + ff * (min(t, self.t_arrived + self.GIVE) - fp[2])
            vmax, accel = info["vmax"], info["accel"]
            a = [(ff[i] + _servo_velocity(ref[i] - q[i], accel[i], vmax[i])) / vmax[i] for i in range(3)]
            return np.clip(np.array(a), -1.0, 1.0)
        if self.arrived:
            self.target = q.copy()
        elif n >= 3 and n != self._fitted and not settled:
            block = obs[11:].reshape(TRACK, TRACK_COLUMNS)
            if block[0, 2] > self.plane_y:  # the newest sample is still in front of the pocket
                self._fitted = n
                times, samples = samples_of(block, n, t)
                f = fit_track(times, samples, info["tracker_noise"], info["gravity"], self.prior_mean, self.prior_sd,
                              self.recency)
                tc = f.crossing(1, self.plane_y, after=float(times[-1]) - 0.05) if f is not None else None
                if tc is not None:
                    p, vel = f.at(tc)
                    self.ball_v = np.array([vel[0], vel[2]])
                    p = p + np.array([self.aim[0], 0.0, self.aim[1]])
                    self.forecast_point = np.array([p[0], p[2], tc])
                    want = np.array([p[0] - self.offset[0], p[2] - self.offset[1], 0.0])
                    self.target = np.clip(want, info["lo"], info["hi"])
        vmax, accel = info["vmax"], info["accel"]
        return np.array([_servo_velocity(self.target[i] - q[i], accel[i], vmax[i]) / vmax[i] for i in range(3)])


def _servo_velocity(error: float, accel: float, vmax: float, gain: float = 40.0) -> float:
    """The velocity :func:`ballthrow.robots.actuation.servo` asks for (its braking curve): the
    drive's velocity loop then gives the servo's acceleration."""
    return math.copysign(min(vmax, math.sqrt(2.0 * accel * abs(error)), gain * abs(error)), error)


assert servo(0.3, 0.0, 70.0, 6.0) == max(-70.0, min(70.0, 60.0 * _servo_velocity(0.3, 70.0, 6.0)))


class BatterPolicy(Policy):
    kind = "bat"
    n_params = 4
    # one unit: swing timing (s, + late), undercut (m), attack angle (deg), swing aim (deg)
    SCALE = np.array([0.004, 0.004, 3.0, 3.0])
    NAMES = ("timing", "undercut", "attack_angle", "swing_aim")
    COCK = math.radians(150.0)
    FOLLOW = math.radians(150.0)
    KP = 2500.0
    KD = 100.0

    def reset(self) -> None:
        info = self.info
        geo = self.geo = info["geometry"]
        v = self.params * self.SCALE
        self.timing = info["swing_timing"] + v[0]
        undercut = info["undercut"] + v[1]
        self.tilt = math.radians(info["attack_angle"] + v[2])
        self.theta_c = math.radians(info["swing_aim"] + v[3])
        self.hand = info["hand"]
        self.omega = info["bat_speed"] / geo.sweet
        self.alpha = self.omega**2 / (2 * self.COCK)
        self.t_contact: float | None = None
        self.swinging = self.takes = False
        self._fitted = 0
        d, n = geo.direction(self.theta_c, self.tilt), geo.normal(self.tilt)
        reach = info["ball_radius"] + geo.barrel
        undercut = max(-0.95 * reach, min(0.95 * reach, undercut))
        self.ball_offset = undercut * n + math.sqrt(reach**2 - undercut**2) * np.cross(n, d)
        self.y_contact = geo.pivot_y + geo.hub * n[1] + geo.sweet * d[1] + self.ball_offset[1]
        self.target = np.array([0.0, 0.0, self.tilt])

    def _angle(self, theta: float) -> float:
        return theta if self.hand > 0 else math.pi - theta

    def _plan(self, t: float, block: np.ndarray, n: int) -> None:
        if self.swinging and t > (self.t_contact or 0) - 0.03:
            return
        if n < 3 or n == self._fitted:
            return
        self._fitted = n
        times, samples = samples_of(block, n, t)
        local = samples - self.info["origin"]
        local[:, 0] *= self.hand
        if local[-1, 1] < self.y_contact:
            return
        f = fit_track(times, local, self.info["tracker_noise"], self.info["gravity"])
        tc = f.crossing(1, self.y_contact, after=float(times[-1]) - 0.05) if f is not None else None
        if tc is None:
            return
        ball, _ = f.at(tc)
        geo = self.geo
        nrm, d = geo.normal(self.tilt), geo.direction(self.theta_c, self.tilt)
        pivot = ball - self.ball_offset - geo.sweet * d
        reach, lift = pivot[0], pivot[2] - geo.lift0 - geo.hub * nrm[2]
        want = np.array([self.hand * reach, lift, self.tilt])
        lo, hi = self.info["lo"], self.info["hi"]
        self.takes = bool(np.any(want < lo) or np.any(want > hi)) and not self.swinging
        self.target = np.clip(want, lo, hi)
        self.t_contact = tc + self.timing

    def _swing_ref(self, t: float) -> tuple[float, float, float]:
        t_start = self.t_contact - self.omega / self.alpha
        if t <= t_start:
            return self.theta_c - self.COCK, 0.0, 0.0
        if t <= self.t_contact:
            s = t - t_start
            return self.theta_c - self.COCK + 0.5 * self.alpha * s * s, self.alpha * s, self.alpha
        decel = self.omega**2 / (2 * self.FOLLOW)
        s = min(t - self.t_contact, self.omega / decel)
        return self.theta_c + self.omega * s - 0.5 * decel * s * s, self.omega - decel * s, -decel if s < self.omega / decel else 0.0

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        t = float(obs[0])
        q, n = obs[1:5], int(obs[9])
        if not self.swinging or t <= (self.t_contact or 0):
            self._plan(t, obs[10:].reshape(TRACK, TRACK_COLUMNS), n)
        vmax, accel = self.info["vmax"], self.info["accel"]
        a = np.zeros(4)
        for i in range(3):
            a[i] = _servo_velocity(self.target[i] - q[i], accel[i], vmax[i]) / vmax[i]
        theta, omega, alpha = self.theta_c - self.COCK, 0.0, 0.0
        if self.t_contact is not None and not self.takes:
            theta, omega, alpha = self._swing_ref(t)
            self.swinging = self.swinging or omega > 0.0
        ref, dref, ddref = self._angle(theta), self.hand * omega, self.hand * alpha
        v = dref + (ddref + self.KP * (ref - q[3])) / self.KD
        a[3] = v / vmax[3]
        return np.clip(a, -1.0, 1.0)


class KeeperPolicy(Policy):
    """The reading keeper on what he sees: at ``reaction_time`` he fits the track (constant
    acceleration, gravity as the prior) and dives for the panel where a drag-free parabola from
    the fitted state meets the goal line, as the scripted ``read`` keeper does from the true state."""

    kind = "keeper"
    n_params = 5
    # one unit: read time (s), gain on the predicted x, shift of the point (m, x z), weight of the fitted acceleration
    SCALE = np.array([0.05, 0.3, 0.3, 0.3, 0.5])
    NAMES = ("read_time", "x_gain", "aim_dx", "aim_dz", "fitted_accel")

    def reset(self) -> None:
        v = self.params * self.SCALE
        self.read_time = max(0.0, self.info["reaction_time"] + v[0])
        self.x_gain, self.shift, self.accel_weight = 1.0 + v[1], v[2:4], v[4]
        self.done = False

    def __call__(self, obs: np.ndarray) -> int:
        t, n = float(obs[0]), int(obs[9])
        if self.done or t + 1e-9 < self.read_time or n < 3:
            return 0
        self.done = True
        info = self.info
        times, samples = samples_of(obs[10:].reshape(TRACK, TRACK_COLUMNS), n, t)
        f = fit_track(times, samples, info["tracker_noise"], info["gravity"])
        p, v = f.p0, f.v0
        g = np.array([0.0, 0.0, -info["gravity"]])
        a = g + self.accel_weight * (f.a - g)
        vy = min(v[1], -1e-6)
        tau = max(-p[1] / vy, 0.0)
        x = p[0] + v[0] * tau + 0.5 * a[0] * tau * tau
        z = p[2] + v[2] * tau + 0.5 * a[2] * tau * tau
        x, z = self.x_gain * x + self.shift[0], z + self.shift[1]
        x = min(max(x, -geo.HALF_WIDTH + 1e-3), geo.HALF_WIDTH - 1e-3)
        z = min(max(z, 1e-3), geo.GOAL_HEIGHT - 1e-3)
        return 1 + int(geo.panel_index(x, z))


POLICIES = {p.kind: p for p in (CatcherPolicy, BatterPolicy, KeeperPolicy)}
