"""Waypoint tracking check (Proposition V.1) and the waypoint shift reported to the action planner.

Proposition V.1: lateral tracking of the high-level waypoint is viable only if (i)
``dy1 in R_dy1`` (Definition V.1: ``dy1 + dy2 <= b_safety``) and ``dy2 in R_dy2`` (Definition
V.2 for the next heading change), and (ii) the sign of ``dy1 + dy2`` alternates between
consecutive keyframes. With this package's stance-oriented magnitudes (see
:mod:`runtime.psp.decision`) the raw signed waypoint-to-foot offset is ``s (dy1 + dy2)``, and the
stance foot alternates, so (ii) holds iff ``dy1_c + dy2_c`` and ``dy1_n + dy2_n`` have the same
sign (the foot stays on its own side of the waypoint line).

When the check fails, the waypoint is re-centred so that ``dy1 = dy1_d`` at the next apex; the
shift is quantised to fine cells (the action planner's nondeterministic lateral transition,
Sec. VI-B, Fig. 9, Fig. 15) and re-checked. ``b_safety`` and the fine cell are the world's (the
artifact's robot block and fine model); without them (None) Definition V.1 is not checked and
the shift is not quantised.
"""

from __future__ import annotations

from dataclasses import dataclass

from specc.rom import dy2_viable_range


@dataclass(frozen=True)
class TrackingResult:
    ok: bool
    reasons: tuple  # failed conditions (empty when ok)
    shift_m: float  # lateral waypoint shift, local frame of the next apex, + = left (0 if ok)
    shift_cells: int  # the same in fine cells
    direction: str  # "none" | "left" | "right"
    ok_after_shift: bool


TRACKED = TrackingResult(True, (), 0.0, 0, "none", True)  # every candidate that tracks (immutable)


def conditions(
    dy1_n, dy2_n, dy1_c, dy2_c, b_safety, omega=None, dtheta_next=0.0, v_min=0.2, v_max=0.7
):
    """The failing conditions of Proposition V.1 (names)."""
    bad = []
    if b_safety is not None and not dy1_n + dy2_n <= b_safety:
        bad.append(f"Definition V.1: dy1 + dy2 = {dy1_n + dy2_n:.3f} > b_safety {b_safety:g} m")
    if dtheta_next and omega:
        lo, hi = dy2_viable_range(omega, dtheta_next, v_min, v_max)
        if not lo <= dy2_n <= hi:
            bad.append(
                f"Definition V.2: dy2 = {dy2_n:.3f} outside [{float(lo):.3f}, {float(hi):.3f}] m"
            )
    elif not dy2_n > 0:
        bad.append(
            f"Definition V.2: dy2 = {dy2_n:.3f} m is not positive (foot under or inside the CoM)"
        )
    if not (dy1_c + dy2_c) * (dy1_n + dy2_n) > 0:
        bad.append(
            "Proposition V.1 (ii): the sign of dy1 + dy2 does not alternate (the foot "
            "crossed the waypoint line)"
        )
    return bad


def check_tracking(
    dy1_n,
    dy2_n,
    dy1_c,
    dy2_c,
    b_safety,
    dy1_d,
    stance_n,
    fine_cell,
    omega=None,
    dtheta_next=0.0,
    v_min=0.2,
    v_max=0.7,
) -> TrackingResult:
    bad = conditions(dy1_n, dy2_n, dy1_c, dy2_c, b_safety, omega, dtheta_next, v_min, v_max)
    if not bad:
        return TRACKED
    shift = stance_n * (dy1_n - dy1_d)
    if fine_cell is None:
        cells, q = 0, shift
    else:
        cells = int(round(shift / fine_cell))
        if cells == 0:
            cells = 1 if shift >= 0 else -1
        q = cells * fine_cell
    dy1_new = dy1_n - stance_n * q
    after = not conditions(dy1_new, dy2_n, dy1_c, dy2_c, b_safety, omega, dtheta_next, v_min, v_max)
    return TrackingResult(False, tuple(bad), q, cells, "left" if q > 0 else "right", after)
