"""The sweep summary of a scene without judges (the paper's free space): where the
realisations end (mean and covariance of the final position) and how long they fly."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..pitch import Pitch
from .summary import (
    NO_JUDGE,
    SUMMARIES,
    Column,
    HeatMap,
    MomentsPartial,
    PointSummary,
    mean_cov_columns,
    mean_cov_values,
    moments_of,
)  # fmt: skip


@SUMMARIES.register(NO_JUDGE)
class FlightSummary(PointSummary):
    name = NO_JUDGE
    columns = (
        *mean_cov_columns("final_", ("x", "y", "z"), "m", "final position"),
        Column("t_end", "float", "s", "mean time of the final state"),
    )
    heat_maps = (
        HeatMap("final_x", "final x", unit="m", cmap="PuOr", centre=0.0),
        HeatMap("final_y", "final y", unit="m", cmap="PuOr", centre=0.0),
        HeatMap("final_z", "final z", unit="m", cmap="PuOr", centre=0.0),
        HeatMap("t_end", "flight time", unit="s"),
    )

    def reduce(self, pitch: Pitch, rows: np.ndarray) -> MomentsPartial:
        return MomentsPartial({}, {"final": moments_of(rows[:, 1:4]), "t_end": moments_of(rows[:, 0:1])})

    def merge(self, total: MomentsPartial | None, part: MomentsPartial) -> MomentsPartial:
        return part if total is None else total.fold(part)

    def values(self, pitch: Pitch, total: MomentsPartial, point: Any) -> dict[str, Any]:
        t = total.moments["t_end"]
        return {**mean_cov_values(total.moments["final"], "final_", ("x", "y", "z")), "t_end": float(t.mean[0])}
