"""The distinct nodes of a formula DAG, children before parents, as one flat list.

Why: a ``.slugsin`` of thousands of clauses is a hash-consed DAG of tens of thousands of nodes,
and the engine passes over it several times before the fixpoint (the word relations that pick
the static order, the size bound of ``specc.synth.options``, the lowering to BDDs). A generator
walk per pass was half of the build of a 13,000-clause game (0.5 of 1.1 CPU s, navgen 10x12
with two obstacles); a plain loop over one list costs a fraction of that.

IR nodes hash by identity (``eq=False`` dataclasses), so sets and dicts keyed by the nodes
themselves are identity memos. The last list is kept (one entry), because the order analysis
(``resolve_auto``) and ``Relations`` ask for the same formula list one after the other.
"""

from __future__ import annotations

from collections.abc import Iterable

from specc.ir.expr import Expr

_last: tuple[tuple, list] = ((), [])


def dag_nodes(roots: Iterable[Expr]) -> list[Expr]:
    """Each distinct node of ``roots`` once, every node after its children (without
    recursion, so a formula nested 100,000 deep is fine)."""
    global _last
    roots = tuple(roots)
    last_roots, last_nodes = _last
    if len(roots) == len(last_roots) and all(a is b for a, b in zip(roots, last_roots)):
        return last_nodes
    seen: set = set()
    add = seen.add
    out: list = []
    emit = out.append
    stack: list = []
    pop, push = stack.pop, stack.append
    for root in roots:
        if root in seen:
            continue
        push(root)
        while stack:
            n = pop()
            if n is None:  # the marker above a node whose children are all emitted
                emit(pop())
                continue
            if n in seen:
                continue
            add(n)
            push(n)
            push(None)
            for c in n.children():
                if c not in seen:
                    push(c)
    _last = (roots, out)
    return out
