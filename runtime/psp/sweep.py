"""Algorithm 1's closed forms for every ``v_apex,n`` sample, written once for two evaluators.

``formulas(M, vn, step, par, variant)`` is evaluated with numpy arrays (``NUMPY``: the sweep of
:mod:`runtime.psp.decision`) and with casadi symbols (:mod:`runtime.psp.csweep` turns the graph
into C with casadi's code generator): the same expressions in the same order, so both give the
same doubles. ``variant`` holds what numpy decides in Python (which cost terms have a weight,
which safety conditions apply), so each variant is its own casadi function.

``step``: ``x0, xdot0, y0, ydot0, y_w, X, ec, stance, omega`` (see ``decision._start``);
``par``: the ``PAR`` fields of a ``DecisionParams`` with the tracking bounds and penalty.
Rows returned: cost (infinite where unsafe), ok, x_switch, v_switch, e^{w t1}, e^{w t2},
y_foot_n, dy1_n, dy2_n, y_switch, ydot_switch, violation (None without tracking).
"""

from __future__ import annotations

from types import SimpleNamespace
from typing import NamedTuple

import numpy as np

PAR = (
    "dy1_d",
    "dy2_d",
    "c1",
    "c2",
    "T_d",
    "c3",
    "W_d",
    "c4",
    "band_lo",
    "band_hi",
    "c_band",
    "b_safety",
    "dy2_lo",
    "dy2_hi",
    "v_switch_max",
    "penalty",
    "b_safety2",
)


class Variant(NamedTuple):
    yd0: bool  # the apex has a lateral velocity (a turning step)
    lateral: bool  # the lateral velocity at the switch must point away from the stance foot
    c2: bool
    c3: bool
    c4: bool
    band: bool
    track: bool


def par_values(p, penalty) -> tuple:
    """The ``PAR`` values of a ``DecisionParams``."""
    lo_v, hi_v = p.v_band if p.v_band is not None else (0.0, 0.0)
    b, lo, hi = p.track if p.track is not None else (0.0, 0.0, 0.0)
    return (p.dy1_d, p.dy2_d, p.c1, p.c2, p.T_d, p.c3, p.W_d, p.c4, lo_v, hi_v, p.c_band) + (
        b,
        lo,
        hi,
        p.v_switch_max,
        penalty,
        2.0 * b,
    )


def variant(p, yd0: float, cross: bool) -> Variant:
    return Variant(
        yd0 != 0.0,
        yd0 != 0.0 and not cross,
        bool(p.c2),
        bool(p.c3),
        bool(p.c4),
        p.v_band is not None,
        p.track is not None,
    )


NUMPY = SimpleNamespace(
    abs=np.abs,
    sqrt=np.sqrt,
    log=np.log,
    max0=lambda x: np.maximum(x, 0.0),
    where=np.where,
    and_=np.logical_and,
)


STEP = ("x0", "X", "ec", "k", "c0", "inv1", "wX", "y0", "yd0", "y0w", "hy0", "yd0w", "iw", "tw")
STEP += ("ms", "s", "yw", "w")


def step_values(st, stance, w) -> tuple:
    """The ``STEP`` values of a step: the sample-independent scalars, computed here with Python
    floats for both evaluators (a casadi graph would rewrite ``x * (1 / y)`` into ``x / y``,
    which rounds differently)."""
    x0, xd0, y0, yd0, yw, X, ec = st
    w2 = w * w
    k = 1.0 / (2.0 * w2 * X)
    s = float(stance)
    return (x0, X, ec, k, 0.5 * X - ec * k, 1.0 / (w * x0 + xd0), w * X, y0, yd0, y0 * w) + (
        0.5 * y0,
        yd0 / w,
        1.0 / w,
        2.0 / w,
        -s,
        s,
        yw,
        w,
    )


def formulas(M, vn, ivn, step, par, v: Variant):
    """The rows of every sample ``vn`` (``ivn = 1 / vn``: given, see ``step_values``)."""
    t = SimpleNamespace(**dict(zip(STEP, step)))
    q = SimpleNamespace(**dict(zip(PAR, par)))
    xs = (vn * vn) * t.k + t.c0
    wxs = t.w * xs
    vs = M.sqrt(M.abs(t.ec + wxs * wxs))
    e1 = (wxs + vs) * t.inv1  # e^{w t1}
    e2 = (vs - wxs + t.wX) * ivn  # e^{w t2}
    ie1 = 1.0 / e1
    sh1 = (e1 - ie1) * 0.5
    if not v.yd0:
        yds = sh1 * t.y0w
        ys = (e1 + ie1) * t.hy0
    else:
        ch1 = (e1 + ie1) * 0.5
        ys = t.y0 * ch1 + t.yd0w * sh1
        yds = t.y0w * sh1 + t.yd0 * ch1
    e2s = e2 * e2
    qq = yds / (e2s - 1.0)
    # y_foot_n = ys + yds / (w tanh(w t2)); y_foot_n - y_apex_n = 2 yds / (w (e2 - 1/e2))
    yfn = ys + qq * (e2s + 1.0) * t.iw
    gap = qq * e2 * t.tw  # y_foot_n - y_apex_n
    dy2n = gap * t.ms
    dy1n = (yfn - gap - t.yw) * t.ms
    cost = M.abs(dy1n - q.dy1_d) * q.c1
    if v.c2:
        cost = cost + M.abs(dy2n - q.dy2_d) * q.c2
    if v.c3:
        cost = cost + M.abs(M.log(e1 * e2) * t.iw - q.T_d) * q.c3
    if v.c4:
        cost = cost + M.abs(M.abs(yfn) - q.W_d) * q.c4
    if v.band:
        cost = cost + (M.max0(q.band_lo - vn) + M.max0(vn - q.band_hi)) * q.c_band
    viol = None
    if v.track:
        sn = dy1n + dy2n
        viol = M.max0(sn - q.b_safety) + M.max0(q.dy2_lo - dy2n) + M.max0(dy2n - q.dy2_hi)
        viol = viol + M.max0(-sn)
        cost = cost + viol * q.penalty
    ok = M.and_(M.and_(xs >= t.x0, xs <= t.X), vs <= q.v_switch_max)
    if v.lateral:
        ok = M.and_(ok, t.s * yds < 0.0)
    if v.track:  # two feet b_safety either side of the waypoint line at most
        ok = M.and_(ok, M.abs(yfn) <= q.b_safety2)
    cost = M.where(ok, cost, np.inf)
    return cost, ok, xs, vs, e1, e2, yfn, dy1n, dy2n, ys, yds, viol
