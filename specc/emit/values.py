"""Value tables: what each value of a game variable means in the source, for every artifact
and report that shows values (strategy.json, the C header's ``#define``s, ``specc diff``, the
runtime's ``named()``), so that all of them print the same thing.

A table is a list indexed by ``value - lo`` of the variable's domain, each entry JSON data:

- a map cell ``[row, col]`` (``robot``; ``obs_<name>``: that obstacle's own cells), printed
  ``(row, col)``;
- ``"not visible"`` (the last value of each ``obs_<name>``);
- a name: an enum value (``action``, ``heading``, user enums) or a goal (``next_goal``: the
  goals of ``task { visit ...; }`` in order).

Plain integers and Booleans have no table (their value is their meaning). Tables come from
the game's type and its ``meta`` (``cells``, ``obstacles[i].variable/cells/not_visible``,
``goals``: written by the navigation stage), never from the map directly.

API: ``value_table(game, var)``, ``value_tables(game)``, ``show(entry)``, ``source_value(game,
var, value)``, ``value_macros(var, table)``.
"""

from __future__ import annotations

import re

from specc.ir.types import BoolType, EnumType

NOT_VISIBLE = "not visible"
NEXT_GOAL = "next_goal"


def value_table(game, var) -> list | None:
    """The table of ``var`` in ``game`` (None: the values are plain numbers or Booleans)."""
    meta = getattr(game, "meta", None) or {}
    if isinstance(var.type, EnumType):
        return list(var.type.values)
    if isinstance(var.type, BoolType):
        return None
    if var.name == "robot" and "cells" in meta:
        cells = [list(c) for c in meta["cells"]]
        return cells if len(cells) == len(var.domain) else None
    for ob in meta.get("obstacles") or ():
        if ob.get("variable") == var.name:
            t = [list(c) for c in ob["cells"]] + [NOT_VISIBLE]
            return t if len(t) == len(var.domain) else None
    if var.name == NEXT_GOAL and meta.get("goals"):
        names = [g[0] for g in meta["goals"]]
        return names if len(names) == len(var.domain) else None
    return None


def value_tables(game) -> dict[str, list]:
    """``{variable name: table}`` for the game's variables that have one, in their order."""
    out = {}
    for v in game.variables:
        t = value_table(game, v)
        if t is not None:
            out[v.name] = t
    return out


def show(entry) -> str:
    """How users read a table entry: a cell as ``(row, col)``, a name as itself."""
    if isinstance(entry, (list, tuple)):
        return "(" + ", ".join(str(x) for x in entry) + ")"
    return str(entry)


def source_value(game, var, value: int):
    """A value as users read it: Booleans as bools, tabled values by ``show``, else the
    integer."""
    if isinstance(var.type, BoolType):
        return bool(value)
    t = value_table(game, var)
    i = int(value) - var.domain.start
    return show(t[i]) if t is not None and 0 <= i < len(t) else int(value)


def value_macros(var, table: list) -> list[tuple[str, int]]:
    """``[(suffix, value)]`` for the C header: ``R2_C3`` for cell (2, 3), ``NOT_VISIBLE``, an
    upper-cased name otherwise; a suffix that two values would share gets ``_<value>``."""
    lo = var.domain.start
    raw = []
    for i, e in enumerate(table):
        if isinstance(e, (list, tuple)):
            s = "R" + "_C".join(str(x).replace("-", "M") for x in e)
        else:
            s = re.sub(r"[^0-9A-Za-z_]", "_", str(e)).upper() or "V"
        raw.append((s, lo + i))
    count: dict[str, int] = {}
    for s, _ in raw:
        count[s] = count.get(s, 0) + 1
    return [(s if count[s] == 1 else f"{s}_{x}", x) for s, x in raw]
