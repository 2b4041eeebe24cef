"""Value tables: what each integer value of each game variable means in the spec's own terms.

Strategies (tables and C) speak integers: a robot cell is an index into the free cells, an
obstacle's cell an index into its own cells with one more value for "not visible", an action
an enum index, a step length an enum index. Whoever runs a strategy needs the way back: this
module builds it from a ``Game`` alone (its variables and the provenance ``meta`` the domain
stages record), so every emitter can carry it: ``world.json`` for the runtime, value tables in
strategy files and ``#define``s in C headers.

``value_table(game)`` returns ``{"game", "kind", "variables": [...]}`` with one entry per
variable, in the game's order::

    {"name", "owner": "env"|"sys", "type": "bool"|"int"|"enum", "lo", "hi",
     "meaning": what the variable is (see MEANINGS),
     "values": [the meaning of value lo, of lo + 1, ..., of hi],
     "labels": [an identifier for each value] (only where every value has a name),
     ...extra keys of that meaning (e.g. "not_visible", "obstacle", "region", "unit")}

Values: a cell is ``[row, col]``, "not visible" is ``null``; numbers are in SI units (metres)
or degrees, as the key "unit" says; enums give their value names.
"""

from __future__ import annotations

from specc.ir import BoolType, EnumType, IntType

FORMAT_NOTE = "values[i] is the meaning of the integer value lo + i"
PLAIN_VALUES_MAX = 4096  # plain integers with more values have no "values" list

# meaning -> what a value of such a variable is
MEANINGS = {
    "robot_cell": "a free cell [row, col] of the map (the robot's coarse cell)",
    "obstacle_cell": "a cell [row, col] the obstacle may occupy, or null: not visible",
    "move": "a navigation action: a compass direction to move to, or stop",
    "heading": "a compass direction",
    "goal": "the name of the goal being pursued",
    "belief": "true iff the obstacle (null: some hidden obstacle) may be in the region",
    "heading_index": "a compass heading in degrees, clockwise from north (canonical frame)",
    "fine_x": "fine column in the canonical frame (east +), 0..N-1 inside the coarse cell",
    "fine_y": "fine row in the canonical frame (south +), 0..N-1 inside the coarse cell",
    "step_length": "a step length in metres",
    "heading_change": "a heading change in degrees, + clockwise (to the right)",
    "step_height": "a step height in metres, + up",
    "perturbation": "where the last foot landed along the heading: nominal, forward, backward",
    "lateral_shift": "the waypoint shift perpendicular to the heading after a turn",
    "stance": "the stance foot",
    "value": "the value itself",
}


def _base(v) -> dict:
    t = v.type
    if isinstance(t, BoolType):
        typ, lo, hi = "bool", 0, 1
    elif isinstance(t, IntType):
        typ, lo, hi = "int", t.lo, t.hi
    elif isinstance(t, EnumType):
        typ, lo, hi = "enum", 0, len(t.values) - 1
    else:  # pragma: no cover - the IR has no other types
        raise TypeError(f"unknown type {t!r}")
    return {"name": v.name, "owner": v.owner.value, "type": typ, "lo": lo, "hi": hi}


def _plain(entry: dict, v) -> dict:
    t = v.type
    if isinstance(t, EnumType):
        entry.update(meaning="value", values=list(t.values), labels=list(t.values))
    elif isinstance(t, BoolType):
        entry.update(meaning="value", values=[False, True], labels=["false", "true"])
    elif entry["hi"] - entry["lo"] < PLAIN_VALUES_MAX:
        entry.update(meaning="value", values=list(range(entry["lo"], entry["hi"] + 1)))
    else:  # a wide plain integer (up to int32): its values are themselves, not listed
        entry.update(meaning="value")
    return entry


def cell_label(cell) -> str:
    return f"r{cell[0]}c{cell[1]}"


def _num_label(prefix: str, x: float) -> str:
    """``d0_21``-style identifier of a number (``m`` for a minus sign)."""
    s = f"{abs(x):g}".replace(".", "_")
    return f"{prefix}{'m' if x < 0 else ''}{s}"


