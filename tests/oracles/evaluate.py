"""Independent explicit evaluator of IR expressions (test oracle; shares no code with the
solver, only the IR node classes).

Values are integers (bool 0/1, int itself, enum index); a truth value is any non-zero integer.
``values`` maps ``"x"`` to the current and ``"x'"`` to the next value of variable ``x``.

``evaluate`` walks the DAG iteratively (children before parents, each shared node once).
``compile_expr`` turns the DAG into a straight-line Python function (one assignment per node),
for the brute-force solver's inner loops; it is equally iterative and linear in the DAG size.
"""

from __future__ import annotations

from specc.ir.expr import (
    And,
    Arith,
    Cmp,
    Const,
    Iff,
    Implies,
    Ite,
    Not,
    Or,
    Var,
    Xor,
)


def _key(v: Var) -> str:
    return v.name + "'" if v.primed else v.name


def _order(root):
    """Distinct nodes of the DAG, children first (explicit stack, no recursion)."""
    seen = set()
    out = []
    stack = [(root, False)]
    while stack:
        node, done = stack.pop()
        if done:
            out.append(node)
            continue
        if id(node) in seen:
            continue
        seen.add(id(node))
        stack.append((node, True))
        for c in node.children():
            if id(c) not in seen:
                stack.append((c, False))
    return out


_CMP = {
    "==": lambda a, b: a == b,
    "!=": lambda a, b: a != b,
    "<": lambda a, b: a < b,
    "<=": lambda a, b: a <= b,
    ">": lambda a, b: a > b,
    ">=": lambda a, b: a >= b,
}


_ORDERS: dict = {}  # id(expr) -> (expr, its nodes children first), the last few evaluated


def _cached_order(expr):
    hit = _ORDERS.get(id(expr))
    if hit is None or hit[0] is not expr:
        if len(_ORDERS) >= 256:
            _ORDERS.pop(next(iter(_ORDERS)))
        hit = _ORDERS[id(expr)] = (expr, _order(expr))
    return hit[1]


def evaluate(expr, values: dict) -> int:
    """The integer value of ``expr`` (truth values as 0/1) under ``values``."""
    val: dict[int, int] = {}
    for n in _cached_order(expr):
        if isinstance(n, Const):
            r = int(n.value)
        elif isinstance(n, Var):
            r = int(values[_key(n)])
        else:
            a = [val[id(c)] for c in n.children()]
            if isinstance(n, Not):
                r = int(not a[0])
            elif isinstance(n, And):
                r = int(all(a))
            elif isinstance(n, Or):
                r = int(any(a))
            elif isinstance(n, Implies):
                r = int((not a[0]) or bool(a[1]))
            elif isinstance(n, Iff):
                r = int(bool(a[0]) == bool(a[1]))
            elif isinstance(n, Xor):
                r = int(bool(a[0]) != bool(a[1]))
            elif isinstance(n, Ite):
                r = a[1] if a[0] else a[2]
            elif isinstance(n, Cmp):
                r = int(_CMP[n.op](a[0], a[1]))
            elif isinstance(n, Arith):
                r = a[0] + a[1] if n.op == "+" else a[0] - a[1] if n.op == "-" else a[0] * a[1]
            else:
                raise TypeError(f"unknown IR node {type(n).__name__}")
        val[id(n)] = r
    return val[id(expr)]


def holds(expr, values: dict) -> bool:
    return bool(evaluate(expr, values))


def compile_expr(expr):
    """A function ``f(values) -> int`` equivalent to ``evaluate(expr, values)``."""
    lines = ["def f(v):"]
    names: dict[int, str] = {}
    for k, n in enumerate(_order(expr)):
        t = f"t{k}"
        names[id(n)] = t
        if isinstance(n, Const):
            rhs = repr(int(n.value))
        elif isinstance(n, Var):
            rhs = f"v[{_key(n)!r}]"
        else:
            a = [names[id(c)] for c in n.children()]
            if isinstance(n, Not):
                rhs = f"int(not {a[0]})"
            elif isinstance(n, And):
                rhs = "int(" + " and ".join(f"bool({x})" for x in a) + ")" if a else "1"
            elif isinstance(n, Or):
                rhs = "int(" + " or ".join(f"bool({x})" for x in a) + ")" if a else "0"
            elif isinstance(n, Implies):
                rhs = f"int((not {a[0]}) or bool({a[1]}))"
            elif isinstance(n, Iff):
                rhs = f"int(bool({a[0]}) == bool({a[1]}))"
            elif isinstance(n, Xor):
                rhs = f"int(bool({a[0]}) != bool({a[1]}))"
            elif isinstance(n, Ite):
                rhs = f"({a[1]} if {a[0]} else {a[2]})"
            elif isinstance(n, Cmp):
                rhs = f"int({a[0]} {n.op} {a[1]})"
            elif isinstance(n, Arith):
                rhs = f"({a[0]} {n.op} {a[1]})"
            else:
                raise TypeError(f"unknown IR node {type(n).__name__}")
        lines.append(f"    {t} = {rhs}")
    lines.append(f"    return {names[id(expr)]}")
    ns: dict = {}
    exec(compile("\n".join(lines), "<oracle-expr>", "exec"), ns)
    return ns["f"]


def compile_conj(clauses):
    """One function for the conjunction of a section's clauses (True when empty)."""
    fs = [compile_expr(c.expr) for c in clauses]
    if not fs:
        return lambda v: 1
    if len(fs) == 1:
        return fs[0]

    def f(v):
        for g in fs:
            if not g(v):
                return 0
        return 1

    return f


def state_values(cur: dict, nxt: dict | None = None) -> dict:
    """The ``values`` of a transition: ``cur`` as ``x``, ``nxt`` as ``x'``."""
    out = dict(cur)
    out.update({k + "'": v for k, v in (nxt or {}).items()})
    return out


_CONJ: dict = {}


def clauses_hold(clauses, values: dict) -> bool:
    """Whether every clause of ``clauses`` holds (compiled once per tuple of clauses)."""
    hit = _CONJ.get(id(clauses))
    if hit is None or hit[0] is not clauses:
        hit = _CONJ[id(clauses)] = (clauses, compile_conj(clauses))
    return bool(hit[1](values))
