"""Parameter sweeps: a grid over pitch keys (:mod:`.grid`), one ensemble per grid point split
into seeded chunks (:mod:`.plan`) that run on any executor (:mod:`.executors`: processes or
Dask), each point reduced by its judges' summaries (:mod:`.summary`) in a fixed order
(:mod:`.run`) into a CSV or Parquet table (:mod:`.output`), with a finished-points checkpoint
(:mod:`.checkpoint`) and heat maps (:mod:`.plot`)."""

from .grid import Axis, Grid, parse_grid, parse_values
from .plan import CHUNK, chunk_seed
from .run import Report, Sweep, write
from .summary import SUMMARIES, Column, HeatMap, PointSummary, RuleSummary

__all__ = [
    "CHUNK", "SUMMARIES", "Axis", "Column", "Grid", "HeatMap", "PointSummary", "Report", "RuleSummary", "Sweep",
    "chunk_seed", "parse_grid", "parse_values", "write",
]  # fmt: skip
