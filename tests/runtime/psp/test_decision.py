"""Algorithm 1: vectorised == scalar loop == brute force over specc.rom.plan_step; the chosen
plan's lateral numbers against integration of the lateral pendulum."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from runtime.psp import HARDWARE, TABLE_III, TABLE_III_STEERING, DecisionParams, decide, decide_loop
from specc import rom


def _cases(n, seed):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        turn = rng.random() < 0.4
        yield dict(
            d=float(rng.choice([0.21, 0.28, 0.31, 0.38, 0.42, 0.43, 0.47, 0.52])),
            v_c=float(rng.uniform(0.2, 0.7)),
            dy1_c=float(rng.uniform(-0.05, 0.2)),
            dy2_c=float(rng.uniform(0.08, 0.2)),
            stance=int(rng.choice([-1, 1])),
            dtheta_deg=float(rng.choice([-22.5, 22.5, -18, 18])) if turn else 0.0,
        )


@pytest.mark.parametrize("params", [TABLE_III, TABLE_III_STEERING, HARDWARE])
def test_vectorised_equals_loop(params):
    n_none = 0
    for c in _cases(300, 5):
        a = decide(**c, p=params)
        b = decide_loop(**c, p=params)
        assert (a is None) == (b is None), c
        if a is None:
            n_none += 1
            continue
        assert a.n_viable == b.n_viable
        if a.index != b.index:  # only a floating-point tie may differ
            assert a.cost == pytest.approx(b.cost, abs=1e-9), c
            continue
        for f in (
            "v_apex_n",
            "cost",
            "x_switch",
            "v_switch",
            "t_fhws",
            "t_shws",
            "y_foot_n",
            "dy1_n",
            "dy2_n",
            "step_width",
        ):
            assert getattr(a, f) == pytest.approx(getattr(b, f), abs=1e-9), (f, c)
    assert n_none < 300


def _brute(d, v_c, dy1_c, dy2_c, stance, dtheta_deg, p):
    """Independent oracle: specc.rom.plan_step for each sample, safety from its violations."""
    best = None
    s = stance
    dth = math.radians(dtheta_deg)
    yw = -s * (dy1_c + dy2_c) * math.cos(dth)
    for vn in p.samples():
        pl = rom.plan_step(
            d,
            v_c,
            float(vn),
            dtheta_deg=dtheta_deg,
            dy2=dy2_c,
            stance=stance,
            v_max=p.v_switch_max,
            h_apex=p.h_apex,
        )
        if pl.violations:
            continue
        # the next foot is on the -s side of the CoM at the next apex
        y_apex_n = pl.y_foot_n + s * pl.dy2_n
        dy1 = -s * (y_apex_n - yw)
        lam = (
            p.c1 * abs(p.dy1_d - dy1)
            + p.c2 * abs(p.dy2_d - pl.dy2_n)
            + p.c3 * abs(p.T_d - pl.t_step)
            + p.c4 * abs(p.W_d - pl.step_width)
        )
        if best is None or lam < best[0] - 1e-12:
            best = (lam, float(vn))
    return best


def test_decision_is_argmin_of_brute_force():
    for c in _cases(120, 6):
        p = TABLE_III_STEERING if c["dtheta_deg"] else TABLE_III
        a = decide(**c, p=p)
        b = _brute(**c, p=p)
        assert (a is None) == (b is None), c
        if a is not None:
            assert a.cost == pytest.approx(b[0], abs=1e-9), c


def test_lateral_plan_against_integration():
    w = rom.omega_from_h(0.985)
    for c in list(_cases(40, 7)):
        if c["dtheta_deg"]:
            continue
        a = decide(**c)
        if a is None:
            continue
        s = c["stance"]
        y0 = -s * c["dy2_c"]

        def f(t, z, yf):
            return [z[1], w * w * (z[0] - yf)]

        r1 = solve_ivp(
            f, (0, a.t_fhws), [y0, 0.0], args=(0.0,), rtol=1e-12, atol=1e-12, method="DOP853"
        )
        r2 = solve_ivp(
            f,
            (0, a.t_shws),
            r1.y[:, -1],
            args=(a.y_foot_n,),
            rtol=1e-12,
            atol=1e-12,
            method="DOP853",
        )
        y_apex, yd_apex = r2.y[:, -1]
        assert abs(yd_apex) < 1e-8  # lateral velocity zero at the next apex
        assert abs(-s * (a.y_foot_n - y_apex) - a.dy2_n) < 1e-8
        yw = -s * (c["dy1_c"] + c["dy2_c"])
        assert abs(-s * (y_apex - yw) - a.dy1_n) < 1e-8
        assert (-s) * (a.y_foot_n - y_apex) > 0  # next foot outside the CoM on its own side


def test_straight_walking_steady_state_reaches_desired_lateral_numbers():
    # from dy1 = 0.1, dy2 = 0.14 at 0.45 m/s the decision keeps the gait (Table III values)
    a = decide(0.42, 0.45, 0.10, 0.14, stance=1)
    assert a.v_apex_n == pytest.approx(0.45)
    assert a.dy2_n == pytest.approx(0.14, abs=0.005)
    assert a.dy1_n == pytest.approx(0.10, abs=0.02)


def test_no_safe_sample_returns_none():
    p = DecisionParams(v_switch_max=0.5)
    assert decide(0.52, 0.7, 0.1, 0.14, p=p) is None
    assert decide_loop(0.52, 0.7, 0.1, 0.14, p=p) is None
