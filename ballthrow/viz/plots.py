"""Figures of a trajectory: time curves (the paper's fig. 9), projections (fig. 10) and the
catcher's view of the strike zone.

Each figure function returns a :class:`matplotlib.figure.Figure` built without pyplot (no
global figure state, no display: PNG and SVG go through the Agg and SVG canvases), so tests
can read the plotted line data back. Lines carry a ``gid`` ("trajectory", "ensemble-<i>",
"release", "end", "crossing", ...) and axes a label ("y-x", "x [m]", ...) to find them by.
Everything is SI: metres, m/s, rad/s, seconds."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import matplotlib
import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Ellipse, Polygon, Rectangle

from ..baseball.umpire import UMPIRE, Call, plate_crossing
from ..baseball.zone import PLATE_FRONT_Y, PLATE_HALF_WIDTH, PLATE_XY
from ..errors import InputError, UnknownNameError
from ..outputs import atomic_path
from ..physics.trajectory import Trajectory
from ..pitch import Pitch
from ..scene.assemble import build_spec
from ..scene.registry import ARENAS
from ..units import M_TO_IN, MPS_TO_MPH

KINDS = ("time", "projections", "zone")
FORMATS = ("png", "svg")
SIZES = {"time": (12.0, 8.0), "projections": (12.0, 7.0), "ensemble": (15.0, 7.0), "zone": (6.0, 7.0)}  # inches
AXES = "xyz"
REF, FIELD_LINE, MOUND, ZONE_FILL = "black", "0.35", "#b08a5a", "#f2d94a"
CALL_COLOURS = {"strike": "#d62728", "ball": "#1f77b4", None: "0.5"}
matplotlib.rcParams["svg.hashsalt"] = "ballthrow"  # reproducible SVG ids


@dataclass(frozen=True)
class Field:
    """The field's landmarks, read from the scene's MJCF (one source of truth)."""

    mound_y: float  # centre of the mound
    mound_base: float  # radius at the ground
    mound_top: float  # radius of the flat top
    mound_height: float
    rubber: tuple[float, float, float, float]  # x half-width, y front, y back, z top



def cov_ellipse(mean: Sequence[float], cov: np.ndarray, scale: float, **kw: object) -> Ellipse:
    """The ellipse of a 2-D covariance, ``scale`` standard deviations along each principal axis
    (1 or 2 for sigma ellipses, sqrt(chi2) for a probability)."""
    vals, vecs = np.linalg.eigh(cov)
    angle = float(np.degrees(np.arctan2(vecs[1, 1], vecs[0, 1])))
    w, h = 2 * scale * np.sqrt(np.maximum(vals[::-1], 0))
    return Ellipse(tuple(mean), float(w), float(h), angle=angle, **kw)

def field_of(pitch: Pitch) -> Field | None:
    """The mound and rubber of the pitch's scene, if it has them (the field does)."""
    spec, _ = build_spec(pitch, instruments=False)
    if spec.mesh("mound") is None or spec.geom("rubber") is None:
        return None
    vert = np.array(spec.mesh("mound").uservert).reshape(-1, 3)
    radial = np.hypot(vert[:, 0], vert[:, 1])
    top = vert[:, 2] >= vert[:, 2].max() - 1e-9
    rubber = spec.geom("rubber")
    (rx, ry, rz), (_, py, pz) = rubber.size[:3], rubber.pos
    return Field(
        mound_y=float(spec.geom("mound").pos[1]),
        mound_base=float(radial[~top].max()),
        mound_top=float(radial[top].max()),
        mound_height=float(vert[:, 2].max()),
        rubber=(float(rx), float(py - ry), float(py + ry), float(pz + rz)),
    )


def _title(traj: Trajectory, what: str) -> str:
    p = traj.pitch
    m = p.model
    noise = f", noise {m.noise:g} N ({m.noise_scaling})" if m.noise else ""
    return f"{p.name} - {what}\n{p.description}\n({p.scene} scene, {p.sim.integrator}, h = {p.sim.timestep * 1e3:g} ms{noise})"


