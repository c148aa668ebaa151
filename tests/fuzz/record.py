"""Outcome counts of the fuzzers, for scripts/reliability.py (BALLTHROW_FUZZ_REPORT=file)."""

import json
import os
from collections import Counter

_counts: Counter = Counter()


def record(what: str, outcome: str) -> None:
    path = os.environ.get("BALLTHROW_FUZZ_REPORT")
    if not path:
        return
    _counts[(what, outcome)] += 1
    with open(path, "w") as f:
        json.dump([[w, o, n] for (w, o), n in sorted(_counts.items())], f)
