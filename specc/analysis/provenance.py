"""Where a clause of a game came from, in the terms of the spec the user wrote.

A clause the user wrote carries its own span. A clause a domain stage generated carries an
``Origin`` (``specc.ir.origin``: the block and item that made it, its role, what it says);
``span(origin, clause, smap, domain)`` finds that item in the source (``specc.analysis.sourcemap``):
a map cell's character in its grid row, the start cell, the goal's name in ``visit``, the
obstacle's ``moves`` or ``forbidden`` setting, the sensor's ``range``.
"""

from __future__ import annotations

from specc.diagnostics import Span
from specc.ir import SECTIONS, Clause, Origin


def origin(clause: Clause) -> Origin:
    """The clause's origin; a clause the user wrote (or a SLUGS input's) is its own."""
    if clause.origin is not None:
        return clause.origin
    label = clause.label
    name = label.split("'")[1] if label.count("'") >= 2 else ""
    return Origin("spec", "clause", name, text=label, kind="clause")


def origins(game) -> dict:
    """``(section, index) -> Origin`` for every clause of ``game``."""
    return {(s, i): origin(c) for s in SECTIONS for i, c in enumerate(getattr(game, s))}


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
