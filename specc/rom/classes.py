"""Apex-velocity classes: which keyframes the phase-space planner can execute from which speeds.

Whether Algorithm 1 has a safe next apex velocity for a keyframe ``(d, dtheta)`` depends on the
current apex velocity and on the lateral CoM-to-foot distance ``dy2``: Theorem IV.1 or
Corollaries IV.3/IV.4 (switch inside the step), ``v_switch <= v_max``, the directional
Theorem IV.2, the lateral velocity at the switch not pointing at the stance foot (no leg
crossing) and the two feet within ``2 b_safety`` of each other. The velocity-free action games
check only the sagittal part for some velocities (``limits.turning_library``), so the planner
meets keyframes it cannot execute. This module computes, from the robot block alone, the
velocity-aware version a game (or a runtime) can rely on.

The grid of Algorithm 1 (``v_min + k v_inc``) is split into a few contiguous *classes*. The
transition ``(d, dtheta, stance, C) -> C'`` is *sound* when

    for every grid velocity v in C and every dy2 in the band D (``N_DY2`` samples, ends
    included), some grid velocity v' in C' is a safe plan of Algorithm 1 for the step
    (d, dtheta) from (v, dy2) on that stance foot,

so a decision maker restricted to C' always has a safe sample while ``dy2`` stays in D. D is
Definition V.2's ``R_dy2`` for the largest heading change (where every apex velocity of the
robot may turn, the band Proposition V.1 makes Algorithm 1 prefer); ``{dy2_d}`` without turns.
Step heights do not enter: with equal apex heights the sloped CoM line leaves the sagittal
dynamics those of the flat step.

What it shows for Table III (``tests/specc/rom/test_rom_classes.py``): over D, a 0.21 m turn
towards the stance foot is executable from v >= 0.32 m/s only and one away from it from
v <= 0.48 m/s only (0.45 and 0.54 m/s for 0.42 m steps), so the speed at which a turning
sequence arrives decides which turns it can make next.

Conventions are those of :mod:`specc.rom` (stance +1 left, ``dtheta > 0`` left, degrees here).
"""

from __future__ import annotations

import math

import numpy as np

from specc.rom.limits import velocity_grid
from specc.rom.pendulum import (
    G,
    half_step_times,
    lateral_step,
    omega_from_h,
    switch_state,
    turn_frame,
)
from specc.rom.theorems import dy2_viable_range

N_CLASSES = 5  # classes over [v_apex_min, v_apex_max]: ~0.1 m/s each for Table III's range
N_DY2 = 7  # samples of the band D in the soundness check
_EPS = 1e-9  # every bound is demanded by this much (float agreement with the runtime)


def speed_classes(v_min, v_max, v_inc=0.01, n=N_CLASSES) -> list:
    """The classes as ``[(lo, hi)]`` (inclusive grid velocities, ascending): the grid split
    into ``n`` contiguous runs of (nearly) equal length (fewer if the grid is shorter)."""
    grid = velocity_grid(v_min, v_max, v_inc)
    parts = np.array_split(np.arange(len(grid)), min(n, len(grid)))
    return [(round(float(grid[p[0]]), 9), round(float(grid[p[-1]]), 9)) for p in parts]


def class_of(v, classes) -> int | None:
    """Index of the class holding apex velocity ``v`` (None outside every class)."""
    for i, (lo, hi) in enumerate(classes):
        if lo - 1e-6 <= v <= hi + 1e-6:
            return i
    return None


def dy2_band(model) -> tuple:
    """D of the module docstring: ``R_dy2`` (Definition V.2) of the largest heading change."""
    turns = [abs(float(h)) for h in model.heading_changes if float(h) != 0.0]
    if not turns:
        return (float(model.dy2_d), float(model.dy2_d))
    w = omega_from_h(model.h_apex, getattr(model, "g", G))
    lo, hi = dy2_viable_range(w, math.radians(max(turns)), model.v_apex_min, model.v_apex_max)
    return (float(lo), float(hi))


def safe_plans(d, v_c, dy2_c, v_n, omega, v_switch_max, b_safety, dtheta_deg=0.0, stance=1):
    """Boolean array (broadcast over ``v_c``, ``dy2_c``, ``v_n``): the plan of the step ``d``
    with heading change ``dtheta_deg`` from apex velocity ``v_c`` and CoM-to-foot distance
    ``dy2_c`` to the next apex velocity ``v_n`` is one Algorithm 1 counts as safe (every bound
    met by ``_EPS``)."""
    s = float(stance)
    dth = math.radians(dtheta_deg)
    v_c, dy2_c, v_n = (np.asarray(a, dtype=float) for a in (v_c, dy2_c, v_n))
    if dth != 0.0:
        x0, xd0, y0, yd0 = turn_frame(v_c, dy2_c, dth, s)
        t = math.tan(abs(dth))
        if s * dth > 0:  # towards the stance foot: climb over it (directional Theorem IV.2)
            gate = v_c >= dy2_c * omega * t + _EPS
        else:
            gate = v_c <= dy2_c * omega / t - _EPS
    else:
        x0, xd0, y0, yd0 = 0.0 * v_c, v_c, -s * dy2_c, 0.0 * v_c
        gate = np.ones(np.broadcast(v_c, dy2_c).shape, bool)
    X = x0 + d
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        xs, vs = switch_state(x0, xd0, X, v_n, omega)
        t1, t2 = half_step_times(x0, xd0, xs, vs, X, v_n, omega)
        lat = lateral_step(y0, yd0, t1, t2, omega)
        ok = gate & (xs >= x0 + _EPS) & (xs <= X - _EPS) & (vs <= v_switch_max - _EPS)
        if dth != 0.0:  # the lateral velocity at the switch must not point at the stance foot
            ok &= s * lat["ydot_switch"] < -_EPS
        ok &= np.abs(lat["y_foot_n"]) <= 2.0 * b_safety - _EPS
    return ok & np.isfinite(t1) & np.isfinite(t2)


def class_transitions(model, classes=None, n_dy2=N_DY2) -> dict:
    """``{(d, dtheta_deg, stance, c): (c', ...)}``: the sound class transitions (module
    docstring) of every step length, heading change (``model.heading_changes``) and stance foot
    (+1 left, -1 right) of a locomotion model (``specc.domain.model.Locomotion``); an empty
    tuple: the keyframe is not executable from every velocity of class ``c``."""
    w = omega_from_h(model.h_apex, getattr(model, "g", G))
    v_inc = getattr(model, "v_inc", 0.01)
    grid = velocity_grid(model.v_apex_min, model.v_apex_max, v_inc)
    classes = classes or speed_classes(model.v_apex_min, model.v_apex_max, v_inc)
    member = [(grid >= lo - 1e-6) & (grid <= hi + 1e-6) for lo, hi in classes]
    lo, hi = dy2_band(model)
    dy2 = np.linspace(lo, hi, n_dy2)[None, :, None]
    out = {}
    for d in model.step_lengths:
        for h in sorted({float(x) for x in model.heading_changes}):
            for st in (1, -1):
                ok = safe_plans(
                    float(d),
                    grid[:, None, None],
                    dy2,
                    grid[None, None, :],
                    w,
                    model.v_max,
                    model.b_safety,
                    h,
                    st,
                )
                # reach[v, y, j]: some velocity of class j is safe from (v, y)
                reach = np.stack([ok[:, :, m].any(axis=2) for m in member], axis=-1)
                for c, m in enumerate(member):
                    every = reach[m].all(axis=(0, 1))
                    out[(float(d), h, st, c)] = tuple(int(j) for j in np.nonzero(every)[0])
    return out
