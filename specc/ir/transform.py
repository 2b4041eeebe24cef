"""Rebuild IR expressions bottom-up without recursion (renaming variables, substituting)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

from specc.ir.expr import And, Expr, Or, Var, postorder


def rebuild(root: Expr, leaf: Callable[[Expr], Expr | None]) -> Expr:
    """Return ``root`` with every node ``n`` for which ``leaf(n)`` is not None replaced by that
    value; parents of replaced nodes are rebuilt, shared sub-DAGs stay shared."""
    new: dict[int, Expr] = {}
    for n in postorder(root):
        r = leaf(n)
        if r is not None:
            new[id(n)] = r
            continue
        kids = n.children()
        if not kids or all(new[id(k)] is k for k in kids):
            new[id(n)] = n
            continue
        if isinstance(n, (And, Or)):
            new[id(n)] = type(n)(tuple(new[id(k)] for k in kids))
            continue
        # every node class below Expr is a dataclass (Expr itself is not)
        fields = [f.name for f in dataclasses.fields(n)]  # type: ignore[arg-type]
        vals = {}
        it = iter(kids)
        for f in fields:
            v = getattr(n, f)
            vals[f] = new[id(next(it))] if isinstance(v, Expr) else v
        new[id(n)] = type(n)(**vals)
    return new[id(root)]


def rename_vars(root: Expr, mapping: dict[str, str]) -> Expr:
    """Rename variables (current and next state alike) by ``mapping``."""

    def leaf(n):
        if isinstance(n, Var) and n.name in mapping:
            return Var(mapping[n.name], n.primed)
        return None

    return rebuild(root, leaf)