def _events(ax, traj: Trajectory) -> None:  # noqa: ANN001 - Axes
    """Dotted lines at each contact and, where there is a zone, at the plate crossing."""
    times = [(e.kind, e.t) for e in traj.events if e.velocity is not None]
    if has_zone(traj.pitch) and (c := plate_crossing(traj)) is not None:
        times.append(("plate", c.t))
    for kind, t in times:
        ax.axvline(t, color="0.5", ls=":", lw=1, gid=f"event-{kind}")


def time_curves(traj: Trajectory, ensemble: Sequence[Trajectory] = (), label: str | None = None) -> Figure:
    """Position, velocity and spin components against time, one panel each (3 x 3).
    ``ensemble`` (e.g. noisy realisations) is drawn thin beneath ``traj`` (drawn bold)."""
    fig = Figure(figsize=SIZES["time"], layout="constrained")
    axes = fig.subplots(3, 3, sharex=True)
    rows = (("position", traj.position, "", "m"), ("velocity", traj.velocity, "v", "m/s"),
            ("spin", traj.spin, "ω", "rad/s"))  # fmt: skip
    label = label or ("noiseless" if ensemble else "trajectory")
    for r, (attr, data, sym, unit) in enumerate(rows):
        for c, comp in enumerate(AXES):
            ax = axes[r, c]
            name = f"{sym}_{comp}" if sym else comp
            ax.set_label(f"{name} [{unit}]")
            for i, other in enumerate(ensemble):
                column = getattr(other, attr)[:, c]
                ax.plot(other.t, column, lw=0.8, alpha=0.7, color=f"C{i % 10}", gid=f"ensemble-{i}",
                        label=f"seed {other.meta.get('seed', i)}")  # fmt: skip
            ax.plot(traj.t, data[:, c], color=REF if ensemble else "C0", lw=1.8, gid="trajectory", label=label)
            _events(ax, traj)
            tex = name.replace("ω", r"\omega")
            ax.set_ylabel(f"${tex}$ [{unit}]")
            ax.grid(alpha=0.3)
            if r == 2:
                ax.set_xlabel("t [s]")
        _flat_panels(axes[r], [data] + [getattr(o, attr) for o in ensemble])
    handles, labels = axes[0, 0].get_legend_handles_labels()
    if ensemble:
        fig.legend(handles[-1:] + handles[:-1], labels[-1:] + labels[:-1], loc="outside right upper", fontsize=8)
    fig.suptitle(_title(traj, "time curves"), fontsize=10)
    return fig


def _flat_panels(row: Sequence, series: Sequence[np.ndarray], rel: float = 1e-9) -> None:
    """A component that stays constant to rounding (e.g. a spin component of 1e-12 rad/s
    against 20 rad/s) gets limits of +-5% of its row's scale instead of a blown-up wiggle."""
    scale = max(float(np.abs(s).max()) for s in series) or 1.0
    for c, ax in enumerate(row):
        column = np.concatenate([s[:, c] for s in series])
        if np.ptp(column) <= rel * scale:
            mid = float(column.mean())
            ax.set_ylim(mid - 0.05 * scale, mid + 0.05 * scale)


