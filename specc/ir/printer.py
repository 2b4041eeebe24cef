"""Print IR expressions as readable infix text in source-level names.

Used for reports, semantic diffs and counterstrategy explanations. Iterative (formulas can be
100,000 conjuncts long); ``limit`` truncates huge formulas with an ellipsis so no caller builds
megabyte strings by accident.
"""

from __future__ import annotations

from specc.ir.expr import (
    And,
    Arith,
    Cmp,
    Const,
    Expr,
    Iff,
    Implies,
    Ite,
    Not,
    Or,
    Var,
    Xor,
    postorder,
)
from specc.ir.types import EnumType

# binding strength: higher binds tighter
_PREC = {Iff: 1, Implies: 2, Or: 3, Xor: 3, And: 4, Not: 6, Cmp: 5, Arith: 7, Ite: 0}
_ATOM = 10


def _prec(node: Expr) -> int:
    return _PREC.get(type(node), _ATOM)


def to_text(root: Expr, limit: int = 4000) -> str:
    """Infix text of ``root``; primed variables print as ``x'``."""
    out: dict[int, str] = {}

    def wrap(child: Expr, min_prec: int) -> str:
        s = out[id(child)]
        return f"({s})" if _prec(child) < min_prec else s

    for n in postorder(root):
        if isinstance(n, Const):
            if isinstance(n.value, bool):
                s = "true" if n.value else "false"
            elif isinstance(n.type, EnumType) and 0 <= n.value < len(n.type.values):
                s = n.type.values[n.value]
            else:
                s = str(n.value)
        elif isinstance(n, Var):
            s = n.name + ("'" if n.primed else "")
        elif isinstance(n, Not):
            s = "!" + wrap(n.arg, _ATOM)
        elif isinstance(n, (And, Or)):
            op = " && " if isinstance(n, And) else " || "
            p = _prec(n)
            parts = []
            total = 0
            for a in n.args:
                t = wrap(a, p + 1)
                parts.append(t)
                total += len(t) + 4
                if total > limit:
                    parts.append("...")
                    break
            s = op.join(parts) if parts else ("true" if isinstance(n, And) else "false")
        elif isinstance(n, Implies):
            s = f"{wrap(n.lhs, 3)} -> {wrap(n.rhs, 2)}"
        elif isinstance(n, Iff):
            s = f"{wrap(n.lhs, 2)} <-> {wrap(n.rhs, 2)}"
        elif isinstance(n, Xor):
            s = f"{wrap(n.lhs, 4)} ^ {wrap(n.rhs, 4)}"
        elif isinstance(n, Ite):
            s = f"if {out[id(n.cond)]} then {out[id(n.then)]} else {out[id(n.other)]}"
        elif isinstance(n, Cmp):
            s = f"{wrap(n.lhs, 6)} {n.op} {wrap(n.rhs, 6)}"
        elif isinstance(n, Arith):
            s = f"{wrap(n.lhs, 7)} {n.op} {wrap(n.rhs, 8)}"
        else:  # pragma: no cover - new node kinds must be added here
            raise TypeError(f"cannot print {type(n).__name__}")
        if len(s) > limit:
            s = s[:limit] + "..."
        out[id(n)] = s
    return out[id(root)]
