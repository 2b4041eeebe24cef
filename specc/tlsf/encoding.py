"""The bit encoding of TLSF and AIGER files: one Boolean signal per bit.

A Boolean ``b`` is the signal ``b``; an integer ``x: lo..hi`` (an enum: its value index
``0..n-1``) is offset binary, ``x - lo`` in ``nb`` bits, least significant first, named ``x@0``,
``x@1``, ...; a one-value range has no bits. This is SLUGS' encoding (``specc.slugs``) with plain
bit names (TLSF identifiers may hold ``@`` but not ``.``). A range that is not a power of two
gets its domain constraint on the owner's side (an input's in the assumptions, an output's in
the guarantees).
"""

from __future__ import annotations

from specc.ir.types import BoolType, EnumType, IntType, Variable


def int_range(v: Variable) -> tuple[int, int]:
    t = v.type
    if isinstance(t, IntType):
        return t.lo, t.hi
    if isinstance(t, EnumType):
        return 0, len(t.values) - 1
    return 0, 1


def n_bits(v: Variable) -> int:
    if isinstance(v.type, BoolType):
        return 1
    lo, hi = int_range(v)
    return (hi - lo).bit_length()


def bit_names(v: Variable) -> list[str]:
    """The signals of ``v``, least significant bit first."""
    if isinstance(v.type, BoolType):
        return [v.name]
    return [f"{v.name}@{i}" for i in range(n_bits(v))]


def encode(v: Variable, value: int) -> list[bool]:
    """The bits of ``value`` of ``v`` (least significant first)."""
    if isinstance(v.type, BoolType):
        return [bool(value)]
    off = int(value) - int_range(v)[0]
    return [bool((off >> i) & 1) for i in range(n_bits(v))]


def decode(v: Variable, bits) -> int:
    """The value of ``v`` whose bits are ``bits`` (least significant first)."""
    if isinstance(v.type, BoolType):
        return int(bool(bits[0]))
    return int_range(v)[0] + sum(1 << i for i, b in enumerate(bits) if b)
