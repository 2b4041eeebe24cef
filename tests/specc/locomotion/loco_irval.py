"""A tiny independent evaluator of IR expressions on concrete values (test oracle)."""

from __future__ import annotations

from specc.ir import And, Arith, Cmp, Const, Iff, Implies, Ite, Not, Or, Var, Xor, postorder

OPS = {
    "==": lambda a, b: a == b,
    "!=": lambda a, b: a != b,
    "<": lambda a, b: a < b,
    "<=": lambda a, b: a <= b,
    ">": lambda a, b: a > b,
    ">=": lambda a, b: a >= b,
}


_ORDER: dict = {}


def evaluate(expr, cur: dict, nxt: dict | None = None):
    order = _ORDER.get(id(expr))
    if order is None:
        order = _ORDER[id(expr)] = (expr, list(postorder(expr)))
    val = {}
    for n in order[1]:
        if isinstance(n, Const):
            v = n.value
        elif isinstance(n, Var):
            v = (nxt if n.primed else cur)[n.name]
        elif isinstance(n, Not):
            v = not val[id(n.arg)]
        elif isinstance(n, And):
            v = all(val[id(a)] for a in n.args)
        elif isinstance(n, Or):
            v = any(val[id(a)] for a in n.args)
        elif isinstance(n, Implies):
            v = (not val[id(n.lhs)]) or bool(val[id(n.rhs)])
        elif isinstance(n, Iff):
            v = bool(val[id(n.lhs)]) == bool(val[id(n.rhs)])
        elif isinstance(n, Xor):
            v = bool(val[id(n.lhs)]) != bool(val[id(n.rhs)])
        elif isinstance(n, Ite):
            v = val[id(n.then)] if val[id(n.cond)] else val[id(n.other)]
        elif isinstance(n, Cmp):
            v = OPS[n.op](int(val[id(n.lhs)]), int(val[id(n.rhs)]))
        elif isinstance(n, Arith):
            a, b = int(val[id(n.lhs)]), int(val[id(n.rhs)])
            v = a + b if n.op == "+" else a - b if n.op == "-" else a * b
        else:
            raise TypeError(type(n))
        val[id(n)] = v
    return val[id(expr)]


def holds(clauses, cur, nxt=None) -> bool:
    return all(evaluate(c.expr, cur, nxt) for c in clauses)
