"""Independent checker of explicit strategies and counterstrategies against a Game (test
oracle; shares no code with specc.synth/specc.bdd/specc.bitblast, only the IR and the explicit
evaluator).

Semantics (``specc.ir.game``): from state s = (x, y) the environment picks x' with
ENV_TRANS(s, x'), then the system picks y' with SYS_TRANS(s, x', y'); liveness formulas are
evaluated on the transition (s, s') of every strategy edge (state goals hold on the edges that
leave a state satisfying them). The system wins a play if the environment has no legal move,
or if (every env liveness infinitely often) implies (every sys liveness infinitely often); it
loses if it has no legal answer.

Strategy (``kind == "strategy"``):

1. variables: the strategy's inputs/outputs are the game's, in order; node values in domain.
2. initial coverage: SLUGS reading: for every x with ENV_INIT(x) an initial node with inputs x;
   robotics reading: for every (x, y) with ENV_INIT & SYS_INIT an initial node with that state;
   every initial node satisfies ENV_INIT and SYS_INIT.
3. transitions: from every reachable node, every env move x' allowed by ENV_TRANS has exactly one
   successor with inputs x', no successor has a disallowed x', and every successor's outputs
   satisfy SYS_TRANS.
4. liveness: for every sys goal j, the graph of reachable edges that do not satisfy goal j has
   no SCC whose internal edges satisfy every env goal (such an SCC holds a cycle that satisfies
   all assumptions infinitely often and never goal j). This is exact for GR(1) (the complement
   of each conjunct is a generalized Buchi condition), stronger than a per-SCC "all goals
   somewhere" test.

Counterstrategy (``kind == "counterstrategy"``):

1. as above.
2. initial: SLUGS reading: all initial nodes share one x with ENV_INIT(x), every initial node
   satisfies SYS_INIT, and every y with SYS_INIT(x, y) has an initial node (no initial node at
   all is accepted only if some ENV_INIT x has no SYS_INIT y); robotics reading: at least one
   initial node, each allowed by both inits.
3. transitions: all successors of a node share one x' allowed by ENV_TRANS; every y' allowed
   by SYS_TRANS has exactly one successor, no successor has a disallowed y'; a node without
   successors must be a system dead end (some allowed x' has no allowed y').
4. liveness: no reachable cycle avoids some env goal (for each i, the edges not satisfying goal i
   form an acyclic graph), and no SCC's internal edges satisfy every sys goal.

``check(game, strategy, init)`` returns a list of problems (empty: valid). Large input/output
spaces are enumerated per node, so keep it to small games (``max_moves`` guards the cost).
"""

from __future__ import annotations

import itertools

from oracles.evaluate import compile_conj, compile_expr

from specc.ir import InitMode


def sccs(n_nodes, adj):
    """Strongly connected components (iterative Tarjan). ``adj[u]`` lists successors."""
    index = [None] * n_nodes
    low = [0] * n_nodes
    on = [False] * n_nodes
    stack = []
    out = []
    counter = 0
    for root in range(n_nodes):
        if index[root] is not None:
            continue
        work = [(root, 0)]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on[root] = True
        while work:
            u, k = work[-1]
            if k < len(adj[u]):
                work[-1] = (u, k + 1)
                w = adj[u][k]
                if index[w] is None:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on[w] = True
                    work.append((w, 0))
                elif on[w]:
                    low[u] = min(low[u], index[w])
            else:
                work.pop()
                if work:
                    p = work[-1][0]
                    low[p] = min(low[p], low[u])
                if low[u] == index[u]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on[w] = False
                        comp.append(w)
                        if w == u:
                            break
                    out.append(comp)
    return out


class _Ctx:
    def __init__(self, game):
        self.game = game
        self.inputs = game.inputs
        self.outputs = game.outputs
        self.inames = [v.name for v in self.inputs]
        self.onames = [v.name for v in self.outputs]
        self.X = list(itertools.product(*[tuple(v.domain) for v in self.inputs]))
        self.Y = list(itertools.product(*[tuple(v.domain) for v in self.outputs]))
        self.env_init = compile_conj(game.env_init)
        self.sys_init = compile_conj(game.sys_init)
        self.env_safe = compile_conj(game.env_safety)
        self.sys_safe = compile_conj(game.sys_safety)
        self.env_live = [compile_expr(c.expr) for c in game.env_liveness]
        self.sys_live = [compile_expr(c.expr) for c in game.sys_liveness]

    def vals(self, x, y, x2=None, y2=None):
        v = dict(zip(self.inames, x))
        v.update(zip(self.onames, y))
        if x2 is not None:
            v.update((n + "'", a) for n, a in zip(self.inames, x2))
        if y2 is not None:
            v.update((n + "'", a) for n, a in zip(self.onames, y2))
        return v


