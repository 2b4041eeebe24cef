"""Where a clause of a game came from, in the terms of the spec the user wrote.

A clause the user wrote carries its own span. The navigation stage generates hundreds of
clauses from a handful of domain items; ``origin(clause)`` says which item made each one (a
map cell, the map's start symbol, an obstacle's ``moves`` or ``forbidden`` setting, the sensor,
a task goal) and what it means in words, and ``span(origin, smap)`` finds that item in the
source (``specc.analysis.sourcemap``).

Each origin also has a *role*. Requirements are what a spec asks for or what the world is like
(the map's moves, the task's goals, no collision). Definitions are bookkeeping that the system
has no freedom in: the belief update, the initial observation, the goal memory of the visiting
order, the heading. Cores leave definitions in place (dropping one would let the system write
its belief freely, and the environment's assumptions read that belief: "realizable" would then
mean "the system deadlocks the environment", not a repair); reports name them as background.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from specc.diagnostics import Span
from specc.ir import Clause

REQUIREMENT, DEFINITION = "requirement", "definition"

_CELL = r"\((\d+), (\d+)\)"


@dataclass(frozen=True)
class Origin:
    block: str  # "spec" (written by the user) | "map" | "obstacle" | "sensor" | "task" | ...
    item: str  # "clause" | "cell" | "grid" | "start" | "moves" | "forbidden" | "visit" | ...
    name: str = ""  # obstacle or goal name, or the user's label
    cell: tuple | None = None  # (row, col) for per-cell items
    role: str = REQUIREMENT
    text: str = ""  # what the clause says, in words


def _cell(m, k=1):
    return (int(m.group(k)), int(m.group(k + 1)))


# The navigation stage's clause labels (specc.domain.navigation.build_game), most specific first.
# name: the obstacle's name where the label starts with it.
_RULES = [
    (
        rf"^move from cell {_CELL}$",
        lambda m: Origin(
            "map", "cell", cell=_cell(m), text=f"the robot moves one cell from {_cs(m)}"
        ),
    ),
    (
        rf"^valid actions in {_CELL}$",
        lambda m: Origin(
            "map",
            "cell",
            cell=_cell(m),
            text=f"the robot commits only to moves possible from {_cs(m)}",
        ),
    ),
    (
        r"^robot stays in allowed cells$",
        lambda m: Origin("map", "grid", text="the robot stays on cells it may enter"),
    ),
    (
        r"^heading$",
        lambda m: Origin("map", "grid", role=DEFINITION, text="the heading follows the moves"),
    ),
    (r"^robot start$", lambda m: Origin("map", "start", text="the robot starts on the start cell")),
    (
        r"^robot starts in an allowed cell$",
        lambda m: Origin("map", "grid", text="the robot starts on a cell it may enter"),
    ),
    (
        r"^robot starts standing$",
        lambda m: Origin("map", "start", text="the robot starts standing"),
    ),
    (
        r"^first goal first$",
        lambda m: Origin(
            "task", "visit", role=DEFINITION, text="the visits start with the first goal"
        ),
    ),
    (
        r"^goal memory (\w+)$",
        lambda m: Origin(
            "task",
            "visit",
            m.group(1),
            role=DEFINITION,
            text=f"after goal {m.group(1)} the next goal in the visiting order is due",
        ),
    ),
    (
        r"^visit (\w+)$",
        lambda m: Origin(
            "task", "visit", m.group(1), text=f"the robot visits goal {m.group(1)} infinitely often"
        ),
    ),
    (
        r"^joint initial belief at " + _CELL + "$",
        lambda m: Origin(
            "regions", "belief", cell=_cell(m), role=DEFINITION, text="the initial belief"
        ),
    ),
    (
        r"^belief update \(" + _CELL + r", (\w+)\)$",
        lambda m: Origin(
            "regions", "belief", cell=_cell(m), role=DEFINITION, text="the belief update"
        ),
    ),
    (
        r"^the obstacles eventually get out of the way$",
        lambda m: Origin(
            "obstacle",
            "fairness",
            text="the obstacles are out of the robot's way infinitely often",
        ),
    ),
    # obstacle clauses: "<name> ..."
    (
        r"^(\w+) initial observation at " + _CELL + "$",
        lambda m: Origin(
            "obstacle", "start", m.group(1), _cell(m, 2), DEFINITION, "the initial observation"
        ),
    ),
    (
        r"^(\w+) stays in its allowed cells$",
        lambda m: Origin(
            "obstacle", "forbidden", m.group(1), text=f"{m.group(1)} stays on its allowed cells"
        ),
    ),
    (
        r"^(\w+) seen from " + _CELL + "$",
        lambda m: Origin(
            "sensor",
            "range",
            m.group(1),
            _cell(m, 2),
            text=f"{m.group(1)} is reported only where the sensor sees from {_cs(m, 2)}",
        ),
    ),
    (
        r"^(\w+) does not run into a standing robot$",
        lambda m: Origin(
            "obstacle",
            "moves",
            m.group(1),
            text=f"{m.group(1)} never moves onto the standing robot",
        ),
    ),
    (
        r"^(\w+) moves from " + _CELL + "$",
        lambda m: Origin(
            "obstacle",
            "moves",
            m.group(1),
            _cell(m, 2),
            text=f"{m.group(1)} moves at most its speed from {_cs(m, 2)}",
        ),
    ),
    (
        r"^(\w+) can hide from " + _CELL + "$",
        lambda m: Origin(
            "sensor", "range", m.group(1), _cell(m, 2), text=f"{m.group(1)} hides only where it can"
        ),
    ),
    (
        r"^(\w+) reappears near a hidden cell of " + _CELL + "$",
        lambda m: Origin(
            "sensor",
            "range",
            m.group(1),
            _cell(m, 2),
            text=f"{m.group(1)} reappears near where it hid",
        ),
    ),
    (
        r"^(\w+) cannot stay hidden \(" + _CELL + r", (\w+)\)$",
        lambda m: Origin(
            "sensor", "range", m.group(1), _cell(m, 2), text=f"{m.group(1)} cannot stay hidden"
        ),
    ),
    (
        r"^(\w+) reappears from its belief near " + _CELL + "$",
        lambda m: Origin(
            "regions",
            "belief",
            m.group(1),
            _cell(m, 2),
            text=f"{m.group(1)} reappears from its belief",
        ),
    ),
    (
        r"^(\w+) stays hidden only where it can \(" + _CELL + r", (\w+)\)$",
        lambda m: Origin(
            "regions",
            "belief",
            m.group(1),
            _cell(m, 2),
            text=f"{m.group(1)} stays hidden only where it can",
        ),
    ),
    (
        r"^no collision with (\w+)$",
        lambda m: Origin(
            "obstacle", "collision", m.group(1), text=f"the robot never collides with {m.group(1)}"
        ),
    ),
    (
        r"^no swap with (\w+)$",
        lambda m: Origin(
            "obstacle",
            "collision",
            m.group(1),
            text=f"the robot never swaps cells with {m.group(1)}",
        ),
    ),
    (
        r"^(\w+) initially$",
        lambda m: Origin(
            "obstacle", "start", m.group(1), text=f"{m.group(1)} starts where its block says"
        ),
    ),
]
_COMPILED = [(re.compile(p), f) for p, f in _RULES]


def _cs(m, k=1) -> str:
    return f"({m.group(k)}, {m.group(k + 1)})"


def origin(clause: Clause, generated: bool) -> Origin:
    """The origin of ``clause``; ``generated``: the clause comes from the domain stage (the
    game's meta says which clauses it added)."""
    label = clause.label
    if generated:
        for rx, make in _COMPILED:
            m = rx.match(label)
            if m:
                return make(m)
        return Origin("map", "grid", text=label)
    name = label.split("'")[1] if label.count("'") >= 2 else ""
    return Origin("spec", "clause", name, text=label)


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