def _frame(ax, points: np.ndarray, margin: float = 0.06) -> None:  # noqa: ANN001
    """Keep ``points`` (n, 2) in view with a margin, then equal scales: the box is kept and
    the data limits grow in the short direction (they stay on autoscale, which equal scales
    with adjustable limits need). A line with no extent in one direction is no problem."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = (lo + hi) / 2
    ax.update_datalim(np.vstack([points, centre - 5e-4, centre + 5e-4]))
    ax.margins(margin)
    ax.autoscale_view()
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)


def _draw_field(ax, plane: str, field: Field, pitch: Pitch) -> list[np.ndarray]:  # noqa: ANN001
    """Plate, mound, rubber and zone in one projection; returns the points to keep in view."""
    rx, ry0, ry1, rz = field.rubber
    y0, b, t, hm = field.mound_y, field.mound_base, field.mound_top, field.mound_height
    zb, zt = pitch.zone.bottom, pitch.zone.top
    kw = {"zorder": 0}
    if plane == "y-x":
        ax.add_patch(Circle((y0, 0), b, fc=MOUND, ec="none", alpha=0.5, label="mound", **kw))
        ax.add_patch(Circle((y0, 0), t, fc=MOUND, ec=FIELD_LINE, lw=0.5, alpha=0.8, **kw))
        ax.add_patch(Rectangle((ry0, -rx), ry1 - ry0, 2 * rx, fc="white", ec=FIELD_LINE, label="rubber", **kw))
        ax.add_patch(Polygon(PLATE_XY[:, ::-1], fc="white", ec=FIELD_LINE, label="home plate", **kw))
        return [np.array([[0, -b], [y0 + b, b]])]
    if plane == "y-z":
        mound = [(y0 - b, 0), (y0 - t, hm), (y0 + t, hm), (y0 + b, 0)]
        ax.add_patch(Polygon(mound, fc=MOUND, ec="none", alpha=0.7, label="mound", **kw))
        ax.add_patch(Rectangle((0, zb), PLATE_FRONT_Y, zt - zb, fc=ZONE_FILL, ec=FIELD_LINE, alpha=0.6,
                               label="strike zone", **kw))  # fmt: skip
        ax.axhline(0, color="#3a7d2c", lw=1.5, label="ground", **kw)
        return [np.array([[0, 0], [y0 + b, zt]])]
    ax.add_patch(Rectangle((-PLATE_HALF_WIDTH, zb), 2 * PLATE_HALF_WIDTH, zt - zb, fc=ZONE_FILL, ec=FIELD_LINE,
                           alpha=0.6, label="strike zone", **kw))  # fmt: skip
    ax.add_patch(Polygon(mound_xz(field), fc=MOUND, ec="none", alpha=0.4, label="mound", **kw))
    ax.axhline(0, color="#3a7d2c", lw=1.5, label="ground", **kw)
    return [np.array([[-PLATE_HALF_WIDTH, 0], [PLATE_HALF_WIDTH, zt]])]


def mound_xz(field: Field) -> list[tuple[float, float]]:
    b, t, hm = field.mound_base, field.mound_top, field.mound_height
    return [(-b, 0), (-t, hm), (t, hm), (b, 0)]


PLANES = {"y-x": (1, 0), "y-z": (1, 2), "x-z": (0, 2)}  # horizontal, vertical axis of each projection


def projections(traj: Trajectory, ensemble: Sequence[Trajectory] = (), end_points: np.ndarray | None = None) -> Figure:
    """The trajectory on the y-x, y-z and x-z planes with equal scales, release and end
    marked, the field drawn in the field scene. With an ``ensemble`` a fourth panel shows
    where the realisations (or ``end_points``, (n, 3)) end relative to ``traj``'s end."""
    fig = Figure(figsize=SIZES["ensemble" if len(ensemble) else "projections"], layout="constrained")
    ratios = [2.2, 1.0] + ([1.0] if len(ensemble) else [])
    grid = fig.add_gridspec(2, len(ratios), width_ratios=ratios)
    axes = {"y-x": fig.add_subplot(grid[0, 0]), "y-z": fig.add_subplot(grid[1, 0]), "x-z": fig.add_subplot(grid[:, 1])}
    field = field_of(traj.pitch)
    ref_colour = REF if len(ensemble) else "C0"
    end_kind = traj.events[-1].kind if traj.events else "end"
    for plane, ax in axes.items():
        i, j = PLANES[plane]
        ax.set_label(plane)
        keep = [traj.position[:, [i, j]]] + [o.position[:, [i, j]] for o in ensemble]
        if field is not None:
            keep += _draw_field(ax, plane, field, traj.pitch)
        for n, other in enumerate(ensemble):
            ax.plot(other.position[:, i], other.position[:, j], lw=0.8, alpha=0.7, color=f"C{n % 10}",
                    gid=f"ensemble-{n}", label="seeded realisations" if n == 0 else None)  # fmt: skip
        p = traj.position
        ax.plot(p[:, i], p[:, j], color=ref_colour, lw=1.8, gid="trajectory", label="noiseless" if ensemble else "path")
        ax.plot(p[0, i], p[0, j], "o", ms=7, mfc="#2ca02c", mec="k", gid="release", label="release", zorder=5)
        ax.plot(p[-1, i], p[-1, j], "X", ms=8, mfc="#d62728", mec="k", gid="end", label=end_kind, zorder=5)
        ax.set_xlabel(f"{AXES[i]} [m]")
        ax.set_ylabel(f"{AXES[j]} [m]")
        ax.set_title(f"{plane} plane" + {"y-x": " (from above)", "y-z": " (from the side)", "x-z": " (along y)"}[plane])
        _frame(ax, np.vstack(keep))
    handles: dict[str, object] = {}
    for ax in axes.values():
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(lab, h)
    fig.legend(handles.values(), handles.keys(), loc="outside lower center", ncols=len(handles), fontsize=8)
    if len(ensemble):
        _end_spread(fig.add_subplot(grid[:, 2]), traj, ensemble, end_points)
    fig.suptitle(_title(traj, "projections (equal scales)"), fontsize=10)
    return fig


