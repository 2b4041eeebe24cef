"""The bit encoding of variables: offset binary, least significant bit first.

Every variable ``v`` of type ``lo..hi`` (enum: ``0..n-1``, bool: one bit) gets
``k = max(1, ceil(log2(hi - lo + 1)))`` bits holding the unsigned number ``value - lo``. Offset
binary needs the fewest bits for any range (negative ranges included) and makes ``v == c`` a
single cube. Bit ``i`` of ``v`` is the BDD variable ``"v#i"``; its next-state copy ``"v#i'"``.
"""

from __future__ import annotations

from collections.abc import Sequence

from specc.bdd import Manager
from specc.ir.types import BoolType, EnumType, IntType, Variable


def nbits(size: int) -> int:
    return max(1, (size - 1).bit_length())


def var_bits(v: Variable) -> int:
    """How many state bits encode ``v`` (offset binary over its range, as BitBlaster declares)."""
    lo, hi = var_range(v.type)
    return nbits(hi - lo + 1)


def bits_cube(mgr: Manager, names: Sequence[str], u: int):
    """The BDD of the bits ``names`` (least significant first) spelling the unsigned ``u``."""
    r = mgr.true
    for i in reversed(range(len(names))):
        x = mgr.var(names[i])
        r = r & (x if (u >> i) & 1 else ~x)
    return r


def var_range(t) -> tuple[int, int]:
    if isinstance(t, BoolType):
        return 0, 1
    if isinstance(t, IntType):
        return t.lo, t.hi
    if isinstance(t, EnumType):
        return 0, len(t.values) - 1
    raise TypeError(f"unknown type {t!r}")


def width(lo: int, hi: int) -> int:
    """Two's complement width that holds every integer in lo..hi."""
    w = 1
    while not (-(1 << (w - 1)) <= lo and hi <= (1 << (w - 1)) - 1):
        w += 1
    return w
