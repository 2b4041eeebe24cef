"""``specc rom explain FILE``: every action the ROM constraints rule out for a spec, and why.

Takes the checked domain description (``DomainSpec``, from ``specc.pipeline.parse_domain``).

The text is deterministic (no timestamps, no absolute paths: the file is named as given). It
lists the model's derived limits, then every ruled-out action with the theorem that decides it,
then the fine abstraction the action games use. An infeasible model is explained, not rejected
(the same model makes ``specc compile`` fail with the ROM's diagnostic).
"""

from __future__ import annotations

from dataclasses import replace

from specc import rom
from specc.diagnostics import SpeccError
from specc.domain.model import CELL_SIZE, DomainSpec
from specc.locomotion.model import AFTER, build_model, rom_analysis


def explain(domain: DomainSpec, name: str) -> str:
    """The explanation of ``domain``'s robot block; ``name`` names the spec (its file name)."""
    loco = domain.locomotion
    if loco is None:
        return f"{name}: no robot/locomotion block: no locomotion constraints apply.\n"
    return explain_model(loco, domain.map.cell_size if domain.map is not None else None, name)


def explain_model(loco, cell_size=None, name="spec") -> str:
    info = rom_analysis(loco, strict=False)
    lim = info["limit"]
    out = [f"{name}: locomotion constraints from the reduced-order model"]
    out.append(
        f"  omega = sqrt(g / h_apex) = {lim.omega:.4f} rad/s (h_apex {loco.h_apex:g} m, "
        f"g {loco.g:g} m/s^2)"
    )
    out.append(
        f"  maximal heading change: {lim.degrees:.2f} deg, decided by the {lim.bound} bound "
        f"of Theorem IV.2 ({lim.explanation()})"
    )
    s90 = info["steps_per_90"]
    out.append(
        "  steps per 90-degree turn: "
        + (str(s90) if s90 else "none (no admissible turn)")
        + f" (heading changes {_fmt(loco.heading_changes)} deg)"
    )
    ruled = info["ruled_out"]
    out.append("")
    if ruled:
        out.append(f"ruled out ({len(ruled)}):")
        for r in ruled:
            out.append(f"  - {r['action']}: {r['reason']}")
    else:
        out.append("ruled out: nothing (every action of the model is viable)")
    out.append("")
    allowed = [float(h) for h in loco.heading_changes if float(h) in info["turns"]]
    out.append(f"allowed heading changes: {_fmt(allowed)} deg")
    ok_pairs = sum(1 for v in info["transitions"].values() if v)
    out.append(f"viable step-length transitions: {ok_pairs} of {len(info['transitions'])}")
    k = info["band"]
    if k is None:
        out.append(
            "keyframe library: none keeps the phase-space planner in a lateral kernel from its "
            "start state (R0106)"
        )
    else:
        out.append(
            "keyframe library (specc.rom.kernel: from every apex state (v, dy2) of the lateral "
            "kernel some safe v_apex,n keeps the robot in it; start "
            f"{k.v_start:g} m/s, dy2 {k.dy2_start:g} m):"
        )
    for r in info["library"]:
        out.append(
            f"  {r['name']} on the {r['stance']} foot after {AFTER[r['from']]} "
            f"({r['case']}): step lengths {_fmt(r['step_lengths'])} m"
        )
    out.append(f"step heights (no ROM restriction in this model): {_fmt(loco.step_heights)} m")
    out.extend(_speed_lines(loco, allowed))
    out.extend(_band_lines(loco, allowed))
    out.append("")
    try:
        m = build_model(loco, cell_size, strict=False)
    except SpeccError as e:
        out.append(
            "fine abstraction: not buildable: " + "; ".join(d.message for d in e.diagnostics)
        )
        return "\n".join(out) + "\n"
    L = m.cell_size
    src = "map" if cell_size is not None else f"no map: the paper's {CELL_SIZE:g} m"
    out.append(
        f"fine abstraction: {m.N} x {m.N} fine cells of {m.c:.4f} m per {L:g} m coarse cell "
        f"({src}); {m.H} headings of {m.g_deg:g} deg; waypoint domain "
        f"{m.lo}..{m.hi} (one step reaches {m.margin} cells)"
    )
    band = [x for x in range(m.N) if m.safe(x, m.N // 2, "N")]
    out.append(
        f"  b_safety {m.b_safety:g} m keeps the waypoint in columns {band[0]}..{band[-1]} "
        f"of a straight move ({len(band)} of {m.N})"
    )
    out.append(
        "  perturbations (environment): forward/backward one fine cell on every step; a "
        "lateral shift of one fine cell on the first straight step after a turn"
    )
    out.append(
        "  action games: one per relative move (straight, left, right, back: a U-turn "
        "leaving through the entry side) and exit height change; when no entry state lets "
        "every game win, the U-turn games and then the turns that change height are left out "
        "and the navigation game never asks for those moves (L0108)"
    )
    out.append("  step table (fine cells per step along headings 0 and 1):")
    for i, d in enumerate(m.step_lengths):
        out.append(f"    {m.step_names[i]} = {d:g} m: {m.nominal[(0, i)]}, {m.nominal[(1, i)]}")
    return "\n".join(out) + "\n"


def _speed_lines(loco, turns) -> list:
    """Per apex-velocity class, the keyframes the phase-space planner can execute from every
    velocity of it (``specc.rom.classes``: Algorithm 1's full safety, dy2 over its band)."""
    if not (0 < loco.v_apex_min <= loco.v_apex_max):
        return []
    model = replace(loco, heading_changes=tuple(sorted(set(turns) | {0.0})))
    classes = rom.speed_classes(loco.v_apex_min, loco.v_apex_max)
    trans = rom.class_transitions(model, classes)
    lo, hi = rom.dy2_band(model)
    out = [
        f"apex-velocity classes (keyframes Algorithm 1 can execute from every velocity of the "
        f"class, dy2 in [{lo:.3f}, {hi:.3f}] m):"
    ]
    for c, (vlo, vhi) in enumerate(classes):
        parts = []
        for h in sorted(model.heading_changes):
            for st, foot in ((1, "left"), (-1, "right")):
                if h == 0.0 and st == -1:
                    continue
                ds = [d for d in model.step_lengths if trans[(float(d), float(h), st, c)]]
                side = "left" if h > 0 else "right"
                what = "straight" if h == 0.0 else f"{side} {abs(h):g} on the {foot} foot"
                parts.append(f"{what} {_fmt(ds)}")
        out.append(f"  {vlo:.2f}..{vhi:.2f} m/s: " + "; ".join(parts))
    return out


def _band_lines(loco, turns) -> list:
    """The slow and fast apex-speed bands (``specc.rom.band``) and, per keyframe kind, stance
    foot and band the robot is in, the step lengths sound into the keyframe's target band."""
    if not (0 < loco.v_apex_min <= loco.v_apex_max):
        return []
    model = replace(loco, heading_changes=tuple(sorted(set(turns) | {0.0})))
    b = rom.speed_bands(model)
    if b is None:
        return ["speed bands: none keeps a straight step and a turn of each direction (R0106)"]
    out = [
        f"speed bands: slow {b.slow[0]:.2f}..{b.slow[1]:.2f} m/s, fast "
        f"{b.fast[0]:.2f}..{b.fast[1]:.2f} m/s (straight steps and turns away from the stance "
        "foot end in the fast band, turns towards it in the slow band; start "
        f"{b.v_start:.2f} m/s):"
    ]
    for h in sorted(model.heading_changes):
        for st, foot in ((1, "left"), (-1, "right")):
            side = "left" if h > 0 else "right"
            what = "straight" if h == 0.0 else f"{side} {abs(h):g} on the {foot} foot"
            if h == 0.0:
                what += f" ({foot} foot)"
            parts = [f"from {x} {_fmt(b.lengths(h, st, x))}" for x in (rom.SLOW, rom.FAST)]
            out.append(f"  {what} -> {rom.band_target(h, st)}: " + ", ".join(parts))
    return out


def _fmt(xs) -> str:
    return "[" + ", ".join(f"{float(x):g}" for x in xs) + "]"
