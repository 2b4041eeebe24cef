"""Strategies from the fixpoint: symbolic (BDDs with a goal counter) and explicit tables.

Symbolic strategy (SLUGS' construction, Bloem et al. JCSS 2012 sec. 5): for goal j, the
transitions are taken from an ordered list of candidate targets, each (x, y, x') covered by the
first candidate that has an answer y' for it:

    1. reach the goal:            SYS_TRANS & G_j & Z'
    2. for each Y iteration r, each assumption i (in iteration order):
                                  SYS_TRANS & (Y_{r-1}' | (~A_i & X_{r,i}'))

With bias for action (as SLUGS ``--biasForAction``), before the waiting candidates of Y iteration r
comes a progress-only candidate ``SYS_TRANS & Y_{r-1}'``: a move that gets closer to the goal is
preferred to one that waits for the environment's liveness. The ranking (r, i) never increases
along a play and stays constant only while assumption i is violated, so both orders win.

Determinism rule (specc/CONTRACTS.md): among the allowed answers the lexicographically smallest tuple of
integer output values (``game.outputs`` order) is chosen; symbolically, output bits are fixed from
the first output's most significant bit down. Memory: the goal counter j advances to j+1 (mod the
number of goals) when the chosen transition satisfies G_j.

Explicit tables are built over reachable nodes only, by a breadth-first search from the initial
nodes whose frontier is pushed through the exported BDDs with numpy (``specc.synth.walk``); node
ids are BFS order, successors sorted by the next inputs.

Counterstrategy (unrealizable games): from the dual fixpoint (``env_fixpoint``). Initial nodes:
under the SLUGS reading the environment moves first, so it picks one initial x (the smallest
losing one) and the table covers every initial y the system may answer; under the robotics
reading no player picks the initial state (realizability asks that every state allowed by both
inits wins), so the table starts from every losing one. Memory: the
system goal j the environment blocks (``Node.goal``) and the environment liveness i it currently
works towards (``Node.rank``). In stage k (the outer least fixpoint) and memory (j, i) the
environment picks the lexicographically smallest x' that, whatever legal y' the system answers,
keeps G_j false (or drops to an earlier stage), stays in Ybar_{k,j} and reaches A_i or a lower
layer of the attractor to A_i; i advances when A_i holds on the transition.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from specc.diagnostics import Diagnostic, SpeccError
from specc.ir import ExplicitStrategy, InitMode, Node

if TYPE_CHECKING:
    import numpy as np

# numpy (and ``specc.synth.walk``, written with it) is imported by the explicit construction
# only: a realizability check or a symbolic strategy never loads it (0.1-0.2 s of start-up)


def lexmin(rel, S, var_list, primed: bool):
    """Determinise S by fixing the bits of ``var_list`` (values in order, MSB first) to the
    lexicographically smallest allowed values; quantifies over those bits."""
    mgr = rel.mgr
    bb = rel.bb
    src = bb.pbits if primed else bb.bits
    allbits = [b for v in var_list for b in src[v.name]]
    for v in var_list:
        for b in reversed(src[v.name]):
            vb = mgr.var(b)
            s0 = S & ~vb
            can0 = mgr.exist(allbits, s0)
            S = s0 | (S & vb & ~can0)
    return S


def _targets(rel, rec, Zp, j: int, bias: bool) -> list:
    """The candidate targets of goal j in priority order (module note)."""
    mgr = rel.mgr
    targets = [rel.sys_live[j] & Zp]
    last_r = -1
    for r, i, X, Yprev in rec:
        Yp = rel.primed(Yprev)
        wait = ~rel.env_live[i] & rel.primed(X)
        if bias:
            if r != last_r and Yprev != mgr.false:
                targets.append(Yp)
            targets.append(wait)
        else:
            targets.append(Yp | wait)
        last_r = r
    return targets


def build_symbolic(rel, fp, bias: bool, determinise: bool = False):
    """The strategy of goal j answers each (x, y, x') from the first of its targets t_k
    (``_targets``) that has an answer there. Built in ranked form, or with ``determinise``
    (an explicit table follows) as the determinised relations, the ranked form coming with
    them (``SymbolicStrategy``)."""
    Zp = rel.primed(fp.Z)
    targets = [_targets(rel, rec, Zp, j, bias) for j, rec in enumerate(fp.layers)]
    sym = SymbolicStrategy(rel, targets, rel.sys_init & fp.Z, fp.Z)
    if determinise:
        sym.strategies  # noqa: B018 - built now, inside the engine's strategy phase
    else:
        sym.ranked  # noqa: B018
    return sym


class SymbolicStrategy:
    """The strategy as BDDs, with the goal counter as memory (specc/CONTRACTS.md).

    Two forms of the same strategy (``build_symbolic`` builds one, the other is built on
    first use):

    - ranked (``ranked``): per goal the targets t_k with the (x, y, x') each is first to
      answer, ``new_k = exists y'. SYS_TRANS & t_k``, minus the earlier ones: one relational
      product per target through the partitioned relation, as SLUGS holds its strategy (a
      permissive relation). ``step`` and ``initial`` pick the lexicographically smallest
      answer from it (the determinism rule).
    - determinised (``strategies``, ``init_bdd``): per goal ``S_j(x, y, x', y')``, the union
      of SYS_TRANS & t_k & new_k with lexmin applied, for the explicit table and the BDD form
      of the C code. Built this way first, the ranked form comes with it at no cost.

    ``step`` and ``initial`` give the answers of the determinised BDDs
    (tests/specc/synth/test_strategy_ranked.py).
    """

    def __init__(self, rel, targets, init_rel, Z):
        self.rel = rel
        self.inputs = rel.inputs
        self.outputs = rel.outputs
        self.n_goals = len(targets)
        self.init_rel = init_rel  # SYS_INIT & Z: the allowed initial outputs
        self.Z = Z
        self._targets = targets
        self._ranked = None
        self._strategies = None
        self._init_bdd = None
        self._msb_y = _msb_order(rel, rel.outputs, False)
        self._msb_yp = _msb_order(rel, rel.outputs, True)

    @property
    def ranked(self) -> list:
        if self._ranked is None:
            rel, mgr = self.rel, self.rel.mgr
            out = []
            for targets in self._targets:
                covered = mgr.false
                goal = []
                for t in targets:
                    e = rel.esys(t)
                    new = e & ~covered
                    if new != mgr.false:
                        goal.append((new, t))
                        covered = covered | e
                out.append(goal)
            self._ranked = out
        return self._ranked

    @property
    def strategies(self) -> list:
        """Per goal, SYS_TRANS & (the first target answering each (x, y, x')), determinised
        (lexmin over the outputs). Not conjoined with Z: inside Z the choice is the same,
        and Z(x, y) over bits interleaved with the targets' (x', y') multiplied the BDD
        (action game: 10.9k -> 1.37M nodes)."""
        if self._strategies is None:
            rel, mgr = self.rel, self.rel.mgr
            T = rel.sys_trans
            out, ranked = [], []
            for targets in self._targets:
                covered = mgr.false
                strat = mgr.false
                goal = []
                for t in targets:
                    cand = T & t & ~covered
                    if cand == mgr.false:
                        continue
                    strat = strat | cand
                    new = mgr.exist(rel.Yp, cand)  # = exists y'. SYS & t, minus covered
                    goal.append((new, t))
                    covered = covered | new
                out.append(lexmin(rel, strat, rel.outputs, primed=True))
                ranked.append(goal)
            self._strategies = out
            if self._ranked is None:
                self._ranked = ranked
        return self._strategies

    @property
    def init_bdd(self):
        if self._init_bdd is None:
            self._init_bdd = lexmin(self.rel, self.init_rel, self.outputs, primed=False)
        return self._init_bdd

    def _assign(self, vars_, vals, primed):
        return self.rel.bb.assignment({v.name: int(x) for v, x in zip(vars_, vals)}, primed)

    def _valid(self, vars_, vals):
        return all(int(x) in v.domain for v, x in zip(vars_, vals))

    def initial(self, inputs):
        rel, mgr = self.rel, self.rel.mgr
        if not self._valid(self.inputs, inputs):
            return None
        a = self._assign(self.inputs, inputs, False)
        if mgr.let(a, rel.env_init) != mgr.true:
            return None
        pick = mgr.pick_min(mgr.let(a, self.init_rel), self._msb_y)
        if pick is None:
            return None
        return rel.bb.decode(pick, self.outputs, False), 0

    def step(self, memory, inputs, outputs, next_inputs):
        rel, mgr = self.rel, self.rel.mgr
        if not (
            self._valid(self.inputs, inputs)
            and self._valid(self.outputs, outputs)
            and self._valid(self.inputs, next_inputs)
        ):
            return None
        a = self._assign(self.inputs, inputs, False)
        a.update(self._assign(self.outputs, outputs, False))
        a.update(self._assign(self.inputs, next_inputs, True))
        if mgr.let(a, rel.env_trans) != mgr.true:
            return None
        for new, t in self.ranked[memory]:
            if mgr.let(a, new) == mgr.true:
                u = mgr.let(a, rel.sys_trans) & mgr.let(a, t)
                break
        else:
            return None
        pick = mgr.pick_min(u, self._msb_yp)
        if pick is None:
            return None
        y2 = rel.bb.decode(pick, self.outputs, True)
        a.update(pick)
        g = mgr.let(a, rel.sys_live[memory])
        mem = (memory + 1) % self.n_goals if g == mgr.true else memory
        return y2, mem

    def nodes(self) -> int:
        """BDD nodes of the determinised strategy once built, else of the ranked form (its
        targets and their cases; SYS_TRANS, the game's own, not counted)."""
        if self._strategies is not None:
            return self.rel.mgr.shared_size(self._strategies + [self.init_bdd])
        parts = [self.init_rel]
        for goal in self.ranked:
            for new, t in goal:
                parts += [new, t]
        return self.rel.mgr.shared_size(parts)


# ---- explicit construction ----------------------------------------------------------------


class _Layout:
    """Levels and value decoding for the explicit search."""

    def __init__(self, rel, graph):
        import numpy as np

        bb = rel.bb
        lv = graph.level_of
        self.rel = rel
        self.X = np.array([lv[b] for b in rel.X], dtype=np.int64)
        self.Y = np.array([lv[b] for b in rel.Y], dtype=np.int64)
        self.Xp = np.array([lv[b] for b in rel.Xp], dtype=np.int64)
        self.Yp = np.array([lv[b] for b in rel.Yp], dtype=np.int64)
        self.XY = np.concatenate([self.X, self.Y])

        def weights(vars_):
            cols = []
            for v in vars_:
                k = len(bb.bits[v.name])
                cols.append((k, bb.lo[v.name]))
            return cols

        self.win = weights(rel.inputs)
        self.wout = weights(rel.outputs)

    @staticmethod
    def decode(bits: np.ndarray, w) -> np.ndarray:
        import numpy as np

        out = np.zeros((bits.shape[0], len(w)), dtype=np.int64)
        c = 0
        for n, (k, lo) in enumerate(w):
            weights = np.int64(1) << np.arange(k, dtype=np.int64)
            out[:, n] = bits[:, c : c + k].astype(np.int64) @ weights + lo
            c += k
        return out


def _keys(*arrays) -> list:
    if arrays[0].shape[0] == 0:
        return []
    return [bytes(r) for r in _packed(*arrays)]


def _packed(*arrays) -> np.ndarray:
    import numpy as np

    if arrays[0].shape[0] == 0:
        return np.zeros((0, 1), dtype=np.uint8)
    m = np.concatenate([a.astype(np.uint8).reshape(a.shape[0], -1) for a in arrays], axis=1)
    packed = np.packbits(m, axis=1)
    if packed.shape[1] == 0:
        packed = np.zeros((m.shape[0], 1), dtype=np.uint8)
    return np.ascontiguousarray(packed)


def _intern(ids: dict, packed: np.ndarray):
    """Map each row of ``packed`` to a node id; unseen rows get new ids in order of first
    occurrence. Returns (child ids per row, row indices of the new nodes in id order)."""
    import numpy as np

    from specc.synth.walk import row_keys

    E = packed.shape[0]
    if E == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    _, first, inv = np.unique(row_keys(packed), return_index=True, return_inverse=True)
    order = np.argsort(first, kind="stable")
    uid = np.empty(len(first), dtype=np.int64)
    new_rows = []
    for u in order.tolist():
        f = first[u]
        key = packed[f].tobytes()
        c = ids.get(key)
        if c is None:
            c = len(ids)
            ids[key] = c
            new_rows.append(f)
        uid[u] = c
    return uid[inv.ravel()], np.array(new_rows, dtype=np.int64)


# average environment moves per node from which the joint (x', y') walk beats walking each
# (x, y, x') row: one pass over many moves against one pass per move (bench/NOTES.md); both
# walks give the same rows
JOINT_BRANCHING = 32


def _lex_weights(w) -> np.ndarray:
    """Per bit column (variables in order, each LSB first) the weight that makes the integer
    order of the weighted sum the lexicographic order of the variables' values."""
    import numpy as np

    cols = []
    shift = sum(k for k, _ in w)
    for k, _ in w:
        shift -= k
        cols.extend(1 << (shift + b) for b in range(k))
    return np.array(cols, dtype=np.int64)


def _not_total() -> SpeccError:
    return SpeccError(
        Diagnostic(
            "E0903",
            "internal: the symbolic strategy is not total on a reachable node",
            help="this is a bug in specc; please report it with the input",
        )
    )


def _sort_rows(values: np.ndarray, first: np.ndarray | None = None) -> np.ndarray:
    """Row order sorted by ``first``, then the columns of ``values`` (lexicographic, stable)."""
    import numpy as np

    keys = [values[:, c] for c in reversed(range(values.shape[1]))]
    if first is not None:
        keys.append(first)
    if not keys:
        return np.arange(values.shape[0])
    if values.shape[0] == 0:
        return np.zeros(0, dtype=np.int64)
    # one mixed-radix integer key when it fits: the same (stable) order as lexsort, faster
    key = np.zeros(values.shape[0], dtype=np.int64)
    span = 1
    for k in keys:
        lo, hi = int(k.min()), int(k.max())
        r = hi - lo + 1
        if span * r >= 1 << 62:
            return np.lexsort(keys)
        key += (k.astype(np.int64) - lo) * span
        span *= r
    return np.argsort(key, kind="stable")


def build_explicit(rel, sym: SymbolicStrategy, mode: InitMode, lim, max_nodes) -> ExplicitStrategy:
    import numpy as np

    from specc.synth.walk import Graph

    mgr = rel.mgr
    n = sym.n_goals
    roots = [rel.env_trans] + sym.strategies + list(rel.sys_live)
    if mode is InitMode.SLUGS:
        roots += [rel.env_init, sym.init_bdd]
    else:
        roots += [rel.env_init & rel.sys_init]
    graph = Graph(mgr.export(roots))
    jgraph = None  # ENV_TRANS & strategy_j, built when a frontier first needs the joint walk
    L = _Layout(rel, graph)
    R_ENV, R_S, R_G = 0, 1, 1 + n
    empty = np.zeros((1, 0), dtype=np.uint8)
    if mode is InitMode.SLUGS:
        _, xb = graph.enumerate(R_G + n, empty, np.zeros(0, dtype=np.int64), L.X)
        p, yb = graph.enumerate(R_G + n + 1, xb, L.X, L.Y)
        if len(p) != len(xb):
            raise SpeccError(Diagnostic("E0903", "internal: initial strategy is not total"))
        xb = xb[p]
        U = np.concatenate([xb, yb], axis=1)
    else:
        _, U = graph.enumerate(R_G + n, empty, np.zeros(0, dtype=np.int64), L.XY)
    nx = len(L.X)
    vin = L.decode(U[:, :nx], L.win)
    vout = L.decode(U[:, nx:], L.wout)
    order = _sort_rows(np.concatenate([vin, vout], axis=1))
    U, vin, vout = U[order], vin[order], vout[order]

    ids: dict = {}
    node_in: list = []
    node_out: list = []
    node_goal: list = []
    succ: list = []
    goal_bits = max(1, (max(n, 2) - 1).bit_length())
    _, nr0 = _intern(ids, _packed(U, np.zeros((len(U), goal_bits), dtype=np.uint8)))
    assert len(nr0) == len(U)
    node_in.extend(map(tuple, vin.tolist()))
    node_out.extend(map(tuple, vout.tolist()))
    node_goal.extend([0] * len(U))
    initial = tuple(range(len(U)))

    F = U
    Fg = np.zeros(len(U), dtype=np.int64)
    klev = np.concatenate([L.XY, L.Xp])
    flev = np.concatenate([L.Xp, L.Yp])
    nxp = len(L.Xp)
    lexw = _lex_weights(L.win) if nxp <= 40 else None
    while len(F):
        lim.check(f"explicit strategy: {len(ids)} nodes")
        penv, xpe = graph.enumerate(R_ENV, F, L.XY, L.Xp)
        joint = len(penv) >= JOINT_BRANCHING * len(F)
        if joint:
            n_env = np.bincount(penv, minlength=len(F))
        parts = [(penv[:0], np.zeros((0, len(flev)), dtype=np.uint8), penv[:0])]
        for j in range(n):
            if joint:
                # many moves per node: x' and y' together from ENV_TRANS & strategy_j, so a
                # node's moves share their walk down to where they differ
                m = np.nonzero(Fg == j)[0]
                if len(m) == 0:
                    continue
                if jgraph is None:
                    jgraph = Graph(mgr.export([rel.env_trans & st for st in sym.strategies]))
                    assert jgraph.level_of == graph.level_of  # no reordering in between
                p2, b2 = jgraph.enumerate(j, F[m], L.XY, flev)
                pj = m[p2]
                if not np.array_equal(np.bincount(p2, minlength=len(m)), n_env[m]):
                    raise _not_total()
            else:
                # few moves per node: walk each (x, y, x') through strategy_j
                me = np.nonzero(Fg[penv] == j)[0]
                if len(me) == 0:
                    continue
                known = np.concatenate([F[penv[me]], xpe[me]], axis=1)
                p2, yb = graph.enumerate(R_S + j, known, klev, L.Yp)
                if len(p2) != len(me):
                    raise _not_total()
                pj = penv[me]
                b2 = np.concatenate([xpe[me], yb], axis=1)
            full = np.concatenate([F[pj], b2], axis=1)
            adv = graph.evaluate(R_G + j, full, np.concatenate([klev, L.Yp]))
            parts.append((pj, b2, np.where(adv, (j + 1) % n, j)))
        par = np.concatenate([q[0] for q in parts])
        b2 = np.concatenate([q[1] for q in parts])
        g2 = np.concatenate([q[2] for q in parts])
        xpb, ypb = b2[:, :nxp], b2[:, nxp:]
        if lexw is not None and len(F) < 1 << (62 - nxp):
            # (parent, x' value tuple) order as one integer: x' bits weighted so that the first
            # input is most significant (values are bits + lower bound, order-preserving)
            key = (par << nxp) | (xpb.astype(np.int64) @ lexw)
            order = np.argsort(key, kind="stable")
            key = key[order]
            dup = key[1:] == key[:-1]
        else:
            order = _sort_rows(L.decode(xpb, L.win), par)
            dup = None
        par, xpb, ypb, g2 = par[order], xpb[order], ypb[order], g2[order]
        if dup is None:
            dup = (par[1:] == par[:-1]) & (xpb[1:] == xpb[:-1]).all(axis=1)
        if dup.any():
            raise _not_total()  # two answers to one move: the strategy is not deterministic
        gb = ((g2[:, None] >> np.arange(goal_bits)) & 1).astype(np.uint8)
        child, nr = _intern(ids, _packed(xpb, ypb, gb))
        if len(nr):
            node_in.extend(map(tuple, L.decode(xpb[nr], L.win).tolist()))
            node_out.extend(map(tuple, L.decode(ypb[nr], L.wout).tolist()))
            node_goal.extend(g2[nr].tolist())
        # successors of the frontier nodes, in frontier order
        bounds = np.searchsorted(par, np.arange(len(F) + 1))
        cl = child.tolist()
        for f in range(len(F)):
            succ.append(tuple(cl[bounds[f] : bounds[f + 1]]))
        if max_nodes is not None and len(ids) > max_nodes:
            raise SpeccError(
                Diagnostic(
                    "E0904",
                    f"explicit strategy exceeds {max_nodes} nodes",
                    help="use --strategy symbolic, or raise the limit",
                )
            )
        F = np.concatenate([xpb[nr], ypb[nr]], axis=1) if len(nr) else F[:0]
        Fg = g2[nr] if len(nr) else Fg[:0]
    nodes = [
        Node(id=k, goal=node_goal[k], inputs=node_in[k], outputs=node_out[k], successors=succ[k])
        for k in range(len(ids))
    ]
    return ExplicitStrategy(
        "strategy", rel.inputs, rel.outputs, nodes, initial, meta={"init": mode.value}
    )


def build_counter(rel, efp, mode: InitMode, lim, max_nodes) -> ExplicitStrategy:
    import numpy as np

    from specc.synth.walk import Graph

    mgr = rel.mgr
    n_goals, n_asm = len(rel.sys_live), len(rel.env_live)
    W = efp.W
    stages = efp.stages
    T = rel.sys_trans
    # stage regions
    bounds = [st[0] for st in stages] + [W]
    valid = [mgr.false] * n_goals
    choice = [[mgr.false] * n_asm for _ in range(n_goals)]
    for k, (Zprev, per_goal) in enumerate(stages):
        region = bounds[k + 1] & ~Zprev
        if region == mgr.false:
            continue
        Zpp = rel.primed(Zprev)
        for j, (Yb, lays_i) in enumerate(per_goal):
            reg_j = region & Yb
            if reg_j == mgr.false:
                continue
            valid[j] = valid[j] | reg_j
            V = (~rel.sys_live[j] | Zpp) & rel.primed(Yb)
            for i, lays in enumerate(lays_i):
                lim.check(f"counterstrategy: stage {k + 1}, goal {j + 1}")
                covered = mgr.false
                ch = mgr.false
                prev = mgr.false
                for Xl in lays:
                    tgt = V & (rel.env_live[i] | rel.primed(prev))
                    good = rel.env_trans & ~rel.esys(~tgt)
                    ch = ch | (good & Xl & ~covered & reg_j)
                    covered = covered | Xl
                    prev = Xl
                choice[j][i] = choice[j][i] | ch
    chosen = [
        [lexmin(rel, choice[j][i], rel.inputs, primed=True) for i in range(n_asm)]
        for j in range(n_goals)
    ]
    if mode is InitMode.SLUGS:
        bad_x = rel.env_init & ~mgr.exist(rel.Y, rel.sys_init & ~W)
        x0 = mgr.pick_min(bad_x, _msb_order(rel, rel.inputs, False))
        if x0 is None:
            raise SpeccError(Diagnostic("E0903", "internal: no losing initial state found"))
        init_rel = rel.sys_init
        for b, val in x0.items():
            v = mgr.var(b)
            init_rel = init_rel & (v if val else ~v)
    else:
        # robotics reading: every state allowed by both inits must be winning; the system picks
        # none of them, so the counterstrategy answers each losing one (as the strategy table
        # starts from each initial state), not one the environment would pick
        init_rel = rel.env_init & rel.sys_init & W
        if init_rel == mgr.false:
            raise SpeccError(Diagnostic("E0903", "internal: no losing initial state found"))
    roots = [T, init_rel] + valid + [c for row in chosen for c in row] + list(rel.env_live)
    graph = Graph(mgr.export(roots))
    L = _Layout(rel, graph)
    R_T, R_I, R_V = 0, 1, 2
    R_C = R_V + n_goals
    R_A = R_C + n_goals * n_asm
    empty = np.zeros((1, 0), dtype=np.uint8)
    _, U = graph.enumerate(R_I, empty, np.zeros(0, dtype=np.int64), L.XY)
    nx = len(L.X)
    vin = L.decode(U[:, :nx], L.win)
    vout = L.decode(U[:, nx:], L.wout)
    order = _sort_rows(np.concatenate([vin, vout], axis=1))
    U, vin, vout = U[order], vin[order], vout[order]

    def assign_goal(rows, jcur, icur):
        """Keep (j, i) where the state is in valid_j, else reset to the first valid j, i=0."""
        j2 = np.array(jcur, dtype=np.int64)
        i2 = np.array(icur, dtype=np.int64)
        ok = np.zeros(len(rows), dtype=bool)
        vals = [graph.evaluate(R_V + j, rows, L.XY) for j in range(n_goals)]
        for j in range(n_goals):
            ok |= (j2 == j) & vals[j]
        newj = np.full(len(rows), -1, dtype=np.int64)
        for j in reversed(range(n_goals)):
            newj = np.where(vals[j], j, newj)
        j2 = np.where(ok, j2, newj)
        i2 = np.where(ok, i2, 0)
        return j2, i2

    j0, i0 = assign_goal(U, np.full(len(U), -1), np.zeros(len(U)))
    ids: dict = {}
    node_in, node_out, node_goal, node_rank, succ = [], [], [], [], []
    mbits = max(1, (max(n_goals * n_asm + 1, 2)).bit_length())

    def mem_bits(j, i):
        code = np.where(j < 0, n_goals * n_asm, j * n_asm + i)
        return ((code[:, None] >> np.arange(mbits)) & 1).astype(np.uint8)

    for e, key in enumerate(_keys(U, mem_bits(j0, i0))):
        if key not in ids:
            ids[key] = len(ids)
            node_in.append(tuple(vin[e].tolist()))
            node_out.append(tuple(vout[e].tolist()))
            node_goal.append(int(max(j0[e], 0)))
            node_rank.append(int(i0[e]))
    initial = tuple(range(len(ids)))
    F, Fj, Fi = U, j0, i0
    while len(F):
        lim.check(f"explicit counterstrategy: {len(ids)} nodes")
        xp = np.zeros((len(F), len(L.Xp)), dtype=np.uint8)
        has = np.zeros(len(F), dtype=bool)
        for j in range(n_goals):
            for i in range(n_asm):
                m = np.nonzero((Fj == j) & (Fi == i))[0]
                if len(m) == 0:
                    continue
                p, xb = graph.enumerate(R_C + j * n_asm + i, F[m], L.XY, L.Xp)
                xp[m[p]] = xb
                has[m[p]] = True
        # frontier nodes without a choice (not in W: cannot happen) get no successors
        idx = np.nonzero(has)[0]
        known = np.concatenate([F[idx], xp[idx]], axis=1)
        klev = np.concatenate([L.XY, L.Xp])
        p, yb = graph.enumerate(R_T, known, klev, L.Yp)
        par = idx[p]
        xpb = xp[par]
        full = np.concatenate([known[p], yb], axis=1)
        flev = np.concatenate([klev, L.Yp])
        jj, ii = Fj[par], Fi[par]
        adv = np.zeros(len(par), dtype=bool)
        for i in range(n_asm):
            m = ii == i
            if m.any():
                adv[m] = graph.evaluate(R_A + i, full[m], flev)
        ii = np.where(adv, (ii + 1) % n_asm, ii)
        nxt = np.concatenate([xpb, yb], axis=1)
        jj, ii = assign_goal(nxt, jj, ii)
        vout2 = L.decode(yb, L.wout)
        vin2 = L.decode(xpb, L.win)
        order = _sort_rows(vout2, par)
        par, nxt, jj, ii, vin2, vout2 = (
            par[order],
            nxt[order],
            jj[order],
            ii[order],
            vin2[order],
            vout2[order],
        )
        child, nr = _intern(ids, _packed(nxt, mem_bits(jj, ii)))
        child = child.tolist()
        if len(nr):
            node_in.extend(map(tuple, vin2[nr].tolist()))
            node_out.extend(map(tuple, vout2[nr].tolist()))
            node_goal.extend(np.maximum(jj[nr], 0).tolist())
            node_rank.extend(ii[nr].tolist())
        b = np.searchsorted(par, np.arange(len(F) + 1))
        for f in range(len(F)):
            succ.append(tuple(child[b[f] : b[f + 1]]))
        if max_nodes is not None and len(ids) > max_nodes:
            raise SpeccError(
                Diagnostic(
                    "E0904",
                    f"explicit counterstrategy exceeds {max_nodes} nodes",
                    help="use --strategy none, or raise the limit",
                )
            )
        if len(nr):
            F, Fj, Fi = nxt[nr], jj[nr], ii[nr]
        else:
            F = F[:0]
            Fj, Fi = Fj[:0], Fi[:0]
    nodes = [
        Node(
            id=k,
            goal=node_goal[k],
            inputs=node_in[k],
            outputs=node_out[k],
            successors=succ[k],
            rank=node_rank[k],
        )
        for k in range(len(ids))
    ]
    return ExplicitStrategy(
        "counterstrategy",
        rel.inputs,
        rel.outputs,
        nodes,
        initial,
        meta={
            "init": mode.value,
            "memory": "goal: blocked system goal; rank: environment liveness pursued",
        },
    )


def _msb_order(rel, vars_, primed):
    src = rel.bb.pbits if primed else rel.bb.bits
    return [b for v in vars_ for b in reversed(src[v.name])]
