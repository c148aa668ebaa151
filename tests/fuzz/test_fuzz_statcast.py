"""Fuzzed Statcast CSVs: bad rows are skipped with their reason, bad files refused with one
line; never a traceback, never a partial output file."""

import csv

from hypothesis import given

from ballthrow import BallthrowError
from ballthrow.baseball import statcast

from .record import record
from .strategies import STATCAST_ROW, statcast_csv


@given(statcast_csv())
def test_statcast_csvs(tmp_path_factory, text):
    d = tmp_path_factory.mktemp("s")
    src, out = d / "in.csv", d / "calls.csv"
    src.write_text(text, encoding="utf-8")
    try:
        summary = statcast.run(src, out, workers=1)
    except BallthrowError as e:
        msg = str(e)
        assert "\n" not in msg and msg.startswith("statcast CSV"), msg
        assert not out.exists() and sorted(p.name for p in d.iterdir()) == ["in.csv"]
        record("Statcast CSVs", "refused with one line")
        return
    rows = list(csv.DictReader(out.open(newline="")))
    assert len(rows) == summary.replayed + summary.failed
    assert sum(summary.skipped.values()) == summary.failed
    for r in rows:
        assert r["call"] in ("strike", "ball", "") and (r["call"] or r["reason"])
    record("Statcast CSVs", f"{'all' if not summary.failed else 'some' if summary.replayed else 'no'} rows replayed"
           if rows else "no rows")  # fmt: skip


def test_the_synthetic_row_is_a_real_pitch():
    """The fuzzer starts from a row that does replay (so its mutations test something)."""
    (res,) = statcast.replay([dict(STATCAST_ROW)], workers=1)
    assert res["call"] in ("strike", "ball")
