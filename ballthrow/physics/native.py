"""The force laws in MuJoCo's passive callback without Python: each law's own scalar kernel,
compiled with numba into a C function that ``mjcb_passive`` reaches with no GIL.

Three pieces, all numba ``cfunc``s cached on disk, none with an address baked in:

- the **dispatcher** (:mod:`.native_jit`), the one function in ``mjcb_passive``: it looks the
  ``mjData`` pointer MuJoCo hands it up in :data:`TABLE` (a process-wide array: a count, then
  slots of (mjData address, function address, block address)) and calls the slot's function, or
  does nothing for an ``mjData`` that is not there (a renderer's, the scratch data MuJoCo's
  compiler steps). The code finds the table through a symbol the process defines at run time
  (:data:`TABLE_SYMBOL`), so the cached machine code holds no address;
- one **apply** function per law (:mod:`.passive_kernel`, a template bound to the law's kernels,
  compiled under a file name that hashes every source it comes from, as the ensemble engine's
  kernels are: an edited law is never served from a stale cache), which adds the force and the
  spin torque to the ball's rows of ``qfrc_passive``;
- one **block** per simulation, a float64 array the caller fills once per run (:data:`QVEL` ..
  :data:`NPARAMS`: the addresses of the ball's rows in that ``mjData`` and the law's parameters;
  :data:`C`) and once per step (the held random draw, :data:`NOISE`), and in which apply leaves a
  failure (:data:`ERROR`, with the state it was called in, :data:`INPUTS`).

A simulation whose law runs as Python (``BALLTHROW_NATIVE_CALLBACK=0``, or a law numba cannot
compile) has a slot too, whose function is the Python callback's ctypes trampoline: both kinds run
side by side. The law's Python source stays the reference (a test flies every law both ways)."""

from __future__ import annotations

import hashlib
import importlib.util
import inspect
import os
import re
import sys
import tempfile
import threading
import warnings
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING

import numpy as np

from ..errors import InputError

if TYPE_CHECKING:
    from .laws import ForceLaw

ENV = "BALLTHROW_NATIVE_CALLBACK"  # "0": every law runs as Python in the callback (the reference)

# a simulation's block: float64 words; the first five hold integers (addresses, a count)
QVEL, QFRC, XMAT, XQUAT, NPARAMS = range(5)  # the ball's rows in the mjData; how many parameters
C = 5  # the torque coefficient c (torque -c omega)
NOISE = 6  # 3 words: the random draw held over this step (world frame)
ERROR = 9  # 0: no failure; else ERROR_FORCE, ERROR_SHAPE or ERROR_NON_FINITE
INPUTS = 10  # 13 words: v, omega (world), q, the held draw at the first failure
OUTPUTS = 23  # 3 words: the non-finite force
HEADER = 26  # the law's parameters follow
ERROR_FORCE, ERROR_SHAPE, ERROR_NON_FINITE = 1.0, 2.0, 3.0
ATTITUDE_LENGTH = 4

CAPACITY = 4096  # simulations with forces at once in one process
SLOT = 3  # words per slot: mjData address, function address, block address
TABLE_LENGTH = 1 + SLOT * CAPACITY
TABLE = np.zeros(TABLE_LENGTH, dtype=np.int64)  # [0]: slots in use (a high-water mark); then the slots
TABLE_SYMBOL = "ballthrow_passive_table"  # the name under which the compiled dispatcher finds TABLE

_TEMPLATE_FILE = Path(__file__).with_name("passive_kernel.py")
_JIT_FILE = Path(__file__).with_name("native_jit.py")
_BIND = re.compile(r"^def _force\(.*?# BIND-END\n", re.M | re.S)
_lock = threading.Lock()
_laws: dict[tuple[type, str], int | str] = {}  # (law class, digest) -> apply's address, or why not
_known: dict[type, tuple[tuple, int | str]] = {}  # law class -> (its files' stamps, _laws' entry)
_warned: set[type] = set()


class NativeFallbackWarning(UserWarning):
    """A force law runs as Python in the MuJoCo callback: numba could not compile it."""


