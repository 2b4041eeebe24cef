"""From a ``locomotion`` block (and the map's cell size) to the fine model, using ``specc.rom``.

Every locomotion constraint of the action game comes from the one ROM library
(``specc.rom.limits``): the maximal heading change (Theorem IV.2), the viable step-length
transitions (Theorem IV.1 and v_switch <= v_max), the minimal steps per 90-degree turn, and the
turning-sequence library (directional Theorem IV.2 with Corollaries IV.3/IV.4). This module only
translates them into indices of the game's enums and records what they rule out (for
``specc rom explain``).
"""

from __future__ import annotations

import functools
import math
from dataclasses import replace

from specc import rom
from specc.diagnostics import Diagnostic, SpeccError
from specc.diagnostics.rom import rom_errors_as_diagnostics
from specc.domain.model import CELL_SIZE
from specc.locomotion.discrete import (
    LAT,
    TND,
    FineModel,
    TurnRule,
    heading_granularity,
    height_name,
    rhalf,
    step_name,
)
from specc.rom.errors import RomError


def _err(code, msg, span=None, help=""):
    return SpeccError(Diagnostic(code, msg, span, help=help), exit_code=1)


def rom_analysis(loco, strict: bool = True) -> dict:
    """What the ROM says about ``loco``: heading limit, admissible heading changes, viable
    step-length transitions, turning library, and the list of ruled-out actions with reasons.

    ``strict``: raise the ROM's diagnostic for an infeasible model (compile); otherwise collect
    everything (explain).
    """
    with rom_errors_as_diagnostics():
        return _rom_analysis(loco, strict)


def _rom_analysis(loco, strict: bool) -> dict:
    if strict:
        rom.check_model(loco)
    lim = rom.max_heading_change(
        loco.dy2_d, loco.v_apex_min, loco.v_apex_max, h_apex=loco.h_apex, g=loco.g
    )
    ruled = []
    ok_turns = []
    for h in loco.heading_changes:
        if abs(h) > lim.degrees + 1e-9:
            ruled.append(
                {
                    "action": f"heading change {h:+g} deg",
                    "reason": f"exceeds the Theorem IV.2 limit {lim.degrees:.2f} deg "
                    f"({lim.explanation()})",
                }
            )
        else:
            ok_turns.append(float(h))
    loco_ok = replace(loco, heading_changes=tuple(ok_turns))
    band = _kernel(loco_ok)
    if band is None and strict:
        raise RomError(
            "R0106",
            "no keyframe library keeps a straight step and a turn of each direction "
            "executable by the phase-space planner from its start state forever (v_apex "
            f"{loco.v_apex_min:g}..{loco.v_apex_max:g} m/s, step lengths "
            f"{list(loco.step_lengths)}, b_safety {loco.b_safety:g} m)",
            "see `specc rom explain` for where each keyframe is executable",
            getattr(loco, "span", None),
        )
    lib = _library(loco_ok, band)
    for r in lib:
        for d in loco.step_lengths:
            if float(d) not in r["step_lengths"]:
                ruled.append(
                    {
                        "action": f"{r['name']} on the {r['stance']} stance foot with step "
                        f"length {d:g} m after {AFTER[r['from']]}",
                        "reason": f"{r['case']}: from some apex state of the lateral kernel "
                        "no safe next apex velocity keeps the robot in it (Algorithm 1's "
                        "safety, specc.rom.kernel)",
                    }
                )
    # the bands decide every succession: the step before matters only through its band
    trans = {(dc, dn): True for dc in loco.step_lengths for dn in loco.step_lengths}
    try:
        steps90 = rom.min_steps_for_turn(loco.heading_changes, 90.0, lim)
    except RomError:
        if strict:
            raise
        steps90 = None
    return {
        "limit": lim,
        "turns": ok_turns,
        "transitions": trans,
        "library": lib,
        "band": band,
        "steps_per_90": steps90,
        "ruled_out": ruled,
    }


CASES = {
    "straight": "straight (Theorem IV.1)",
    "towards": "towards stance (Corollary IV.4, d_-)",
    "away": "away from stance (Corollary IV.3, d_+)",
}


AFTER = {rom.SLOW: "a towards turn", rom.FAST: "a straight step or an away turn"}


@functools.lru_cache(maxsize=16)
def _kernel_of(loco):
    return rom.lateral_kernel(loco)


def _kernel(loco):
    """``specc.rom.lateral_kernel`` of ``loco`` (memoised: every stage builds the model)."""
    return _kernel_of(replace(loco, span=None))


def _library(loco, band) -> list:
    """The keyframe library of the lateral kernel (``specc.rom.kernel``): for every heading
    change (straight included), stance foot and label of the last keyframe (``slow`` after a
    turn towards the stance foot, else ``fast``), the step lengths the phase-space planner can
    execute from every kernel state (eqs. (8)-(9): a short towards turn after a straight step or
    an away turn, then an away turn)."""
    out = []
    for h in sorted({float(x) for x in loco.heading_changes} | {0.0}):
        for st_name, st in (("left", 1), ("right", -1)):
            k = rom.band_kind(h, st)
            for x in (rom.SLOW, rom.FAST):
                ds = band.lengths(h, st, x) if band is not None else ()
                out.append(
                    {
                        "name": "straight"
                        if h == 0
                        else f"turn {'left' if h > 0 else 'right'} {abs(h):g} deg",
                        "dtheta_deg": h,
                        "stance": st_name,
                        "kind": k,
                        "case": CASES[k],
                        "from": x,
                        "to": rom.band_target(h, st),
                        "step_lengths": ds,
                    }
                )
    return out


