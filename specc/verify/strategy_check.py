"""Does an explicit strategy still satisfy a (changed) spec?

A model check of the strategy graph against the new game's BDDs (``specc diff``):

1. initial coverage under the new initial conditions (SLUGS or robotics reading);
2. from every node reachable along moves the new assumptions allow, every such environment move
   has a successor, and each successor's outputs satisfy the new guarantees;
3. liveness (a Streett emptiness check on the finite graph): for every system goal j, the graph
   without the edges that satisfy j has no strongly connected component whose edges satisfy
   every environment liveness; otherwise a run can meet all assumptions infinitely often and
   miss goal j forever.

Liveness formulas are evaluated on edges (x, y, x', y'), so transition goals are exact. Values are
mapped from the old variables to the new ones as ``specc.verify.diff`` describes.
"""

from __future__ import annotations

from specc.ir import ExplicitStrategy, Game, InitMode
from specc.verify.values import render_value, value_map


def _sccs(n: int, succ: list[list[int]]) -> list[list[int]]:
    """Tarjan's algorithm, iterative."""
    index = [-1] * n
    low = [0] * n
    on = [False] * n
    stack: list[int] = []
    out = []
    counter = 0
    for root in range(n):
        if index[root] != -1:
            continue
        work = [(root, 0)]
        while work:
            v, i = work.pop()
            if i == 0:
                index[v] = low[v] = counter
                counter += 1
                stack.append(v)
                on[v] = True
            if i < len(succ[v]):
                work.append((v, i + 1))
                w = succ[v][i]
                if index[w] == -1:
                    work.append((w, 0))
                elif on[w]:
                    low[v] = min(low[v], index[w])
                continue
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on[w] = False
                    comp.append(w)
                    if w == v:
                        break
                out.append(comp)
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[v])
    return out


def check_strategy_against(
    strategy: ExplicitStrategy, old: Game, res_new, init: InitMode
) -> tuple[bool, str]:
    """Return (ok, reason). ``strategy`` is over the old game's variables; ``res_new`` is the
    engine's result for the new game."""
    new = res_new.game
    in_names = [v.name for v in strategy.inputs]
    out_names = [v.name for v in strategy.outputs]
    if sorted(in_names) != sorted(v.name for v in new.inputs) or sorted(out_names) != sorted(
        v.name for v in new.outputs
    ):
        return False, "not comparable: the variables changed (names or owners)"
    maps = {n: value_map(old, new, n) for n in in_names + out_names}
    rel = res_new._rel
    mgr, bb = rel.mgr, rel.bb

    def state(node) -> dict | None:
        vals = {}
        for n, x in zip(in_names, node.inputs):
            if x not in maps[n]:
                return None
            vals[n] = maps[n][x]
        for n, x in zip(out_names, node.outputs):
            if x not in maps[n]:
                return None
            vals[n] = maps[n][x]
        return vals

    nodes = strategy.nodes
    states = [state(nd) for nd in nodes]
    env_trans, sys_trans = rel.env_trans, rel.sys_trans

    def holds(u, cur: dict, nxt: dict | None = None) -> bool:
        a = bb.assignment(cur, False)
        if nxt is not None:
            a.update(bb.assignment(nxt, True))
        return mgr.let(a, u) == mgr.true

    def describe(vals: dict) -> str:
        return ", ".join(f"{k}={render_value(new, new.variable(k), x)}" for k, x in vals.items())

    # 1. initial coverage
    init_states = [states[i] for i in strategy.initial if states[i] is not None]
    cover = mgr.false
    for s in init_states:
        cube = mgr.true
        for k, v in s.items():
            cube = cube & bb.value_cube(new.variable(k), v)
        cover = cover | cube
    if init is InitMode.SLUGS:
        good = mgr.and_exists(rel.sys_init, cover, rel.Y)
        missing = rel.env_init & ~good
    else:
        missing = rel.env_init & rel.sys_init & ~cover
    if missing != mgr.false:
        return False, "an initial state of the new spec is not covered by the old strategy"
    starts = [
        i
        for i in strategy.initial
        if states[i] is not None and holds(rel.env_init & rel.sys_init, states[i])
    ]

    # 2. reachable part under the new assumptions, with legal answers
    ins = new.inputs
    succ: dict[int, list[int]] = {}
    seen = set(starts)
    todo = list(starts)
    while todo:
        i = todo.pop()
        s = states[i]
        allowed = mgr.let(bb.assignment(s, False), env_trans)  # over x' (and y' vacuous)
        handled = mgr.false
        legal = []
        for j in nodes[i].successors:
            t = states[j]
            if t is None:
                # an env move the new spec may forbid leads to a state that does not exist
                continue
            nxt_in = {v.name: t[v.name] for v in ins}
            if not holds(env_trans, s, nxt_in):
                continue
            cube = mgr.true
            for v in ins:
                cube = cube & bb.value_cube(v, t[v.name], True)
            handled = handled | cube
            if not holds(sys_trans, s, t):
                return False, (
                    f"from {describe(s)} the old answer {describe(t)} violates the new guarantees"
                )
            legal.append(j)
            if j not in seen:
                seen.add(j)
                todo.append(j)
        left = mgr.exist(rel.Yp, allowed) & ~handled
        if left != mgr.false:
            return False, (
                f"from {describe(s)} the new assumptions allow an environment move "
                "the old strategy does not handle"
            )
        succ[i] = legal

    # 3. liveness: Streett emptiness on the reachable graph
    order = sorted(seen)
    index = {n: k for k, n in enumerate(order)}
    edges = [(a, b) for a in order for b in succ[a]]
    env_live = [u for u in rel.env_live]
    sys_live = [u for u in rel.sys_live]
    sat_env = {e: [holds(u, states[e[0]], states[e[1]]) for u in env_live] for e in edges}
    sat_sys = {e: [holds(u, states[e[0]], states[e[1]]) for u in sys_live] for e in edges}
    for j in range(len(sys_live)):
        adj = [[] for _ in order]
        for e in edges:
            if not sat_sys[e][j]:
                adj[index[e[0]]].append(index[e[1]])
        comps = _sccs(len(order), adj)
        comp_of = {}
        for k, comp in enumerate(comps):
            for v in comp:
                comp_of[v] = k
        inner_of: dict[int, list] = {}
        for e in edges:  # edges inside one component that miss goal j, in one pass
            a, b = comp_of[index[e[0]]], comp_of[index[e[1]]]
            if a == b and not sat_sys[e][j]:
                inner_of.setdefault(a, []).append(e)
        for k in sorted(inner_of):
            inner = inner_of[k]
            if all(any(sat_env[e][i] for e in inner) for i in range(len(env_live))):
                s = states[order[comps[k][0]]]
                return False, (
                    f"a run through {describe(s)} meets every assumption infinitely "
                    f"often but never reaches system goal {j}"
                )
    return True, f"checked {len(seen)} reachable nodes, {len(edges)} edges"
