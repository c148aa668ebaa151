"""What one grid point's ensemble reduces to: the sweep's columns, one judge at a time.

A sweep writes, for each grid point, the grid values, ``n``, and the columns of one
:class:`PointSummary` per judge of the pitch's scene (a scene without judges uses
``SUMMARIES["flight"]``). A summary:

- reduces one chunk of the ensemble engine's rows (:data:`ballthrow.ensemble.COLUMNS`) to a small
  picklable partial, on a worker (:meth:`PointSummary.reduce`);
- merges partials in chunk order, on the driver (:meth:`PointSummary.merge`), so the result does
  not depend on the executor;
- may ask for one more task per grid point that needs no randomness, such as the noiseless
  pitch's movement (:meth:`PointSummary.point`), run on a worker too;
- turns the merged partial and that point result into its columns (:meth:`PointSummary.values`)
  and names the columns worth a heat map (:attr:`PointSummary.heat_maps`).

A judge's summary is registered under the judge's name, ``@SUMMARIES.register("referee")``, in
any module that is imported with the judge (the judge's own module is the natural place): the
sweep looks it up by the judge's name and needs no edit. The built-in ones are listed below."""

from __future__ import annotations

from abc import ABC, abstractmethod
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from ..ensemble.stats import Moments
from ..registry import Registry

if TYPE_CHECKING:
    from ..pitch import Pitch

NO_JUDGE = "flight"  # the summary of a scene without judges


@dataclass(frozen=True)
class Column:
    name: str
    kind: str  # "int", "float" or "str"
    unit: str  # SI ("" for a number without a unit)
    doc: str


@dataclass(frozen=True)
class HeatMap:
    """One panel of the heat-map figure: a column, shown times ``scale`` in ``unit``."""

    column: str
    label: str
    scale: float = 1.0
    unit: str = ""
    cmap: str = "viridis"
    limits: tuple[float, float] | None = None  # fixed colour range (e.g. 0..1 for a probability)
    centre: float | None = None  # a diverging map: colours symmetric about this value
    band: tuple[str, str] | None = None  # columns of an interval, drawn around a one-key sweep's line


class PointSummary(ABC):
    name: ClassVar[str]
    columns: ClassVar[tuple[Column, ...]]
    heat_maps: ClassVar[tuple[HeatMap, ...]] = ()
    has_point_task: ClassVar[bool] = False  # True: :meth:`point` runs once per grid point

    @abstractmethod
    def reduce(self, pitch: Pitch, rows: np.ndarray) -> Any:
        """One chunk's rows (``ensemble.run_chunk``) to a small partial (on a worker)."""

    @abstractmethod
    def merge(self, total: Any, part: Any) -> Any:
        """Fold ``part`` (the next chunk) into ``total`` (None before the first chunk)."""

    def point(self, pitch: Pitch) -> Any:
        """Work done once per grid point, without randomness (on a worker)."""
        return None

    @abstractmethod
    def values(self, pitch: Pitch, total: Any, point: Any) -> dict[str, Any]:
        """The columns of the merged partial (and the point task's result)."""


SUMMARIES: Registry[type[PointSummary]] = Registry("sweep summary", modules=("ballthrow.sweep.flight", "ballthrow.sweep.umpire"))


def summaries_for(pitch: Pitch) -> list[PointSummary]:
    """One summary per judge of the pitch's scene, or the flight summary when it has none."""
    from ..judges import judges_for

    names = [j.name for j in judges_for(pitch)] or [NO_JUDGE]
    return [SUMMARIES.get(n)() for n in names]


# ---------------------------------------------------------------------------------------------
# Reusable pieces


@dataclass
class MomentsPartial:
    """Counts by name plus running moments by name: merged exactly in order."""

    counts: dict[str, int] = field(default_factory=dict)
    moments: dict[str, Moments] = field(default_factory=dict)

    def fold(self, other: MomentsPartial) -> MomentsPartial:
        for k, v in other.counts.items():
            self.counts[k] = self.counts.get(k, 0) + v
        for k, m in other.moments.items():
            if k in self.moments:
                self.moments[k].merge(m)
            else:
                self.moments[k] = m
        return self


def moments_of(x: np.ndarray) -> Moments:
    m = Moments(x.shape[1])
    m.add(x)
    return m


def mean_cov_columns(prefix: str, names: tuple[str, ...], unit: str, what: str) -> tuple[Column, ...]:
    """Mean and upper-triangle covariance columns of a len(names)-dimensional quantity."""
    cols = [Column(f"{prefix}{a}", "float", unit, f"mean {what} {a}") for a in names]
    for i, a in enumerate(names):
        for b in names[i:]:
            cols.append(Column(f"{prefix}cov_{a}{b}", "float", f"{unit}^2", f"covariance of {what} {a} and {b}"))
    return tuple(cols)


def mean_cov_values(m: Moments | None, prefix: str, names: tuple[str, ...]) -> dict[str, float]:
    d = len(names)
    mean = m.mean if m is not None and m.n else np.full(d, np.nan)
    cov = m.cov if m is not None and m.n > 1 else np.full((d, d), np.nan)
    out = {f"{prefix}{a}": float(mean[i]) for i, a in enumerate(names)}
    for i, a in enumerate(names):
        for j in range(i, d):
            out[f"{prefix}cov_{a}{names[j]}"] = float(cov[i, j])
    return out
