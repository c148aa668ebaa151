"""The finished-points checkpoint beside a sweep's output: ``OUT.checkpoint``.

Points are reduced in grid order, so the finished ones are always a prefix of the grid. The
checkpoint is a JSON line naming the sweep (a hash of the base pitch, the grid, ``n``, the seed,
the chunk size and the columns), then one JSON line per finished point: its row, floats written
as Python reads them back exactly. ``--resume`` replays those rows and runs the rest, so a
resumed sweep writes the same bytes as one that was never interrupted. A torn last line (the
process killed mid-write) is dropped. The checkpoint goes away when the output is written."""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import time
from pathlib import Path
from typing import Any

from ..errors import InputError

FORMAT = "ballthrow-sweep-checkpoint/1"
SYNC_SECONDS = 5.0  # fsync the checkpoint at most this often


def identity(spec: dict[str, Any]) -> str:
    return hashlib.sha256(json.dumps(spec, sort_keys=True, default=repr).encode()).hexdigest()


def path_for(out: str | Path) -> Path:
    return Path(f"{out}.checkpoint")


class Checkpoint:
    def __init__(self, out: str | Path, spec: dict[str, Any]):
        self.path = path_for(out)
        self.id = identity(spec)
        self.spec = spec
        self._f = None
        self._synced = time.monotonic()
        self.points: int | None = None  # finished points in the open checkpoint (None: not opened)

    def _read(self) -> tuple[dict | None, list[list], int]:
        """The header, the complete rows and the byte length they fill."""
        try:
            data = self.path.read_bytes()
        except FileNotFoundError:
            return None, [], 0
        lines = data.split(b"\n")
        try:
            header = json.loads(lines[0])
        except ValueError:
            return {}, [], 0
        rows, end = [], len(lines[0]) + 1
        for line in lines[1:-1]:  # the last piece has no newline: torn or empty
            try:
                rows.append(json.loads(line))
            except ValueError:
                break
            end += len(line) + 1
        return header, rows, end

    def on_disk(self) -> tuple[int | None, bool]:
        """How many finished points a checkpoint already on disk holds (None: there is none), and
        whether this sweep wrote it."""
        header, rows, _ = self._read()
        if header is None:
            return None, False
        return len(rows), header.get("format") == FORMAT and header.get("id") == self.id

    def resume(self) -> list[list]:
        """The finished rows of this sweep, and the checkpoint opened to append the next ones."""
        header, rows, end = self._read()
        if header is None:
            self.start()
            return []
        if header.get("format") != FORMAT or header.get("id") != self.id:
            raise InputError(f"--resume: {self.path} was written by another sweep (pitch, grid, -n, --seed or "
                             "--chunk differ); delete it to start over")  # fmt: skip
        self._f = open(self.path, "r+b")  # noqa: SIM115 - kept open, closed by close()
        self._f.truncate(end)
        self._f.seek(end)
        self.points = len(rows)
        return rows

    def start(self) -> None:
        """A new checkpoint holding no point yet."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
        header = {"format": FORMAT, "id": self.id, "sweep": self.spec}
        tmp.write_text(json.dumps(header, default=repr) + "\n", encoding="utf-8")
        os.replace(tmp, self.path)
        self._f = open(self.path, "ab")  # noqa: SIM115 - kept open, closed by close()
        self.points = 0

    def add(self, row: list) -> None:
        self._f.write(json.dumps(row).encode() + b"\n")
        self._f.flush()
        self.points += 1
        if time.monotonic() - self._synced > SYNC_SECONDS:
            os.fsync(self._f.fileno())
            self._synced = time.monotonic()

    def close(self) -> None:
        if self._f is not None:
            with contextlib.suppress(OSError):
                os.fsync(self._f.fileno())
            self._f.close()
            self._f = None

    def remove(self) -> None:
        self.close()
        with contextlib.suppress(FileNotFoundError):
            self.path.unlink()
