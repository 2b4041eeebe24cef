"""Prismatic inverted pendulum (PIPM, eq. 2 of the paper) and closed-form half-step plans.

Dynamics of one stance phase (foot at ``x_foot``), CoM constrained to the line
``h = a (x - x_foot) + h_apex``:

    xddot = omega^2 (x - x_foot),   omega = sqrt(g / h_apex),   zddot = a xddot.

(The sloped line keeps the sagittal dynamics *exactly* linear: the moment balance
``xddot (z - z_foot) = (x - x_foot)(zddot + g)`` with ``z - z_foot = a (x - x_foot) + h_apex``
reduces to ``h_apex xddot = g (x - x_foot)``.)

Invariant: the orbital energy ``E = xdot^2 - omega^2 (x - x_foot)^2`` is constant along a
stance phase. All functions broadcast over numpy arrays.

Frame convention (used by every function in ``specc.rom`` and ``runtime.psp``)
-----------------------------------------------------------------------------
The sagittal frame of one walking step (OWS) has its origin at the *current stance foot*,
``x_foot,c = 0``. In straight walking the current apex is over that foot (``x_apex,c = 0``) and
the next apex and next foot are at ``x = d``. With a heading change the frame is the *new* local
frame after the turn (rotated by ``dtheta`` about the vertical at the apex, Fig. 6): the current
CoM is then at ``x0 = (y_apex,c - y_foot,c) sin(dtheta)`` (a non-apex state) with velocity
``v_apex,c cos(dtheta)``, and the next apex/foot is ``d`` ahead of the CoM, ``X = x0 + d``.
With this convention ``specc rom step --d 0.416 --v-c 0.45 --v-n 0.6`` gives
``x_switch = 0.2270 m`` (from the current foot), ``v_switch = 0.846 m/s``, ``t_FHWS = 0.394 s``,
``t_SHWS = 0.278 s``.
"""

from __future__ import annotations

import math

import numpy as np

G = 9.81
"""Default gravitational acceleration (m/s^2)."""

H_APEX = 0.985
"""Default apex CoM height above the stance foot (m), Table III."""


def omega_from_h(h_apex=H_APEX, g=G):
    """Asymptote slope ``omega = sqrt(g / h_apex)`` (rad/s) of eq. (2)."""
    return (
        np.sqrt(g / np.asarray(h_apex, dtype=float)) if np.ndim(h_apex) else math.sqrt(g / h_apex)
    )


def h_from_omega(omega, g=G):
    """Inverse of :func:`omega_from_h`: ``h_apex = g / omega^2`` (m)."""
    return g / np.square(omega)


def orbital_energy(x, xdot, x_foot, omega):
    """``xdot^2 - omega^2 (x - x_foot)^2``: constant along one stance phase (m^2/s^2)."""
    dx = np.subtract(x, x_foot)
    return np.square(xdot) - np.square(omega) * np.square(dx)


def flow(x0, v0, x_foot, omega, t):
    """Exact state ``(x(t), xdot(t))`` of eq. (2) after time ``t`` from ``(x0, v0)``."""
    w = np.asarray(omega, dtype=float)
    u0 = np.subtract(x0, x_foot)
    c, s = np.cosh(w * t), np.sinh(w * t)
    return x_foot + u0 * c + v0 / w * s, u0 * w * s + v0 * c


def flow_matrix(omega, t):
    """State-transition matrix ``M`` with ``(u, v)(t) = M (u, v)(0)``, ``u = x - x_foot``."""
    c, s = math.cosh(omega * t), math.sinh(omega * t)
    return np.array([[c, s / omega], [omega * s, c]])


def time_between(x_a, v_a, x_b, v_b, x_foot, omega):
    """Time to go from ``(x_a, v_a)`` to ``(x_b, v_b)`` on the same orbit, both velocities > 0.

    Closed form (no integration): with ``u = x - x_foot``, ``u(t) = A e^{wt} + B e^{-wt}``, hence
    ``e^{w t} = (w u + v)|_b / (w u + v)|_a``. Stable for all positive velocities (apex or not,
    either side of the foot); ``nan`` where the ratio is not positive.
    """
    w = np.asarray(omega, dtype=float)
    num = w * np.subtract(x_b, x_foot) + v_b
    den = w * np.subtract(x_a, x_foot) + v_a
    with np.errstate(divide="ignore", invalid="ignore"):
        r = num / den
        return np.where(r > 0, np.log(np.where(r > 0, r, 1.0)) / w, np.nan)


def switch_state(x0, v0, x_next, v_next, omega_c, omega_n=None):
    """Where the forward orbit of the current stance meets the backward orbit of the next apex.

    Current stance: foot at 0, state ``(x0, v0)``, slope ``omega_c``. Next apex: ``(x_next,
    v_next)`` over the next foot at ``x_next``, slope ``omega_n`` (defaults to ``omega_c``).
    Solves ``E_c + omega_c^2 xs^2 = v_next^2 + omega_n^2 (xs - x_next)^2`` for the root where the
    forward-minus-backward velocity-squared difference increases (the unique root in
    ``[0, x_next]``); returns ``(x_switch, v_switch)``. ``v_switch`` is ``nan`` where the orbits do
    not meet. Equal slopes give ``xs = X/2 + (v_next^2 - E_c) / (2 omega^2 X)``.
    """
    wc = np.asarray(omega_c, dtype=float)
    wn = wc if omega_n is None else np.asarray(omega_n, dtype=float)
    X = np.asarray(x_next, dtype=float)
    e_c = orbital_energy(x0, v0, 0.0, wc)
    a = wc * wc - wn * wn
    b = 2.0 * wn * wn * X
    c = e_c - np.square(v_next) - wn * wn * X * X
    disc = b * b - 4.0 * a * c
    with np.errstate(divide="ignore", invalid="ignore"):
        xs = np.where(disc >= 0, -2.0 * c / (b + np.sqrt(np.maximum(disc, 0.0))), np.nan)
        v2 = e_c + wc * wc * xs * xs
        vs = np.where(v2 >= 0, np.sqrt(np.maximum(v2, 0.0)), np.nan)
    return xs, vs


