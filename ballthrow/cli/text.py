"""Human and machine summaries of a trajectory, in the units people read."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

from ..units import MPS_TO_KMH, MPS_TO_MPH, RADS_TO_RPM

if TYPE_CHECKING:
    from ..throw import Throw



def _speed(v: np.ndarray) -> str:
    s = float(np.linalg.norm(v))
    return f"{s:.2f} m/s ({s * MPS_TO_MPH:.1f} mph, {s * MPS_TO_KMH:.1f} km/h)"


def _vec(x: np.ndarray, unit: str) -> str:
    return "(" + ", ".join(f"{c:+.3f}" for c in x) + f") {unit}"


def text(throw: Throw) -> str:
    traj = throw.trajectory
    p = traj.pitch
    lines = [
        f"pitch      {p.name}  (scene {p.scene}, model {p.model.name}, {p.sim.integrator}, h = {p.sim.timestep * 1e3:g} ms)",
        f"release    at {_vec(traj.position[0], 'm')}, {_speed(traj.velocity[0])}, "
        f"spin {np.linalg.norm(traj.spin[0]) * RADS_TO_RPM:.0f} rpm",
        f"final      t = {traj.t[-1]:.3f} s at {_vec(traj.position[-1], 'm')}, {_speed(traj.velocity[-1])}, "
        f"spin {np.linalg.norm(traj.spin[-1]) * RADS_TO_RPM:.0f} rpm",
    ]
    for e in traj.events:
        speed = f", {_speed(np.array(e.velocity))}" if e.velocity is not None else ""
        lines.append(f"event      {e.kind:<13} t = {e.t:.4f} s at {_vec(np.array(e.position), 'm')}{speed}")
    for v in throw.verdicts.values():
        lines.extend(v.text_lines() if hasattr(v, "text_lines") else [f"verdict    {v.outcome}"])
    if throw.extras.get("movement"):
        lines.append(movement_table(throw.extras["movement"]))
    return "\n".join(lines)


def ensemble_text(pitch, out: dict[str, Any]) -> str:  # noqa: ANN001 - Pitch
    from ..ensemble.rules import rule_for

    lines = [f"ensemble   {pitch.name}: {out['n']} realisations in {out['seconds']:.2f} s "
             f"({out['pitches_per_second']:.0f} pitches/s)"]  # fmt: skip
    lines += rule_for(pitch).text(out)
    mean = out["final_mean"]
    lines.append(
        f"final      mean position {_vec(np.array(mean[:3]), 'm')}, velocity {_vec(np.array(mean[3:]), 'm/s')}"
    )
    if "plot" in out:
        lines.append(f"plot       {out['plot']}")
    return "\n".join(lines)


def movement_table(m: dict[str, Any]) -> str:
    """The Statcast-style numbers of :func:`ballthrow.movement.attach`, as a small table."""
    from ..baseball.spin import format_axis

    tilt = "" if m["spin_tilt"] is None else f", tilt {m['spin_tilt']}"
    axis = "-" if m["spin_axis_deg"] is None else f"{format_axis(m['spin_axis_deg'])} deg"
    rows = [
        ("release speed", f"{m['release_speed_mph']:7.1f} mph"),
        ("plate speed", f"{m['plate_speed_mph']:7.1f} mph"),
        ("flight time", f"{m['flight_time']:7.3f} s"),
        ("induced vertical break", f"{m['induced_vertical_break_in']:+7.1f} in"),
        ("horizontal break", f"{m['horizontal_break_in']:+7.1f} in  (+ toward the catcher's right)"),
        ("vertical drop", f"{m['vertical_drop_in']:7.1f} in  (gravity included)"),
        ("plate_x", f"{m['plate_x_ft']:+7.2f} ft  ({m['plate_x_in']:+6.1f} in)"),
        ("plate_z", f"{m['plate_z_ft']:+7.2f} ft  ({m['plate_z_in']:+6.1f} in)"),
        ("release spin", f"{m['spin_rate_rpm']:7.0f} rpm, axis {axis}{tilt} ({m['hand']}HP)"),
        ("spin efficiency", f"{100 * m['active_spin']:7.0f} %  (gyro degree {m['gyro_degree']:.0f} deg)"),
        ("Bauer units", f"{m['bauer_units']:7.1f} rpm/mph"),
    ]
    head = "movement   as Statcast defines it: against the release line at the plate, gravity's drop removed"
    return "\n".join([head] + [f"  {k:<24}{v}" for k, v in rows])
