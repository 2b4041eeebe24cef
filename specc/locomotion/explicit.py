"""An explicit (numpy) model of one action game: the same semantics as the GR(1) game built by
``specc.locomotion.game``, solved by a plain attractor computation over arrays.

Uses: (a) a cross-check of the BDD engine's verdict on the same game, (b) the attractor rank of
every state, whose maximum over the initial states is a derived bound on the number of walking
steps any rank-decreasing strategy needs to reach the exit cell, and (c) a simple strategy for
random plays when no engine strategy is at hand.

State array axes: ``[fy, fx, h, st, lt, d, u]``: waypoint (offset by ``margin``), heading, stance
(0 left, 1 right), last executed turn (index into ``units``), and the action (step length index,
turn index) chosen at that state. ``last_d`` only matters initially (the first action must be a
viable successor of it) and is handled by :meth:`initial_actions`; afterwards it equals ``d`` of
the previous state.
"""

from __future__ import annotations

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view

from specc.locomotion.discrete import LAT, SIDES, TND, TURNS, FineModel

UNREACHED = np.iinfo(np.int32).max


class ExplicitGame:
    def __init__(self, model: FineModel, turn: str, dz_exit: float = 0.0):
        self.m = m = model
        self.turn = turn
        self.exit = TURNS[turn]
        self.dz_exit = dz_exit
        self.W = W = m.N + 2 * m.margin
        self.units = list(m.turn_units)
        self.U = len(self.units)
        self.nd = len(m.step_lengths)
        off = m.margin
        ex = self.exit
        inside = np.zeros((W, W), bool)
        goalr = np.zeros((W, W), bool)
        for fy in range(m.lo, m.hi + 1):
            for fx in range(m.lo, m.hi + 1):
                if m.region(fx, fy) == (0, 0):
                    inside[fy + off, fx + off] = m.safe(fx, fy, ex)
                else:
                    goalr[fy + off, fx + off] = m.in_goal_region(fx, fy, ex)
        self.inside, self.goalr = inside, goalr
        self.hok = np.array([m.heading_ok(k, ex) for k in range(m.H)])
        # rule[st, lt, u, d]: the keyframe library (after last turn lt)
        rule = np.ones((2, self.U, self.U, self.nd), bool)
        for r in m.turn_rules:
            ui = self.units.index(r.turn)
            lts = [i for i, v in enumerate(self.units) if r.last_turns is None or v in r.last_turns]
            for s in (0, 1) if r.stance is None else (("left", "right").index(r.stance),):
                mask = np.zeros(self.nd, bool)
                mask[list(r.steps)] = True
                rule[s, lts, ui] &= mask
        self.rule = rule
        V = np.zeros((self.nd, self.nd), bool)
        for i, js in m.viable.items():
            V[i, list(js)] = True
        self.V = V
        self.amb = self._height_mask()
        self.win = None
        self.rank = None

    # -- dz rule: actions whose outcomes disagree about crossing a height change -------------
    def _height_mask(self):
        """ok[fy, fx, h, u, d]: the step-height guarantee can be met (always, on flat ground)."""
        m = self.m
        W, H = self.W, m.H
        ok = np.ones((W, W, H, self.U, self.nd), bool)
        if round(self.dz_exit, 6) == 0.0:
            return ok
        dr, dc = SIDES[self.exit]
        comp = 1 if dr else 0
        off = m.margin
        coords = np.arange(W) - off
        for k in range(H):
            for ui, u in enumerate(self.units):
                k2 = (k + u) % H
                for di in range(self.nd):
                    vals = {m.displacement(k2, di, t, l)[comp] for t in TND for l in LAT}

                    def crosses(a):
                        p = coords + a
                        return (p < 0) if (dr == -1 or dc == -1) else (p >= m.N)

                    cs = np.array([crosses(a) for a in vals])  # [outcome, coord]
                    bad = cs.any(0) & ~cs.all(0)
                    if comp == 1:
                        ok[bad, :, k, ui, di] = False
                    else:
                        ok[:, bad, k, ui, di] = False
        return ok

    def entry_mask(self):
        """[st, lt]: the (stance, last turn) pairs a game may start with (all without bands)."""
        m = self.m
        return np.array(
            [[m.entry_turns is None or u in m.entry_turns[s] for u in self.units] for s in (0, 1)]
        )

    def crossings(self):
        """[h', st', lt', fy, fx]: the waypoint may enter the exit cell in that state (with the
        speed bands only in the band every game starts in, ``entry_mask``)."""
        ent = self.entering().transpose(2, 0, 1)[:, None, None]
        return ent & self.entry_mask()[None, :, :, None, None]

    def entering(self):
        """[fy, fx, h]: the waypoint may enter the exit cell there (crossing_ok)."""
        m = self.m
        off = m.margin
        out = np.zeros((self.W, self.W, m.H), bool)
        ys, xs = np.nonzero(self.goalr)
        for y, x in zip(ys, xs):
            for k in range(m.H):
                out[y, x, k] = m.crossing_ok(int(x) - off, int(y) - off, k, self.exit)
        return out

    def solve(self, max_iter: int = 10_000):
        """Least fixpoint of the attractor to the exit cell within the safe set.

        Computed in the layout ``[h, st, lt, d, u, fy, fx]`` (the waypoint axes last, so every
        shifted successor slice is a contiguous block) and exposed as views in the documented
        ``[fy, fx, h, st, lt, d, u]`` order.
        """
        m = self.m
        W, H, U, nd = self.W, m.H, self.U, self.nd
        shape = (H, 2, U, nd, U, W, W)
        ent = np.ascontiguousarray(self.crossings())  # [h', st', lt', fy, fx]
        lt_turning = np.array([u != 0 for u in self.units])
        # a state in the exit cell is absorbing; it is winning iff the guarantee admits it
        # (the crossing was admissible), as in the GR(1) game
        win = np.broadcast_to(ent[:, :, :, None, None], shape).copy()
        rank = np.where(win, 0, UNREACHED).astype(np.int32)
        allowed = self.inside[None, None, None] | ent  # [h, st, lt, fy, fx]
        # M[h, st, lt, d, u, fy, fx]: the action (d, u) is allowed by the keyframe library
        # (after last turn lt) and the height rule there
        M = np.ascontiguousarray(
            self.rule.transpose(0, 1, 3, 2)[None, :, :, :, :, None, None]
            & self.amb.transpose(2, 4, 3, 0, 1)[:, None, None]
        )
        succ = [np.nonzero(self.V[d])[0].tolist() for d in range(nd)]
        pad = m.margin + 2
        Qp = np.zeros((H, 2, U, nd, W + 2 * pad, W + 2 * pad), bool)
        u0 = self.units.index(0) if 0 in self.units else None
        gathers = {}
        for after_turn in (False, True):
            if after_turn and (u0 is None or not lt_turning.any()):
                continue
            keys = (
                [(h, ui, di) for h in range(H) for ui in range(U) for di in range(nd)]
                if not after_turn
                else [(h, u0, di) for h in range(H) for di in range(nd)]
            )
            outs = m.outcomes(after_turn)
            idx = [[], [], [], [], []]  # h', lt' = ui, d, window row, window column
            for h, ui, di in keys:
                h2 = (h + self.units[ui]) % H
                for t, l in outs:
                    dx, dy = m.displacement(h2, di, t, l)
                    for a, v in zip(idx, (h2, ui, di, pad + dy, pad + dx)):
                        a.append(v)
            gathers[after_turn] = (len(keys), len(outs), [np.array(a) for a in idx])
        view = sliding_window_view(Qp, (W, W), axis=(4, 5))  # a view: sees every update of Qp
        it = 0
        while True:
            it += 1
            # R[h, st, lt, d', fy, fx] = exists u': win & rule(st, u', d') & height ok
            R = win[:, :, :, :, 0] & M[:, :, :, :, 0]
            for ui in range(1, U):
                R |= win[:, :, :, :, ui] & M[:, :, :, :, ui]
            # Q[h, st, lt, d] = entering, or allowed and some viable next step d' wins
            inner = Qp[:, :, :, :, pad : pad + W, pad : pad + W]
            for d in range(nd):
                acc = np.zeros((H, 2, U, W, W), bool)
                for d2 in succ[d]:
                    acc |= R[:, :, :, d2]
                inner[:, :, :, d] = ent | (allowed & acc)
            # successors of every (h, u, d): one gather of the shifted windows, AND over the
            # outcomes; lt' = u, st' = 1 - st (reversed axis)
            nxt = np.empty(shape, bool)
            for after_turn in sorted(gathers):  # plain steps first, then the lateral-shift ones
                n_keys, n_out, idx = gathers[after_turn]
                G = view[idx[0], :, idx[1], idx[2], idx[3], idx[4]][:, ::-1]
                acc = np.logical_and.reduce(G.reshape((n_keys, n_out) + G.shape[1:]), axis=1)
                if not after_turn:  # keys (h, ui, di), for every last turn
                    nxt[:] = acc.reshape(H, U, nd, 2, W, W).transpose(0, 3, 2, 1, 4, 5)[:, :, None]
                else:  # keys (h, di): a straight step after a turning one
                    acc = acc.reshape(H, nd, 2, W, W).transpose(0, 2, 1, 3, 4)
                    for lti in np.nonzero(lt_turning)[0]:
                        nxt[:, :, lti, :, u0] = acc
            new = win | nxt
            grown = new & ~win
            if not grown.any():
                break
            rank[grown] = it
            win = new
            if it >= max_iter:
                break
        order = (5, 6, 0, 1, 2, 3, 4)  # -> [fy, fx, h, st, lt, d, u]
        self.win, self.rank, self.iterations = win.transpose(order), rank.transpose(order), it
        return self.win

    # -- initial states --------------------------------------------------------------------
    def initial_states(self):
        """Env initial states as dicts (tnd/lat nominal), canonical values."""
        m = self.m
        out = []
        for fx, fy, h in sorted(m.entry_states()):
            if True:
                for st in (0, 1):
                    for lt in self.units:
                        if not self.entry_mask()[st, self.units.index(lt)]:
                            continue
                        for ld in range(self.nd):
                            out.append(dict(fx=fx, fy=fy, h=h, st=st, last_turn=lt, last_d=ld))
        return out

    def initial_actions(self, s):
        """(d, u) allowed by the initial guarantees at env state ``s``, winning, by rank."""
        m = self.m
        off = m.margin
        res = []
        lti = self.units.index(s["last_turn"])
        for d in sorted(m.viable[s["last_d"]]):
            for ui, u in enumerate(self.units):
                if not self.rule[s["st"], lti, ui, d]:
                    continue
                if not self.amb[s["fy"] + off, s["fx"] + off, s["h"], ui, d]:
                    continue
                r = self.rank[s["fy"] + off, s["fx"] + off, s["h"], s["st"], lti, d, ui]
                if r != UNREACHED:
                    res.append((int(r), d, u))
        return sorted(res)

    def losing_entries(self) -> set:
        """Entry (fx, fy, h) with some (stance, last turn, last step) that is not winning."""
        m = self.m
        off = m.margin
        ok_init = self.rule.transpose(0, 1, 3, 2)  # [st, lt, d, u]
        bad = set()
        for fx, fy, h in m.entry_states():
            w = (
                self.win[fy + off, fx + off, h]
                & ok_init
                & self.amb[fy + off, fx + off, h].T[None, None]
            )
            R = w.any(axis=-1)  # [st, lt, d]

            # for every last step ld: some viable d
            good = (R[:, :, None, :] & self.V[None, None, :, :]).any(axis=-1)  # [st, lt, ld]
            if not good[self.entry_mask()].all():
                bad.add((fx, fy, h))
        return bad

    def realizable(self) -> bool:
        return all(self.initial_actions(s) for s in self.initial_states())

    def max_initial_rank(self) -> int:
        return max(self.initial_actions(s)[0][0] for s in self.initial_states())

    # -- playing ---------------------------------------------------------------------------
    def step_outcomes(self, fx, fy, h, st, lt, d, u):
        """All env successors (fx', fy', h', st', lt', tnd, lat) of executing (d, u)."""
        m = self.m
        h2 = (h + u) % m.H
        out = []
        for t, l in m.outcomes(u == 0 and lt != 0):
            dx, dy = m.displacement(h2, d, t, l)
            out.append((fx + dx, fy + dy, h2, 1 - st, u, t, l))
        return out

    def respond(self, fx, fy, h, st, lt, last_d):
        """A rank-minimal winning action (d, u) at the state, or None (lexicographic ties)."""
        m = self.m
        off = m.margin
        lti = self.units.index(lt)
        best = None
        for d in sorted(m.viable[last_d]):
            for ui, u in enumerate(self.units):
                if not (self.rule[st, lti, ui, d] and self.amb[fy + off, fx + off, h, ui, d]):
                    continue
                r = self.rank[fy + off, fx + off, h, st, lti, d, ui]
                if r != UNREACHED and (best is None or r < best[0]):
                    best = (int(r), d, u)
        return None if best is None else best[1:]

    def in_goal(self, fx, fy):
        return bool(self.goalr[fy + self.m.margin, fx + self.m.margin])
