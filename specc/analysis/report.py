"""A core as diagnostics (``path:line:col``, source line, carets, label) and as JSON.

E1610 per guarantee the user wrote and per generated item (a task goal at its name in ``visit``,
an obstacle's collision rule, the map's start cell), and per grid row for the robot's moves from
that row's cells (cell-level cores). W1612 per grid row for the walls, forbidden cells and
stairs that close the robot's region (``specc.analysis.explain``), W1611 per origin of the
assumptions the core needs. The JSON has a top-level ``core`` list with one item per core
clause: its ``label``, ``text``, 1-based ``line`` and ``column`` (null when the input has no
source positions), ``section`` and ``origin``; a map core adds its region and the cells that
close it (``explanation_json``).
"""

from __future__ import annotations

import dataclasses

from specc.analysis.provenance import span as origin_span
from specc.diagnostics import Diagnostic, Severity, Span


def _items(core, ids, smap, domain):
    out = []
    for cid in ids:
        c = getattr(core.game, cid[0])[cid[1]]
        o = core.origins[cid]
        out.append((cid, c, o, origin_span(o, c, smap, domain)))
    return out


def _what(o, c) -> str:
    if o.block == "spec" or not o.text:
        return c.label or f"{o.block} clause"
    return o.text


# per-cell kinds shown one diagnostic per grid row (cores with ``cells=True``)
_ROW_TEXT = {
    "robot_moves": "the robot moves one cell from",
    "valid_actions": "the robot commits only to moves possible from",
}


def _grouped(items):
    """Per-cell items of one grid row and one kind become one entry."""
    rows: dict = {}
    out = []
    for it in items:
        cid, c, o, sp = it
        if o.kind in _ROW_TEXT and o.cell and sp is not None:
            key = (o.cell[0], o.kind)
            if key not in rows:
                rows[key] = [it]
                out.append(rows[key])
            else:
                rows[key].append(it)
        else:
            out.append([it])
    return out


def _entry(group, code, severity, what_all):
    cid, c, o, sp = group[0]
    what = _what(o, c)
    if len(group) > 1:
        cells = ", ".join(f"({r}, {cc})" for r, cc in sorted(it[2].cell for it in group))
        sps = [it[3] for it in group]
        sp = Span(sp.path, sp.line, min(s.col for s in sps), sp.line, max(s.end_col for s in sps))
        what = f"{_ROW_TEXT[o.kind]} {cells}"
    return Diagnostic(code, f"{what_all}: {what}", sp, severity=severity)


def core_diagnostics(core, smap=None, domain=None, explanation=None) -> list[Diagnostic]:
    n = len(core.clauses)
    items = _items(core, core.clauses, smap, domain)
    groups = _grouped(items)
    diags = [_entry(g, "E1610", Severity.ERROR, "in the unrealizable core") for g in groups]
    if n > 1:
        diags = [
            dataclasses.replace(d, help=f"one of {n} guarantees that cannot hold together")
            for d in diags
        ]
    if explanation is not None and smap is not None and smap.map is not None:
        diags += obstruction_diagnostics(explanation, smap)
    for what, sp, k in assumption_groups(core, smap, domain):
        more = f" ({k} generated clauses)" if k > 1 else ""
        diags.append(
            Diagnostic(
                "W1611",
                f"an assumption the core needs: {what}{more}",
                sp,
                severity=Severity.WARNING,
            )
        )
    diags.sort(key=_order)
    if diags and diags[0].code == "E1610":
        help_ = (
            "without this guarantee the spec is realizable"
            if n == 1
            else f"dropping any one of the core's {n} guarantees makes the spec realizable"
        ) + "; every other guarantee is innocent of this conflict"
        diags[0] = dataclasses.replace(diags[0], help=help_)
    return diags