def _navigation(game) -> list:
    meta = game.meta
    cells = [list(c) for c in meta["cells"]]
    obstacles = {ob["variable"]: ob for ob in meta.get("obstacles", ())}
    goals = [g[0] for g in meta.get("goals", ())]
    regions = list(meta.get("regions", {}))
    belief_bits = {}  # variable name -> (obstacle or None, region)
    for r in regions:
        belief_bits[f"belief_{r}"] = (None, r)
        for ob in obstacles.values():
            belief_bits[f"belief_{ob['name']}_{r}"] = (ob["name"], r)
    out = []
    for v in game.variables:
        e = _base(v)
        if v.name == "robot":
            e.update(meaning="robot_cell", values=cells, labels=[cell_label(c) for c in cells])
        elif v.name in obstacles:
            ob = obstacles[v.name]
            own = [list(c) for c in ob["cells"]]
            e.update(
                meaning="obstacle_cell",
                obstacle=ob["name"],
                not_visible=ob["not_visible"],
                values=own + [None],
                labels=[cell_label(c) for c in own] + ["not_visible"],
            )
        elif v.name == "action":
            e.update(meaning="move", values=list(v.type.values), labels=list(v.type.values))
        elif v.name == "heading":
            e.update(meaning="heading", values=list(v.type.values), labels=list(v.type.values))
        elif v.name == "next_goal" and len(goals) == e["hi"] - e["lo"] + 1:
            e.update(meaning="goal", values=goals, labels=goals)
        elif v.name in belief_bits and isinstance(v.type, BoolType):
            ob, r = belief_bits[v.name]
            e.update(
                meaning="belief",
                obstacle=ob,
                region=r,
                values=[False, True],
                labels=["false", "true"],
            )
        else:
            _plain(e, v)  # a variable of the user's own sections
        out.append(e)
    return out


def _action(game) -> list:
    meta = game.meta
    H = int(meta["headings"])
    g = 360.0 / H
    lengths = [float(x) for x in meta["step_lengths"]]
    heights = [float(x) for x in meta["heights"]]
    out = []
    for v in game.variables:
        e = _base(v)
        vals = list(range(e["lo"], e["hi"] + 1))
        if v.name == "h":
            e.update(
                meaning="heading_index",
                unit="deg",
                values=[k * g for k in vals],
                labels=[f"h{k}" for k in vals],
            )
        elif v.name in ("fx", "fy"):
            e.update(meaning="fine_" + v.name[1], values=vals)
        elif v.name in ("d", "last_d") and len(lengths) == len(vals):
            e.update(meaning="step_length", unit="m", values=lengths, labels=list(v.type.values))
        elif v.name in ("dth", "last_turn"):
            units = [int(u) for u in meta.get("turn_values", vals)]  # value -> units of g
            e.update(
                meaning="heading_change",
                unit="deg",
                values=[u * g for u in units],
                labels=[
                    "straight" if u == 0 else _num_label("right" if u > 0 else "left", abs(u * g))
                    for u in units
                ],
            )
        elif v.name == "dz" and len(heights) == len(vals):
            e.update(meaning="step_height", unit="m", values=heights, labels=list(v.type.values))
        elif v.name in ("tnd", "lat", "st"):
            meaning = {"tnd": "perturbation", "lat": "lateral_shift", "st": "stance"}[v.name]
            e.update(meaning=meaning, values=list(v.type.values), labels=list(v.type.values))
        else:
            _plain(e, v)
        out.append(e)
    return out


def game_kind(game) -> str:
    meta = game.meta or {}
    if meta.get("generator") == "specc.domain.navigation":
        return "navigation"
    if meta.get("kind") == "action":
        return "action"
    return "plain"


def value_table(game) -> dict:
    """The value table of one game (see the module docstring)."""
    kind = game_kind(game)
    if kind == "navigation":
        variables = _navigation(game)
    elif kind == "action":
        variables = _action(game)
    else:
        variables = [_plain(_base(v), v) for v in game.variables]
    return {"game": game.name, "kind": kind, "note": FORMAT_NOTE, "variables": variables}