def _common(ctx, strat, problems):
    if [v.name for v in strat.inputs] != ctx.inames or [
        v.name for v in strat.outputs
    ] != ctx.onames:
        problems.append("strategy variables differ from the game's inputs/outputs")
        return False
    doms_i = [set(v.domain) for v in ctx.inputs]
    doms_o = [set(v.domain) for v in ctx.outputs]
    for k, n in enumerate(strat.nodes):
        if n.id != k:
            problems.append(f"node at position {k} has id {n.id}")
            return False
        if (
            len(n.inputs) != len(doms_i)
            or len(n.outputs) != len(doms_o)
            or any(a not in d for a, d in zip(n.inputs, doms_i))
            or any(a not in d for a, d in zip(n.outputs, doms_o))
        ):
            problems.append(f"node {k}: state {n.inputs}/{n.outputs} outside the domains")
            return False
        for t in n.successors:
            if not (0 <= t < len(strat.nodes)):
                problems.append(f"node {k}: successor {t} does not exist")
                return False
    for t in strat.initial:
        if not (0 <= t < len(strat.nodes)):
            problems.append(f"initial node {t} does not exist")
            return False
    return True


def _reachable(strat):
    seen = set(strat.initial)
    todo = list(strat.initial)
    while todo:
        u = todo.pop()
        for w in strat.nodes[u].successors:
            if w not in seen:
                seen.add(w)
                todo.append(w)
    return seen


def _edge_masks(ctx, strat, reach):
    """For each reachable node u: list of (w, envmask, sysmask) over its edges."""
    out = {}
    memo: dict = {}
    for u in reach:
        n = strat.nodes[u]
        lst = []
        for w in n.successors:
            m = strat.nodes[w]
            key = (n.inputs, n.outputs, m.inputs, m.outputs)
            if key not in memo:
                v = ctx.vals(*key)
                memo[key] = (
                    sum(1 << i for i, f in enumerate(ctx.env_live) if f(v)),
                    sum(1 << j for j, f in enumerate(ctx.sys_live) if f(v)),
                )
            em, sm = memo[key]
            lst.append((w, em, sm))
        out[u] = lst
    return out


def _scc_with_all(reach, masks, keep, which, n_goals):
    """An SCC (over edges passing ``keep``) with an internal edge and whose internal edges'
    ``which``-masks cover all n_goals goals; returns its nodes or None."""
    nodes = sorted(reach)
    pos = {u: k for k, u in enumerate(nodes)}
    adj = [[pos[w] for (w, em, sm) in masks[u] if keep(em, sm)] for u in nodes]
    full = (1 << n_goals) - 1
    for comp in sccs(len(nodes), adj):
        cs = set(comp)
        cover = 0
        internal = False
        for k in comp:
            u = nodes[k]
            for w, em, sm in masks[u]:
                if keep(em, sm) and pos[w] in cs:
                    internal = True
                    cover |= em if which == "env" else sm
        if internal and (cover & full) == full:
            return [nodes[k] for k in comp]
    return None