_ASSUMPTION_GROUPS = {
    ("obstacle", "moves"): "how obstacle {name} moves (speed, neighbourhood, never onto the "
    "standing robot)",
    ("obstacle", "forbidden"): "the cells obstacle {name} may occupy",
    ("obstacle", "start"): "where obstacle {name} starts",
    ("obstacle", "fairness"): "the obstacles are out of the robot's way infinitely often",
    ("sensor", "range"): "what the sensor reports of obstacle {name} (range, occlusion)",
    ("regions", "belief"): "where a hidden obstacle {name} may reappear (its belief regions)",
}


def assumption_groups(core, smap, domain) -> list:
    """[(what, span, number of clauses)] for the assumptions the core needs, one entry per
    origin (an obstacle's moves, the sensor, ...) or per clause the user wrote."""
    groups: dict = {}
    for cid, c, o, sp in _items(core, core.assumptions or [], smap, domain):
        key = (o.block, o.item, o.name) if o.block != "spec" else (cid,)
        if key not in groups:
            text = _ASSUMPTION_GROUPS.get((o.block, o.item))
            what = text.format(name=o.name) if text else _what(o, c)
            groups[key] = [what, sp, 0]
        groups[key][2] += 1
    return [tuple(v) for v in groups.values()]


def _order(d: Diagnostic):
    sp = d.span
    return (d.code != "E1610", sp is None, sp or Span("", 0, 0, 0, 0), d.message)


def core_json(core, smap=None, domain=None) -> dict:
    def item(it):
        cid, c, o, sp = it
        return {
            "label": c.label,
            "text": _what(o, c),
            "section": cid[0],
            "index": cid[1],
            "path": sp.path if sp else None,
            "line": sp.line if sp else None,
            "column": sp.col if sp else None,
            "origin": {
                "block": o.block,
                "item": o.item,
                "name": o.name,
                "cell": list(o.cell) if o.cell else None,
                "role": o.role,
                "kind": o.kind,
            },
        }

    return {
        "core": [item(it) for it in _items(core, core.clauses, smap, domain)],
        "assumptions": None
        if core.assumptions is None
        else [item(it) for it in _items(core, core.assumptions, smap, domain)],
        "background": len(core.background),
        "checks": core.stats.get("checks"),
    }


def obstruction_diagnostics(ex, smap) -> list[Diagnostic]:
    """W1612 per grid row: the walls, forbidden cells and stair cells that close the region the
    robot is confined to in the core's game (carets under those cells)."""
    kinds = [
        (ex.walls, "walls"),
        (ex.forbidden, "cells it may not enter"),
        (ex.stairs, "stairs it cannot pass sideways"),
    ]
    rows: dict = {}
    for cells, what in kinds:
        for r, c in cells:
            rows.setdefault(r, []).append((c, what))
    out = []
    for r in sorted(rows):
        cols = sorted(c for c, _ in rows[r])
        sp = smap.map.cells(r, cols[0], cols[-1])
        if sp is None:
            continue
        whats = []
        for _, what in sorted(rows[r]):
            if what not in whats:
                whats.append(what)
        cells = ", ".join(f"({r}, {c})" for c in cols)
        out.append(
            Diagnostic(
                "W1612",
                f"the robot cannot get past these cells of map row {r} ({' and '.join(whats)}): {cells}",
                sp,
                help="open a way (a free cell for a wall, stairs along the robot's way), let the "
                "robot onto the cells, or move the goal",
                severity=Severity.WARNING,
            )
        )
    return out


def explanation_json(ex, smap) -> dict:
    """The region of a map core and the cells that close it, each with its place in the grid."""

    def where(cell, what):
        sp = smap.map.cell(cell) if smap is not None and smap.map is not None else None
        return {
            "cell": list(cell),
            "what": what,
            "line": sp.line if sp else None,
            "column": sp.col if sp else None,
        }

    closed = [(c, "wall") for c in ex.walls] + [(c, "forbidden") for c in ex.forbidden]
    closed += [(c, "stairs") for c in ex.stairs] + [(c, "ruled out") for c in ex.ruled_out]
    return {
        "region": [list(c) for c in sorted(ex.region)],
        "closed_by": [where(c, w) for c, w in sorted(closed)],
    }
