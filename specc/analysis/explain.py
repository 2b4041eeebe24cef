"""A core in the terms of the map: why the guarantees of a core cannot all hold.

``explain(core, lay, domain)`` reads the core of a navigation game against its map. The core
was checked (``specc.analysis.core``); the explanation rests on one more exact fact it computes,
the robot's moves in the core's own game (every assumption, the core's guarantees and the map's
rules; ``Core.robot_moves``), whose strongly connected parts are the sets of cells the robot can
move between both ways. C is the part the robot starts in (or the first goal's):

- C is named, with what closes each way out of it: a wall, the map's edge, a forbidden cell, a
  stair cell entered only along its axis, or a move the map allows but a guarantee of the core
  rules out (one the user wrote, no collision with an obstacle);
- each goal of the core lies outside C, or inside C while the next goal of the visiting order
  lies outside (the goal memory makes the robot reach that one first);
- an obstacle whose collision rule is in the core: the cells it may occupy that every path of
  the robot to the goal crosses (chokepoints).

The ways out that the map closes are returned as ``Obstruction`` s, which ``report`` shows as
diagnostics on the grid.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

from specc.domain.model import DELTAS, DIRECTIONS

_AXIS = {"N": ("N", "S"), "S": ("N", "S"), "E": ("E", "W"), "W": ("E", "W")}


@dataclass
class Explanation:
    sentences: list = field(default_factory=list)
    region: frozenset = frozenset()  # the cells the robot can reach, (row, col)
    walls: frozenset = frozenset()  # static cells next to the region
    forbidden: frozenset = frozenset()  # cells next to it that the robot may not enter
    stairs: frozenset = frozenset()  # stair cells it cannot pass sideways
    ruled_out: frozenset = frozenset()  # free cells next to it the core's guarantees keep it from


def cell_list(cells, limit: int = 8) -> str:
    cs = sorted(cells)
    text = ", ".join(f"({r}, {c})" for r, c in cs[:limit])
    return text + (f" and {len(cs) - limit} more" if len(cs) > limit else "")


def _reach(lay, start: set, blocked=frozenset()) -> set:
    seen = set(start) - set(blocked)
    todo = deque(seen)
    while todo:
        p = todo.popleft()
        for q in lay.moves[p].values():
            if q not in seen and q not in blocked:
                seen.add(q)
                todo.append(q)
    return seen


def parts(moves: dict) -> list[frozenset]:
    """The strongly connected parts of the robot's move graph ``cell -> next cells``: the sets
    of cells it can move between both ways."""
    nodes = set(moves) | {q for qs in moves.values() for q in qs}

    def reach(p):
        seen, todo = {p}, [p]
        while todo:
            for q in moves.get(todo.pop(), ()):
                if q not in seen:
                    seen.add(q)
                    todo.append(q)
        return seen

    fwd = {p: reach(p) for p in nodes}
    out, done = [], set()
    for p in sorted(nodes):
        if p not in done:
            part = frozenset(q for q in fwd[p] if p in fwd[q])
            done |= part
            out.append(part)
    return out


def explain(core, lay, domain) -> Explanation:
    """The explanation of a navigation game's core (module docstring)."""
    origins = [core.origins[c] for c in core.clauses]
    goals = [o.name for o in origins if o.block == "task" and o.item == "visit" and o.name]
    users = [o.name or o.text for o in origins if o.block == "spec"]
    hitters = sorted({o.name for o in origins if o.block == "obstacle" and o.item == "collision"})
    order = [name for name, _ in lay.goals]
    goal_idx = {name: set(cs) for name, cs in lay.goals}
    g = domain.map
    ex = Explanation()
    out = ex.sentences
    started = any(o.kind == "robot_start" for o in origins) and lay.robot_start is not None
    if started:
        out.append(f"the robot starts at {g.start}")
    moves = core.robot_moves or {}
    ps = parts(moves) if moves else []
    whole = len(ps) == 1 and ps[0] >= lay.robot_allowed
    if ps and not whole:
        # the part that matters: the start's, else the first goal's of the core
        home = next((p for p in ps if started and lay.robot_start in p), None)
        if home is None:
            first = goals[0] if goals else (order[0] if order else None)
            home = next((p for p in ps if first and goal_idx[first] & p), max(ps, key=len))
        cells = {lay.cells[i] for i in home}
        ex.region = frozenset(cells)
        one_way = {lay.cells[q] for p in home for q in moves.get(p, ()) if q not in home}
        _exits(ex, cells, g, one_way)
        out.append(
            ("the robot can" if started else "wherever it starts, the robot can")
            + f" move back and forth only among the {len(cells)} cells {cell_list(cells)}: "
            + _ways_out(ex, cells, g, users, hitters, one_way)
        )
        for name in goals or order[:1]:
            gc = {lay.cells[i] for i in goal_idx.get(name, ())}
            if not gc & cells:
                out.append(f"goal {name} at {cell_list(gc, 3)} is not among them")
            elif len(order) > 1:
                k = order.index(name)
                nxt = order[(k + 1) % len(order)]
                nc = {lay.cells[i] for i in goal_idx[nxt]}
                if not nc & cells:
                    out.append(
                        f"goal {name} is among them, but the goals are visited in the order "
                        f"{', '.join(order)}: after {name} the robot must reach {nxt} at "
                        f"{cell_list(nc, 3)}, which is not"
                    )
    for ob in hitters:
        out.extend(_chokepoints(lay, ob, goals or order, goal_idx))
    if users and not ex.ruled_out:
        out.append("the guarantees " + ", ".join(f"'{u}'" for u in users) + " take part")
    if core.assumptions == []:
        out.append(
            "no assumption takes part: these guarantees conflict whatever the environment does"
        )
    return ex


