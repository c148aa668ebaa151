"""The sweep summary of a scene without judges (the paper's free space): where the
realisations end (mean and covariance of the final position) and how long they fly."""

from __future__ import annotations

from typing import Any

from ..ensemble.engine import Summary
from ..pitch import Pitch
from .summary import NO_JUDGE, SUMMARIES, Column, HeatMap, RuleSummary, mean_cov_columns, mean_cov_values


@SUMMARIES.register(NO_JUDGE)
class FlightSummary(RuleSummary):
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

    def values(self, pitch: Pitch, total: Summary, point: Any) -> dict[str, Any]:
        return {**mean_cov_values(total.final, "final_", ("x", "y", "z")), "t_end": float(total.t_end.mean[0])}