def _entry_turns(units, g_deg) -> dict:
    """{stance index (0 left): game turn units} of the last turns (on the other foot) that
    leave the robot in the band a straight step ends in: where every game starts."""
    start = rom.band_target(0.0, 1)
    return {
        i: frozenset(u for u in units if rom.band_target(-u * g_deg, -sr) == start)
        for i, sr in ((0, 1), (1, -1))
    }


def build_model(
    loco, cell_size: float | None = None, strict: bool = True, cross_units: int | None = None
) -> FineModel:
    """The fine model of ``loco`` for coarse cells of ``cell_size`` metres (the map's;
    ``specc.domain.model.CELL_SIZE`` when the spec has no map)."""
    span = getattr(loco, "span", None)
    L = float(cell_size if cell_size is not None else CELL_SIZE)
    N = int(loco.fine_cells)
    if N < 2:
        raise _err("L0101", f"fine_cells must be at least 2, got {N}", span)
    if not loco.step_lengths:
        raise _err("L0102", "the locomotion block has no step lengths", span)
    info = rom_analysis(loco, strict=strict)
    c = L / N
    # the granularity of the admissible heading changes (those within the Theorem IV.2 limit)
    g = heading_granularity(info["turns"])
    H = 360 / g
    if H.denominator != 1 or int(H) % 4:
        raise _err(
            "L0103",
            f"heading changes {info['turns']} have granularity "
            f"{float(g):g} deg, which does not divide 90 deg",
            span,
            help="use heading changes whose gcd divides 90 (e.g. 22.5 or 18)",
        )
    H = int(H)
    g_deg = float(g)
    units = sorted({int(round(h / g_deg)) for h in info["turns"]} | {0})
    if 0.0 not in [float(z) for z in loco.step_heights]:
        raise _err("L0104", "step heights must include 0 (flat ground)", span)

    lengths = tuple(float(d) for d in loco.step_lengths)
    names = tuple(step_name(d) for d in lengths)
    if len(set(names)) != len(names):
        names = tuple(f"d{i}" for i in range(len(lengths)))
    nominal, unit = {}, {}
    for k in range(H):
        th = math.radians(k * g_deg)
        s, co = math.sin(th), math.cos(th)
        unit[k] = (rhalf(s), -rhalf(co))
        for i, d in enumerate(lengths):
            nominal[(k, i)] = (rhalf(d * s / c), -rhalf(d * co / c))
    trans = info["transitions"]
    viable = {
        i: frozenset(j for j, dn in enumerate(lengths) if trans[(dc, dn)])
        for i, dc in enumerate(lengths)
    }
    rules = []
    for r in info["library"]:
        u = -int(round(r["dtheta_deg"] / g_deg))  # ROM: + is left; the game: + is right
        steps = frozenset(i for i, d in enumerate(lengths) if d in r["step_lengths"])
        # the band the robot is in follows from the last executed turn on the other foot
        sr = 1 if r["stance"] == "left" else -1
        last = frozenset(v for v in units if rom.band_target(-v * g_deg, -sr) == r["from"])
        if len(steps) == len(lengths) or not last:
            continue  # restricts nothing
        rules.append(
            TurnRule(
                r["stance"],
                u,
                steps,
                f"{r['name']} on the {r['stance']} foot from the {r['from']} band: {r['case']}",
                last,
            )
        )
    steps90 = info["steps_per_90"]
    if cross_units is None:
        cross_units = max(1, (steps90 or 2) // 2)
    m = FineModel(
        N=N,
        cell_size=L,
        c=c,
        H=H,
        g_deg=g_deg,
        step_lengths=lengths,
        step_names=names,
        turn_units=tuple(units),
        heights=tuple(float(z) for z in loco.step_heights),
        height_names=tuple(height_name(z) for z in loco.step_heights),
        b_safety=float(loco.b_safety),
        margin=0,
        nominal=nominal,
        unit=unit,
        viable=viable,
        turn_rules=rules,
        steps_per_90=steps90,
        max_turn_deg=info["limit"].degrees,
        cross_units=cross_units,
        rom_info={"heading_limit": info["limit"].as_dict()},
        band=info["band"],
        entry_turns=_entry_turns(units, g_deg) if info["band"] is not None else None,
        ruled_out=info["ruled_out"],
    )
    m.margin = max(
        max(abs(a) for a in m.displacement(k, i, t, l))
        for k in range(H)
        for i in range(len(lengths))
        for t in TND
        for l in LAT
    )
    if not m.entry_cells():
        raise _err(
            "L0105",
            f"b_safety {loco.b_safety:g} m leaves no room in a {L:g} m cell "
            f"({N} fine cells of {c:.3f} m): no fine cell is {loco.b_safety:g} m from "
            "both side neighbours",
            span,
            help="use larger coarse cells or a smaller b_safety",
        )
    return m
