"""Monte Carlo ensembles of a stochastic pitch: the engine (:mod:`.engine`), its compiled step
(:mod:`.kernel`, :mod:`.compiled`), streaming statistics (:mod:`.stats`) and the zone chart
(:mod:`.plot`)."""

from .engine import (
    BALL,
    BOUNCED,
    CALL_NAMES,
    CHUNK,
    COLUMNS,
    NO_CALL,
    STRIKE,
    Summary,
    chunk_seeds,
    columns_for,
    release_states,
    run,
    run_chunk,
)  # fmt: skip

__all__ = [
    "BALL", "BOUNCED", "CALL_NAMES", "CHUNK", "COLUMNS", "NO_CALL", "STRIKE", "Summary", "chunk_seeds", "columns_for",
    "release_states", "run", "run_chunk",
]  # fmt: skip
