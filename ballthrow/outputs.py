"""Writing output files so that a failure never leaves a half-written one behind."""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

from .errors import InputError


def check_writable(path: str | Path) -> Path:
    """Fail early, before any work, with a clear message, when ``path`` cannot be created: it is
    a directory, a parent is a file, or the nearest existing folder does not take a new file (a
    probe file is made there and removed at once; root ignores permission bits, not read-only
    file systems)."""
    p = Path(path)
    if p.is_dir():
        raise InputError(f"output {str(p)!r} is a directory; give a file name")
    folder = p.parent if str(p.parent) else Path(".")
    while not folder.exists():
        folder = folder.parent
    if not folder.is_dir():
        raise InputError(f"output {str(p)!r}: {str(folder)!r} is not a directory")
    try:
        with tempfile.TemporaryFile(dir=folder, prefix=".ballthrow-probe-"):
            pass
    except OSError as e:
        raise InputError(f"output {str(p)!r}: cannot write in {str(folder)!r} ({e.strerror or e})") from None
    return p


def check_folder(path: str | Path, flag: str = "--out") -> Path:
    """The same early check for an output folder (made later if missing)."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise InputError(f"{flag}: {str(p)!r} is a file, not a folder")
    try:
        check_writable(p / ".ballthrow-output")
    except InputError as e:
        raise InputError(f"{flag}: {str(e).split(': ', 1)[1]}") from None
    return p


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it to ``path`` only if the block succeeds."""
    p = check_writable(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{p.stem}-", suffix=f".partial{p.suffix}", dir=p.parent)
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, p)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def atomic_text(path: str | Path) -> Iterator:
    with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8", newline="") as f:
        yield f
