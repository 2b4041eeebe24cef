"""Expressions of the GR(1) game IR.

Formulas are immutable trees (DAGs when a node object is shared, as SLUGS' ``$`` buffers
produce). Every consumer must walk them iteratively (``postorder``), never recursively: a map
spec yields formulas with 100,000 conjuncts and deep chains.

Node kinds:

- ``Const(value)``: ``True``/``False`` or an integer; enum literals are resolved to their index
  by the front end, with the type recorded (``Const(2, EnumType(...))``) so printers can name it.
- ``Var(name, primed)``: the current (``primed=False``) or next (``primed=True``) value.
- ``Not``, n-ary ``And``/``Or``, ``Implies``, ``Iff``, ``Xor``, ``Ite`` (Boolean or integer
  branches).
- ``Cmp(op, a, b)`` with ``op`` in ``== != < <= > >=`` on integer-valued operands.
- ``Arith(op, a, b)`` with ``op`` in ``+ -`` (``*`` by a constant is allowed too): exact integer
  arithmetic; the bit-blaster widens as needed, so ``x + y`` never wraps.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

from specc.ir.types import Type

CMP_OPS = ("==", "!=", "<", "<=", ">", ">=")
ARITH_OPS = ("+", "-", "*")


class Expr:
    """Base class of IR expression nodes (all frozen dataclasses)."""

    __slots__ = ()

    def children(self) -> tuple[Expr, ...]:
        return ()


@dataclass(frozen=True, eq=False)
class Const(Expr):
    value: bool | int
    type: Type | None = None  # set for enum literals so printers can name them


@dataclass(frozen=True, eq=False)
class Var(Expr):
    name: str
    primed: bool = False


@dataclass(frozen=True, eq=False)
class Not(Expr):
    arg: Expr

    def children(self):
        return (self.arg,)


@dataclass(frozen=True, eq=False)
class And(Expr):
    args: tuple[Expr, ...]

    def children(self):
        return self.args


@dataclass(frozen=True, eq=False)
class Or(Expr):
    args: tuple[Expr, ...]

    def children(self):
        return self.args


@dataclass(frozen=True, eq=False)
class Implies(Expr):
    lhs: Expr
    rhs: Expr

    def children(self):
        return (self.lhs, self.rhs)


@dataclass(frozen=True, eq=False)
class Iff(Expr):
    lhs: Expr
    rhs: Expr

    def children(self):
        return (self.lhs, self.rhs)


@dataclass(frozen=True, eq=False)
class Xor(Expr):
    lhs: Expr
    rhs: Expr

    def children(self):
        return (self.lhs, self.rhs)


@dataclass(frozen=True, eq=False)
class Ite(Expr):
    cond: Expr
    then: Expr
    other: Expr

    def children(self):
        return (self.cond, self.then, self.other)


@dataclass(frozen=True, eq=False)
class Cmp(Expr):
    op: str
    lhs: Expr
    rhs: Expr

    def __post_init__(self):
        if self.op not in CMP_OPS:
            raise ValueError(f"unknown comparison {self.op!r}")

    def children(self):
        return (self.lhs, self.rhs)


@dataclass(frozen=True, eq=False)
class Arith(Expr):
    op: str
    lhs: Expr
    rhs: Expr

    def __post_init__(self):
        if self.op not in ARITH_OPS:
            raise ValueError(f"unknown arithmetic operator {self.op!r}")

    def children(self):
        return (self.lhs, self.rhs)


TRUE = Const(True)
FALSE = Const(False)


def conj(args) -> Expr:
    """n-ary conjunction, flattening nothing and folding the trivial cases."""
    args = tuple(args)
    if not args:
        return TRUE
    if len(args) == 1:
        return args[0]
    return And(args)


def disj(args) -> Expr:
    args = tuple(args)
    if not args:
        return FALSE
    if len(args) == 1:
        return args[0]
    return Or(args)


def postorder(root: Expr, done=()) -> Iterator[Expr]:
    """Yield each distinct node (by identity) once, children before parents, without recursion.
    Nodes whose ``id`` is in ``done`` (e.g. a memo of nodes already processed) are skipped with
    everything below them."""
    seen: set[int] = set()
    stack: list[tuple[Expr, bool]] = [(root, False)]
    while stack:
        node, expanded = stack.pop()
        if expanded:
            yield node
            continue
        if id(node) in seen or id(node) in done:
            continue
        seen.add(id(node))
        stack.append((node, True))
        for c in reversed(node.children()):
            if id(c) not in seen and id(c) not in done:
                stack.append((c, False))


def variables(root: Expr) -> set[tuple[str, bool]]:
    """The ``(name, primed)`` pairs that occur in ``root``."""
    return {(n.name, n.primed) for n in postorder(root) if isinstance(n, Var)}


def dag_size(roots) -> int:
    """The number of distinct nodes (by identity) of ``roots`` together."""
    seen: set[int] = set()
    for root in roots:
        for n in postorder(root, seen):
            seen.add(id(n))
    return len(seen)


def variables_of(roots) -> set[tuple[str, bool]]:
    """The ``(name, primed)`` pairs that occur in any of ``roots``, each shared node visited
    once (linear in the DAG of all roots together, not in the sum of their trees)."""
    out: set[tuple[str, bool]] = set()
    seen: set[int] = set()
    stack = list(roots)
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if isinstance(node, Var):
            out.add((node.name, node.primed))
        else:
            stack.extend(node.children())
    return out
