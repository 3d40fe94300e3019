"""Atomic counters and flags for compiled kernels that share work (numba has none of its own).

The sweep's threads take rows from a shared counter (so a thread the OS slows down takes fewer),
and a row's second pass waits until its first pass is published. Sequentially consistent
read-modify-write for the counter; release stores and acquire loads for the flags.
"""

from __future__ import annotations

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

__all__ = ["claim", "is_published", "publish"]


def _slot(context, builder, array_type, array, index):
    arr = context.make_array(array_type)(context, builder, array)
    return cgutils.get_item_pointer(context, builder, array_type, arr, [index])


@intrinsic
def claim(typingctx, counters, index):
    """Atomically add 1 to ``counters[index]`` (an int64 array) and return its value before."""
    sig = types.int64(counters, index)

    def codegen(context, builder, signature, args):
        ptr = _slot(context, builder, signature.args[0], args[0], args[1])
        return builder.atomic_rmw("add", ptr, ir.Constant(ir.IntType(64), 1), "seq_cst")

    return sig, codegen


@intrinsic
def publish(typingctx, flags, index):
    """Set ``flags[index]`` (an int64 array) to 1 after every write before it (release)."""
    sig = types.void(flags, index)

    def codegen(context, builder, signature, args):
        ptr = _slot(context, builder, signature.args[0], args[0], args[1])
        builder.store_atomic(ir.Constant(ir.IntType(64), 1), ptr, "release", 8)
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def is_published(typingctx, flags, index):
    """Whether ``flags[index]`` is set, seeing every write made before it was (acquire)."""
    sig = types.boolean(flags, index)

    def codegen(context, builder, signature, args):
        ptr = _slot(context, builder, signature.args[0], args[0], args[1])
        value = builder.load_atomic(ptr, "acquire", 8)
        return builder.icmp_signed("!=", value, ir.Constant(ir.IntType(64), 0))

    return sig, codegen
