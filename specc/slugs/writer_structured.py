"""Writer for SLUGS' ``.structuredslugs`` format (infix, integers ``x:lo...hi``).

Enums become integers ``0...n-1`` (with a comment naming the values); a Boolean ``==``/``!=`` is
written ``<->``/``^``; a Boolean if-then-else ``ite(c, a, b)`` as ``((c) -> (a)) & (!(c) -> (b))``.
Refused (SpeccError E0120): integer-valued if-then-else, comparisons between truth values other
than ``==``/``!=``, names that are not SLUGS identifiers, and DAGs whose textual expansion would
exceed ``MAX_TOKENS`` (SLUGS' infix has no sharing: write ``.slugsin`` instead). Negative ranges,
``-`` and ``*`` are written (specc reads them) with a header comment, since SLUGS' own compiler
rejects them. Parentheses follow SLUGS' precedence (``grammar.wi``); printing is iterative.
"""

from __future__ import annotations

import re

from specc.ir import SECTIONS, And, Arith, Cmp, Const, Iff, Implies, Ite, Not, Or, Var, Xor
from specc.ir.types import BoolType, IntType, Owner
from specc.slugs._common import HEADER_OF_SECTION, error

MAX_TOKENS = 2_000_000
_NAME = re.compile(r"[A-Za-z_.][A-Za-z0-9_.]*")
_KEYWORDS = {"X", "F", "G", "U", "W", "FALSE", "TRUE", "next", "LEASTSIGNIFICANTBITOVERWRITES"}
_PREC = {Iff: 1, Implies: 2, Xor: 3, Or: 4, And: 5, Not: 7, Cmp: 8}
_SYM = {Iff: "<->", Implies: "->", Xor: "^", Or: "|", And: "&"}


def write_structuredslugs(game) -> str:
    problems = game.validate()
    if problems:
        raise error("E0120", "the game is not well formed: " + "; ".join(problems[:3]))
    types = {v.name: v.type for v in game.variables}
    extensions = set()
    lines = [f"# {game.name}: written by specc (specc.slugs.write_structuredslugs)"]
    decl = {"[INPUT]": [], "[OUTPUT]": []}
    for v in game.variables:
        if not _NAME.fullmatch(v.name) or v.name in _KEYWORDS:
            raise error(
                "E0120",
                f"the name {v.name!r} is not a .structuredslugs identifier",
                v.span,
                "rename it (letters, digits, '_' and '.'), or write .slugsin",
            )
        head = "[INPUT]" if v.owner is Owner.ENV else "[OUTPUT]"
        t = v.type
        if isinstance(t, BoolType):
            decl[head].append(v.name)
        elif isinstance(t, IntType):
            if t.lo < 0:
                extensions.add("negative ranges")
            decl[head].append(f"{v.name}:{t.lo}...{t.hi}")
        else:
            decl[head].append(
                "# " + v.name + ": enum " + ", ".join(f"{i}={s}" for i, s in enumerate(t.values))
            )
            decl[head].append(f"{v.name}:0...{len(t.values) - 1}")
    body = []
    for sec in SECTIONS:
        clauses = getattr(game, sec)
        if not clauses:
            continue
        body.append(HEADER_OF_SECTION[sec])
        for c in clauses:
            body.append(_infix(c.expr, types, extensions, c))
        body.append("")
    if extensions:
        lines.append(
            "# uses specc extensions that SLUGS' own compiler rejects: "
            + ", ".join(sorted(extensions))
        )
    lines.append("")
    for head in ("[INPUT]", "[OUTPUT]"):
        lines.append(head)
        lines.extend(decl[head])
        lines.append("")
    return "\n".join(lines + body)


