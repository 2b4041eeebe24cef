"""Values as users read them, from the value tables of ``specc.emit.values``: one spelling for
``specc diff``, reports and C macro names (the runtime's ``named()`` reads the same tables from
strategy.json and spells them the same way).

- a cell ``[row, col]`` reads ``(row, col)``; ``null`` (an obstacle out of sight) reads
  ``not visible``; an enum value or goal its name; a Boolean ``true``/``false`` as a bool;
  numbers (plain integers, metres, degrees) as themselves.
- ``macro_suffixes(entry)``: ``[(suffix, value)]`` for the C header's ``#define``s, from the
  table's ``labels`` (``R2C3``, ``NOT_VISIBLE``, enum names), upper-cased; values without labels
  get none.
"""

from __future__ import annotations

import re

NOT_VISIBLE = "not visible"


def show(value):
    """One table value as users read it."""
    if value is None:
        return NOT_VISIBLE
    if isinstance(value, (list, tuple)):
        return "(" + ", ".join(str(x) for x in value) + ")"
    return value


def entries(table: dict) -> dict[str, dict]:
    """``{variable name: entry}`` of a game's value table."""
    return {e["name"]: e for e in table["variables"]}


def source_value(entry: dict, x: int):
    """The integer ``x`` of the variable described by ``entry`` as users read it."""
    i = int(x) - entry["lo"]
    if entry["type"] == "bool":
        return bool(x)
    vals = entry.get("values")
    if vals is None or not 0 <= i < len(vals) or entry.get("meaning") == "value":
        return entry["values"][i] if entry["type"] == "enum" and vals else int(x)
    return show(vals[i])


def macro_suffixes(entry: dict) -> list[tuple[str, int]]:
    """``[(suffix, value)]``: each label upper-cased into a C identifier; a suffix two values
    would share gets ``_<value>``; no labels, no macros (Booleans have none either)."""
    labels = entry.get("labels")
    if not labels or entry["type"] == "bool":
        return []
    raw = [
        (re.sub(r"[^0-9A-Za-z_]", "_", str(lab)).upper() or "V", entry["lo"] + i)
        for i, lab in enumerate(labels)
    ]
    count: dict[str, int] = {}
    for s, _ in raw:
        count[s] = count.get(s, 0) + 1
    return [(s if count[s] == 1 else f"{s}_{x}", x) for s, x in raw]
