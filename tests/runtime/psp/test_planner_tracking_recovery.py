"""Online OWS planner (global frame), Proposition V.1 tracking, eq. (7) recovery."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from runtime.psp import (
    ApexState,
    InfeasibleStep,
    PhaseSpacePlanner,
    capture_foot,
    check_tracking,
    recover,
)
from runtime.psp.tracking import conditions
from specc import rom

TOL = dict(method="DOP853", rtol=1e-12, atol=1e-12)


def test_straight_walking_global_frame():
    pl = PhaseSpacePlanner()
    feet = [pl.state.foot]
    prev_shws = 0.0
    for _ in range(8):
        r = pl.step(0.42)
        assert r.t_alip == pytest.approx(prev_shws + r.t_fhws)
        prev_shws = r.t_shws
        feet.append(r.foot_n)
        assert r.tracking.ok
    xs = [f[0] for f in feet]
    assert np.allclose(np.diff(xs), 0.42)
    ys = [f[1] for f in feet]
    assert all(np.sign(ys[k] - ys[k + 1]) != np.sign(ys[k + 1] - ys[k + 2]) for k in range(6))
    assert pl.state.dy2 == pytest.approx(0.14, abs=0.01)


def test_turn_sequence_heading_and_step_geometry():
    # 90 degree left turn in four 22.5 degree steps, stances alternating (eqs. 8-9 pattern)
    pl = PhaseSpacePlanner(ApexState(stance=-1, v_apex=0.45, dy1=0.0, dy2=0.14))
    for d in (0.42, 0.21, 0.42, 0.21):
        st = pl.state
        r = pl.step(d, 22.5)
        # the next foot is d ahead of the CoM (not of the foot) along the new heading
        com = st.com()
        h = st.heading + math.radians(22.5)
        ahead = (r.foot_n[0] - com[0]) * math.cos(h) + (r.foot_n[1] - com[1]) * math.sin(h)
        assert ahead == pytest.approx(d, abs=1e-12)
    assert math.degrees(pl.state.heading) == pytest.approx(90.0)


def test_global_switch_state_matches_integration_of_a_turning_step():
    st = ApexState(stance=-1, v_apex=0.45, dy1=0.0, dy2=0.14, heading=0.3, foot=(1.0, 2.0, 0.1))
    pl = PhaseSpacePlanner(st)
    r = pl.step(0.42, 22.5, dz_foot=0.1)
    w = rom.omega_from_h(0.985)
    # integrate eq. (2) in the world frame from the apex: CoM velocity along the old heading
    com = st.com()
    v0 = (st.v_apex * math.cos(st.heading), st.v_apex * math.sin(st.heading))

    def f(t, s):
        return [s[2], s[3], w * w * (s[0] - st.foot[0]), w * w * (s[1] - st.foot[1])]

    sol = solve_ivp(f, (0, r.t_fhws), [com[0], com[1], *v0], **TOL)
    x, y, vx, vy = sol.y[:, -1]
    assert np.allclose([x, y], r.com_switch[:2], atol=1e-8)
    assert np.allclose([vx, vy], r.vel_switch, atol=1e-8)
    sol2 = solve_ivp(
        lambda t, s: [s[2], s[3], w * w * (s[0] - r.foot_n[0]), w * w * (s[1] - r.foot_n[1])],
        (0, r.t_shws),
        [x, y, vx, vy],
        **TOL,
    )
    vx, vy = sol2.y[2:, -1]
    h = r.next_state.heading  # next apex: velocity v_apex,n along the new heading, no lateral
    assert vx * math.cos(h) + vy * math.sin(h) == pytest.approx(r.v_apex_n, abs=1e-8)
    assert -vx * math.sin(h) + vy * math.cos(h) == pytest.approx(0.0, abs=1e-8)
    assert r.foot_n[2] == pytest.approx(0.2)


def test_infeasible_action_raises():
    pl = PhaseSpacePlanner(ApexState(stance=1, v_apex=0.2, dy2=0.14))
    with pytest.raises(InfeasibleStep):
        pl.step(0.42, 40.0)  # beyond Theorem IV.2 for v = 0.2 on this stance


def test_prop_v1_conditions():
    assert conditions(0.1, 0.14, 0.1, 0.14, 0.52) == []
    assert any("V.1" in c for c in conditions(0.45, 0.14, 0.1, 0.14, 0.52))
    assert any("(ii)" in c for c in conditions(-0.3, 0.14, 0.1, 0.14, 0.52))
    assert any(
        "V.2" in c
        for c in conditions(0.1, 0.3, 0.1, 0.14, 0.52, omega=3.156, dtheta_next=math.radians(22.5))
    )


def test_waypoint_shift_fixes_dy1():
    cell = 2.7 / 26
    r = check_tracking(
        dy1_n=0.5,
        dy2_n=0.14,
        dy1_c=0.1,
        dy2_c=0.14,
        b_safety=0.52,
        dy1_d=0.1,
        stance_n=1,
        fine_cell=cell,
    )
    assert not r.ok and r.ok_after_shift
    assert r.shift_cells == round(0.4 / cell) and r.direction == "left"
    # applying the shift in the planner moves dy1 accordingly
    pl = PhaseSpacePlanner(ApexState(stance=1, dy1=0.5))
    pl.shift_waypoint(r.shift_m)
    assert pl.state.dy1 == pytest.approx(0.5 - r.shift_m)


def _integrate_to(x0, v0, xf, w, x_event):
    def f(t, s):
        return [s[1], w * w * (s[0] - xf)]

    def ev(t, s):
        return s[0] - x_event

    ev.terminal, ev.direction = True, 1
    r = solve_ivp(f, (0, 5), [x0, v0], events=ev, **TOL)
    return r.y_events[0][0] if len(r.t_events[0]) else None


@pytest.mark.parametrize("seed", range(5))
def test_eq7_recovery_reaches_apex_velocity(seed):
    rng = np.random.default_rng(seed)
    w = rom.omega_from_h(0.985)
    d, vc, vn = 0.416, rng.uniform(0.3, 0.6), rng.uniform(0.3, 0.6)
    plan = rom.plan_step(d, vc, vn)
    x = rng.uniform(0.02, plan.x_switch - 0.02)
    v_nom = float(np.sqrt(vc * vc + w * w * x * x))
    v = v_nom + rng.uniform(0.05, 0.3)  # pushed forward
    r = recover(x, v, plan.x_switch, d, vn, w)
    assert r.feasible and r.shift > 0
    s = _integrate_to(x, v, 0.0, w, plan.x_switch)  # position guard
    assert s[1] == pytest.approx(r.v_switch_dist, abs=1e-8)
    s2 = _integrate_to(s[0], s[1], r.x_foot_n, w, r.x_foot_n)  # reaches the new apex
    assert s2[1] == pytest.approx(vn, abs=1e-8)
    # the printed sign of eq. (7) would place the foot where the CoM never arrives
    xf_plus = plan.x_switch + math.sqrt(r.v_switch_dist**2 + vn**2) / w
    assert _integrate_to(s[0], s[1], xf_plus, w, xf_plus) is None


def test_capture_point_limit():
    assert capture_foot(0.2, 0.8, 0.0, 3.0) == pytest.approx(0.2 + 0.8 / 3.0)
    r = recover(0.1, 0.3, 0.2, 0.416, 0.9, 3.156)  # too slow to keep v_apex,n
    assert not r.feasible