def _infix(expr, types, extensions, clause) -> str:
    # pass 1: types (bool?) and expanded sizes, iteratively
    isbool: dict[int, bool] = {}
    size: dict[int, int] = {}
    order = []
    seen = set()
    stack = [(expr, False)]
    while stack:
        n, done = stack.pop()
        if done:
            order.append(n)
            continue
        if id(n) in seen:
            continue
        seen.add(id(n))
        stack.append((n, True))
        for ch in n.children():
            stack.append((ch, False))
    for n in order:
        kids = n.children()
        if isinstance(n, Const):
            b = isinstance(n.value, bool) and n.type is None
        elif isinstance(n, Var):
            t = types.get(n.name)
            if t is None:
                raise error("E0120", f"unknown variable {n.name!r}", clause.span)
            b = isinstance(t, BoolType)
        elif isinstance(n, Arith):
            b = False
            if n.op == "-":
                extensions.add("subtraction")
            if n.op == "*":
                extensions.add("multiplication by a constant")
        elif isinstance(n, Ite):
            b = isbool[id(kids[1])] and isbool[id(kids[2])]
            if not b:
                raise error(
                    "E0120",
                    "an integer-valued if-then-else cannot be written in .structuredslugs",
                    clause.span,
                    "write .slugsin instead",
                )
        elif isinstance(n, Cmp):
            b = True
            lb, rb = isbool[id(kids[0])], isbool[id(kids[1])]
            if lb != rb or (lb and n.op not in ("==", "!=")):
                raise error(
                    "E0120",
                    f"the comparison {n.op!r} between a truth value and a "
                    "number cannot be written in .structuredslugs",
                    clause.span,
                )
        else:
            b = True
        isbool[id(n)] = b
        s = 1 + sum(size[id(ch)] for ch in kids)
        if isinstance(n, Ite):
            s += size[id(kids[0])]
        size[id(n)] = s
    if size[id(expr)] > MAX_TOKENS:
        raise error(
            "E0120",
            f"this formula's textual expansion has {size[id(expr)]} nodes "
            "(its shared subformulas would be copied)",
            clause.span,
            "write .slugsin, whose $ buffers keep the sharing",
        )
    # pass 2: emit
    out: list[str] = []
    stack = [expr]
    while stack:
        item = stack.pop()
        if isinstance(item, str):
            out.append(item)
            continue
        n = item
        if isinstance(n, Const):
            if isinstance(n.value, bool) and n.type is None:
                out.append("TRUE" if n.value else "FALSE")
            else:
                v = int(n.value)
                if v < 0:
                    extensions.add("negative numbers")
                out.append(str(v) if v >= 0 else f"(-{-v})")
            continue
        if isinstance(n, Var):
            out.append(n.name + ("'" if n.primed else ""))
            continue
        seq: list = []
        if isinstance(n, Not):
            seq = ["!(", n.arg, ")"] if not _atomic(n.arg) else ["!", n.arg]
        elif isinstance(n, (And, Or)):
            if not n.args:
                seq = ["TRUE" if isinstance(n, And) else "FALSE"]
            else:
                sym = " & " if isinstance(n, And) else " | "
                for k, a in enumerate(n.args):
                    if k:
                        seq.append(sym)
                    seq.extend(_wrap(a, None, _PREC[type(n)], same_ok=isinstance(a, type(n))))
        elif isinstance(n, (Iff, Implies, Xor)):
            p = _PREC[type(n)]
            seq = _wrap(n.lhs, None, p) + [f" {_SYM[type(n)]} "] + _wrap(n.rhs, None, p)
        elif isinstance(n, Ite):
            seq = ["((", n.cond, ") -> (", n.then, ")) & (!(", n.cond, ") -> (", n.other, "))"]
        elif isinstance(n, Cmp):
            if isbool[id(n.lhs)]:
                sym = " <-> " if n.op == "==" else " ^ "
                seq = ["((", n.lhs, ")", sym, "(", n.rhs, "))"]
            else:
                sym = {"==": " = "}.get(n.op, f" {n.op} ")
                seq = _wrap_num(n.lhs, None) + [sym] + _wrap_num(n.rhs, None)
        elif isinstance(n, Arith):
            seq = _wrap_num(n.lhs, n) + [f" {n.op} "] + _wrap_num(n.rhs, n)
        else:
            raise error("E0120", f"unknown IR node {type(n).__name__}", clause.span)
        for it in reversed(seq):
            stack.append(it)
    return "".join(out)


def _atomic(n):
    return isinstance(n, (Var, Const))


def _prec_of(n):
    if isinstance(n, (Var, Const)):
        return 99
    if isinstance(n, Arith):
        return 9
    if isinstance(n, Ite):
        return 5  # printed as a conjunction
    return _PREC.get(type(n), 0)


def _wrap(child, _unused, parent_prec, strict=True, same_ok=False):
    """Parenthesize unless the child binds tighter (or is the same n-ary operator)."""
    if same_ok or _prec_of(child) > parent_prec:
        return [child]
    return ["(", child, ")"]


def _wrap_num(child, parent):
    if isinstance(child, (Var, Const)):
        return [child]
    if isinstance(child, Arith) and parent is not None and parent.op == "+" and child.op == "+":
        return [child]
    if isinstance(child, Arith) and parent is None:
        return [child]
    return ["(", child, ")"]
