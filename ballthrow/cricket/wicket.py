"""The wicket judge: bowled from the bails, LBW as the DRS ball tracker rules it.

**Bowled** (Law 32; Law 29: a bail is "completely removed from the top of the stumps"): the judge
puts a position sensor on each bail; the bails are free bodies lying in the stump tops' grooves,
so only MuJoCo's own contact moves them: a ball that hits a stump knocks it back on its hinges and
throws the bails, one that brushes a stump and leaves them in their grooves is not out. A bail
counts as off when at the end of the run (:data:`AFTER` after the ball reached the crease: time
for a bail flicked up to come down) it lies :data:`BAIL_OFF` or more from where it lay.

**LBW** (Law 36, the DRS ball tracker). Three legs, each from the flight:

- *pitching*: where the ball first met the pitch. ``outside leg`` when no part of the ball was
  within the line of leg stump (the ball's centre more than the wicket's half width plus the
  ball's radius to the leg side), ``outside off`` likewise to the off side, else ``in line``.
  Outside leg is not out.
- *impact*: where the ball first touched the batter (not the bat). ``in line`` when the ball's
  centre is within the stumps' lines, ``umpire's call`` when less than half the ball is (the
  centre outside, part of the ball inside), else ``outside off`` / ``outside leg``. Outside leg is
  not out; outside off is out only where no shot was offered (the ``leave`` stance offers none).
- *wickets*: the path predicted on from the impact to the plane of the stumps (y = 0): the ball's
  free flight under the same force law from its state at the impact, a bounce on the pitch
  included, as a tracker extrapolates the tracked flight (:func:`predict`). ``hitting`` when the
  ball's centre crosses inside the wicket zone (the stumps' width, up to the top of the bails),
  ``umpire's call`` when less than half the ball would hit it (centre outside, ball touching),
  ``missing`` otherwise.

An umpire's call on impact or wickets leaves the on-field decision (``batter.on_field``). The
decision: ``bowled``; else ``lbw`` or ``not out`` where the ball hit the batter first; ``not out``
where it hit the bat; ``missed`` where it beat everything.

The swing is measured in the air, before the ball pitches: the pitching point's distance from the
straight line of the release velocity's horizontal direction, + toward the batter's off side."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from ..judges.base import JUDGES, Judge, StopRule
from ..physics.trajectory import Trajectory
from ..units import MPS_TO_KMH
from . import geometry as geo
from .rule import WicketRule
from .tracker import IMPACTS, WICKETS, ZONES, impact_zone, pitching_zone, predict, wickets_zone

if TYPE_CHECKING:
    from ..pitch import Pitch
    from ..scene.assemble import Builder

BAIL_OFF = 0.01  # m: a bail this far from where it lay, at the end, is off its grooves
AFTER = 0.8  # s the run goes on after the ball reaches the crease: a bail flicked 0.7 m up comes down
DECIDING = ("batter", "bat", "stumps", "bails")  # the touches at which the decision is known
CREASE_REACHED = 2.0  # m in front of the stumps: the ball is at the batter
def sensor_name(bail: str) -> str:
    return f"wicket/{bail}"


@dataclass(frozen=True)
class Leg:
    """One leg of the LBW decision."""

    zone: str
    x: float
    z: float | None = None  # height (impact, wickets); None for the pitching point
    y: float | None = None

    def as_dict(self) -> dict[str, Any]:
        d: dict[str, Any] = {"zone": self.zone, "x": self.x}
        if self.y is not None:
            d["y"] = self.y
        if self.z is not None:
            d["z"] = self.z
        return d


@dataclass(frozen=True)
class Decision:
    kind: str  # one of KINDS
    outcome: str  # the kind, for the judges' common face
    reason: str
    swing_m: float | None  # + toward the batter's off side
    pitched: Leg | None
    impact: Leg | None
    wickets: str | None  # hitting / umpire's call / missing (None: no impact on the batter)
    predicted: list[list[float]] = field(default_factory=list)  # the tracker's path, (x, y, z) rows
    bails_off: tuple[str, ...] = ()
    touches: dict[str, float] = field(default_factory=dict)
    release_speed: float = 0.0
    turn_deg: float | None = None  # change of the ball's heading at the bounce, + toward the off side
    pace: float | None = None  # speed along the pitch kept at the bounce

    def decision_dict(self) -> dict[str, Any]:
        return {"kind": self.kind, "pitching": self.pitched.zone if self.pitched else None,
                "impact": self.impact.zone if self.impact else None, "wickets": self.wickets,
                "reason": self.reason}  # fmt: skip

    def summary_fields(self) -> dict[str, Any]:
        """What ``simulate --json`` shows."""
        pitched = None
        if self.pitched is not None:
            pitched = {"x": self.pitched.x, "y": self.pitched.y, "zone": self.pitched.zone}
        return {"outcome": self.outcome, "swing_m": self.swing_m, "pitched": pitched,
                "decision": self.decision_dict(), "wicket": self.as_dict()}  # fmt: skip

    def as_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind, "reason": self.reason, "swing_m": self.swing_m,
            "pitched": self.pitched.as_dict() if self.pitched else None,
            "impact": self.impact.as_dict() if self.impact else None, "wickets": self.wickets,
            "predicted_path": self.predicted, "bails_off": list(self.bails_off), "touches": self.touches,
            "turn_deg": self.turn_deg, "pace": self.pace,
        }  # fmt: skip

    def text_lines(self) -> list[str]:
        lines = [f"release    {self.release_speed:.1f} m/s ({self.release_speed * MPS_TO_KMH:.0f} km/h)"]
        if self.swing_m is not None:
            lines.append(f"swing      {self.swing_m:+.3f} m in the air ({'away' if self.swing_m > 0 else 'in'}, "
                         "+ toward the off side)")  # fmt: skip
        if self.pitched is not None:
            turn = f", turned {self.turn_deg:+.1f} deg, kept {self.pace:.0%} of its pace" if self.turn_deg is not None else ""
            lines.append(f"pitched    x {self.pitched.x:+.3f} m, {self.pitched.y:.2f} m from the stumps: "
                         f"{self.pitched.zone}{turn}")  # fmt: skip
        if self.impact is not None:
            lines.append(f"impact     x {self.impact.x:+.3f} m, z {self.impact.z:.3f} m: {self.impact.zone}")
            lines.append(f"wickets    {self.wickets}")
        lines.append(f"decision   {self.kind.upper()}: {self.reason}")
        return lines

    def guides(self) -> list[tuple[list[list[float]], tuple[float, float, float, float]]]:
        """What a video draws once the decision is known: the tracker's predicted path, red where
        it goes on to hit the stumps, amber on an umpire's call, blue where it misses."""
        if len(self.predicted) < 2:
            return []
        rgba = {"hitting": (0.9, 0.1, 0.1, 0.95), "umpire's call": (1.0, 0.75, 0.1, 0.95)}.get(self.wickets or "", (0.2, 0.5, 1.0, 0.95))
        return [(self.predicted, rgba)]

    def hud(self) -> str | None:
        return f"{self.kind.upper()}" + (f"  swing {self.swing_m:+.2f} m" if self.swing_m is not None else "")

    @property
    def known_at(self) -> float | None:
        """When a video may show the decision: the ball at the batter, the bat or the stumps (a
        ball that beat them all: the video's end, None)."""
        times = [t for k, t in self.touches.items() if k in DECIDING]
        return min(times) if times else None


