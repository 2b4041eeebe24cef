"""Scalar convenience over the closed forms: a keyframe (Definition III.1) and the plan of one
step from it (``plan_step`` -> ``StepPlan``), in degrees and metres."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

from specc.rom.pendulum import (
    H_APEX,
    G,
    com_height_line,
    half_step_times,
    lateral_step,
    omega_from_h,
    switch_state,
    turn_frame,
)
from specc.rom.theorems import (
    step_violations,
)


@dataclass(frozen=True)
class Keyframe:
    """Locomotion keyframe state (Definition III.1): ``(d, dtheta, dz_foot, v_apex, z_apex)``.

    ``(d, dtheta_deg, dz_foot)`` is the high-level action, ``(v_apex, z_apex)`` the low-level one.
    """

    d: float
    dtheta_deg: float = 0.0
    dz_foot: float = 0.0
    v_apex: float = 0.5
    z_apex: float = H_APEX

    @property
    def a_hl(self):
        return (self.d, self.dtheta_deg, self.dz_foot)

    @property
    def a_ll(self):
        return (self.v_apex, self.z_apex)


@dataclass(frozen=True)
class StepPlan:
    """Closed-form plan of one walking step (all positions in the step frame, see module doc)."""

    d: float
    v_apex_c: float
    v_apex_n: float
    dtheta_deg: float
    dz_foot: float
    omega_c: float
    omega_n: float
    x0: float  # CoM at the start, relative to the current foot (non-zero after a turn)
    xdot0: float
    x_foot_n: float  # = next apex position
    x_switch: float
    v_switch: float
    t_fhws: float
    t_shws: float
    z_slope: float  # slope a of the CoM line (Sec. III-A)
    z_switch: float  # CoM height at the switch above the current foot
    y0: float  # lateral CoM relative to the current foot at the start
    ydot0: float
    y_switch: float
    ydot_switch: float
    y_foot_n: float  # lateral position of the next foot relative to the current foot
    dy2_n: float  # |y_apex,n - y_foot,n|
    step_width: float  # |y_foot,n - y_foot,c|
    violations: tuple = field(default_factory=tuple)

    @property
    def viable(self) -> bool:
        return not self.violations

    @property
    def t_step(self) -> float:
        return self.t_fhws + self.t_shws

    def as_dict(self, ndigits=6) -> dict:
        out = {}
        for k, v in asdict(self).items():
            if isinstance(v, float):
                out[k] = round(v, ndigits) if math.isfinite(v) else None
            elif isinstance(v, tuple):
                out[k] = list(v)
            else:
                out[k] = v
        out["viable"] = self.viable
        out["t_step"] = round(self.t_step, ndigits) if math.isfinite(self.t_step) else None
        return out


def plan_step(
    d,
    v_apex_c,
    v_apex_n,
    *,
    dtheta_deg=0.0,
    dz_foot=0.0,
    h_apex=H_APEX,
    h_apex_n=None,
    g=G,
    dy2=0.14,
    stance=1,
    v_max=None,
) -> StepPlan:
    """Closed-form plan of one walking step between apex states (sagittal + lateral).

    ``h_apex_n`` (default ``h_apex``) is the next apex height above the next foot; the CoM moves
    on the sloped line from ``z = h_apex`` over the current foot to ``dz_foot + h_apex_n`` over
    the next one, so each half step is the linear pendulum with its own ``omega``. ``v_max``
    enables the switching-velocity check. ``violations`` lists every failing bound.
    """
    wc = omega_from_h(h_apex, g)
    wn = omega_from_h(h_apex if h_apex_n is None else h_apex_n, g)
    dth = math.radians(dtheta_deg)
    if dth != 0:
        x0, xd0, y0, yd0 = (float(v) for v in turn_frame(v_apex_c, dy2, dth, stance))
    else:
        x0, xd0, y0, yd0 = 0.0, float(v_apex_c), -stance * dy2, 0.0
    X = x0 + d
    xs, vs = (float(v) for v in switch_state(x0, xd0, X, v_apex_n, wc, wn))
    t1, t2 = (float(v) for v in half_step_times(x0, xd0, xs, vs, X, v_apex_n, wc, wn))
    line = com_height_line(X, dz_foot, h_apex, h_apex_n)
    lat = {k: float(v) for k, v in lateral_step(y0, yd0, t1, t2, wc, wn).items()}
    viol = []
    if dth == 0 and h_apex_n in (None, h_apex):
        viol = step_violations(d, v_apex_c, v_apex_n, wc, v_max)
    elif dth != 0 and h_apex_n in (None, h_apex):
        viol = step_violations(d, v_apex_c, v_apex_n, wc, v_max, dth, dy2, stance)
    else:  # different apex heights: check the plan itself
        if not (x0 - 1e-12 <= xs <= X + 1e-12):
            viol.append("switch outside [x_apex,c, x_apex,n] (Theorem IV.1, general form)")
        if v_max is not None and not vs <= v_max:
            viol.append(f"v_switch <= v_max (v_switch {vs:.4f} > {v_max:g} m/s)")
    if not np.isnan(lat["ydot_switch"]) and lat["ydot_switch"] * stance > 0:
        viol.append("lateral: velocity at the switch points at the stance foot (leg crossing)")
    return StepPlan(
        d=float(d),
        v_apex_c=float(v_apex_c),
        v_apex_n=float(v_apex_n),
        dtheta_deg=float(dtheta_deg),
        dz_foot=float(dz_foot),
        omega_c=float(wc),
        omega_n=float(wn),
        x0=x0,
        xdot0=xd0,
        x_foot_n=X,
        x_switch=xs,
        v_switch=vs,
        t_fhws=t1,
        t_shws=t2,
        z_slope=float(line["slope"]),
        z_switch=float(h_apex + line["slope"] * xs),
        y0=float(y0),
        ydot0=float(yd0),
        y_switch=lat["y_switch"],
        ydot_switch=lat["ydot_switch"],
        y_foot_n=lat["y_foot_n"],
        dy2_n=abs(lat["y_apex_n"] - lat["y_foot_n"]),
        step_width=abs(lat["y_foot_n"]),
        violations=tuple(viol),
    )
