"""Pictures of a sweep: for a grid with two varying keys, one heat map per summary column worth
one (strike probability, IVB, HB, plate speed for the umpire), the keys in the units they were
given in; for one varying key, the same columns as lines, with the probability's 95% band."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..errors import InputError  # noqa: E402
from ..outputs import atomic_path  # noqa: E402
from .grid import Axis  # noqa: E402
from .run import Sweep  # noqa: E402
from .summary import HeatMap  # noqa: E402

ANNOTATE = 12  # write the values in the cells of grids up to this many cells a side


def varying(sweep: Sweep) -> list[int]:
    return [j for j, a in enumerate(sweep.grid.axes) if len(a) > 1]


def check(sweep: Sweep) -> None:
    k = len(varying(sweep))
    if k not in (1, 2):
        raise InputError(f"--plot: draws grids with one or two varying keys; this one has {k}")


def panels(sweep: Sweep) -> list[HeatMap]:
    return [h for s in sweep.summaries for h in s.heat_maps]


def columns(sweep: Sweep) -> tuple[str, ...]:
    """The columns the pictures need."""
    out: list[str] = []
    for h in panels(sweep):
        out += [h.column, *(h.band or ())]
    return tuple(dict.fromkeys(out))


def _numeric(ax: Axis) -> bool:
    if ax.names:
        return False
    d = np.diff(ax.shown)
    return bool(np.all(d > 0) or np.all(d < 0))


def _edges(x: np.ndarray) -> np.ndarray:
    mid = (x[1:] + x[:-1]) / 2
    return np.concatenate([[2 * x[0] - mid[0]], mid, [2 * x[-1] - mid[-1]]])


def _coords(ax: Axis) -> tuple[np.ndarray, list[str] | None]:
    """Cell centres, and tick labels for a categorical axis."""
    if _numeric(ax):
        return np.asarray(ax.shown, float), None
    labels = [str(v) if ax.names else f"{v:g}" for v in ax.shown]
    return np.arange(len(ax), dtype=float), labels


def _label(ax: Axis) -> str:
    return ax.key if ax.names or not ax.unit else f"{ax.key} ({ax.unit})"


def draw(sweep: Sweep, data: dict[str, list], out_dir: str | Path) -> Path:
    vary = varying(sweep)
    shape = sweep.grid.shape
    arrays = {c: np.asarray(v, float).reshape(shape).squeeze(tuple(j for j in range(len(shape)) if j not in vary))
              for c, v in data.items()}  # fmt: skip
    maps = panels(sweep)
    cols = min(2, len(maps))
    rows = -(-len(maps) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.2 * cols, 4.8 * rows), dpi=110, squeeze=False)
    base = sweep.grid.base
    fig.suptitle(f"{base.name}: {sweep.n:,} pitches per grid point, seed {sweep.seed}", fontsize=12)
    for ax, h in zip(axes.flat, maps, strict=False):
        z = arrays[h.column] * h.scale
        title = f"{h.label} ({h.unit})" if h.unit else h.label
        if len(vary) == 2:
            _heat(ax, sweep.grid.axes[vary[0]], sweep.grid.axes[vary[1]], z, h, title, fig)
        else:
            band = tuple(arrays[c] * h.scale for c in h.band) if h.band else None
            _line(ax, sweep.grid.axes[vary[0]], z, band, title)
    for ax in list(axes.flat)[len(maps):]:
        ax.set_visible(False)
    fig.tight_layout()
    path = Path(out_dir) / f"{base.name}-sweep.png"
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png")
    plt.close(fig)
    return path


def _heat(ax, ya: Axis, xa: Axis, z: np.ndarray, h: HeatMap, title: str, fig) -> None:  # noqa: ANN001
    x, xl = _coords(xa)
    y, yl = _coords(ya)
    order_x, order_y = np.argsort(x), np.argsort(y)
    z = z[np.ix_(order_y, order_x)]
    x, y = x[order_x], y[order_y]
    xe, ye = _edges(x), _edges(y)
    finite = z[np.isfinite(z)]
    lo, hi = h.limits or ((float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0))
    if h.centre is not None and h.limits is None:
        half = max(abs(lo - h.centre), abs(hi - h.centre)) or 1.0
        lo, hi = h.centre - half, h.centre + half
    mesh = ax.pcolormesh(xe, ye, np.ma.masked_invalid(z), cmap=h.cmap, vmin=lo, vmax=hi, shading="flat")
    fig.colorbar(mesh, ax=ax, label=title)
    if len(x) <= ANNOTATE and len(y) <= ANNOTATE:
        counts = finite.size and np.all(finite == np.round(finite))  # counts read as counts: 599, not 599.0
        spread = float(np.ptp(finite)) if finite.size else 0.0  # enough digits to tell the cells apart
        digits = 1 if spread <= 0 else int(np.clip(np.ceil(-np.log10(spread)) + 1, 1, 3))
        for i, yy in enumerate(y):
            for j, xx in enumerate(x):
                if np.isfinite(z[i, j]):
                    dark = (z[i, j] - lo) / ((hi - lo) or 1.0)
                    ax.text(xx, yy, f"{z[i, j]:.2f}" if h.limits else f"{z[i, j]:.0f}" if counts else f"{z[i, j]:.{digits}f}", ha="center", va="center",
                            fontsize=7, color="white" if dark < 0.25 or dark > 0.75 else "black")  # fmt: skip
    elif h.limits is not None and finite.size and lo < 0.5 < hi:
        ax.contour(x, y, z, levels=[0.5], colors="k", linewidths=1.2)
    if xl:
        ax.set_xticks(x, [xl[k] for k in order_x])
    if yl:
        ax.set_yticks(y, [yl[k] for k in order_y])
    ax.set_xlabel(_label(xa))
    ax.set_ylabel(_label(ya))
    ax.set_title(title, fontsize=10)


def _line(ax, xa: Axis, z: np.ndarray, band, title: str) -> None:  # noqa: ANN001
    x, labels = _coords(xa)
    ax.plot(x, z, "o-", ms=3)
    if band is not None:
        ax.fill_between(x, band[0], band[1], alpha=0.3, label="95% interval")
        ax.legend(fontsize=8)
    if labels:
        ax.set_xticks(x, labels)
    ax.set_xlabel(_label(xa))
    ax.set_ylabel(title)
    ax.grid(alpha=0.3)
