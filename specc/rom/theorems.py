"""Safety theorems of Sec. IV-A and the viable ranges of Sec. V (vectorised, numpy only).

Notation follows the paper: ``d`` step length, ``v_c``/``v_n`` current/next sagittal apex
velocities, ``omega = sqrt(g / h_apex)``, ``dy2`` lateral CoM-to-foot distance at the apex
(magnitude), ``dtheta`` heading change (radians here; degrees in the model and the CLI).
See ``specc.rom.pendulum`` for the frame convention.

Which bound binds in a turn depends on the stance foot and the turn direction (derivation in the
docstring of :func:`turn_case`): turning *towards* the stance foot puts the CoM behind the foot
in the new frame (sagittal bound, Theorem IV.2 lower, Corollary IV.4 with ``d_-``); turning
*away* from it puts the CoM ahead of the foot and moving towards it laterally (lateral bound,
Theorem IV.2 upper, Corollary IV.3 with ``d_+``). Theorem IV.2 as stated in the paper is the
conjunction of both (safe for either stance foot).
"""

from __future__ import annotations

import numpy as np

from specc.rom.pendulum import switch_state


def theorem_iv1_bounds(d, omega, x_apex_c=0.0, x_foot_c=0.0):
    """Theorem IV.1 (eq. 3): ``-w^2 d^2 <= v_n^2 - v_c^2 <= w^2 d2`` with the general
    ``d2 = (x_apex,n - x_apex,c)(x_apex,c + x_apex,n - 2 x_foot,c)``, ``x_apex,n = x_apex,c + d``.

    Returns ``(lo, hi)`` bounds on ``v_n^2 - v_c^2``. The lower bound keeps the switch after the
    current state (``x_switch >= x_apex,c``), the upper one before the next apex.
    """
    d = np.asarray(d, dtype=float)
    x_an = np.add(x_apex_c, d)
    d2 = d * (np.add(x_apex_c, x_an) - 2.0 * np.asarray(x_foot_c))
    w2 = np.square(omega)
    return -w2 * d * d, w2 * d2


def theorem_iv1(d, v_c, v_n, omega, x_apex_c=0.0, x_foot_c=0.0):
    """True where Theorem IV.1 holds (straight walking when ``x_apex_c == x_foot_c == 0``)."""
    lo, hi = theorem_iv1_bounds(d, omega, x_apex_c, x_foot_c)
    diff = np.square(v_n) - np.square(v_c)
    return (diff >= lo) & (diff <= hi)


def v_switch(d, v_c, v_n, omega):
    """``v_switch = Psi(v_apex,c, v_apex,n, d)`` of straight walking (closed form)."""
    return switch_state(0.0, v_c, d, v_n, omega)[1]


def v_switch_ok(d, v_c, v_n, omega, v_max):
    """The switching-velocity limit ``v_switch <= v_max`` (Sec. IV-A)."""
    return v_switch(d, v_c, v_n, omega) <= v_max


def theorem_iv2_bounds(dy2, omega, dtheta):
    """Theorem IV.2 (eq. 4): ``dy2 w tan|dth| <= v_apex,c <= dy2 w / tan|dth|``; ``(lo, hi)``.

    For ``dtheta == 0`` the bounds are ``(0, inf)``.
    """
    t = np.tan(np.abs(dtheta))
    k = np.asarray(dy2, dtype=float) * omega
    with np.errstate(divide="ignore"):
        return k * t, np.where(t > 0, k / np.where(t > 0, t, 1.0), np.inf)


def theorem_iv2(v_c, dy2, omega, dtheta):
    """True where Theorem IV.2 holds (both bounds: safe whatever the stance foot)."""
    lo, hi = theorem_iv2_bounds(dy2, omega, dtheta)
    return (v_c >= lo) & (v_c <= hi)


def turn_case(dtheta, stance):
    """Which side of the theorems binds: ``+1`` turning away from the stance foot (CoM ahead of
    the foot in the new frame: lateral bound, Corollary IV.3, ``d_+``), ``-1`` turning towards it
    (CoM behind the foot: sagittal bound, Corollary IV.4, ``d_-``), ``0`` straight.

    Derivation: in the new frame the CoM relative to the stance foot is
    ``(x0, y0) = r (sin dth, cos dth)``, ``r = y_apex - y_foot = -stance dy2``, with velocity
    ``(v cos dth, -v sin dth)``. ``x0 < 0`` (``stance * dth > 0``) needs positive orbital energy to
    climb over the foot: ``v cos dth > w dy2 sin dth``. ``x0 > 0`` makes the lateral velocity point
    at the stance foot, which must vanish before the CoM passes over the foot:
    ``v sin dth < w dy2 cos dth``.
    """
    return -np.sign(np.asarray(stance) * np.asarray(dtheta)).astype(int)