def check_strategy(game, strat, init=InitMode.SLUGS, max_moves=2_000_000):
    ctx = _Ctx(game)
    problems: list[str] = []
    if not _common(ctx, strat, problems):
        return problems
    nodes = strat.nodes
    # initial coverage
    init_nodes = [nodes[t] for t in strat.initial]
    for n in init_nodes:
        v = ctx.vals(n.inputs, n.outputs)
        if not ctx.env_init(v) or not ctx.sys_init(v):
            problems.append(f"initial node {n.id} violates ENV_INIT or SYS_INIT")
    if init is InitMode.ROBOTICS:
        have = {(n.inputs, n.outputs) for n in init_nodes}
        for x in ctx.X:
            for y in ctx.Y:
                v = ctx.vals(x, y)
                if ctx.env_init(v) and ctx.sys_init(v) and (x, y) not in have:
                    problems.append(f"allowed initial state {x}/{y} has no initial node")
                    break
    else:
        have = {n.inputs for n in init_nodes}
        for x in ctx.X:
            if ctx.env_init(dict(zip(ctx.inames, x))) and x not in have:
                problems.append(f"initial environment state {x} has no initial node")
    # transitions
    reach = _reachable(strat)
    if len(reach) * max(1, len(ctx.X)) > max_moves:
        raise ValueError("game too large for the explicit checker")
    allowed_in: dict = {}  # state -> set of allowed env moves (nodes share states)
    edge_ok: dict = {}
    for u in sorted(reach):
        n = nodes[u]
        by_in = {}
        for w in n.successors:
            by_in.setdefault(nodes[w].inputs, []).append(w)
        key = (n.inputs, n.outputs)
        if key not in allowed_in:
            allowed_in[key] = {
                x2 for x2 in ctx.X if ctx.env_safe(ctx.vals(n.inputs, n.outputs, x2))
            }
        env_ok = allowed_in[key]
        for x2 in ctx.X:
            allowed = x2 in env_ok
            got = by_in.pop(x2, [])
            if allowed and len(got) != 1:
                problems.append(f"node {u}: env move {x2} has {len(got)} successors, want 1")
            elif not allowed and got:
                problems.append(f"node {u}: successor(s) {got} for disallowed env move {x2}")
            for w in got:
                m = nodes[w]
                ek = (key, m.inputs, m.outputs)
                if ek not in edge_ok:
                    edge_ok[ek] = bool(
                        ctx.sys_safe(ctx.vals(n.inputs, n.outputs, m.inputs, m.outputs))
                    )
                if not edge_ok[ek]:
                    problems.append(f"node {u} -> {w}: answer {m.outputs} violates SYS_TRANS")
        if by_in:
            problems.append(f"node {u}: successors with inputs outside the domain")
        if len(problems) > 20:
            return problems
    # liveness
    masks = _edge_masks(ctx, strat, reach)
    n_env = len(ctx.env_live)
    for j in range(len(ctx.sys_live)):
        bad = _scc_with_all(reach, masks, lambda em, sm, j=j: not (sm >> j) & 1, "env", n_env)
        if bad is not None:
            problems.append(
                f"a cycle through nodes {bad[:10]} satisfies every environment "
                f"liveness but never system liveness {j}"
            )
    return problems


