"""Where a clause of a game came from, in the terms of the spec the user wrote.

A clause the user wrote carries its own span. The navigation stage generates hundreds of
clauses from a handful of domain items; ``origin(clause)`` says which item made each one (a
map cell, the map's start symbol, an obstacle's ``moves`` or ``forbidden`` setting, the sensor,
a task goal) and what it means in words, and ``span(origin, smap)`` finds that item in the
source (``specc.analysis.sourcemap``).

Each origin also has a *role*:

- requirements: what the spec asks of the robot (the task's goals, no collision, the start
  cell the map marks, every clause the user wrote);
- the world: how the robot moves on the map (one cell along its committed move, only onto cells
  it may enter, stairs along their axis, standing at the start). Dropping one of these is no
  repair (the robot would jump across walls), so cores keep them in place and the explanation
  says what they do (``specc.analysis.explain``); ``find_core(cells=True)`` minimises them too;
- definitions: bookkeeping the system has no freedom in (the belief update, the initial
  observation, the goal memory of the visiting order, the heading). Always kept: dropping one
  would let the system write its belief freely, and the environment's assumptions read that
  belief, so "realizable" would mean "the system deadlocks the environment", not a repair.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from specc.diagnostics import Span
from specc.ir import Clause

REQUIREMENT, DEFINITION, WORLD = "requirement", "definition", "world"


@dataclass(frozen=True)
class Origin:
    block: str  # "spec" (written by the user) | "map" | "obstacle" | "sensor" | "task" | ...
    item: str  # "clause" | "cell" | "grid" | "start" | "moves" | "forbidden" | "visit" | ...
    name: str = ""  # obstacle or goal name, or the user's label
    cell: tuple | None = None  # (row, col) for per-cell items
    role: str = REQUIREMENT
    text: str = ""  # what the clause says, in words
    kind: str = ""  # the rule of the lowering that made it ("robot_moves", "visit", ...)


# The navigation stage's clause labels (specc.domain.navigation.build_game): (kind, pattern,
# origin). "{c}" is a cell "(r, c)" (group c1 for the first, c2 for a second); "{n}" a name.
def _rx(p: str):
    p = p.replace("(", r"\(").replace(")", r"\)")
    p = p.replace("{c}", r"\((\d+), (\d+)\)").replace("{n}", r"(\w+)")
    return re.compile("^" + p + "$")


D, M = DEFINITION, WORLD
_RULES = [
    ("robot_moves", "move from cell {c}", "map", "cell", "the robot moves one cell from {c}", M),
    (
        "valid_actions",
        "valid actions in {c}",
        "map",
        "cell",
        "the robot commits only to moves possible from {c}",
        M,
    ),
    (
        "robot_cells",
        "robot stays in allowed cells",
        "map",
        "grid",
        "the robot stays on cells it may enter",
        M,
    ),
    ("heading", "heading", "map", "grid", "the heading follows the moves", D),
    ("robot_start", "robot start", "map", "start", "the robot starts on the start cell", 0),
    (
        "start_allowed",
        "robot starts in an allowed cell",
        "map",
        "grid",
        "the robot starts on a cell it may enter",
        M,
    ),
    ("start_standing", "robot starts standing", "map", "start", "the robot starts standing", M),
    ("first_goal", "first goal first", "task", "visit", "the visits start with the first goal", D),
    (
        "goal_memory",
        "goal memory {n}",
        "task",
        "visit",
        "after goal {n} the next goal in the visiting order is due",
        D,
    ),
    ("visit", "visit {n}", "task", "visit", "the robot visits goal {n} infinitely often", 0),
    ("joint_belief", "joint initial belief at {c}", "regions", "belief", "the initial belief", D),
    ("belief_update", "belief update ({c}, {n})", "regions", "belief", "the belief update", D),
    (
        "fairness",
        "the obstacles eventually get out of the way",
        "obstacle",
        "fairness",
        "the obstacles are out of the robot's way infinitely often",
        0,
    ),
    (
        "initial_observation",
        "{n} initial observation at {c}",
        "obstacle",
        "start",
        "the initial observation",
        D,
    ),
    (
        "obstacle_cells",
        "{n} stays in its allowed cells",
        "obstacle",
        "forbidden",
        "{n} stays on its allowed cells",
        0,
    ),
    (
        "observation",
        "{n} seen from {c}",
        "sensor",
        "range",
        "{n} is reported only where the sensor sees from {c}",
        0,
    ),
    (
        "no_run_in",
        "{n} does not run into a standing robot",
        "obstacle",
        "moves",
        "{n} never moves onto the standing robot",
        0,
    ),
    (
        "obstacle_moves",
        "{n} moves from {c}",
        "obstacle",
        "moves",
        "{n} moves at most its speed from {c}",
        0,
    ),
    ("can_hide", "{n} can hide from {c}", "sensor", "range", "{n} hides only where it can", 0),
    (
        "reappears_hidden",
        "{n} reappears near a hidden cell of {c}",
        "sensor",
        "range",
        "{n} reappears near where it hid",
        0,
    ),
    (
        "cannot_stay_hidden",
        "{n} cannot stay hidden ({c}, {n})",
        "sensor",
        "range",
        "{n} cannot stay hidden",
        0,
    ),
    (
        "reappears_belief",
        "{n} reappears from its belief near {c}",
        "regions",
        "belief",
        "{n} reappears from its belief",
        0,
    ),
    (
        "stays_hidden",
        "{n} stays hidden only where it can ({c}, {n})",
        "regions",
        "belief",
        "{n} stays hidden only where it can",
        0,
    ),
    (
        "no_collision",
        "no collision with {n}",
        "obstacle",
        "collision",
        "the robot never collides with {n}",
        0,
    ),
    (
        "no_swap",
        "no swap with {n}",
        "obstacle",
        "collision",
        "the robot never swaps cells with {n}",
        0,
    ),
    ("obstacle_start", "{n} initially", "obstacle", "start", "{n} starts where its block says", 0),
]
_COMPILED = [
    (kind, _rx(p), p, block, item, text, role) for kind, p, block, item, text, role in _RULES
]


def _make(kind, pattern, m, block, item, text, role) -> Origin:
    """The origin of a label that ``pattern`` matched: the first name and cell it holds."""
    slots = re.findall(r"\{[cn]\}", pattern)
    name, cell, k = "", None, 1
    for sl in slots:
        if sl == "{c}":
            cell = cell or (int(m.group(k)), int(m.group(k + 1)))
            k += 2
        else:
            name = name or m.group(k)
            k += 1
    words = text.replace("{n}", name)
    if cell is not None:
        words = words.replace("{c}", f"({cell[0]}, {cell[1]})")
    return Origin(block, item, name, cell, role or REQUIREMENT, words, kind)


def origin(clause: Clause, generated: bool) -> Origin:
    """The origin of ``clause``; ``generated``: the clause comes from the domain stage (the
    game's meta says which clauses it added)."""
    label = clause.label
    if generated:
        for kind, rx, pattern, block, item, text, role in _COMPILED:
            m = rx.match(label)
            if m:
                return _make(kind, pattern, m, block, item, text, role)
        return Origin("map", "grid", text=label, kind="other")
    name = label.split("'")[1] if label.count("'") >= 2 else ""
    return Origin("spec", "clause", name, text=label, kind="clause")


def origins(game) -> dict:
    """``(section, index) -> Origin`` for every clause of ``game``. The navigation stage's
    clauses come first in each section and have no span; the user's merged after them do."""
    out = {}
    from specc.ir import SECTIONS

    nav = game.meta.get("generator") == "specc.domain.navigation"
    for s in SECTIONS:
        for i, c in enumerate(getattr(game, s)):
            out[(s, i)] = origin(c, generated=nav and c.span is None)
    return out


def span(o: Origin, clause: Clause, smap, domain) -> Span | None:
    """Where ``o`` is written: the user's clause, or the domain item that made the clause."""
    if clause.span is not None:
        return clause.span
    if smap is None:
        return None
    if o.block == "map":
        m = smap.map
        if m is None:
            return None
        if o.item == "cell" and o.cell is not None:
            return m.cell(o.cell) or m.head
        if o.item == "start" and domain is not None and domain.map.start is not None:
            return m.cell(domain.map.start) or m.head
        return m.setting("grid") if "grid" in m.settings else m.head
    if o.block == "task":
        if o.name:
            return smap.goal(o.name) or (smap.task.head if smap.task else None)
        return smap.task.setting("visit") if smap.task else None
    if o.block == "sensor":
        return smap.sensor.setting("range") if smap.sensor else None
    if o.block == "regions":
        return smap.regions.head if smap.regions else None
    if o.block == "obstacle":
        ob = smap.obstacle(o.name) if o.name else next(iter(smap.obstacles.values()), None)
        if ob is None:
            return None
        key = {"moves": "moves", "forbidden": "forbidden", "start": "start"}.get(o.item)
        if key == "moves" and "moves" not in ob.settings:
            key = "speed"
        return ob.setting(key) if key else ob.head
    return None
