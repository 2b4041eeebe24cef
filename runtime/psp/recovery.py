"""Recovery from a large CoM perturbation: capture-point foot relocation (eq. 7, Sec. VII).

The perturbed state is propagated (closed form) to the position guard ``x = x_switch`` of the
nominal plan; the next foot is moved so that the next apex velocity is kept:

    x_foot,n = x_switch + sqrt(xdot_switch,dist^2 - v_apex,n^2) / omega.

Note on the sign: the paper prints ``(xdot^2 + v^2)^(1/2)``. With that sign the orbital energy
about the new foot is ``xdot^2 - omega^2 (x_foot - x_switch)^2 = -v_apex,n^2 < 0`` and the CoM
never reaches the next apex; the minus sign is the one that reaches it with ``v_apex,n`` (and
reduces to the capture point ``x + xdot / omega`` for ``v_apex,n = 0``). The tests check this
against integration.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Recovery:
    feasible: bool  # False: the CoM does not reach the guard, or is too slow for v_apex,n
    x_foot_n: float  # relocated next foot (step frame)
    shift: float  # x_foot_n - nominal next foot
    v_switch_dist: float  # velocity at the guard
    t_to_guard: float  # time from the perturbed state to the guard (0 if already past it)
    x_guard: float  # where the foot switch happens (the guard, or the current x if past it)
    v_apex_n: float  # apex velocity actually reached (= target when feasible)


def guard_velocity(x, v, x_guard, omega, x_foot=0.0):
    """Velocity and time when the current stance orbit reaches ``x = x_guard`` (closed form);
    ``(nan, nan)`` if it turns back first."""
    e = v * v - omega * omega * (x - x_foot) ** 2
    v2 = e + omega * omega * (x_guard - x_foot) ** 2
    if v <= 0 or v2 <= 0 or (x - x_foot < 0 < x_guard - x_foot and e <= 0):
        return math.nan, math.nan
    vg = math.sqrt(v2)
    t = math.log((omega * (x_guard - x_foot) + vg) / (omega * (x - x_foot) + v)) / omega
    return vg, t


def capture_foot(x_switch, v_switch_dist, v_apex_n, omega):
    """Eq. (7) with the physically consistent sign (see module doc)."""
    return x_switch + math.sqrt(max(v_switch_dist**2 - v_apex_n**2, 0.0)) / omega


def recover(x, v, x_switch, x_foot_nominal, v_apex_n, omega) -> Recovery:
    """Relocate the next foot after a perturbation that left the CoM at ``(x, v)`` during the
    first half step (current foot at 0)."""
    if x >= x_switch:  # already past the guard: switch now
        xg, vg, t = x, v, 0.0
    else:
        vg, t = guard_velocity(x, v, x_switch, omega)
        xg = x_switch
    if math.isnan(vg):
        return Recovery(False, math.nan, math.nan, math.nan, math.nan, x_switch, math.nan)
    if vg < v_apex_n:  # cannot keep v_apex,n: step under the CoM, the apex velocity drops
        return Recovery(False, xg, xg - x_foot_nominal, vg, t, xg, vg)
    xf = capture_foot(xg, vg, v_apex_n, omega)
    return Recovery(True, xf, xf - x_foot_nominal, vg, t, xg, v_apex_n)
