"""Closed forms and theorems of specc.rom against high-accuracy integration of eq. (2).

Oracle: scipy's DOP853 (rtol = atol = 1e-12) on the full 3-D PIPM (x, y, z with the CoM on the
sloped line), with the foot switch located by an *event* on the physical switching guard
``xdot^2 - w_n^2 (x - X)^2 = v_apex,n^2`` (the orbital energy about the next foot equals the one
of the next apex), never by the closed-form switch position.
"""

import math

import numpy as np
from scipy.integrate import solve_ivp

from specc import rom

TOL = dict(method="DOP853", rtol=1e-12, atol=1e-12)


def rhs(xf, yf, w, a):
    def f(t, s):
        x, xd, y, yd, z, zd = s
        ax = w * w * (x - xf)
        return [xd, ax, yd, w * w * (y - yf), zd, a * ax]

    return f


def integrate_step(x0, v0, y0, yd0, X, vn, wc, wn, a, y_foot_n, tmax=4.0):
    """Forward through the hybrid step. Returns a dict of integrated quantities or a failure."""
    z0 = rom.H_APEX + a * x0

    def guard(t, s):
        return s[1] ** 2 - wn * wn * (s[0] - X) ** 2 - vn * vn

    guard.terminal, guard.direction = True, 1

    def past(t, s):
        return s[0] - X

    past.terminal, past.direction = True, 1

    def stop(t, s):
        return s[1]

    stop.terminal, stop.direction = True, -1

    s0 = [x0, v0, y0, yd0, z0, a * v0]
    if guard(0, s0) > 0:
        return {"ok": False, "why": "guard already passed"}
    r1 = solve_ivp(
        rhs(0.0, 0.0, wc, a), (0, tmax), s0, events=(guard, past, stop), dense_output=False, **TOL
    )
    if not len(r1.t_events[0]):
        return {"ok": False, "why": "no switch"}
    t1 = r1.t_events[0][0]
    ss = r1.y_events[0][0]
    vmax_1 = float(np.max(np.abs(r1.y[1])))

    def apex(t, s):
        return s[0] - X

    apex.terminal, apex.direction = True, 1

    def stop2(t, s):
        return s[1]

    stop2.terminal, stop2.direction = True, -1
    r2 = solve_ivp(rhs(X, y_foot_n, wn, a), (0, tmax), ss, events=(apex, stop2), **TOL)
    if not len(r2.t_events[0]):
        return {"ok": False, "why": "next apex not reached"}
    t2 = r2.t_events[0][0]
    sn = r2.y_events[0][0]
    return {
        "ok": True,
        "t1": t1,
        "t2": t2,
        "switch": ss,
        "apex": sn,
        "vmax": max(vmax_1, float(np.max(np.abs(r2.y[1]))), abs(ss[1])),
    }


def random_keyframes(n, seed):
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        d = rng.uniform(0.2, 0.55)
        vc, vn = rng.uniform(0.2, 0.7, 2)
        turn = rng.random() < 0.4
        dth = rng.uniform(-24.0, 24.0) if turn else 0.0
        stance = int(rng.choice([-1, 1]))
        hn = rom.H_APEX if rng.random() < 0.7 else rng.uniform(0.9, 1.05)
        dz = float(rng.choice([0.0, 0.1, -0.1, 0.2, -0.2]))
        p = rom.plan_step(d, vc, vn, dtheta_deg=dth, stance=stance, h_apex_n=hn, dz_foot=dz)
        if not (p.x0 + 1e-3 < p.x_switch < p.x_foot_n - 1e-3) or p.violations:
            continue
        out.append(p)
    return out


# per keyframe: closed form against the integration (positions m, velocities m/s, times s)
KEYFRAME_TOL = dict(xs=1e-6, vs=1e-6, t1=1e-6, t2=1e-6, vn=1e-6, ydot=1e-6, energy=1e-8, z=1e-6)


def keyframe_errors(p, r) -> dict:
    """How far the closed-form plan ``p`` is from the integrated step ``r``."""
    hn = 9.81 / p.omega_n**2
    ss, sn = r["switch"], r["apex"]
    # orbital energy: first-half invariant (about foot c) and second-half invariant (about foot
    # n) both hold at the integrated switch state; velocity is continuous there
    e_c = rom.orbital_energy(p.x0, p.xdot0, 0.0, p.omega_c)
    return {
        "xs": abs(ss[0] - p.x_switch),
        "vs": abs(ss[1] - p.v_switch),
        "t1": abs(r["t1"] - p.t_fhws),
        "t2": abs(r["t2"] - p.t_shws),
        "vn": abs(sn[1] - p.v_apex_n),
        "ydot": abs(sn[3]),  # lateral velocity zero at the next apex
        "energy": max(
            abs(rom.orbital_energy(ss[0], ss[1], 0.0, p.omega_c) - e_c),
            abs(rom.orbital_energy(ss[0], ss[1], p.x_foot_n, p.omega_n) - p.v_apex_n**2),
            abs(rom.orbital_energy(sn[0], sn[1], p.x_foot_n, p.omega_n) - p.v_apex_n**2),
        ),
        # CoM on the sloped line: next apex at dz + h_apex,n above the current foot
        "z": abs(sn[4] - (p.dz_foot + hn)),
    }


