"""The numba side of :mod:`.native`: the table's symbol, three small LLVM intrinsics (an address
as a pointer and back, a call through a function address) and the dispatcher in ``mjcb_passive``.
Imported only once a simulation runs its law natively (numba takes a while to import)."""

from __future__ import annotations

import ctypes
import threading

import llvmlite.binding
import numba
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

from . import native
from .native import TABLE, TABLE_SYMBOL

# the table's layout as the dispatcher's cached code has it (numba keys that cache on this file
# alone): a count, then slots of this many words; no capacity is compiled in
SLOT = 3
if native.SLOT != SLOT:
    raise RuntimeError(f"native.SLOT is {native.SLOT}, the dispatcher's is {SLOT}: change both")

# the dispatcher's machine code names the table by this symbol, resolved when it is linked (or
# loaded from numba's cache) in this process: no address is written into the cache
llvmlite.binding.add_symbol(TABLE_SYMBOL, TABLE.ctypes.data)

APPLY = types.void(types.voidptr, types.voidptr, types.voidptr)  # (mjModel*, mjData*, block*)
PASSIVE = types.void(types.voidptr, types.voidptr)  # mjcb_passive: (const mjModel*, mjData*)
_I8P = ir.IntType(8).as_pointer()
_lock = threading.Lock()
_dispatcher: list = []


@intrinsic
def _table_address(typingctx):  # noqa: ANN001, ANN202
    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        table = builder.module.globals.get(TABLE_SYMBOL)
        if table is None:
            table = ir.GlobalVariable(builder.module, ir.IntType(64), TABLE_SYMBOL)  # external: the process's TABLE
        return builder.ptrtoint(table, ir.IntType(64))

    return types.int64(), codegen


@intrinsic
def pointer(typingctx, address):  # noqa: ANN001, ANN201
    """An address (int64) as a ``void*`` (for ``numba.carray``)."""

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.inttoptr(args[0], _I8P)

    return types.voidptr(types.int64), codegen


@intrinsic
def address(typingctx, ptr):  # noqa: ANN001, ANN201
    """A ``void*`` as its address (int64)."""

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        return builder.ptrtoint(args[0], ir.IntType(64))

    return types.int64(types.voidptr), codegen


@intrinsic
def call_apply(typingctx, function, m, d, block):  # noqa: ANN001, ANN201
    """Call the function at address ``function`` as ``void f(void*, void*, void*)``."""

    def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
        fnty = ir.FunctionType(ir.VoidType(), [_I8P, _I8P, _I8P])
        builder.call(builder.inttoptr(args[0], fnty.as_pointer()), list(args[1:]))
        return context.get_dummy_value()

    return types.void(types.int64, types.voidptr, types.voidptr, types.voidptr), codegen


def _dispatch(m, d):  # noqa: ANN001, ANN202 - compiled as mjcb_passive
    start = pointer(_table_address())
    n = numba.carray(start, 1, dtype=np.int64)[0]
    table = numba.carray(start, 1 + SLOT * n, dtype=np.int64)
    key = address(d)
    for i in range(n):
        j = 1 + SLOT * i
        if table[j] == key:
            call_apply(table[j + 1], m, d, pointer(table[j + 2]))
            return


def compile_apply(apply):  # noqa: ANN001, ANN201
    """A law's apply function (a generated module's) as a cached cfunc."""
    return numba.cfunc(APPLY, cache=True)(apply)


def dispatcher() -> ctypes._CFuncPtr:
    """The dispatcher's cfunc as a ctypes function pointer (compiled or loaded once per process)."""
    with _lock:
        if not _dispatcher:
            _dispatcher.append(numba.cfunc(PASSIVE, cache=True)(_dispatch))
        return _dispatcher[0].ctypes