def enabled() -> bool:
    """Whether the callback runs laws natively (``BALLTHROW_NATIVE_CALLBACK``: 1, the default, or 0)."""
    value = os.environ.get(ENV, "1").strip()
    if value not in ("0", "1", ""):
        raise InputError(f"{ENV}: {value!r} is not 0 (the force laws run as Python) or 1 (natively, the default)")
    return value != "0"


def cache_dir() -> Path:
    """Where the compiled kernels live: ``$BALLTHROW_CACHE_DIR``, else ``$XDG_CACHE_HOME/ballthrow``
    (``~/.cache/ballthrow``), else a folder in the temporary directory; ``kernels`` under it."""
    for candidate in (
        os.environ.get("BALLTHROW_CACHE_DIR"),
        os.path.join(os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "ballthrow"),
        os.path.join(tempfile.gettempdir(), f"ballthrow-cache-{os.getuid() if hasattr(os, 'getuid') else 0}"),
    ):
        if not candidate:
            continue
        path = Path(candidate) / "kernels"
        try:
            path.mkdir(parents=True, exist_ok=True)
        except OSError:
            continue
        if os.access(path, os.W_OK):
            return path
    raise OSError("no writable directory for ballthrow's compiled kernels; set BALLTHROW_CACHE_DIR")


def _binding(fn: object, name: str) -> str:
    """Source lines that bind ``name`` to the function ``fn`` (module-level, or a class's staticmethod)."""
    module, qualname = fn.__module__, fn.__qualname__
    if "<locals>" in qualname:
        raise ValueError(f"{module}.{qualname} is defined inside a function (numba's cache cannot find it)")
    owner, _, attr = qualname.rpartition(".")
    if not owner:
        return f"from {module} import {attr} as {name}  # noqa: E402\n"
    return f"import {module} as {name}_module  # noqa: E402\n{name} = {name}_module.{qualname}\n"


def source_for(law: type[ForceLaw]) -> str:
    """:mod:`.passive_kernel`'s source with the law's kernels bound."""
    shape = law.shaped_noise()
    bind = (
        _binding(law.kernel, "_law") + _binding(shape, "_law_noise")
        # called, not inlined into apply (numba's try/except does not catch what an inlined law raises)
        + "_force = numba.njit(cache=True)(_law)\n"
        + "_shape = numba.njit(cache=True)(_law_noise)\n"
        + f"_ATTITUDE = {bool(law.uses_attitude)}\n_SHAPED = {law.noise_kernel is not None}\n"
    )  # fmt: skip
    src, n = _BIND.subn(bind.replace("\\", "\\\\"), _TEMPLATE_FILE.read_text(encoding="utf-8"), count=1)
    if n != 1:
        raise RuntimeError("passive_kernel.py lost its '_force ... # BIND-END' placeholders")
    return f"# generated by ballthrow.physics.native for force law {law.name!r}; do not edit\n" + src


def _digest(law: type[ForceLaw], source: str) -> str:
    """The generated source, this module, the dispatcher's and every module the law's kernels use."""
    h = hashlib.sha256(source.encode())
    for path in (Path(__file__), _JIT_FILE):
        h.update(path.read_bytes())
    for module in law.source_modules():
        h.update(module.__name__.encode())
        h.update(inspect.getsource(module).encode())
    return h.hexdigest()[:16]


def _jit() -> ModuleType:
    from . import native_jit  # numba is imported only once a simulation runs a law natively

    return native_jit


def _compile(law: type[ForceLaw], source: str, digest: str) -> int:
    name = f"passive_{re.sub(r'[^A-Za-z0-9_]', '_', law.name)}_{digest}"
    path = cache_dir() / f"{name}.py"
    if not path.exists():
        tmp = path.with_suffix(f".{os.getpid()}.{threading.get_ident()}.tmp")
        tmp.write_text(source, encoding="utf-8")
        os.replace(tmp, path)  # atomic: another process writing the same file writes the same bytes
    spec = importlib.util.spec_from_file_location(f"_ballthrow_kernels.{name}", path)
    module: ModuleType = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    module.apply_native = _jit().compile_apply(module.apply)
    return int(module.apply_native.address)


