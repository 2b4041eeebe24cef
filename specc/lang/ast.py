"""The .spec abstract syntax tree. Every node keeps its source span.

Spans are ``(line, col, end_line, end_col)`` tuples (1-based, end exclusive) relative to the file
the node came from; ``SourceFile.span(sp)`` turns one into a ``specc.diagnostics.Span``.

Expressions are one generic node type ``Ex(kind, args, value, sp)`` so that every pass can walk
them iteratively (a map spec can hold formulas with 100,000 conjuncts):

=========  ===========================================  ==========================
kind       args                                         value
=========  ===========================================  ==========================
num        ()                                           int
bool       ()                                           True / False
name       ()                                           identifier
call       argument expressions                         (name, name span)
prime      (operand,)                                   None   (``x'``)
next       (operand,)                                   None   (``next(x)``)
not        (operand,)                                   None
and / or   operands (n-ary, flat)                       None
impl, iff  (lhs, rhs)                                   None
cmp        (lhs, rhs)                                   "==" "!=" "<" "<=" ">" ">="
arith      operands                                     tuple of operators ("+", "-", "*")
neg        (operand,)                                   None
ite        (cond, then, else)                           None
temporal   (body,)                                      "always" | "eventually" | "initially"
quant      (domain, body)                               ("forall"|"exists", var, var span)
range      (lo, hi)                                     None    (quantifier domain)
set        items                                        None    (quantifier domain)
cell       (row, col)                                   None    (a map cell ``(r, c)``)
=========  ===========================================  ==========================
"""

from __future__ import annotations

from dataclasses import dataclass, field

SpanT = tuple  # (line, col, end_line, end_col)


class Ex:
    __slots__ = ("k", "a", "v", "sp")

    def __init__(self, k: str, a: tuple, v, sp: SpanT):
        self.k = k
        self.a = a
        self.v = v
        self.sp = sp

    def __repr__(self) -> str:  # shallow, never recursive
        return f"Ex({self.k}, {self.v!r}, {len(self.a)} args @ {self.sp[0]}:{self.sp[1]})"


@dataclass
class SpecDecl:
    name: str
    name_sp: SpanT
    sp: SpanT


@dataclass
class Expect:
    """``expect unrealizable;`` (or ``realizable``): the verdict CI should expect."""

    value: str
    value_sp: SpanT
    sp: SpanT


@dataclass
class Import:
    path: str
    path_sp: SpanT
    sp: SpanT


@dataclass
class ConstDecl:
    name: str
    name_sp: SpanT
    expr: Ex
    sp: SpanT


@dataclass
class TypeNode:
    kind: str  # "bool" | "range" | "enum"
    lo: Ex | None = None
    hi: Ex | None = None
    values: tuple = ()  # ((name, span), ...) for enums
    sp: SpanT = (0, 0, 0, 0)


@dataclass
class VarDecl:
    owner: str  # "env" | "sys"
    names: tuple  # ((name, span), ...)
    type: TypeNode
    sp: SpanT


@dataclass
class Define:
    name: str
    name_sp: SpanT
    params: tuple | None  # ((name, span), ...) or None for a plain macro
    body: Ex
    sp: SpanT


@dataclass
class ClauseDecl:
    kind: str  # "assume" | "guarantee"
    label: str
    label_sp: SpanT | None
    body: Ex
    sp: SpanT
    kw_sp: SpanT = (0, 0, 0, 0)


@dataclass
class Value:
    """A value in a domain block: kind in int, float, name, char, string, cell, range, rect,
    list. ``v`` is the Python value (cell: (Value, Value); range/rect: (lo, hi); list: tuple)."""

    kind: str
    v: object
    sp: SpanT


@dataclass
class Setting:
    key: str
    key_sp: SpanT
    groups: tuple  # tuple of tuples of Value (comma-separated groups)
    sp: SpanT


@dataclass
class LegendAttr:
    name: str
    name_sp: SpanT
    values: tuple  # of Value
    sp: SpanT


@dataclass
class LegendEntry:
    char: str
    char_sp: SpanT
    attrs: tuple  # of LegendAttr
    sp: SpanT


@dataclass
class Grid:
    rows: tuple  # ((text, span of the text inside the quotes), ...)
    sp: SpanT


@dataclass
class Block:
    kind: str  # map | regions | obstacle | sensor | task | robot | locomotion
    kind_sp: SpanT
    name: str
    name_sp: SpanT | None
    settings: list = field(default_factory=list)
    legends: list = field(default_factory=list)  # of list[LegendEntry] (one per legend block)
    grids: list = field(default_factory=list)  # of Grid
    sp: SpanT = (0, 0, 0, 0)


@dataclass
class SourceFile:
    """One parsed file: its path as given, its text and its top-level items in order."""

    path: str
    text: str
    items: list = field(default_factory=list)

    def span(self, sp: SpanT):
        from specc.diagnostics import Span

        return Span(self.path, sp[0], sp[1], sp[2], sp[3])
