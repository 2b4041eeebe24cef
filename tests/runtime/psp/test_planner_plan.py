"""The planner's own plan (from Algorithm 1's closed forms) against specc.rom.plan_step and
against integration; ranked candidates and the Proposition V.1 preference against a per-sample
brute force with the scalar loop."""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from runtime.psp import ApexState, PhaseSpacePlanner
from runtime.psp.decision import (
    TABLE_III,
    TABLE_III_STEERING,
    decide_loop,
    params_from_robot,
    ranked,
)
from specc import rom

ROBOT = {
    "h_apex": 0.985,
    "g": 9.81,
    "v_apex": [0.2, 0.7],
    "v_max": 1.0,
    "dy1": 0.1,
    "dy2": 0.14,
    "heading_changes": [-22.5, 0, 22.5],
}


def _cases(n, seed):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield dict(
            d=float(rng.choice([0.21, 0.31, 0.42, 0.52])),
            th=float(rng.choice([-22.5, 0.0, 22.5])),
            dz=float(rng.choice([-0.1, 0.0, 0.1])),
            st=ApexState(
                foot=tuple(rng.uniform(-2, 2, 3)),
                heading=float(rng.uniform(-math.pi, math.pi)),
                stance=int(rng.choice([-1, 1])),
                v_apex=float(rng.uniform(0.25, 0.65)),
                dy1=float(rng.uniform(0.0, 0.15)),
                dy2=float(rng.uniform(0.1, 0.18)),
            ),
        )


def test_step_is_plan_step_of_the_chosen_velocity():
    n = 0
    for c in _cases(200, 1):
        pl = PhaseSpacePlanner(c["st"])
        try:
            r = pl.step(c["d"], c["th"], c["dz"])
        except Exception:
            continue
        n += 1
        st = c["st"]
        ref = rom.plan_step(
            c["d"],
            st.v_apex,
            r.v_apex_n,
            dtheta_deg=c["th"],
            dz_foot=c["dz"],
            dy2=st.dy2,
            stance=st.stance,
        )
        assert r.x_switch == pytest.approx(ref.x_switch, abs=1e-9)
        assert r.v_switch == pytest.approx(ref.v_switch, abs=1e-9)
        assert r.t_fhws == pytest.approx(ref.t_fhws, abs=1e-9)
        assert r.t_shws == pytest.approx(ref.t_shws, abs=1e-9)
        assert r.foot_n_local == pytest.approx((ref.x_foot_n, ref.y_foot_n), abs=1e-9)
        assert r.geometry.y_switch == pytest.approx(ref.y_switch, abs=1e-9)
        assert r.geometry.ydot_switch == pytest.approx(ref.ydot_switch, abs=1e-9)
        assert r.com_switch[2] - st.foot[2] == pytest.approx(ref.z_switch, abs=1e-9)
    assert n > 100


def test_step_geometry_replays_the_pendulum():
    """StepGeometry.com(t) against integrating eq. (2) in the world frame about each foot."""
    w = rom.omega_from_h(0.985)
    n = 0
    for c in _cases(40, 2):
        pl = PhaseSpacePlanner(c["st"])
        try:
            r = pl.step(c["d"], c["th"], 0.0)
        except Exception:
            continue
        n += 1
        g, st = r.geometry, c["st"]
        (x0, y0, _), v0 = g.com(0.0)
        assert (x0, y0) == pytest.approx(st.com()[:2], abs=1e-9)
        c0, s0 = math.cos(st.heading), math.sin(st.heading)
        assert v0 == pytest.approx((st.v_apex * c0, st.v_apex * s0), abs=1e-9)

        def f(foot):
            return lambda t, s: [s[2], s[3], w * w * (s[0] - foot[0]), w * w * (s[1] - foot[1])]

        kw = dict(rtol=1e-11, atol=1e-12, dense_output=True)
        s1 = solve_ivp(f(st.foot), (0, g.t_fhws), [x0, y0, *v0], **kw)
        s2 = solve_ivp(f(r.foot_n), (0, g.t_shws), s1.y[:, -1], **kw)
        for t in np.linspace(0, g.duration, 9):
            ref = s1.sol(t) if t <= g.t_fhws else s2.sol(t - g.t_fhws)
            (x, y, _), v = g.com(float(t))
            assert (x, y) == pytest.approx(tuple(ref[:2]), abs=1e-7)
            assert v == pytest.approx(tuple(ref[2:]), abs=1e-7)
        # and the step ends at the next apex the planner reports
        (xe, ye, _), _ = g.com(g.duration)
        assert (xe, ye) == pytest.approx(r.next_state.com()[:2], abs=1e-9)
    assert n >= 10


