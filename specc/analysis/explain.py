"""A core in the terms of the map: why the guarantees of a core cannot all hold.

``explain(core, lay, domain)`` turns the core of a navigation game into sentences about the
map. The core itself is what was checked (``specc.analysis.core``); these sentences read it:

- the robot's moves from a set C of cells are in the core: the robot cannot leave C. Each way
  out of C is named by what closes it: a wall, the map's edge, a forbidden cell, a stair cell
  entered only along its axis, or another guarantee of the core (one the user wrote, no
  collision with an obstacle);
- a goal of the task is in the core: it lies outside C, or inside C while the next goal of the
  visiting order lies outside (the goal memory makes the robot reach that one first);
- an obstacle's collision rule is in the core: the cells it may occupy that every path of the
  robot to the goal crosses (chokepoints).
"""

from __future__ import annotations

from collections import deque

from specc.domain.model import DELTAS, DIRECTIONS

_AXIS = {"N": ("N", "S"), "S": ("N", "S"), "E": ("E", "W"), "W": ("E", "W")}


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


def explain(core, lay, domain) -> list[str]:
    """Sentences explaining a navigation game's core (empty when it has no map items)."""
    origins = [core.origins[c] for c in core.clauses]
    cells = {o.cell for o in origins if o.block == "map" and o.item == "cell" and o.cell}
    goals = [o.name for o in origins if o.block == "task" and o.item == "visit" and o.name]
    users = [o.name or o.text for o in origins if o.block == "spec"]
    hitters = sorted({o.name for o in origins if o.block == "obstacle" and o.item == "collision"})
    order = [name for name, _ in lay.goals]
    goal_cells = {name: {lay.cells[i] for i in cs} for name, cs in lay.goals}
    g = domain.map
    out = []
    if any(o.block == "map" and o.item == "start" for o in origins) and g.start is not None:
        out.append(f"the robot starts at {g.start}")
    if cells:
        out.append(
            f"the robot cannot leave the {len(cells)} cells {cell_list(cells)}: "
            + _exits(cells, g, users, hitters)
        )
        for name in goals:
            gc = goal_cells.get(name, set())
            if not gc & cells:
                out.append(f"goal {name} at {cell_list(gc, 3)} is not among them")
            elif len(order) > 1:
                k = order.index(name)
                nxt = order[(k + 1) % len(order)]
                if not goal_cells[nxt] & cells:
                    out.append(
                        f"goal {name} is among them, but the goals are visited in the order "
                        f"{', '.join(order)}: after {name} the robot must reach {nxt} at "
                        f"{cell_list(goal_cells[nxt], 3)}, which is not"
                    )
    for ob in hitters:
        out.extend(_chokepoints(lay, ob, goals or order, goal_cells))
    if users and not cells:
        out.append("the guarantees " + ", ".join(f"'{u}'" for u in users) + " take part")
    if core.assumptions == []:
        out.append(
            "no assumption takes part: these guarantees conflict whatever the environment does"
        )
    return out


def _exits(cells: set, g, users, hitters) -> str:
    stairs = dict(g.stairs)
    walls, edge, forbidden, stair, other = set(), False, set(), set(), set()
    for r, c in cells:
        for d in DIRECTIONS:
            q = (r + DELTAS[d][0], c + DELTAS[d][1])
            if q in cells:
                continue
            if not g.in_bounds(q):
                edge = True
            elif q in g.static:
                walls.add(q)
            elif q in g.forbidden:
                forbidden.add(q)
            elif (q in stairs and d not in _AXIS[stairs[q]]) or (
                (r, c) in stairs and d not in _AXIS[stairs[(r, c)]]
            ):
                stair.add(q if q in stairs else (r, c))
            else:
                other.add(q)
    parts = []
    if walls:
        parts.append(f"walls at {cell_list(walls, 4)}")
    if edge:
        parts.append("the map's edge")
    if forbidden:
        parts.append(f"cells the robot may not enter at {cell_list(forbidden, 4)}")
    for s in sorted(stair):
        parts.append(
            f"the stair cell {s}, entered and left only moving {' or '.join(_AXIS[stairs[s]])}"
        )
    if other:
        why = [f"guarantee '{u}'" for u in users] + [f"no collision with {h}" for h in hitters]
        parts.append(
            f"moves to {cell_list(other, 4)} that "
            + (" and ".join(why) if why else "the other guarantees of the core")
            + " rule out"
        )
    return "; ".join(parts) if parts else "no way out"


def _chokepoints(lay, ob_name: str, goals, goal_cells) -> list[str]:
    ob = next((o for o in lay.obstacles if o.name == ob_name), None)
    if ob is None or lay.robot_start is None:
        return []
    start = {lay.robot_start}
    out = []
    for name in goals:
        targets = {lay.index[c] for c in goal_cells.get(name, ())}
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