def _end_spread(ax, traj: Trajectory, ensemble: Sequence[Trajectory], end_points: np.ndarray | None) -> None:  # noqa: ANN001
    ends = np.array([o.position[-1] for o in ensemble]) if end_points is None else np.asarray(end_points)
    d = ends - traj.position[-1]
    ax.set_label("end spread")
    ax.plot(d[:, 0], d[:, 2], ".", color="0.3", ms=4, gid="end-points", label=f"{len(d)} realisations")
    for n, other in enumerate(ensemble):
        e = other.position[-1] - traj.position[-1]
        ax.plot(e[0], e[2], "o", color=f"C{n % 10}", ms=6, mec="k", gid=f"ensemble-end-{n}")
    ax.plot(0, 0, "X", ms=9, mfc=REF, mec="w", gid="reference-end", label="noiseless end")
    std = d.std(axis=0, ddof=1) if len(d) > 1 else np.zeros(3)
    ax.set_title(f"end point minus noiseless end\nstd x {std[0]:.2f} m, y {std[1]:.2f} m, z {std[2]:.2f} m", fontsize=9)
    ax.set_xlabel("Δx [m]")
    ax.set_ylabel("Δz [m]")
    ax.legend(loc="best", fontsize=8)
    _frame(ax, np.vstack([d[:, [0, 2]], [[0, 0]]]), margin=0.15)


def has_zone(pitch: Pitch) -> bool:
    """Whether an umpire judges the pitch's scene (so there is a zone to chart)."""
    return "umpire" in ARENAS.get(pitch.scene).judges