def _ways_out(ex, cells, g, users, hitters, one_way) -> str:
    parts_ = []
    if ex.walls:
        parts_.append(f"walls at {cell_list(ex.walls, 4)}")
    if any(not g.in_bounds((r + dr, c + dc)) for r, c in cells for dr, dc in DELTAS.values()):
        parts_.append("the map's edge")
    if ex.forbidden:
        parts_.append(f"cells the robot may not enter at {cell_list(ex.forbidden, 4)}")
    stairs = dict(g.stairs)
    for s in sorted(ex.stairs):
        parts_.append(
            f"the stair cell {s}, entered and left only moving {' or '.join(_AXIS[stairs[s]])}"
        )
    if one_way:
        parts_.append(f"moves to {cell_list(one_way, 4)}, from where it can never come back")
    if ex.ruled_out:
        why = [f"guarantee '{u}'" for u in users] + [f"no collision with {h}" for h in hitters]
        parts_.append(
            f"moves to {cell_list(ex.ruled_out, 4)} that "
            + (" and ".join(why) if why else "the core's guarantees")
            + " rule out"
        )
    return "; ".join(parts_) if parts_ else "no way out"


def _exits(ex: Explanation, cells: set, g, one_way=frozenset()) -> None:
    stairs = dict(g.stairs)
    walls, forbidden, stair, other = set(), set(), set(), set()
    for r, c in cells:
        for d in DIRECTIONS:
            q = (r + DELTAS[d][0], c + DELTAS[d][1])
            if q in cells or not g.in_bounds(q) or q in one_way:
                continue
            if q in g.static:
                walls.add(q)
            elif q in g.forbidden:
                forbidden.add(q)
            elif q in stairs and d not in _AXIS[stairs[q]]:
                stair.add(q)
            elif (r, c) in stairs and d not in _AXIS[stairs[(r, c)]]:
                stair.add((r, c))
            else:
                other.add(q)
    ex.walls, ex.forbidden = frozenset(walls), frozenset(forbidden)
    ex.stairs, ex.ruled_out = frozenset(stair), frozenset(other)


def _chokepoints(lay, ob_name: str, goals, goal_idx) -> list[str]:
    ob = next((o for o in lay.obstacles if o.name == ob_name), None)
    if ob is None or lay.robot_start is None:
        return []
    start = {lay.robot_start}
    out = []
    for name in goals:
        targets = set(goal_idx.get(name, ()))
        if not targets & _reach(lay, start):
            continue
        cuts = [
            q
            for q in sorted(ob.allowed & lay.robot_allowed)
            if q not in start | targets and not targets & _reach(lay, start, {q})
        ]
        if cuts:
            out.append(
                f"obstacle {ob_name} may stand at {cell_list([lay.cells[q] for q in cuts], 4)}, "
                f"and goal {name} is reachable only through "
                + ("it" if len(cuts) == 1 else "each of them")
            )
    return out
