"""Model-level limits derived from the theorems, for the compiler (action-planner game).

Inputs are plain numbers or a :class:`specc.domain.model.Locomotion` (read by attribute, so this
module does not import the domain package). Infeasible models raise ``RomError`` (``specc.rom.errors``)
naming the theorem and the numbers (codes ``R0101``-``R0105``; ``specc explain CODE``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from specc.rom.errors import RomError
from specc.rom.pendulum import G, omega_from_h, switch_state, turn_frame
from specc.rom.theorems import corollary_bounds, theorem_iv2_bounds, turn_case

EPS_DEG = 1e-9


def _err(code, message, help_="", span=None):
    return RomError(code, message, help_, span)


def _omega(omega=None, h_apex=None, g=G):
    if omega is None and h_apex is None:
        raise _err("R0102", "give omega or h_apex", "omega = sqrt(g / h_apex)")
    if omega is None:
        if not h_apex > 0:
            raise _err("R0102", f"h_apex must be positive, got {h_apex}")
        omega = omega_from_h(h_apex, g)
    if not omega > 0:
        raise _err("R0102", f"omega must be positive, got {omega}")
    return float(omega)


@dataclass(frozen=True)
class HeadingLimit:
    """Result of :func:`max_heading_change`."""

    degrees: float  # maximal |dtheta| such that every v_apex in [v_min, v_max] meets Thm IV.2
    bound: str  # "sagittal" (lower bound of eq. 4, decided by v_min) or "lateral" (upper, v_max)
    sagittal_degrees: float  # atan(v_min / (dy2 w))
    lateral_degrees: float  # atan(dy2 w / v_max)
    omega: float
    dy2: float
    v_min: float
    v_max: float

    def explanation(self) -> str:
        if self.bound == "sagittal":
            return (
                f"Theorem IV.2 lower bound dy2*w*tan(dth) <= v_apex,min: "
                f"tan(dth) <= {self.v_min:g}/({self.dy2:g}*{self.omega:.4g})"
            )
        return (
            f"Theorem IV.2 upper bound v_apex,max <= dy2*w/tan(dth): "
            f"tan(dth) <= {self.dy2:g}*{self.omega:.4g}/{self.v_max:g}"
        )

    def as_dict(self) -> dict:
        return {
            "max_heading_change_deg": round(self.degrees, 6),
            "bound": self.bound,
            "theorem": "Theorem IV.2",
            "explanation": self.explanation(),
            "sagittal_limit_deg": round(self.sagittal_degrees, 6),
            "lateral_limit_deg": round(self.lateral_degrees, 6),
            "omega": round(self.omega, 6),
            "dy2": self.dy2,
            "v_min": self.v_min,
            "v_max": self.v_max,
        }


def max_heading_change(dy2, v_min, v_max, omega=None, h_apex=None, g=G) -> HeadingLimit:
    """Largest heading change for which Theorem IV.2 holds for every ``v_apex,c`` in
    ``[v_min, v_max]``: ``tan(dth) <= min(v_min / (dy2 w), dy2 w / v_max)``.

    Paper check (Sec. VI-C): ``omega=3.15, dy2=0.14, v in [0.2, 0.7]`` gives 24.40 degrees,
    decided by the sagittal (lower) bound.
    """
    w = _omega(omega, h_apex, g)
    if not (dy2 > 0):
        raise _err("R0102", f"dy2 must be positive, got {dy2}")
    if not (0 < v_min <= v_max):
        raise _err(
            "R0102",
            f"apex velocity range [{v_min}, {v_max}] m/s is empty or not positive",
            "need 0 < v_apex_min <= v_apex_max",
        )
    sag = math.degrees(math.atan(v_min / (dy2 * w)))
    lat = math.degrees(math.atan(dy2 * w / v_max))
    bound = "sagittal" if sag <= lat else "lateral"
    return HeadingLimit(min(sag, lat), bound, sag, lat, w, float(dy2), float(v_min), float(v_max))


def steps_for_turn(dtheta_deg, total_deg=90.0, limit: HeadingLimit | None = None) -> int:
    """Minimal number of consecutive turning steps of ``dtheta_deg`` covering ``total_deg``
    (22.5 -> 4, 18 -> 5 for 90 degrees). With ``limit``, a heading change above it raises R0101."""
    a = abs(float(dtheta_deg))
    if a <= 0:
        raise _err(
            "R0104",
            "a zero heading change cannot complete a turn",
            "add a non-zero heading change to the locomotion block",
        )
    if limit is not None and a > limit.degrees + EPS_DEG:
        raise _err(
            "R0101",
            f"heading change {a:g} deg exceeds the Theorem IV.2 limit "
            f"{limit.degrees:.2f} deg ({limit.explanation()})",
            f"use |heading change| <= {limit.degrees:.2f} deg or widen the v_apex range",
        )
    return int(math.ceil(total_deg / a - 1e-9))


def min_steps_for_turn(heading_changes_deg, total_deg=90.0, limit=None) -> int:
    """Minimal steps for a ``total_deg`` turn when each step may use any of the non-zero heading
    changes of one sign (the largest admissible one decides)."""
    mags = sorted({abs(float(h)) for h in heading_changes_deg if float(h) != 0.0})
    if limit is not None:
        mags = [m for m in mags if m <= limit.degrees + EPS_DEG]
    if not mags:
        raise _err(
            "R0104", f"no admissible non-zero heading change among {list(heading_changes_deg)}"
        )
    return steps_for_turn(mags[-1], total_deg)


def velocity_grid(v_min, v_max, v_inc=0.01):
    """The apex velocities the keyframe decision maker can choose (Algorithm 1 samples)."""
    n = int(math.floor((v_max - v_min) / v_inc + 1e-9)) + 1
    return v_min + v_inc * np.arange(n)


def transition_matrix(d, omega, v_grid, v_switch_max, dtheta_rad=0.0, dy2=0.0, stance=1):
    """Boolean matrix ``M[i, j]``: the step ``d`` from apex velocity ``v_grid[i]`` to
    ``v_grid[j]`` is viable: the switch lies between the current state and the next apex
    (Theorem IV.1, or Corollary IV.3/IV.4 in a turn), ``v_switch <= v_switch_max``, and in a turn
    the directional Theorem IV.2 holds."""
    vc = np.asarray(v_grid)[:, None]
    vn = np.asarray(v_grid)[None, :]
    if dtheta_rad == 0:
        x0, xd0 = 0.0, vc
        ok = np.ones((len(v_grid), 1), bool)
        case = 0
    else:
        x0, xd0, _, _ = turn_frame(vc, dy2, dtheta_rad, stance)
        case = int(turn_case(dtheta_rad, stance))
        lo2, hi2 = theorem_iv2_bounds(dy2, omega, dtheta_rad)
        ok = (vc >= lo2) if case < 0 else (vc <= hi2)
    X = x0 + d
    xs, vs = switch_state(x0, xd0, X, vn, omega)
    ok = ok & (xs >= x0 - 1e-12) & (xs <= X + 1e-12) & (vs <= v_switch_max)
    if case != 0:
        lo, hi = corollary_bounds(d, dy2, omega, dtheta_rad, case)
        diff = vn**2 - (vc * math.cos(dtheta_rad)) ** 2
        ok = ok & (diff >= lo - 1e-12) & (diff <= hi + 1e-12)
    return ok


def _model(model):
    w = omega_from_h(model.h_apex, getattr(model, "g", G))
    return w, velocity_grid(model.v_apex_min, model.v_apex_max, getattr(model, "v_inc", 0.01))


def viable_step_transitions(model) -> dict:
    """Which step-length transitions ``d_c -> d_n`` are viable for a locomotion model.

    Semantics (the action planner does not track the CoM velocity): ``d_c -> d_n`` is viable iff
    every apex velocity on the decision maker's grid that a straight step ``d_c`` can end with
    (from some grid velocity) admits a grid velocity for the next straight step ``d_n``
    (Theorem IV.1 and ``v_switch <= v_max``). Returns
    ``{(d_c, d_n): bool}`` over ``model.step_lengths``.
    """
    w, grid = _model(model)
    mats = {d: transition_matrix(d, w, grid, model.v_max) for d in model.step_lengths}
    out = {}
    for dc in model.step_lengths:
        arrive = mats[dc].any(axis=0)  # velocities reachable at the end of step dc
        for dn in model.step_lengths:
            leave = mats[dn].any(axis=1)  # velocities from which step dn is possible
            out[(dc, dn)] = bool(arrive.any() and np.all(leave[arrive]))
    return out


def step_velocity_ranges(model) -> dict:
    """For each straight step length: the grid apex velocities from which it is possible and the
    ones it can end with, as ``{d: {"from": [lo, hi], "to": [lo, hi]}}`` (``None`` if empty)."""
    w, grid = _model(model)
    res = {}
    for d in model.step_lengths:
        m = transition_matrix(d, w, grid, model.v_max)
        fr, to = grid[m.any(axis=1)], grid[m.any(axis=0)]
        res[d] = {
            "from": [float(fr.min()), float(fr.max())] if fr.size else None,
            "to": [float(to.min()), float(to.max())] if to.size else None,
        }
    return res


@dataclass(frozen=True)
class TurnRule:
    """One entry of the turning-sequence library (cf. eqs. 8-9)."""

    stance: str  # "left" | "right": stance foot at the turning apex
    turn: str  # "left" | "right"
    dtheta_deg: float
    case: str  # "towards stance (Corollary IV.4, d_-)" or "away from stance (Corollary IV.3, d_+)"
    step_lengths: tuple  # viable step lengths for the turning step, ascending
    recommended: float | None  # the smallest viable length for d_- turns, the middle one for d_+

    def as_dict(self):
        return {
            "stance": self.stance,
            "turn": self.turn,
            "dtheta_deg": self.dtheta_deg,
            "case": self.case,
            "step_lengths": list(self.step_lengths),
            "recommended": self.recommended,
        }


def turning_library(model) -> list:
    """Permissible turning steps for every (stance foot, turn direction, heading change).

    A step length is listed for a turn iff every grid apex velocity satisfying the directional
    Theorem IV.2 admits a grid next-apex velocity under the applicable corollary and
    ``v_switch <= v_max`` (and at least one such velocity exists). Mirrors eqs. (8)-(9): turning
    away from the stance foot (``d_+``) allows longer steps than turning towards it (``d_-``).
    """
    w, grid = _model(model)
    rules = []
    for h in sorted({float(x) for x in model.heading_changes if float(x) != 0.0}):
        dth = math.radians(h)
        for st_name, st in (("left", 1), ("right", -1)):
            case = int(turn_case(dth, st))
            ds = []
            for d in sorted(model.step_lengths):
                m = transition_matrix(d, w, grid, model.v_max, dth, model.dy2_d, st)
                lo2, hi2 = theorem_iv2_bounds(model.dy2_d, w, dth)
                start = (grid >= lo2) if case < 0 else (grid <= hi2)
                if start.any() and np.all(m.any(axis=1)[start]):
                    ds.append(float(d))
            if case < 0:
                rec = ds[0] if ds else None
                cname = "towards stance (Corollary IV.4, d_-)"
            else:
                rec = ds[len(ds) // 2] if ds else None
                cname = "away from stance (Corollary IV.3, d_+)"
            rules.append(TurnRule(st_name, "left" if h > 0 else "right", h, cname, tuple(ds), rec))
    return rules


def analyze(model) -> dict:
    """Everything the compiler needs from a locomotion model, as plain data (sorted, JSON-ready).

    Raises ``RomError`` for infeasible models (see :func:`check_model`).
    """
    check_model(model)
    lim = max_heading_change(
        model.dy2_d,
        model.v_apex_min,
        model.v_apex_max,
        h_apex=model.h_apex,
        g=getattr(model, "g", G),
    )
    trans = viable_step_transitions(model)
    return {
        "heading_limit": lim.as_dict(),
        "steps_per_90_deg_turn": min_steps_for_turn(model.heading_changes, 90.0, lim),
        "step_transitions": sorted([[dc, dn, ok] for (dc, dn), ok in trans.items()]),
        "step_velocity_ranges": {f"{d:g}": r for d, r in step_velocity_ranges(model).items()},
        "turning_library": [r.as_dict() for r in turning_library(model)],
    }


def check_model(model) -> None:
    """Reject an infeasible locomotion model with a diagnostic naming the theorem and numbers."""
    span = getattr(model, "span", None)
    if not (model.h_apex > 0):
        raise _err("R0102", f"h_apex must be positive, got {model.h_apex} m", span=span)
    if not (0 < model.v_apex_min <= model.v_apex_max):
        raise _err(
            "R0102",
            f"apex velocity range [{model.v_apex_min}, {model.v_apex_max}] m/s "
            "is empty or not positive",
            "need 0 < v_apex_min <= v_apex_max",
            span,
        )
    w = omega_from_h(model.h_apex, getattr(model, "g", G))
    lim = max_heading_change(model.dy2_d, model.v_apex_min, model.v_apex_max, omega=w)
    for h in model.heading_changes:
        if abs(h) > lim.degrees + EPS_DEG:
            raise _err(
                "R0101",
                f"heading change {h:g} deg exceeds the Theorem IV.2 limit "
                f"{lim.degrees:.2f} deg for omega {w:.4f} rad/s, dy2 {model.dy2_d:g} m, "
                f"v_apex in [{model.v_apex_min:g}, {model.v_apex_max:g}] m/s "
                f"({lim.explanation()})",
                f"use |heading change| <= {lim.degrees:.2f} deg",
                span,
            )
    grid = velocity_grid(model.v_apex_min, model.v_apex_max, getattr(model, "v_inc", 0.01))
    for d in model.step_lengths:
        if not d > 0:
            raise _err("R0102", f"step length must be positive, got {d} m", span=span)
        if not transition_matrix(d, w, grid, model.v_max).any():
            vs = float(switch_state(0.0, model.v_apex_min, d, model.v_apex_min, w)[1])
            raise _err(
                "R0103",
                f"step length {d:g} m admits no apex-velocity transition in "
                f"[{model.v_apex_min:g}, {model.v_apex_max:g}] m/s: the slowest plan "
                f"switches at {vs:.3f} m/s > v_max {model.v_max:g} m/s "
                "(v_switch <= v_max, Sec. IV-A; Theorem IV.1)",
                "shorten the step or raise v_max",
                span,
            )
    if any(h != 0 for h in model.heading_changes):
        for r in turning_library(model):
            if not r.step_lengths:
                raise _err(
                    "R0105",
                    f"no step length is viable for a {r.turn} turn of "
                    f"{abs(r.dtheta_deg):g} deg on the {r.stance} stance foot ({r.case})",
                    "add shorter step lengths or reduce the heading change",
                    span,
                )
