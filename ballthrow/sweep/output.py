"""The sweep's table, streamed row by row into a CSV or Parquet file that appears only when the
sweep is complete (:func:`ballthrow.outputs.atomic_path`). Parquet needs pyarrow, an optional
extra: ``pip install 'ballthrow[parquet]'``; its columns carry their unit and meaning as field
metadata, and its row groups hold a fixed number of rows, so the file's bytes depend on the
rows alone."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any

from ..errors import InputError
from .summary import Column

FORMATS = (".csv", ".parquet")
PARQUET_MISSING = "--out FILE.parquet needs pyarrow: pip install 'ballthrow[parquet]'"
ROW_GROUP = 4096  # rows per Parquet row group: memory stays flat


def check_format(path: str | Path) -> str:
    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        raise InputError(f"--out {str(path)!r}: the file name must end in .csv or .parquet")
    if suffix == ".parquet":
        try:
            import pyarrow  # noqa: F401
            import pyarrow.parquet  # noqa: F401
        except ImportError:
            raise InputError(PARQUET_MISSING) from None
    return suffix


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return "" if math.isnan(value) else repr(value)
    return str(value)


class CsvTable:
    """A header, then one row per grid point (floats as Python writes them back exactly)."""

    def __init__(self, path: Path, columns: list[Column]):
        self.columns = columns
        self._f = open(path, "w", encoding="utf-8", newline="")  # noqa: SIM115 - closed by close()
        self._w = csv.writer(self._f)
        self._w.writerow([c.name for c in columns])

    def write(self, row: list) -> None:
        self._w.writerow([_cell(v) for v in row])

    def close(self) -> None:
        self._f.close()


class ParquetTable:
    def __init__(self, path: Path, columns: list[Column]):
        import pyarrow as pa
        import pyarrow.parquet as pq

        self._pa = pa
        types = {"int": pa.int64(), "float": pa.float64(), "str": pa.string()}
        self.schema = pa.schema([
            pa.field(c.name, types[c.kind], metadata={"unit": c.unit, "doc": c.doc}) for c in columns
        ])  # fmt: skip
        self.columns = columns
        self._writer = pq.ParquetWriter(str(path), self.schema, compression="zstd")
        self._rows: list[list] = []

    def write(self, row: list) -> None:
        self._rows.append(row)
        if len(self._rows) == ROW_GROUP:
            self._flush()

    def _flush(self) -> None:
        if not self._rows:
            return
        cols = list(zip(*self._rows, strict=True))
        arrays = [self._pa.array(list(v), type=f.type) for v, f in zip(cols, self.schema, strict=True)]
        self._writer.write_table(self._pa.Table.from_arrays(arrays, schema=self.schema))
        self._rows = []

    def close(self) -> None:
        self._flush()
        self._writer.close()


def open_table(path: Path, columns: list[Column], suffix: str) -> CsvTable | ParquetTable:
    return ParquetTable(path, columns) if suffix == ".parquet" else CsvTable(path, columns)