def theorem_iv2_directional(v_c, dy2, omega, dtheta, stance):
    """The half of Theorem IV.2 that applies to this stance foot and turn direction."""
    lo, hi = theorem_iv2_bounds(dy2, omega, dtheta)
    case = turn_case(dtheta, stance)
    return np.where(case < 0, v_c >= lo, np.where(case > 0, v_c <= hi, True))


def corollary_bounds(d, dy2, omega, dtheta, case):
    """Corollaries IV.3 (``case=+1``, ``d_+``) and IV.4 (``case=-1``, ``d_-``): bounds ``(lo, hi)``
    on ``v_n^2 - (v_c cos dth)^2``: ``-w^2 d^2 <= . <= w^2 (d^2 +- 2 dy2 d sin|dth|)``."""
    d = np.asarray(d, dtype=float)
    w2 = np.square(omega)
    d2pm = d * d + np.asarray(case) * 2.0 * np.asarray(dy2) * d * np.sin(np.abs(dtheta))
    return -w2 * d * d, w2 * d2pm


def corollary_iv3(d, v_c, v_n, dy2, omega, dtheta):
    """Corollary IV.3 (eq. 5), the ``d_+`` case."""
    lo, hi = corollary_bounds(d, dy2, omega, dtheta, +1)
    diff = np.square(v_n) - np.square(v_c * np.cos(dtheta))
    return (diff >= lo) & (diff <= hi)


def corollary_iv4(d, v_c, v_n, dy2, omega, dtheta):
    """Corollary IV.4 (eq. 6), the ``d_-`` case."""
    lo, hi = corollary_bounds(d, dy2, omega, dtheta, -1)
    diff = np.square(v_n) - np.square(v_c * np.cos(dtheta))
    return (diff >= lo) & (diff <= hi)


def dy1_viable(dy1, dy2, b_safety):
    """Definition V.1: ``dy1 + dy2 <= b_safety`` (lateral waypoint-to-foot distance)."""
    return np.add(dy1, dy2) <= b_safety


def dy2_viable_range(omega, dtheta, v_min, v_max):
    """Definition V.2: ``v_max tan|dth| / w <= dy2 <= v_min / (w tan|dth|)``; ``(lo, hi)`` (m).

    Empty (``lo > hi``) when no ``dy2`` makes every apex velocity in ``[v_min, v_max]`` satisfy
    Theorem IV.2 for this heading change.
    """
    t = np.tan(np.abs(dtheta))
    with np.errstate(divide="ignore"):
        return v_max * t / omega, np.where(t > 0, v_min / (omega * np.where(t > 0, t, 1.0)), np.inf)


def step_violations(d, v_c, v_n, omega, v_max=None, dtheta=0.0, dy2=0.0, stance=1):
    """Names of the bounds a single keyframe transition violates (empty list: viable).

    Straight steps are checked against Theorem IV.1 and ``v_switch <= v_max``; turns against the
    directional Theorem IV.2, the applicable corollary and the switching-velocity limit. Scalars
    only (use the array functions for sweeps).
    """
    out = []
    if dtheta == 0:
        lo, hi = theorem_iv1_bounds(d, omega)
        diff = v_n * v_n - v_c * v_c
        if diff < lo:
            out.append("Theorem IV.1 lower bound (v_n^2 - v_c^2 >= -w^2 d^2)")
        if diff > hi:
            out.append("Theorem IV.1 upper bound (v_n^2 - v_c^2 <= w^2 d^2)")
        x0, xd0 = 0.0, v_c
    else:
        case = int(turn_case(dtheta, stance))
        lo2, hi2 = theorem_iv2_bounds(dy2, omega, dtheta)
        if case < 0 and v_c < lo2:
            out.append("Theorem IV.2 lower bound (sagittal: dy2 w tan(dth) <= v_c)")
        if case > 0 and v_c > hi2:
            out.append("Theorem IV.2 upper bound (lateral: v_c <= dy2 w / tan(dth))")
        lo, hi = corollary_bounds(d, dy2, omega, dtheta, case)
        diff = v_n * v_n - (v_c * np.cos(dtheta)) ** 2
        name = "Corollary IV.3" if case > 0 else "Corollary IV.4"
        if diff < lo:
            out.append(f"{name} lower bound")
        if diff > hi:
            out.append(f"{name} upper bound")
        r = -stance * dy2
        x0, xd0 = r * np.sin(dtheta), v_c * np.cos(dtheta)
    if v_max is not None:
        _, vs = switch_state(x0, xd0, x0 + d, v_n, omega)
        if not (vs <= v_max):
            out.append(f"v_switch <= v_max (v_switch {float(vs):.4f} > {v_max:g} m/s)")
    return out
