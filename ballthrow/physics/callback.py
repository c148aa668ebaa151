"""The MuJoCo passive-force callback, safe for any number of simulations on any threads.

``mjcb_passive`` is one process-wide function pointer. ballthrow installs a single dispatcher
there: MuJoCo hands it raw ``mjData`` pointers, and the dispatcher looks the pointer up in a table
of the simulations that are running now, each with its own force law, and does nothing for any
other ``mjData`` (a renderer's, or the scratch data MuJoCo's compiler steps internally: a
Python-level callback would fail there with "engine error: Python exception raised").
:class:`PassiveForces` adds its simulation to the table on ``__enter__`` and removes it on
``__exit__`` (and if its ``MjData`` is collected), so a finished simulation leaves nothing behind.

By default the law runs natively (:mod:`.native`): the dispatcher and the law's own kernels,
compiled with numba, add the forces with no Python and no GIL in the step, so threads step in
parallel. ``BALLTHROW_NATIVE_CALLBACK=0`` (or ``PassiveForces(..., native=False)``) runs the law as
Python instead, through a ctypes trampoline, as the reference: :meth:`PassiveForces.__call__` below
is the physics both paths compute, in the same order, to the same bits. A law numba cannot compile
runs as Python too (with a :class:`~.native.NativeFallbackWarning` that says why).

A handler adds to ``qfrc_passive`` (MuJoCo may have put joint damping or fluid forces there),
never overwrites it. With RK4 MuJoCo calls it four times per step; the random force is drawn
once per step by the caller and stored in :attr:`PassiveForces.noise` (a world-frame draw held
over the step, shaped by the law's ``noise_kernel`` where it has one). An exception inside a
force law is kept, not raised into MuJoCo: the caller checks after each step
(:meth:`PassiveForces.check`), which also re-raises a Ctrl-C or SIGTERM that arrived while the
callback ran (ctypes would print it and carry on). A native law that fails (raises, or gives a
non-finite force) leaves a flag and its inputs; check() runs the Python law on them, to raise the
same error as the Python path."""

from __future__ import annotations

import ctypes
import threading
import weakref
from typing import Any

import mujoco

from .. import interrupts
from ..errors import PhysicsError
from . import native as native_
from .laws import IDENTITY, ForceLaw

_PASSIVE = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p)
_APPLY = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p)  # a native table slot's
_handlers: dict[int, PassiveForces] = {}  # mjData address -> the simulation's handler (native or Python)
_lock = threading.Lock()
_NOISE, _ERROR = native_.NOISE, native_.ERROR
_installed: list[str] = []  # what is in mjcb_passive: "python" (the ctypes dispatcher) or "native"


def _dispatch(model: int, data: int) -> None:
    try:
        handler = _handlers.get(data)
        if handler is not None and handler._block is None:
            handler()
    except BaseException as e:  # noqa: BLE001 - Ctrl-C or SIGTERM landing here: ctypes would swallow it
        if e not in interrupts.pending:
            interrupts.pending.append(e)


def _trampoline(model: int, data: int, block: int) -> None:
    """A Python law's slot in the native dispatcher's table."""
    _dispatch(model, data)


_native = _PASSIVE(_dispatch)  # kept alive for the life of the process
_native_trampoline = _APPLY(_trampoline)
_TRAMPOLINE = ctypes.cast(_native_trampoline, ctypes.c_void_p).value


def install(native: bool = False) -> None:
    """Put the dispatcher into ``mjcb_passive`` (ballthrow owns that pointer; code that installs
    its own passive callback afterwards takes the forces away): the Python one, or the native one
    (which also serves the Python laws, through their trampolines). Native, once installed, stays."""
    with _lock:
        _install(native)


def _install(native: bool) -> None:
    if native and _installed != ["native"]:
        function = native_.dispatcher()
        for key, handler in _handlers.items():  # Python laws running now: each gets its slot first
            if handler._slot is None:
                handler._slot = native_.claim(key, _TRAMPOLINE, 0)
        mujoco.set_mjcb_passive(function)
        _installed[:] = ["native"]
    elif not _installed:
        mujoco.set_mjcb_passive(_native)
        _installed[:] = ["python"]
    install.done = True  # type: ignore[attr-defined]


install.done = False  # type: ignore[attr-defined]


def active() -> int:
    """How many simulations have a handler installed now (0 when all have finished)."""
    return len(_handlers)