def test_closed_form_matches_integration_1000_keyframes():
    """Each keyframe is checked as soon as it is integrated, so a broken closed form fails at the
    first keyframe it gets wrong (naming it), not after integrating all 1,000."""
    for k, p in enumerate(random_keyframes(1000, seed=1)):
        hn = 9.81 / p.omega_n**2
        a = float(rom.com_height_line(p.x_foot_n, p.dz_foot, rom.H_APEX, hn)["slope"])
        r = integrate_step(
            p.x0,
            p.xdot0,
            p.y0,
            p.ydot0,
            p.x_foot_n,
            p.v_apex_n,
            p.omega_c,
            p.omega_n,
            a,
            p.y_foot_n,
        )
        assert r["ok"], (k, p, r)
        err = keyframe_errors(p, r)
        bad = {q: e for q, e in err.items() if not e < KEYFRAME_TOL[q]}
        assert bad == {}, (k, p)


def _margin_ok(val, lo, hi, eps=1e-6):
    return min(abs(val - lo), abs(val - hi)) > eps


def test_theorem_iv1_and_vswitch_against_integration():
    rng = np.random.default_rng(2)
    w = rom.omega_from_h(rom.H_APEX)
    seen = {True: 0, False: 0}
    for _ in range(300):
        d = rng.uniform(0.05, 0.6)
        vc, vn = rng.uniform(0.05, 1.6, 2)
        lo, hi = rom.theorem_iv1_bounds(d, w)
        if not _margin_ok(vn * vn - vc * vc, lo, hi):
            continue
        pred = bool(rom.theorem_iv1(d, vc, vn, w))
        r = integrate_step(0.0, vc, 0.0, 0.0, d, vn, w, w, 0.0, 0.0)
        assert r["ok"] == pred, (d, vc, vn, r)
        seen[pred] += 1
        if pred:
            vmax = rng.uniform(0.3, 1.5)
            vs = float(rom.v_switch(d, vc, vn, w))
            if abs(vs - vmax) > 1e-6:
                assert (r["vmax"] <= vmax) == bool(rom.v_switch_ok(d, vc, vn, w, vmax))
    assert seen[True] > 50 and seen[False] > 50, seen


def _turn_experiment(vc, dy2, w, dth, stance, tmax=4.0):
    """Integrate the first stance in the new frame for a long horizon: does the CoM climb over
    the foot sagittally (when behind it) and turn back laterally before passing over the foot
    (when moving towards it)?"""
    x0, xd0, y0, yd0 = (float(v) for v in rom.turn_frame(vc, dy2, dth, stance))
    if x0 < 0:

        def over(t, s):
            return s[0]

        over.terminal, over.direction = True, 1

        def back(t, s):
            return s[1]

        back.terminal, back.direction = True, -1
        r = solve_ivp(
            rhs(0, 0, w, 0), (0, tmax), [x0, xd0, y0, yd0, 0, 0], events=(over, back), **TOL
        )
        return len(r.t_events[0]) > 0
    # x0 >= 0: lateral velocity points at the foot; it must vanish before y crosses 0

    def cross(t, s):
        return s[2]

    def turn(t, s):
        return s[3]

    cross.terminal = True
    turn.terminal = True
    r = solve_ivp(rhs(0, 0, w, 0), (0, tmax), [x0, xd0, y0, yd0, 0, 0], events=(cross, turn), **TOL)
    return len(r.t_events[1]) > 0 and not len(r.t_events[0])


def test_theorem_iv2_against_integration():
    rng = np.random.default_rng(3)
    seen = {True: 0, False: 0}
    for _ in range(400):
        w = rng.uniform(2.8, 3.5)
        dy2 = rng.uniform(0.05, 0.25)
        dth = math.radians(rng.uniform(1.0, 45.0)) * rng.choice([-1, 1])
        vc = rng.uniform(0.05, 1.5)
        lo, hi = rom.theorem_iv2_bounds(dy2, w, dth)
        if not _margin_ok(vc, lo, hi):
            continue
        left = _turn_experiment(vc, dy2, w, dth, +1)
        right = _turn_experiment(vc, dy2, w, dth, -1)
        for st, res in ((+1, left), (-1, right)):
            assert bool(rom.theorem_iv2_directional(vc, dy2, w, dth, st)) == res
        pred = bool(rom.theorem_iv2(vc, dy2, w, dth))
        assert pred == (left and right)
        seen[pred] += 1
    assert seen[True] > 40 and seen[False] > 40, seen


def test_corollaries_against_integration():
    rng = np.random.default_rng(4)
    seen = {(c, ok): 0 for c in (-1, 1) for ok in (True, False)}
    for _ in range(500):
        w = rom.omega_from_h(rom.H_APEX)
        dy2 = rng.uniform(0.08, 0.2)
        dth = math.radians(rng.uniform(2.0, 30.0)) * rng.choice([-1, 1])
        stance = int(rng.choice([-1, 1]))
        d = rng.uniform(0.1, 0.6)
        vc, vn = rng.uniform(0.1, 1.2, 2)
        case = int(rom.turn_case(dth, stance))
        lo, hi = rom.corollary_bounds(d, dy2, w, dth, case)
        diff = vn * vn - (vc * math.cos(dth)) ** 2
        lo2, hi2 = rom.theorem_iv2_bounds(dy2, w, dth)
        if not _margin_ok(diff, lo, hi) or not _margin_ok(vc, lo2, hi2):
            continue
        cor = rom.corollary_iv3 if case > 0 else rom.corollary_iv4
        pred = bool(cor(d, vc, vn, dy2, w, dth))
        if case < 0:  # CoM behind the foot: it must also climb over it (Theorem IV.2 lower)
            pred = pred and vc >= lo2
        x0, xd0, _, _ = (float(v) for v in rom.turn_frame(vc, dy2, dth, stance))
        r = integrate_step(x0, xd0, 0.0, 0.0, x0 + d, vn, w, w, 0.0, 0.0)
        assert r["ok"] == pred, (case, d, vc, vn, dth, r)
        seen[(case, pred)] += 1
    assert min(seen.values()) > 10, seen