def zone_chart(traj: Trajectory, call: Call | None = None) -> Figure:
    """The catcher's view (along +y, +x to the right): zone, plate, the path and the ball,
    true size, where it crosses the front of the plate, and the umpire's ``call`` (judged
    here unless given)."""
    p = traj.pitch
    if not has_zone(p):
        raise InputError(f"the zone chart needs a scene with an umpire; {p.name!r} is in the {p.scene!r} scene")
    call_ = call if call is not None else UMPIRE.judge(traj)
    fig = Figure(figsize=SIZES["zone"], layout="constrained")
    ax = fig.add_subplot()
    ax.set_label("zone")
    zb, zt, hw, r = p.zone.bottom, p.zone.top, PLATE_HALF_WIDTH, p.ball.radius
    ax.add_artist(Rectangle((-50, -50), 100, 50, fc="#3a7d2c", alpha=0.25, zorder=0))  # no autoscale
    ax.add_patch(Rectangle((-hw, zb), 2 * hw, zt - zb, fc=ZONE_FILL, ec="k", alpha=0.5, label="strike zone", zorder=1))
    for f in (1 / 3, 2 / 3):
        ax.plot([-hw + 2 * hw * f] * 2, [zb, zt], color="k", lw=0.5, ls="--", zorder=1)
        ax.plot([-hw, hw], [zb + (zt - zb) * f] * 2, color="k", lw=0.5, ls="--", zorder=1)
    plate = [(-hw, 0), (hw, 0), (hw, -0.02), (0, -0.045), (-hw, -0.02)]  # foreshortened
    ax.add_patch(Polygon(plate, fc="white", ec="k", lw=0.8, label="home plate (foreshortened)", zorder=1))
    crossing = call_.plate
    plate_step = crossing.step + 1 if crossing is not None else len(traj) - 1
    path = traj.position[: plate_step + 1]
    ax.plot(path[:, 0], path[:, 2], color="0.3", lw=1, gid="path", label="path (catcher's view)", zorder=2)
    ax.plot(path[0, 0], path[0, 2], "o", ms=5, mfc="#2ca02c", mec="k", gid="release", label="release")
    call = call_.call
    colour = CALL_COLOURS[call]
    keep = [[-0.6, -0.08], [0.6, max(zt + 0.3, 1.6)], path[:, [0, 2]].min(axis=0), path[:, [0, 2]].max(axis=0)]
    if crossing is not None:
        c = crossing
        ax.add_patch(
            Circle((c.x, c.z), r, fc=colour, ec="k", alpha=0.85, zorder=4, label="ball at the plate (true size)")
        )
        ax.plot([c.x], [c.z], "+", color="k", ms=8, gid="crossing", zorder=5)
        keep += [[c.x - 2 * r, c.z - 2 * r], [c.x + 2 * r, c.z + 2 * r]]
        x_in, z_in = round(c.x * M_TO_IN, 1) + 0.0, round(c.z * M_TO_IN, 1) + 0.0  # + 0.0: no "-0.0"
        ax.text(0.02, 0.98, f"at the front of the plate: x = {x_in:+.1f} in, z = {z_in:.1f} in\n"
                f"t = {c.t:.3f} s, {c.speed * MPS_TO_MPH:.1f} mph", transform=ax.transAxes, fontsize=8, va="top",
                bbox={"fc": "white", "ec": "0.7", "alpha": 0.85})  # fmt: skip
    head = (call or "no call").upper()
    reason = call_.reason
    ax.set_title(f"{p.name}: {head}\n{reason}", color=colour, fontsize=11, fontweight="bold")
    ax.set_xlabel("x [m] (catcher's right)")
    ax.set_ylabel("z [m]")
    ax.secondary_xaxis("top", functions=(lambda m: m * M_TO_IN, lambda i: i / M_TO_IN)).set_xlabel("x [in]")
    ax.secondary_yaxis("right", functions=(lambda m: m * M_TO_IN, lambda i: i / M_TO_IN)).set_ylabel("z [in]")
    ax.legend(loc="best", fontsize=7)
    _frame(ax, np.array(keep, dtype=float), margin=0.02)
    return fig


def save(fig: Figure, stem: str | Path, formats: Sequence[str] = ("png",), dpi: int = 100) -> list[Path]:
    """Write ``stem.<format>`` for each format, each atomically; returns the paths."""
    paths = []
    for fmt in formats:
        if fmt not in FORMATS:
            raise UnknownNameError("image format", fmt, FORMATS)
        path = Path(f"{stem}.{fmt}")
        metadata = {"Date": None} if fmt == "svg" else {"Software": None}
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt, dpi=dpi, metadata=metadata)
        paths.append(path)
    return paths


def kinds_for(kind: str, pitch: Pitch) -> list[str]:
    """``all`` is every kind the scene has (no zone chart in free space)."""
    if kind == "all":
        return [k for k in KINDS if k != "zone" or has_zone(pitch)]
    if kind not in KINDS:
        raise UnknownNameError("plot kind", kind, [*KINDS, "all"])
    return [kind]


def plot_pitch(traj: Trajectory, out_dir: str | Path, kind: str = "all", formats: Sequence[str] = ("png",),
               dpi: int = 100) -> list[Path]:  # fmt: skip
    """Draw and save the requested kinds as ``<out_dir>/<pitch>-<kind>.<format>``."""
    paths: list[Path] = []
    for k in kinds_for(kind, traj.pitch):
        fig = {"time": time_curves, "projections": projections, "zone": zone_chart}[k](traj)
        paths += save(fig, Path(out_dir) / f"{traj.pitch.name}-{k}", formats, dpi)
    return paths
