"""A BDD graph as flat arrays, for vectorised evaluation (``specc.synth.walk``) and C export."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from specc.bdd.protocol import Manager


class Exported:
    """A BDD graph as arrays, for vectorised evaluation of many assignments at once (numpy).

    Node 0 is the constant TRUE (regular); every other node ``k`` tests variable ``var[k]``
    (an index into ``names``) at position ``pos[k]`` in the manager's order at export time, with
    children ``lo[k]``/``hi[k]`` and complement flags ``lo_neg[k]``/``hi_neg[k]``. A root is a
    pair ``(node, negated)``. The value of an edge ``(k, neg)`` is ``neg XOR value(k)``.
    """

    def __init__(self, names, var, pos, lo, hi, lo_neg, hi_neg, roots):
        self.names = names
        self.var = var
        self.pos = pos
        self.lo = lo
        self.hi = hi
        self.lo_neg = lo_neg
        self.hi_neg = hi_neg
        self.roots = roots

    @classmethod
    def build(cls, mgr: Manager, roots: Sequence) -> Exported:
        import numpy as np  # only here: importing specc.bdd stays cheap

        order = mgr.order()
        level = {n: i for i, n in enumerate(order)}
        names = list(order)
        ids: dict[int, int] = {}
        var, pos, lo, hi, lon, hin = [-1], [len(order)], [0], [0], [False], [False]
        true_id = int(mgr.true)
        neg_true = int(mgr.false)
        ids[true_id] = 0

        def key(f):
            # identity of the regular node of f
            k = int(f)
            if f.negated:
                k = int(~f)
            return k

        out_roots = []
        for r in roots:
            # iterative DFS, children before parents
            stack = [r]
            while stack:
                f = stack[-1]
                k = key(f)
                if k in ids or k == neg_true:
                    stack.pop()
                    continue
                l, h = f.low, f.high
                pend = [c for c in (l, h) if key(c) not in ids]
                if pend:
                    stack.extend(pend)
                    continue
                stack.pop()
                ids[k] = len(var)
                var.append(level[f.var])
                pos.append(level[f.var])
                lo.append(ids[key(l)])
                lon.append(bool(l.negated) if l.var is not None else (l == mgr.false))
                hi.append(ids[key(h)])
                hin.append(bool(h.negated) if h.var is not None else (h == mgr.false))
            if r.var is None:
                out_roots.append((0, r == mgr.false))
            else:
                out_roots.append((ids[key(r)], bool(r.negated)))
        return cls(
            names,
            np.array(var),
            np.array(pos),
            np.array(lo),
            np.array(hi),
            np.array(lon, dtype=bool),
            np.array(hin, dtype=bool),
            out_roots,
        )