def compiled_for(law: type[ForceLaw] | ForceLaw) -> int | str:
    """The address of the law's compiled apply function (compiled, or loaded from the cache), or
    a one-line reason why it runs as Python instead (warned about once per law)."""
    cls = law if isinstance(law, type) else type(law)
    stamps = _stamps(cls)
    known = _known.get(cls)
    if known is not None and known[0] == stamps:  # no source file changed since: no need to hash them
        return known[1] if isinstance(known[1], int) else _fallback(cls, known[1])
    try:
        source = source_for(cls)
        key = (cls, _digest(cls, source))
    except Exception as e:  # noqa: BLE001 - a law we cannot even read: it runs as Python
        return _fallback(cls, f"its source could not be bound ({e.__class__.__name__}: {e})")
    with _lock:
        if key not in _laws:
            try:
                _laws[key] = _compile(cls, source, key[1])
            except Exception as e:  # noqa: BLE001 - numba's typing errors, an unreadable cache
                first = str(e).strip().splitlines()[0] if str(e).strip() else ""
                _laws[key] = f"numba could not compile it ({e.__class__.__name__}: {first})"
        out = _laws[key]
        if stamps is not None:
            _known[cls] = (stamps, out)
    return out if isinstance(out, int) else _fallback(cls, out)


def fallback(law: ForceLaw, reason: str) -> str:
    """Warn (once per law) that ``law`` runs as Python for ``reason``; the reason."""
    return _fallback(type(law), reason)


def _stamps(cls: type[ForceLaw]) -> tuple | None:
    """The files a law's compiled code comes from, as (path, mtime, size): None if one has no file."""
    try:
        paths = [_TEMPLATE_FILE, Path(__file__), _JIT_FILE, *(Path(m.__file__) for m in cls.source_modules())]
        return tuple((str(p), (st := p.stat()).st_mtime_ns, st.st_size) for p in paths)
    except (OSError, TypeError, AttributeError):
        return None


def _fallback(cls: type, reason: str) -> str:
    if cls not in _warned:
        _warned.add(cls)
        warnings.warn(f"the {cls.name!r} force law runs as Python in the MuJoCo callback: {reason}",
                      NativeFallbackWarning, stacklevel=3)  # fmt: skip
    return reason


def dispatcher() -> object:
    """The compiled dispatcher, as a ctypes function pointer for ``mujoco.set_mjcb_passive``."""
    return _jit().dispatcher()


def block_for(data: object, body: int, dof: int, law: ForceLaw) -> np.ndarray:
    """A simulation's block: the ball's rows in ``data`` (an ``MjData``), the law's c and parameters."""
    params = np.asarray(law.params, dtype=np.float64).reshape(-1)
    block = np.zeros(HEADER + len(params), dtype=np.float64)
    head = block[:NPARAMS + 1].view(np.int64)
    head[QVEL] = data.qvel.ctypes.data + 8 * dof
    head[QFRC] = data.qfrc_passive.ctypes.data + 8 * dof
    head[XMAT] = data.xmat.ctypes.data + 72 * body
    head[XQUAT] = data.xquat.ctypes.data + 32 * body
    head[NPARAMS] = len(params)
    block[C] = law.torque_coefficient
    block[HEADER:] = params
    return block


def claim(data_address: int, function: int, block: int) -> int:
    """Put a simulation in the table (its mjData, the function to call, its block's address); its slot."""
    with _lock:
        keys = TABLE[1::SLOT]
        free = np.flatnonzero(keys == 0)
        if not len(free):
            raise RuntimeError(f"more than {CAPACITY} simulations with forces at once in one process")
        i = int(free[0])
        j = 1 + SLOT * i
        TABLE[j + 1], TABLE[j + 2] = function, block
        TABLE[j] = data_address  # last: a dispatcher on another thread sees a whole slot or none
        TABLE[0] = max(int(TABLE[0]), i + 1)
        return i


def release(slot: int) -> None:
    """Take a simulation out of the table."""
    with _lock:
        j = 1 + SLOT * slot
        TABLE[j] = 0
        TABLE[j + 1] = TABLE[j + 2] = 0
        keys = TABLE[1 : 1 + SLOT * int(TABLE[0]) : SLOT]
        used = np.flatnonzero(keys)
        TABLE[0] = int(used[-1]) + 1 if len(used) else 0


def in_use() -> int:
    """How many slots are taken now."""
    return int(np.count_nonzero(TABLE[1::SLOT]))
