"""``world.json``: everything the runtime needs besides the strategies, computed at compile time.

A spec with a ``map`` and a ``robot`` block compiles to one navigation game and one action game
per coarse move. To run them together (``python -m runtime.tamp``) the runtime needs the world
they were built for: the map (static cells, stairs, heights, goals, start), the belief regions,
the obstacles and the moves the spec allows them, the sensor and the observation model as data
(which cells are visible from which, occlusion included), the fine model of the action games
(cell size, fine cells, b_safety, step lengths, heading changes, step heights, the motion table
the games were built from, the entry contract), which action game serves which coarse move, and
the value table of every variable of every game (``specc.emit.values``). The runtime imports
nothing of the compiler's domain code: this file is its only source for all of that.

Deterministic: sorted keys, no timestamps, no paths; ``source_sha256`` is the hash of the spec,
the same as in every strategy file of the folder (the runtime refuses a mixed folder).

Frames (recorded in the document as text, too): a coarse cell is ``[row, col]``, row 0 the top
line of the map, north = row - 1. Fine cells of a coarse cell are ``(fx, fy)``, fx east, fy
south, from its north-west corner. An action game works in its canonical frame, entered through
the south side; the runtime rotates the absolute fine state into it by quarter turns (clockwise
``q = (2 - "NESW".index(entry)) % 4`` times: ``(fx, fy) -> (N - 1 - fy, fx)``, heading
``+ H / 4``).
"""

from __future__ import annotations

import json

FORMAT = "specc-world"
VERSION = 1
NAME = "world.json"

FRAMES = {
    "coarse": "cell [row, col]; row 0 is the top line of the map; north = row - 1, east = col + 1",
    "world": "metres: x east from the map's west edge, y north from its south edge; cell "
    "[r, c] covers x in [c L, (c + 1) L], y in [(rows - 1 - r) L, (rows - r) L]",
    "fine": "fine cell (fx, fy) of a coarse cell: fx east, fy south, from its north-west corner; "
    "centre at ((fx + 0.5) c, (fy + 0.5) c) metres east and south of that corner",
    "canonical": "an action game's frame: the cell entered through its south side; rotate the "
    "absolute fine state clockwise q = (2 - index(entry in N,E,S,W)) mod 4 times, "
    "(fx, fy) -> (N - 1 - fy, fx), heading -> heading + H/4 (mod H)",
    "heading": "fine heading k is the compass angle k * heading_unit_deg, clockwise from north",
}


def _cell(c) -> list:
    return [int(c[0]), int(c[1])]


def _r(x: float) -> float:
    """Floats as written in the spec (no binary noise in the artifact)."""
    return round(float(x), 9)


def _map(domain) -> dict:
    g = domain.map
    heights = [[_r(g.height((r, c))) for c in range(g.cols)] for r in range(g.rows)]
    return {
        "name": g.name,
        "rows": g.rows,
        "cols": g.cols,
        "cell_size": _r(g.cell_size),
        "static": sorted(_cell(c) for c in g.static),
        "forbidden": sorted(_cell(c) for c in g.forbidden),
        "heights": heights,
        "stairs": sorted([*_cell(c), d] for c, d in g.stairs),
        "goals": {name: sorted(_cell(c) for c in cells) for name, cells in g.goals},
        "start": _cell(g.start) if g.start is not None else None,
    }


def _observation(lay, domain) -> dict:
    s = domain.sensor
    from specc.domain.navigation import VISIBILITY_RULE

    return {
        "sensor": None
        if s is None
        else {"range": s.range, "metric": s.metric, "occlusion": bool(s.occlusion)},
        "rule": VISIBILITY_RULE,
        "cells": [_cell(c) for c in lay.cells],
        "visible": [sorted(lay.vis[p]) for p in range(len(lay.cells))],
        "note": "visible[i]: indices into cells of the cells the sensor sees from cells[i]",
    }


def _obstacles(lay, domain) -> list:
    out = []
    for ob, spec in zip(lay.obstacles, domain.obstacles):
        allowed = sorted(ob.allowed)
        out.append(
            {
                "name": ob.name,
                "speed": ob.speed,
                "moves": ob.neighbourhood,
                "start": _cell(spec.start) if spec.start is not None else None,
                "allowed": allowed,
                "reach": {str(x): sorted(ob.reach[x]) for x in allowed},
                "note": "allowed: indices into observation.cells; reach[x]: the cells one turn "
                "can take it to from x (x included), within its allowed cells",
            }
        )
    return out


def _robot(loco) -> dict:
    return {
        "h_apex": _r(loco.h_apex),
        "g": _r(loco.g),
        "v_apex": [_r(loco.v_apex_min), _r(loco.v_apex_max)],
        "v_max": _r(loco.v_max),
        "dy1": _r(loco.dy1_d),
        "dy2": _r(loco.dy2_d),
        "step_lengths": [_r(d) for d in loco.step_lengths],
        "heading_changes": [_r(h) for h in loco.heading_changes],
        "step_heights": [_r(z) for z in loco.step_heights],
        "b_safety": _r(loco.b_safety),
        "fine_cells": int(loco.fine_cells),
    }


