"""The movement chart, as Baseball Savant draws it: horizontal break against induced vertical
break (inches, Statcast's pfx_x and pfx_z), one colour per pitch type; behind it a day's
pitches by type (from a Statcast CSV or DataFrame), in front each pitch type's measured cloud
as a 90% ellipse with its mean, and the simulated pitches.

Built without pyplot (no global state); artists carry a ``gid`` ("background-FF",
"ellipse-<name>", "measured-<name>", "pitch-<name>") so tests read them back."""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from ..baseball.statcast import read_rows
from ..outputs import atomic_path
from ..units import M_TO_IN
from ..viz.plots import cov_ellipse

# Baseball Savant's pitch-type colours
PITCH_COLOURS = {
    "FF": "#d22d49", "SI": "#fe9d00", "FC": "#933f2c", "SL": "#eee716", "ST": "#ddb33a", "SV": "#93afd4",
    "CU": "#00d1ed", "KC": "#6236cd", "CS": "#0068ff", "CH": "#1dbe3a", "FS": "#3bacac", "FO": "#55ccab",
    "SC": "#60db33", "KN": "#867a08", "EP": "#888888",
}  # fmt: skip
OTHER = "#555555"
CHI2_90 = 4.605  # chi-square, 2 degrees of freedom, 90%: the ellipse holding 90% of a Gaussian cloud


@dataclass(frozen=True)
class ChartPitch:
    name: str
    hb: float  # m (simulated, or the only value)
    ivb: float  # m
    pitch_type: str = ""
    measured: tuple[float, float] | None = None  # the measured mean (hb, ivb), m
    cov: tuple[tuple[float, float], tuple[float, float]] | None = None  # of the measured (hb, ivb), m^2


def colour(pitch_type: str, i: int = 0) -> str:
    if pitch_type in PITCH_COLOURS:
        return PITCH_COLOURS[pitch_type]
    cycle = ["#1f77b4", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"]
    return cycle[i % len(cycle)]


PFX_ROUNDING = 1.2  # in: Statcast's CSVs round pfx_x and pfx_z to 0.1 ft


def background_points(source: Any, jitter: bool = True) -> dict[str, np.ndarray]:
    """The pitches of a Statcast CSV or DataFrame by type: (pfx_x, pfx_z) in inches, spread
    uniformly (a fixed seed) over the 0.1 ft cell each was rounded to, so the cloud does not
    print as a grid."""
    _, rows = read_rows(source, ("pitch_type", "pfx_x", "pfx_z"))
    out: dict[str, list[tuple[float, float]]] = defaultdict(list)
    for r in rows:
        try:
            x, z = float(r["pfx_x"]) * 12, float(r["pfx_z"]) * 12
        except (TypeError, ValueError):
            continue
        if np.isfinite(x) and np.isfinite(z) and str(r["pitch_type"]).strip():
            out[str(r["pitch_type"])].append((x, z))
    rng = np.random.default_rng(0)
    spread = PFX_ROUNDING if jitter else 0.0
    return {
        k: np.array(v) + rng.uniform(-spread / 2, spread / 2, (len(v), 2))
        for k, v in sorted(out.items(), key=lambda kv: -len(kv[1]))
    }


def movement_chart(pitches: list[ChartPitch], background: Any = None, title: str = "") -> Figure:
    fig = Figure(figsize=(7.5, 7.0), dpi=120)
    ax = fig.add_subplot()
    if background is not None:
        points = background if isinstance(background, dict) else background_points(background)
        for i, (kind, pts) in enumerate(points.items()):
            ax.scatter(pts[:, 0], pts[:, 1], s=5, alpha=0.18, color=PITCH_COLOURS.get(kind, OTHER), lw=0,
                       gid=f"background-{kind}", label=f"{kind} ({len(pts)})" if i < 10 else None)  # fmt: skip
    for i, p in enumerate(pitches):
        c = colour(p.pitch_type, i)
        if p.cov is not None and p.measured is not None:
            mean = np.array(p.measured) * M_TO_IN
            ax.add_patch(cov_ellipse(mean, np.array(p.cov) * M_TO_IN**2, math.sqrt(CHI2_90), fill=False, lw=1.8, color=c,
                                  gid=f"ellipse-{p.name}"))  # fmt: skip
        if p.measured is not None:
            ax.plot(*(np.array(p.measured) * M_TO_IN), "o", ms=11, mfc="none", mec="k", mew=1.5,
                    gid=f"measured-{p.name}")  # fmt: skip
        x, z = p.hb * M_TO_IN, p.ivb * M_TO_IN
        ax.plot(x, z, "D", ms=8, color=c, mec="k", mew=1.0, gid=f"pitch-{p.name}")
        ax.annotate(p.name, (x, z), xytext=(7, 6), textcoords="offset points", fontsize=8)
    ax.axhline(0, color="0.4", lw=0.8)
    ax.axvline(0, color="0.4", lw=0.8)
    lim = max(25.0, *(abs(v) * M_TO_IN + 4 for p in pitches for v in (p.hb, p.ivb)))
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.set_xlabel("horizontal break, HB (in): catcher's view, + toward first base")
    ax.set_ylabel("induced vertical break, IVB (in)")
    note = "diamonds: simulated; circles and 90% ellipses: measured" if any(p.measured for p in pitches) else ""
    ax.set_title("\n".join(s for s in (title, note) if s), fontsize=10)
    if background is not None:
        ax.legend(loc="lower left", fontsize=7, markerscale=2, title="the file's pitches", title_fontsize=7)
    return fig


def save(fig: Figure, path: str | Path) -> Path:
    path = Path(path)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=path.suffix.lstrip(".") or "png")
    return path


def arsenal_pitches(arsenal: Any) -> list[ChartPitch]:
    """The chart's pitches of an :class:`~.arsenal.Arsenal`: simulated, measured mean and cloud."""
    return [
        ChartPitch(p.measured.pitch_type, p.simulated.hb, p.simulated.ivb, p.measured.pitch_type,
                   (p.measured.hb, p.measured.ivb), p.measured.movement_cov)  # fmt: skip
        for p in arsenal.pitches
    ]