class PassiveForces:
    """The force law of one ball in one ``MjData``, as a context manager. ``native``: run the law
    compiled (None: as ``BALLTHROW_NATIVE_CALLBACK`` says, natively by default); a law numba
    cannot compile runs as Python, and :attr:`why_python` says why."""

    def __init__(
        self, data: mujoco.MjData, body: int, dof: int, law: ForceLaw, label: str = "pitch",
        native: bool | None = None,
    ):  # fmt: skip
        a = dof
        self._key = data._address
        # memoryviews of MjData's own buffers: item access on them is ~10x cheaper than numpy's
        self._qvel = memoryview(data.qvel[a : a + 6])
        self._qfrc = memoryview(data.qfrc_passive[a : a + 6])
        self._xmat = memoryview(data.xmat[body])
        self._xquat = memoryview(data.xquat[body])  # the attitude at this stage (MuJoCo's kinematics)
        self._attitude = law.uses_attitude
        self._force = law.kernel
        self._shape = law.noise_kernel  # None: the draw is the force (the paper's)
        self._params = law.params
        self._c = law.torque_coefficient
        self.law = law
        self.label = label
        self._noise = (0.0, 0.0, 0.0)
        self.error: BaseException | None = None
        self._finalizer: Any = None
        self._data = weakref.ref(data)
        self._slot: int | None = None
        self._block = self._b = None  # the native law's block (numpy) and a memoryview of it
        self._function = 0  # the native law's apply function
        self.why_python: str | None = "BALLTHROW_NATIVE_CALLBACK=0" if native is None else "native=False"
        if native_.enabled() if native is None else native:
            compiled = native_.compiled_for(law)
            if isinstance(compiled, int):
                self._function, self.why_python = compiled, None
                self._block = native_.block_for(data, body, dof, law)
                self._b = memoryview(self._block)
            else:
                self.why_python = compiled

    @property
    def native(self) -> bool:
        """Whether the law runs compiled in the callback (else as Python)."""
        return self._block is not None

    @property
    def noise(self) -> tuple[float, float, float]:
        """The random draw held over this step (world frame, N): set by the caller every step."""
        return self._noise

    @noise.setter
    def noise(self, value: tuple[float, float, float]) -> None:
        self._noise = value
        b = self._b
        if b is not None:
            b[_NOISE], b[_NOISE + 1], b[_NOISE + 2] = value

    def __call__(self) -> None:
        try:
            vx, vy, vz, bx, by, bz = self._qvel.tolist()
            r0, r1, r2, r3, r4, r5, r6, r7, r8 = self._xmat.tolist()
            # world-frame spin = R @ body-frame spin
            wx = r0 * bx + r1 * by + r2 * bz
            wy = r3 * bx + r4 * by + r5 * bz
            wz = r6 * bx + r7 * by + r8 * bz
            qw, qx, qy, qz = self._xquat.tolist() if self._attitude else IDENTITY
            fx, fy, fz = self._force(vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, self._params)
            nx, ny, nz = self._noise
            if self._shape is not None and (nx or ny or nz):
                nx, ny, nz = self._shape(nx, ny, nz, vx, vy, vz, wx, wy, wz, qw, qx, qy, qz, self._params)
            c = self._c
            q = self._qfrc
            q[0] += fx + nx
            q[1] += fy + ny
            q[2] += fz + nz
            q[3] -= c * bx  # torque -c omega: isotropic, so the same law in the body frame
            q[4] -= c * by
            q[5] -= c * bz
        except Exception as e:  # noqa: BLE001 - raised by check() in the caller's thread
            if self.error is None:
                self.error = e
        # an interrupt (BaseException) goes on to _dispatch, which keeps it for check()

    def check(self, t: float) -> None:
        """Re-raise an interrupt that arrived while MuJoCo ran the callback (ctypes would have
        printed and swallowed it); raise the force law's exception as a clear one-line error."""
        interrupts.raise_pending()
        b = self._b
        if b is not None and b[_ERROR] != 0.0 and self.error is None:  # the compiled law failed
            self.error = self._native_error()
        if self.error is not None:
            e = self.error
            raise PhysicsError(
                f"{self.label}: the {self.law.name!r} force law failed at t = {t:.4f} s "
                f"({e.__class__.__name__}: {e})"
            ) from e

    def _native_error(self) -> BaseException:
        """The compiled law's failure as the Python law's: the Python law run on the same state
        (its exception, where it raises one), else what the compiled law gave."""
        b, n = self._block, native_
        kind = float(b[n.ERROR])
        state = [float(x) for x in b[n.INPUTS : n.INPUTS + 10]]
        draw = [float(x) for x in b[n.INPUTS + 10 : n.INPUTS + 13]]
        try:
            force = self._force(*state, self._params)
            if self._shape is not None and any(draw):
                force = self._shape(*draw, *state, self._params)
        except Exception as e:  # noqa: BLE001 - the Python law's own error, as the Python path raises it
            return e
        where = f"at velocity {_rounded(state[:3])} m/s, spin {_rounded(state[3:6])} rad/s"
        if kind == n.ERROR_NON_FINITE:
            out = _rounded(b[n.OUTPUTS : n.OUTPUTS + 3])
            return FloatingPointError(f"the force is not finite: {out} N {where}")
        return RuntimeError(f"the compiled law raised {where}, where its Python source gives {_rounded(force)} N")

    def __enter__(self) -> PassiveForces:
        with _lock:
            if self._key in _handlers:
                raise RuntimeError("this MjData already has a force law installed")
            try:
                _install(self.native)
            except Exception as e:  # noqa: BLE001 - no native dispatcher in this process: the law runs as Python
                self._block = self._b = None
                self.why_python = native_.fallback(self.law, f"the dispatcher did not compile ({e.__class__.__name__}: {e})")
                _install(False)
            if self.native:
                self._slot = native_.claim(self._key, self._function, self._block.ctypes.data)
            elif _installed == ["native"]:
                self._slot = native_.claim(self._key, _TRAMPOLINE, 0)
            _handlers[self._key] = self
        data = self._data()
        if data is not None:  # a collected MjData takes its handler with it
            self._finalizer = weakref.finalize(data, _forget, self._key, self)
        return self

    def __exit__(self, *exc: object) -> None:
        _forget(self._key, self)
        if self._finalizer is not None:
            self._finalizer.detach()


def _rounded(xs: object) -> list[float]:
    return [float(f"{float(x):.4g}") for x in xs]


def _forget(key: int, handler: PassiveForces) -> None:
    with _lock:
        if _handlers.get(key) is handler:
            del _handlers[key]
            if handler._slot is not None:
                native_.release(handler._slot)
                handler._slot = None


interrupts.defer_inside(_dispatch, _trampoline, PassiveForces.__call__)