def half_step_times(x0, v0, xs, vs, x_next, v_next, omega_c, omega_n=None):
    """``(t_FHWS, t_SHWS)``: from ``(x0, v0)`` to the switch around foot 0, then to the next apex
    around the foot at ``x_next`` (closed forms of :func:`time_between`; equal to
    ``asinh(omega xs / v_apex,c) / omega`` and ``asinh(omega (X - xs) / v_apex,n) / omega`` in
    straight walking)."""
    wn = omega_c if omega_n is None else omega_n
    t1 = time_between(x0, v0, xs, vs, 0.0, omega_c)
    t2 = time_between(xs, vs, x_next, v_next, x_next, wn)
    return t1, t2


def turn_frame(v_apex_c, dy2, dtheta_rad, stance=1):
    """Express the current apex state in the new local frame after a heading change (Fig. 6).

    ``dy2`` is the paper's lateral CoM-to-foot distance magnitude at the apex; ``stance`` is +1 for
    a left stance foot (foot on the +y side of the CoM), -1 for right; ``dtheta_rad`` > 0 turns
    left (counter-clockwise). Returns ``(x0, xdot0, y0, ydot0)`` of the CoM *relative to the
    stance foot* in the new frame: ``x0 = r sin(dtheta)``, ``y0 = r cos(dtheta)`` with
    ``r = y_apex - y_foot = -stance * dy2``, velocity ``(v cos dtheta, -v sin dtheta)``.
    """
    r = -np.asarray(stance, dtype=float) * dy2
    s, c = np.sin(dtheta_rad), np.cos(dtheta_rad)
    return r * s, v_apex_c * c, r * c, -np.asarray(v_apex_c, dtype=float) * s


def plan_sagittal(d, v_apex_c, v_apex_n, omega, omega_n=None, dtheta_rad=0.0, dy2=0.0, stance=1):
    """Closed-form sagittal PSP of one walking step. Broadcasts over all arguments.

    Returns a dict of arrays: ``x0, xdot0`` (start in the step frame), ``x_next`` (next apex =
    next foot), ``x_switch, v_switch, t_fhws, t_shws`` and ``e_c`` (orbital energy of the first
    half, ``e_n = v_apex,n^2`` of the second). Times are ``nan`` where the plan does not exist.
    """
    if np.any(np.asarray(dtheta_rad) != 0):
        x0, xd0, _, _ = turn_frame(v_apex_c, dy2, dtheta_rad, stance)
    else:
        x0 = np.zeros(np.shape(v_apex_c)) if np.ndim(v_apex_c) else 0.0
        xd0 = v_apex_c
    X = np.add(x0, d)
    xs, vs = switch_state(x0, xd0, X, v_apex_n, omega, omega_n)
    t1, t2 = half_step_times(x0, xd0, xs, vs, X, v_apex_n, omega, omega_n)
    return {
        "x0": x0,
        "xdot0": xd0,
        "x_next": X,
        "x_switch": xs,
        "v_switch": vs,
        "t_fhws": t1,
        "t_shws": t2,
        "e_c": orbital_energy(x0, xd0, 0.0, omega),
    }


def com_height_line(x_next, dz_foot=0.0, h_apex_c=H_APEX, h_apex_n=None):
    """The sloped CoM line of Sec. III-A for one step with a foot height change ``dz_foot``.

    Heights are above the current foot. The CoM moves on the straight line through
    ``(0, h_apex,c)`` (over the current foot) and the next apex ``(x_next, z_apex,n)`` (``x_next =
    d`` in straight walking, ``x0 + d`` after a turn) with ``z_apex,c = h_apex,c`` (height above the current foot) and
    ``z_apex,n = dz_foot + h_apex,n``. Returns the slope ``a`` and the heights of the line above
    each foot (both equal the respective ``h_apex`` at the foot's x, so each stance phase is the
    linear pendulum with ``omega = sqrt(g / h_apex)``).
    """
    hn = h_apex_c if h_apex_n is None else h_apex_n
    a = (dz_foot + hn - h_apex_c) / x_next
    return {"slope": a, "z_apex_c": h_apex_c, "z_apex_n": dz_foot + hn}


def lateral_step(y0, ydot0, t1, t2, omega, omega_n=None):
    """Closed-form lateral plan of one step (replaces the Newton-Raphson search of [63]).

    Lateral dynamics ``yddot = omega^2 (y - y_foot)``. From ``(y0, ydot0)`` relative to the current
    foot, the first half lasts ``t1`` (sagittal plan); the next foot is then placed so that the
    lateral velocity is zero after the second half ``t2``:
    ``y_foot,n = y_s + ydot_s / (omega_n tanh(omega_n t2))``. Returns a dict (all relative to the
    current foot): ``y_switch, ydot_switch, y_foot_n, y_apex_n`` with
    ``y_apex_n - y_foot_n = -ydot_s / (omega_n sinh(omega_n t2))``.
    """
    wn = omega if omega_n is None else omega_n
    ys, yds = flow(y0, ydot0, 0.0, omega, t1)
    with np.errstate(divide="ignore", invalid="ignore"):
        yfn = ys + yds / (wn * np.tanh(wn * t2))
        yan = yfn - yds / (wn * np.sinh(wn * t2))
    return {"y_switch": ys, "ydot_switch": yds, "y_foot_n": yfn, "y_apex_n": yan}
