"""Values of a variable across two versions of a spec: which new value an old one is (by label
where both versions label their values, by integer value otherwise) and how users read one."""

from __future__ import annotations

from specc.emit.value_text import show
from specc.emit.values import value_table
from specc.ir import Game, Variable
from specc.ir.types import BoolType, EnumType


def value_labels(game: Game, v: Variable) -> list[str] | None:
    """How users read each of ``v``'s values: the game's ``meta["value_labels"]`` where it has
    them, else the value table of ``specc.emit.values`` (cells ``(row, col)``, ``not visible``,
    enum and goal names, as the runtime's ``named()`` prints them), None for plain numbers."""
    labels = game.meta.get("value_labels", {}).get(v.name)  # a game's own, e.g. SLUGS tools'
    if labels is not None:
        return [str(x) for x in labels]
    entry = next((e for e in value_table(game)["variables"] if e["name"] == v.name), None)
    if entry is None or isinstance(v.type, BoolType) or entry.get("meaning") == "value":
        return list(v.type.values) if isinstance(v.type, EnumType) else None
    return [str(show(x)) for x in entry["values"]]


def value_map(old: Game, new: Game, name: str) -> dict[int, int]:
    """Old value -> new value of variable ``name``: by label where both versions label it,
    by integer value otherwise; values with no counterpart are left out."""
    ov, nv = old.variable(name), new.variable(name)
    lo, ln = value_labels(old, ov), value_labels(new, nv)
    if lo is not None and ln is not None:
        where = {lab: i for i, lab in enumerate(ln)}
        nd = list(nv.domain)
        return {x: nd[where[lab]] for x, lab in zip(ov.domain, lo) if lab in where}
    dom = set(nv.domain)
    return {x: x for x in ov.domain if x in dom}


def render_value(game: Game, v: Variable, x: int):
    """A value as users read it: bools as bools, labelled values by their label."""
    if isinstance(v.type, BoolType):
        return bool(x)
    labels = value_labels(game, v)
    i = x - v.domain.start
    return labels[i] if labels is not None and 0 <= i < len(labels) else x