def check_counterstrategy(game, strat, init=InitMode.SLUGS, max_moves=2_000_000):
    ctx = _Ctx(game)
    problems: list[str] = []
    if not _common(ctx, strat, problems):
        return problems
    nodes = strat.nodes
    init_nodes = [nodes[t] for t in strat.initial]
    for n in init_nodes:
        v = ctx.vals(n.inputs, n.outputs)
        if not ctx.env_init(v) or not ctx.sys_init(v):
            problems.append(f"initial node {n.id} violates ENV_INIT or SYS_INIT")
    if init is InitMode.ROBOTICS:
        if not init_nodes:
            problems.append("no initial node")
    else:
        xs = {n.inputs for n in init_nodes}
        if len(xs) > 1:
            problems.append(f"initial nodes disagree on the environment's initial choice {xs}")
        elif not xs:
            if not any(
                ctx.env_init(dict(zip(ctx.inames, x)))
                and not any(ctx.sys_init(ctx.vals(x, y)) for y in ctx.Y)
                for x in ctx.X
            ):
                problems.append(
                    "no initial node, yet every initial environment state has an "
                    "initial system state"
                )
        else:
            (x,) = xs
            have = {n.outputs for n in init_nodes}
            for y in ctx.Y:
                if ctx.sys_init(ctx.vals(x, y)) and y not in have:
                    problems.append(f"initial system choice {y} (with inputs {x}) has no node")
    reach = _reachable(strat)
    if len(reach) * max(1, len(ctx.Y)) > max_moves:
        raise ValueError("game too large for the explicit checker")
    answers: dict = {}  # (state, x') -> set of allowed system answers
    for u in sorted(reach):
        n = nodes[u]
        succ = [nodes[w] for w in n.successors]
        if not succ:
            dead = False
            for x2 in ctx.X:
                if ctx.env_safe(ctx.vals(n.inputs, n.outputs, x2)) and not any(
                    ctx.sys_safe(ctx.vals(n.inputs, n.outputs, x2, y2)) for y2 in ctx.Y
                ):
                    dead = True
                    break
            if not dead:
                problems.append(f"node {u} has no successors but is no system dead end")
            continue
        xs = {m.inputs for m in succ}
        if len(xs) != 1:
            problems.append(f"node {u}: successors disagree on the environment's move {xs}")
            continue
        (x2,) = xs
        if not ctx.env_safe(ctx.vals(n.inputs, n.outputs, x2)):
            problems.append(f"node {u}: env move {x2} violates ENV_TRANS")
        by_out = {}
        for m in succ:
            by_out.setdefault(m.outputs, []).append(m.id)
        key = (n.inputs, n.outputs, x2)
        if key not in answers:
            answers[key] = {
                y2 for y2 in ctx.Y if ctx.sys_safe(ctx.vals(n.inputs, n.outputs, x2, y2))
            }
        sys_ok = answers[key]
        for y2 in ctx.Y:
            allowed = y2 in sys_ok
            got = by_out.pop(y2, [])
            if allowed and len(got) != 1:
                problems.append(f"node {u}: system answer {y2} has {len(got)} successors, want 1")
            elif not allowed and got:
                problems.append(f"node {u}: successor(s) {got} for disallowed answer {y2}")
        if len(problems) > 20:
            return problems
    masks = _edge_masks(ctx, strat, reach)
    for i in range(len(ctx.env_live)):
        bad = _scc_with_all(reach, masks, lambda em, sm, i=i: not (em >> i) & 1, "sys", 0)
        if bad is not None:
            problems.append(
                f"a cycle through nodes {bad[:10]} never satisfies environment liveness {i}"
            )
    bad = _scc_with_all(reach, masks, lambda em, sm: True, "sys", len(ctx.sys_live))
    if bad is not None:
        problems.append(f"a cycle through nodes {bad[:10]} satisfies every system liveness")
    return problems


def check(game, strat, init=InitMode.SLUGS, **kw):
    if strat.kind == "strategy":
        return check_strategy(game, strat, init, **kw)
    return check_counterstrategy(game, strat, init, **kw)


def unroll_symbolic(game, sym, max_nodes=20000):
    """The explicit strategy that a symbolic strategy (``initial``/``step``, specc/CONTRACTS.md)
    plays from every initial environment state (SLUGS reading) against every env move that
    ENV_TRANS allows, as an ExplicitStrategy for ``check_strategy``. Returns (strategy,
    problems): problems list env states or moves for which the symbolic strategy had no answer.
    """
    from collections import deque

    from specc.ir import ExplicitStrategy, Node

    ctx = _Ctx(game)
    problems = []
    ids, order, queue = {}, [], deque()
    initial = []
    for x in ctx.X:
        if not ctx.env_init(dict(zip(ctx.inames, x))):
            continue
        r = sym.initial(x)
        if r is None:
            problems.append(f"no initial answer for env state {x}")
            continue
        y, mem = r
        key = (tuple(x), tuple(y), mem)
        if key not in ids:
            ids[key] = len(order)
            order.append(key)
            queue.append(key)
        initial.append(ids[key])
    succ = {}
    while queue:
        key = queue.popleft()
        x, y, mem = key
        out = []
        for x2 in ctx.X:
            if not ctx.env_safe(ctx.vals(x, y, x2)):
                continue
            r = sym.step(mem, x, y, x2)
            if r is None:
                problems.append(f"no answer from {x}/{y} (memory {mem}) to env move {x2}")
                continue
            y2, mem2 = r
            k2 = (tuple(x2), tuple(y2), mem2)
            if k2 not in ids:
                if len(order) >= max_nodes:
                    raise ValueError("symbolic strategy too large to unroll")
                ids[k2] = len(order)
                order.append(k2)
                queue.append(k2)
            out.append(ids[k2])
        succ[key] = tuple(out)
    nodes = [Node(k, m, x, y, succ[(x, y, m)]) for k, (x, y, m) in enumerate(order)]
    return ExplicitStrategy("strategy", ctx.inputs, ctx.outputs, nodes, tuple(initial)), problems