def _kernel(kernel) -> dict | None:
    """The lateral viability kernel the keyframe library is made for (``specc.rom.kernel``):
    the runtime's phase-space planner picks only ``v_apex,n`` whose next apex state is in it."""
    if kernel is None:
        return None
    d = kernel.as_dict()
    d["note"] = (
        "sets[label + stance]: per grid velocity v[0] + i v[1], the runs [first, last] of dy2 "
        "grid indices (dy2[0] + j dy2[1] m) in the kernel; label: slow after a turn towards "
        "the stance foot, fast otherwise; stance + left, - right; library: the keyframes the "
        "action games may command after a keyframe of that label"
    )
    return d


def _fine(model, entry) -> dict:
    H, nd = model.H, len(model.step_lengths)
    return {
        "N": model.N,
        "cell_m": _r(model.c),
        "headings": H,
        "heading_unit_deg": _r(model.g_deg),
        "margin": model.margin,
        "cross_units": model.cross_units,
        "turn_units": list(model.turn_units),
        "steps_per_90": model.steps_per_90,
        "max_turn_deg": _r(model.max_turn_deg),
        "step_lengths": [_r(d) for d in model.step_lengths],
        "step_names": list(model.step_names),
        "heights": [_r(z) for z in model.heights],
        "height_names": list(model.height_names),
        "b_safety": _r(model.b_safety),
        "nominal": [[list(model.nominal[(k, i)]) for i in range(nd)] for k in range(H)],
        "unit": [list(model.unit[k]) for k in range(H)],
        "entry_states": sorted([int(x), int(y), int(k)] for x, y, k in entry),
        "lateral_kernel": _kernel(model.band),
        "note": "nominal[k][i]: fine-cell displacement (dx east, dy south) of a step of length "
        "step_lengths[i] along heading k; unit[k]: one fine cell along heading k (the forward/"
        "backward perturbation; lateral shifts use unit[k +- H/4]); entry_states: canonical "
        "(fx, fy, h) where every action game may start",
    }


def world_document(domain, games, *, source_name: str, source_sha256: str) -> dict:
    """The world of a spec with a map and a robot block, as a JSON-ready dict."""
    from specc.domain.navigation import layout
    from specc.emit.names import c_name
    from specc.emit.table import compiler_id
    from specc.emit.values import game_kind, value_table
    from specc.locomotion.compose import composition

    if domain.map is None or domain.locomotion is None:
        raise ValueError("world.json needs a spec with a map and a robot block")
    lay = layout(domain)
    nav = [g for g in games if game_kind(g) == "navigation"]
    actions = [g for g in games if game_kind(g) == "action"]
    if len(nav) != 1 or not actions:
        raise ValueError("world.json needs one navigation game and its action games")
    model, _, entry = composition(domain)
    regions = {
        nm: sorted(_cell(lay.cells[x]) for x in cs)
        for nm, cs in zip(lay.region_names, lay.region_cells)
    }
    task = domain.task
    return {
        "format": FORMAT,
        "version": VERSION,
        "compiler": compiler_id(),
        "source": source_name,
        "source_sha256": source_sha256,
        "frames": FRAMES,
        "map": _map(domain),
        "regions": {"names": list(lay.region_names), "cells": regions},
        "obstacles": _obstacles(lay, domain),
        "observation": _observation(lay, domain),
        "robot": _robot(domain.locomotion),
        "fine": _fine(model, entry),
        "task": {
            "visit": list(task.goals) if task is not None else [],
            "belief": lay.belief,
        },
        "navigation": {
            "game": nav[0].name,
            "artifact": c_name(nav[0].name),
            "robot_cells": sorted(lay.robot_allowed),
            "moves": [
                {str(a): q for a, q in sorted(lay.moves[p].items())} for p in range(len(lay.cells))
            ],
            "actions": list(nav[0].variable("action").type.values),
            "barred_moves": [list(k) for k in nav[0].meta.get("barred_moves", [])],
            "note": "moves[i][a]: the cell action index a takes the robot to from cells[i] "
            "(stairs and forbidden cells respected); robot_cells: where the robot may be; "
            "barred_moves: [relative move, height change] pairs the game never asks for (no "
            "action game executes them)",
        },
        "action_games": [
            {
                "game": g.name,
                "artifact": c_name(g.name),
                "turn": g.meta["turn"],
                "exit": g.meta["exit"],
                "dz_exit": _r(g.meta["dz_exit"]),
            }
            for g in actions
        ],
        "values": {g.name: value_table(g) for g in games},
    }


def world_json(domain, games, *, source_name: str, source_sha256: str) -> bytes:
    doc = world_document(domain, games, source_name=source_name, source_sha256=source_sha256)
    return (json.dumps(doc, sort_keys=True, indent=1, ensure_ascii=False) + "\n").encode("utf-8")


def has_world(domain) -> bool:
    """A spec gets a world.json when it has a map and a robot block."""
    return domain is not None and domain.map is not None and domain.locomotion is not None


def world_files(path: str, games=None) -> dict:
    """``{"world.json": bytes}`` for the spec at ``path`` (empty if it has no map or robot);
    ``games`` (from ``load_games``) saves lowering the spec again. ``specc compile`` writes the
    same file next to the strategies."""
    import hashlib
    from pathlib import Path

    from specc.pipeline import load_games, parse_domain

    data = Path(path).read_bytes()
    domain = parse_domain(path)
    if not has_world(domain):
        return {}
    if games is None:
        games = load_games(path)
    return {
        NAME: world_json(
            domain,
            games,
            source_name=Path(path).name,
            source_sha256=hashlib.sha256(data).hexdigest(),
        )
    }
