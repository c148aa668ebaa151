"""The umpire's sweep summary (baseball): strike probability with its 95% Wilson interval, where
the ensemble crosses the front of the plate (mean and covariance), and the movement of the
grid point's noiseless pitch (induced vertical and horizontal break, plate speed, flight time)
from :mod:`ballthrow.baseball.movement`. SI, like every ballthrow CSV; the heat maps show
inches, mph and probabilities."""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from ..ensemble.engine import BALL, BOUNCED, STRIKE
from ..ensemble.stats import wilson_interval
from ..pitch import Pitch
from ..units import M_TO_IN, MPS_TO_MPH
from .summary import (
    SUMMARIES,
    Column,
    HeatMap,
    MomentsPartial,
    PointSummary,
    mean_cov_columns,
    mean_cov_values,
    moments_of,
)  # fmt: skip

MOVEMENT = ("ivb", "hb", "plate_speed", "flight_time")


@SUMMARIES.register("umpire")
class UmpireSummary(PointSummary):
    name = "umpire"
    columns = (
        Column("called", "int", "", "realisations called a ball or a strike"),
        Column("strikes", "int", "", "called strikes"),
        Column("bounced", "int", "", "balls that touched the ground before the plate"),
        Column("reached_plate", "int", "", "realisations that crossed the front of the plate (bounced ones included)"),
        Column("strike_probability", "float", "", "strikes / called"),
        Column("strike_probability_lo", "float", "", "95% Wilson interval, lower end"),
        Column("strike_probability_hi", "float", "", "95% Wilson interval, upper end"),
        *mean_cov_columns("plate_", ("x", "z"), "m", "plate crossing"),
        Column("ivb", "float", "m", "induced vertical break of the noiseless pitch"),
        Column("hb", "float", "m", "horizontal break of the noiseless pitch"),
        Column("plate_speed", "float", "m/s", "speed of the noiseless pitch at the front of the plate"),
        Column("flight_time", "float", "s", "noiseless pitch: release to the front of the plate"),
    )
    heat_maps = (
        HeatMap("strike_probability", "P(strike)", cmap="RdYlBu_r", limits=(0.0, 1.0),
                band=("strike_probability_lo", "strike_probability_hi")),
        HeatMap("ivb", "induced vertical break", M_TO_IN, "in", cmap="PuOr", centre=0.0),
        HeatMap("hb", "horizontal break", M_TO_IN, "in", cmap="PuOr", centre=0.0),
        HeatMap("plate_speed", "plate speed", MPS_TO_MPH, "mph", cmap="viridis"),
    )
    has_point_task = True

    def reduce(self, pitch: Pitch, rows: np.ndarray) -> MomentsPartial:
        call = rows[:, 9]
        strikes, bounced = int((call == STRIKE).sum()), int((call == BOUNCED).sum())
        crossed = np.isfinite(rows[:, 7])
        counts = {"strikes": strikes, "bounced": bounced, "called": strikes + int((call == BALL).sum()) + bounced}
        return MomentsPartial(counts, {"plate": moments_of(rows[crossed][:, 7:9])})

    def merge(self, total: MomentsPartial | None, part: MomentsPartial) -> MomentsPartial:
        return part if total is None else total.fold(part)

    def point(self, pitch: Pitch) -> tuple[float, ...]:
        from ..baseball.movement import movement
        from ..physics.simulate import simulate

        calm = pitch.replace(model=dataclasses.replace(pitch.model, noise=0.0))
        m = movement(simulate(calm))
        if m is None:
            return (math.nan,) * len(MOVEMENT)
        return tuple(math.nan if x is None else float(x) for x in (m.ivb, m.hb, m.plate_speed, m.flight_time))

    def values(self, pitch: Pitch, total: MomentsPartial, point: Any) -> dict[str, Any]:
        called, strikes = total.counts["called"], total.counts["strikes"]
        lo, hi = wilson_interval(strikes, called)
        plate = total.moments["plate"]
        return {
            "called": called,
            "strikes": strikes,
            "bounced": total.counts["bounced"],
            "reached_plate": plate.n,
            "strike_probability": strikes / called if called else math.nan,
            "strike_probability_lo": lo,
            "strike_probability_hi": hi,
            **mean_cov_values(plate, "plate_", ("x", "z")),
            **dict(zip(MOVEMENT, point, strict=True)),
        }