def _per_sample(d, v_c, dy1, dy2, stance, th, p):
    """Every sample's scalar-loop decision (one-sample parameter sets): the brute force."""
    out = []
    for vn in p.samples():
        q = replace(p, v_min=float(vn), v_max=float(vn) + 1e-12)
        r = decide_loop(d, v_c, dy1, dy2, stance, th, q)
        if r is not None:
            out.append(r)
    return out


@pytest.mark.parametrize("p", [TABLE_III, TABLE_III_STEERING, params_from_robot(ROBOT, 0.52)[1]])
def test_ranked_is_the_brute_force_order(p):
    rng = np.random.default_rng(4)
    for _ in range(25):
        args = (
            float(rng.choice([0.21, 0.42])),
            float(rng.uniform(0.25, 0.65)),
            float(rng.uniform(0.0, 0.15)),
            float(rng.uniform(0.1, 0.18)),
            int(rng.choice([-1, 1])),
            float(rng.choice([-22.5, 0.0, 22.5])),
        )
        got = list(ranked(*args, p))
        ref = sorted(_per_sample(*args, p), key=lambda r: r.cost)
        assert len(got) == len(ref)
        assert [g.cost for g in got] == pytest.approx([r.cost for r in ref], abs=1e-9)
        if got:
            assert got[0].cost == pytest.approx(min(r.cost for r in ref), abs=1e-12)


def test_tracking_preference_picks_a_viable_sample_when_there_is_one():
    a, s = params_from_robot(ROBOT, b_safety=0.52)
    rng = np.random.default_rng(6)
    seen = 0
    for _ in range(120):
        th = float(rng.choice([-22.5, 0.0, 22.5]))
        p = s if th else a
        args = (
            float(rng.choice([0.21, 0.31, 0.42])),
            float(rng.uniform(0.25, 0.65)),
            float(rng.uniform(-0.05, 0.2)),
            float(rng.uniform(0.08, 0.2)),
            int(rng.choice([-1, 1])),
            th,
        )
        ref = _per_sample(*args, p)
        best = next(iter(ranked(*args, p)), None)
        if best is None:
            assert not ref
            continue
        if any(r.violation == 0 for r in ref):
            seen += 1
            assert best.violation == 0
            b, lo, hi = p.track
            assert best.dy1_n + best.dy2_n <= b + 1e-12 and lo - 1e-12 <= best.dy2_n <= hi + 1e-12
        else:
            assert best.violation == pytest.approx(min(r.violation for r in ref), abs=1e-9)
    assert seen > 20


def test_params_from_robot():
    a, s = params_from_robot(dict(ROBOT, v_apex=[0.3, 0.6], dy2=0.2), b_safety=0.4)
    assert (a.v_min, a.v_max, a.dy2_d, a.dy1_d) == (0.3, 0.6, 0.2, 0.1)
    assert (s.dy1_d, s.c1, s.c2) == (TABLE_III_STEERING.dy1_d, 7.0, 4.0)
    t = math.tan(math.radians(22.5))
    w = rom.omega_from_h(0.985)
    assert a.track == pytest.approx((0.4, 0.6 * t / w, 0.3 / (w * t)))
    assert params_from_robot(ROBOT)[0].track is None


def test_waypoint_geometry_is_the_callers():
    """No default world: without b_safety the planner does not check Definition V.1; with the
    world's numbers it does, and quantises the shift to the world's fine cell."""
    st = ApexState(stance=1, v_apex=0.45, dy1=0.1, dy2=0.14)
    free = PhaseSpacePlanner(st).step(0.42)
    assert free.tracking.ok
    boxed = PhaseSpacePlanner(st, b_safety=0.1, fine_cell=0.05).step(0.42)
    assert any("Definition V.1" in r for r in boxed.tracking.reasons)
    assert boxed.tracking.shift_m == pytest.approx(boxed.tracking.shift_cells * 0.05)