def swing_of(traj: Trajectory, until: float, off: float) -> float:
    """The ball's distance at time ``until`` from the line of its release velocity's horizontal
    direction, + toward the off side."""
    p0, v0 = traj.position[0], traj.velocity[0]
    h = np.array([v0[0], v0[1]]) / math.hypot(v0[0], v0[1])
    k = int(np.searchsorted(traj.t, until))
    k = min(max(k, 1), len(traj.t) - 1)
    f = (until - traj.t[k - 1]) / (traj.t[k] - traj.t[k - 1]) if traj.t[k] > traj.t[k - 1] else 1.0
    p = traj.position[k - 1] + f * (traj.position[k] - traj.position[k - 1])
    d = p[:2] - p0[:2]
    lateral = d[0] * -h[1] + d[1] * h[0]  # d . (h turned +90 deg): + toward the left of the heading
    # toward +x: for a ball bowled down the pitch (-y) the left of the heading is -x
    sign = 1.0 if -h[1] > 0 else -1.0
    return float(lateral * sign * off)


def _heading(v: np.ndarray) -> float:
    return math.degrees(math.atan2(v[0], -v[1]))  # 0 straight down the pitch, + toward +x


class WicketJudge(Judge):
    name = "wicket"

    def instrument(self, scene: Builder, pitch: Pitch) -> None:
        for bail in geo.BAILS:
            s = scene.spec.add_sensor(name=sensor_name(bail), type=mujoco.mjtSensor.mjSENS_FRAMEPOS)
            s.objtype, s.objname = mujoco.mjtObj.mjOBJ_BODY, bail

    def watched_plane(self, pitch: Pitch) -> float:
        return 0.0

    def stop_rule(self, pitch: Pitch) -> StopRule:
        reached = [math.inf]

        def rule(t: float, x: float, y: float, z: float, vx: float, vy: float, vz: float) -> str | None:
            if y < CREASE_REACHED and reached[0] == math.inf:
                reached[0] = t
            return "" if t >= reached[0] + AFTER else None

        return rule

    def ensemble_rule(self, pitch: Pitch) -> WicketRule:
        return WicketRule(pitch)

    def marks(self, traj: Trajectory) -> list[tuple[str, float]]:
        """The first touch of the pitch and of the batter: read from the events, not by ruling
        again (that would fly the tracker's prediction once more)."""
        return [(name, e.t) for name, kind in (("pitched", "pitch"), ("impact", "batter")) if (e := traj.event(kind))]

    def judge(self, traj: Trajectory) -> Decision:
        pitch = traj.pitch
        batter = pitch.batter
        off, r = batter.off, pitch.ball.radius
        touches: dict[str, float] = {}
        first: dict[str, Any] = {}
        for e in traj.events:
            if e.kind not in touches:
                touches[e.kind], first[e.kind] = e.t, e
        speed0 = float(np.linalg.norm(traj.velocity[0]))
        # bowled: a bail moved off its groove
        bails_off = []
        for bail in geo.BAILS:
            s = traj.sensors.get(sensor_name(bail))
            if s is not None and len(s) and float(np.linalg.norm(s[-1] - s[0])) >= BAIL_OFF:
                bails_off.append(bail)
        # pitching
        pitched = turn = pace = None
        pe = first.get("pitch")
        wicket_t = min((touches.get(k, math.inf) for k in ("batter", "bat", "stumps", "bails")), default=math.inf)
        if pe is not None and pe.t < wicket_t:
            zone = ZONES[int(pitching_zone(pe.position[0], off, r))]
            pitched = Leg(zone, float(pe.position[0]), y=float(pe.position[1]))
            k = int(np.searchsorted(traj.t, pe.t))
            if 1 <= k < len(traj.t) - 1:
                v_in, v_out = traj.velocity[k - 1], traj.velocity[min(k + 1, len(traj.t) - 1)]
                turn = (_heading(v_out) - _heading(v_in)) * off
                pace = float(math.hypot(v_out[0], v_out[1]) / math.hypot(v_in[0], v_in[1]))
        swing = swing_of(traj, pe.t if pitched is not None else min(wicket_t, float(traj.t[-1])), off)
        impact_leg = wickets = None
        predicted: list[list[float]] = []
        be = first.get("batter")
        hit_bat_first = "bat" in touches and touches["bat"] < touches.get("batter", math.inf)
        if be is not None and not hit_bat_first:
            impact_leg = Leg(IMPACTS[int(impact_zone(be.position[0], off, r))], float(be.position[0]),
                             z=float(be.position[2]), y=float(be.position[1]))  # fmt: skip
            k = max(int(np.searchsorted(traj.t, be.t)) - 1, 0)
            p, v = np.asarray(be.position, float), np.asarray(be.velocity, float)
            line: list = []
            cross = predict(pitch, p, v, traj.spin[k], traj.quaternion[k], path=line)[0]
            wickets = WICKETS[int(wickets_zone(cross[0], cross[1], r))]
            predicted = [[float(c) for c in pt] for pt in line[:: max(1, len(line) // 40)] + line[-1:]]
        kind, reason = self._decide(batter, bails_off, touches, pitched, impact_leg, wickets, hit_bat_first)
        return Decision(kind, kind, reason, swing, pitched, impact_leg, wickets, predicted, tuple(bails_off),
                        touches, speed0, turn, pace)  # fmt: skip

    @staticmethod
    def _decide(batter, bails_off, touches, pitched, impact_leg, wickets, hit_bat_first) -> tuple[str, str]:  # noqa: ANN001
        if bails_off:
            via = "off the batter " if "batter" in touches and touches["batter"] < touches.get("stumps", math.inf) else ""
            return "bowled", f"{via}onto the stumps: {' and '.join(b.replace('_', ' ') for b in bails_off)} off"
        if hit_bat_first:
            return "not out", f"hit the bat at t = {touches['bat']:.3f} s"
        if impact_leg is None:
            if "stumps" in touches:
                return "missed", "brushed the stumps, the bails stayed on"
            return "missed", "beat the bat and the stumps"
        if pitched is not None and pitched.zone == "outside leg":
            return "not out", "pitched outside leg"
        if impact_leg.zone == "outside leg":
            return "not out", "struck the batter outside the line of leg stump"
        if impact_leg.zone == "outside off" and batter.stance != "leave":
            return "not out", "struck outside off, playing a shot"
        if wickets == "missing":
            return "not out", "the tracker has it missing the stumps"
        calls = [leg for leg, z in (("impact", impact_leg.zone), ("wickets", wickets)) if z == "umpire's call"]
        if calls:
            kind = "lbw" if batter.on_field == "out" else "not out"
            return kind, f"umpire's call on {' and '.join(calls)}: the on-field {batter.on_field} stands"
        return "lbw", "pitched " + (pitched.zone if pitched else "on the full") + f", struck {impact_leg.zone}, hitting the stumps"


JUDGES.add("wicket", WicketJudge())
