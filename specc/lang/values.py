"""The value of a checked expression (``V``) and the IR builders that fold constants."""

from __future__ import annotations

from specc.ir import expr as X

QUANT_LIMIT = 1_000_000  # copies of a quantifier body (nested quantifiers multiply)
STEP_LIMIT = 50_000_000  # evaluation steps of one formula


class V:
    """The value of a checked expression: its type, its IR (None for unresolved enum literals),
    its constant value (or None) and, for integers, the interval of its values."""

    __slots__ = ("t", "ir", "c", "lo", "hi", "et", "name", "bound", "sp")

    def __init__(self, t, ir=None, c=None, lo=0, hi=0, et=None, name="", bound=False, sp=None):
        self.t = t  # bool | int | enum | lit | err
        self.ir = ir
        self.c = c
        self.lo = lo
        self.hi = hi
        self.et = et
        self.name = name
        self.bound = bound  # constant that came from a quantifier (no range warnings)
        self.sp = sp


ERR = V("err")


def const_bool(b: bool) -> V:
    return V("bool", X.TRUE if b else X.FALSE, c=bool(b))


def const_int(i: int, bound=False) -> V:
    return V("int", X.Const(int(i)), c=int(i), lo=int(i), hi=int(i), bound=bound)


def tname(v: V) -> str:
    if v.t == "int":
        return "an integer"
    if v.t == "bool":
        return "a Boolean"
    if v.t == "enum":
        return f"an enum value of {v.et}"
    if v.t == "lit":
        return f"the enum value `{v.name}`"
    if v.t == "cell":
        return f"the map cell {v.c}"
    return "an invalid value"


# ----------------------------------------------------------------------------- IR builders with folding


def mk_not(a: V) -> V:
    if a.c is not None:
        return const_bool(not a.c)
    if isinstance(a.ir, X.Not):
        return V("bool", a.ir.arg)
    return V("bool", X.Not(a.ir))


def mk_nary(kind: str, vals: list) -> V:
    is_and = kind == "and"
    args = []
    for v in vals:
        if v.c is not None:
            if bool(v.c) != is_and:  # False in and, True in or
                return const_bool(not is_and)
            continue
        args.append(v.ir)
    if not args:
        return const_bool(is_and)
    if len(args) == 1:
        return V("bool", args[0])
    return V("bool", X.And(tuple(args)) if is_and else X.Or(tuple(args)))


def mk_impl(a: V, b: V) -> V:
    if a.c is not None:
        return b if a.c else const_bool(True)
    if b.c is not None:
        return const_bool(True) if b.c else mk_not(a)
    return V("bool", X.Implies(a.ir, b.ir))


def mk_iff(a: V, b: V, neg=False) -> V:
    if a.c is not None and b.c is not None:
        return const_bool((bool(a.c) == bool(b.c)) != neg)
    for p, q in ((a, b), (b, a)):
        if p.c is not None:
            return q if bool(p.c) != neg else mk_not(q)
    return V("bool", X.Xor(a.ir, b.ir) if neg else X.Iff(a.ir, b.ir))


CMP = {
    "==": lambda x, y: x == y,
    "!=": lambda x, y: x != y,
    "<": lambda x, y: x < y,
    "<=": lambda x, y: x <= y,
    ">": lambda x, y: x > y,
    ">=": lambda x, y: x >= y,
}
