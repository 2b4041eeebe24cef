"""Vectorised evaluation and enumeration of exported BDDs (numpy), for explicit strategies.

Building an explicit table one BDD cofactor at a time costs tens of microseconds per edge in
Python; here a whole BFS frontier is pushed through the BDD graph at once, level by level, so
the cost per edge is a few numpy element operations.
"""

from __future__ import annotations

import numpy as np

from specc.bdd import Exported


def row_keys(packed: np.ndarray) -> np.ndarray:
    """One hashable, sortable key per row of a packed-bits array (``np.packbits`` rows), for
    ``np.unique``: a uint64 when a row fits in 8 bytes (far faster than void rows), else the
    row's bytes as a void scalar. Equal rows, and only those, get equal keys."""
    n, w = packed.shape
    if w <= 8:
        wide = np.zeros((n, 8), dtype=np.uint8)
        wide[:, :w] = packed
        return wide.view(np.uint64).ravel()
    return np.ascontiguousarray(packed).view(np.dtype((np.void, w))).ravel()


class Graph:
    """An exported BDD graph with level-indexed helpers."""

    def __init__(self, exp: Exported):
        self.exp = exp
        self.nlevels = len(exp.names)
        self.level_of = {n: i for i, n in enumerate(exp.names)}
        self.pos = exp.pos
        self.lo = exp.lo
        self.hi = exp.hi
        self.lo_neg = exp.lo_neg
        self.hi_neg = exp.hi_neg
        self._cone: dict = {}

    def cone_levels(self, root: int) -> np.ndarray:
        """Levels tested below root ``root`` (its support), sorted."""
        got = self._cone.get(root)
        if got is None:
            seen = np.zeros(len(self.pos), dtype=bool)
            front = np.array([self.exp.roots[root][0]], dtype=np.int64)
            while len(front):
                seen[front] = True
                front = np.unique(np.concatenate([self.lo[front], self.hi[front]]))
                front = front[~seen[front]]
            seen[0] = False
            got = np.unique(self.pos[np.nonzero(seen)[0]])
            self._cone[root] = got
        return got

    def enumerate(
        self, root: int, known: np.ndarray, known_levels: np.ndarray, free_levels: np.ndarray
    ):
        """Expand every row of ``known`` (M x len(known_levels) bits) into all assignments of
        ``free_levels`` that satisfy root ``root`` (index into exp.roots).

        Returns ``(parent, free)``: parent row index per result and the bits of the free levels
        (K x len(free_levels), column order of ``free_levels``). The BDD must not depend on any
        level outside ``known_levels`` and ``free_levels``.
        """
        known_levels = np.asarray(known_levels, dtype=np.int64)
        M = known.shape[0]
        used = np.nonzero(np.isin(known_levels, self.cone_levels(root)))[0]
        if M < 2 or len(free_levels) > 62 or len(used) == len(known_levels):
            return self._walk(root, known, known_levels, free_levels)
        # walk each distinct projection onto the root's support once (a frontier repeats them:
        # ENV_TRANS often reads a few of the state bits)
        proj = np.ascontiguousarray(known[:, used])
        key = row_keys(np.packbits(proj, axis=1))
        _, first, inv = np.unique(key, return_index=True, return_inverse=True)
        if len(first) == M:
            return self._walk(root, known, known_levels, free_levels)
        inv = inv.ravel()
        upar, ufb = self._walk(root, proj[first], known_levels[used], free_levels)
        counts = np.bincount(upar, minlength=len(first))
        starts = np.cumsum(counts) - counts
        c = counts[inv]
        total = int(c.sum())
        parent = np.repeat(np.arange(M, dtype=np.int64), c)
        src = np.repeat(starts[inv] - (np.cumsum(c) - c), c) + np.arange(total, dtype=np.int64)
        return parent, ufb[src]

    def _walk(
        self, root: int, known: np.ndarray, known_levels: np.ndarray, free_levels: np.ndarray
    ):
        node0, neg0 = self.exp.roots[root]
        M = known.shape[0]
        nf = len(free_levels)
        if nf > 62:
            return self._enumerate_wide(root, known, known_levels, free_levels)
        kcol = np.full(self.nlevels + 1, -1, dtype=np.int64)
        kcol[known_levels] = np.arange(len(known_levels))
        fcol = np.full(self.nlevels + 1, -1, dtype=np.int64)
        fcol[free_levels] = np.arange(nf)
        row = np.arange(M, dtype=np.int64)
        node = np.full(M, node0, dtype=np.int64)
        neg = np.full(M, bool(neg0), dtype=bool)
        code = np.zeros(M, dtype=np.int64)
        dc = np.zeros(M, dtype=np.int64)
        if node0 == 0 and neg0:
            return row[:0], np.zeros((0, nf), dtype=np.uint8)
        levels = sorted(set(self.cone_levels(root).tolist()) | set(free_levels.tolist()))
        # rows that reached TRUE leave the walk; the free levels below are don't-cares
        done = []
        from_lev = {}  # free bits of the levels >= lev
        acc = np.int64(0)
        for lev in reversed(levels):
            if fcol[lev] >= 0:
                acc |= np.int64(1) << np.int64(fcol[lev])
            from_lev[lev] = acc
        for lev in levels:
            if len(row) == 0:
                break
            fin = node == 0
            if fin.any():
                done.append((row[fin], code[fin], dc[fin] | from_lev[lev]))
                k = ~fin
                row, node, neg, code, dc = row[k], node[k], neg[k], code[k], dc[k]
                if len(row) == 0:
                    break
            p = self.pos[node]
            at = p == lev
            if fcol[lev] >= 0:
                bitv = np.int64(1) << np.int64(fcol[lev])
                if not at.any():
                    dc |= bitv
                    continue
                # rows testing lev: split by child; other rows: don't care, expanded at the end
                dc[~at] |= bitv
                sel = node[at]
                lo_n, hi_n = self.lo[sel], self.hi[sel]
                lo_g = neg[at] ^ self.lo_neg[sel]
                hi_g = neg[at] ^ self.hi_neg[sel]
                dcn = ~at
                ra, ca, da = row[at], code[at], dc[at]
                row = np.concatenate([ra, ra, row[dcn]])
                node = np.concatenate([lo_n, hi_n, node[dcn]])
                neg = np.concatenate([lo_g, hi_g, neg[dcn]])
                code = np.concatenate([ca, ca | bitv, code[dcn]])
                dc = np.concatenate([da, da, dc[dcn]])
                keep = ~((node == 0) & neg)
                if not keep.all():
                    row, node, neg, code, dc = (
                        row[keep],
                        node[keep],
                        neg[keep],
                        code[keep],
                        dc[keep],
                    )
            elif at.any():
                kc = kcol[lev]
                if kc < 0:
                    raise ValueError(f"BDD depends on unassigned level {lev}")
                sel = node[at]
                b = known[row[at], kc].astype(bool)
                node[at] = np.where(b, self.hi[sel], self.lo[sel])
                neg[at] ^= np.where(b, self.hi_neg[sel], self.lo_neg[sel])
                keep = ~((node == 0) & neg)
                if not keep.all():
                    row, node, neg, code, dc = (
                        row[keep],
                        node[keep],
                        neg[keep],
                        code[keep],
                        dc[keep],
                    )
        if done:
            row = np.concatenate([row] + [d[0] for d in done])
            code = np.concatenate([code] + [d[1] for d in done])
            dc = np.concatenate([dc] + [d[2] for d in done])
        # expand the don't-care bits (levels a row's path skipped)
        for c in range(nf):
            bitv = np.int64(1) << np.int64(c)
            m = (dc & bitv) != 0
            if m.any():
                row = np.concatenate([row, row[m]])
                code = np.concatenate([code, code[m] | bitv])
                dc = np.concatenate([dc, dc[m]])
        # keep the rows in input order (stable), as callers group by parent
        order = np.argsort(row, kind="stable")
        row, code = row[order], code[order]
        fb = ((code[:, None] >> np.arange(nf, dtype=np.int64)) & 1).astype(np.uint8)
        return row, fb

    def _enumerate_wide(self, root, known, known_levels, free_levels):
        node0, neg0 = self.exp.roots[root]
        M = known.shape[0]
        nf = len(free_levels)
        kcol = np.full(self.nlevels + 1, -1, dtype=np.int64)
        kcol[known_levels] = np.arange(len(known_levels))
        fcol = np.full(self.nlevels + 1, -1, dtype=np.int64)
        fcol[free_levels] = np.arange(nf)
        row = np.arange(M, dtype=np.int64)
        node = np.full(M, node0, dtype=np.int64)
        neg = np.full(M, bool(neg0), dtype=bool)
        fb = np.zeros((M, nf), dtype=np.uint8)
        if node0 == 0 and neg0:
            return row[:0], fb[:0]
        levels = sorted(set(np.unique(self.pos[1:]).tolist()) | set(free_levels.tolist()))
        for lev in levels:
            if len(row) == 0:
                break
            p = self.pos[node]
            at = p == lev
            if fcol[lev] >= 0:
                c = fcol[lev]
                n = len(row)
                node2 = np.concatenate([node, node])
                neg2 = np.concatenate([neg, neg])
                at2 = np.concatenate([at, at])
                bit = np.concatenate([np.zeros(n, dtype=np.uint8), np.ones(n, dtype=np.uint8)])
                sel = node2[at2]
                b = bit[at2].astype(bool)
                node2[at2] = np.where(b, self.hi[sel], self.lo[sel])
                neg2[at2] ^= np.where(b, self.hi_neg[sel], self.lo_neg[sel])
                fb2 = np.concatenate([fb, fb])
                fb2[:, c] = bit
                row2 = np.concatenate([row, row])
                keep = ~((node2 == 0) & neg2)
                row, node, neg, fb = row2[keep], node2[keep], neg2[keep], fb2[keep]
            elif at.any():
                kc = kcol[lev]
                if kc < 0:
                    raise ValueError(f"BDD depends on unassigned level {lev}")
                sel = node[at]
                b = known[row[at], kc].astype(bool)
                node[at] = np.where(b, self.hi[sel], self.lo[sel])
                neg[at] ^= np.where(b, self.hi_neg[sel], self.lo_neg[sel])
                keep = ~((node == 0) & neg)
                if not keep.all():
                    row, node, neg, fb = row[keep], node[keep], neg[keep], fb[keep]
        order = np.argsort(row, kind="stable")
        return row[order], fb[order]

    def evaluate(self, root: int, known: np.ndarray, known_levels: np.ndarray) -> np.ndarray:
        """Truth value of root for every row of ``known``."""
        node0, neg0 = self.exp.roots[root]
        M = known.shape[0]
        kcol = np.full(self.nlevels + 1, -1, dtype=np.int64)
        kcol[known_levels] = np.arange(len(known_levels))
        node = np.full(M, node0, dtype=np.int64)
        neg = np.full(M, bool(neg0), dtype=bool)
        idx = np.arange(M)
        for _ in range(self.nlevels + 1):
            live = node != 0
            if not live.any():
                break
            sel = node[live]
            kc = kcol[self.pos[sel]]
            if (kc < 0).any():
                raise ValueError("BDD depends on an unassigned level")
            b = known[idx[live], kc].astype(bool)
            node[live] = np.where(b, self.hi[sel], self.lo[sel])
            neg[live] ^= np.where(b, self.hi_neg[sel], self.lo_neg[sel])
        return ~neg
