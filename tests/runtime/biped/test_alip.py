import math

import numpy as np
import pytest

from runtime.biped.controller import alip_foothold, alip_predict, cos_blend
from runtime.biped.gait import Gait, GaitTiming
from runtime.biped.plan import Footstep

REACH = {"sagittal": 0.55, "lateral": (0.05, 0.6), "max_correction": 0.3}


def test_alip_prediction_matches_numerical_integration():
    mh, lam = 47.2 * 0.985, math.sqrt(9.81 / 0.985)
    r0, L0 = np.array([-0.1, 0.05]), mh * np.array([0.4, -0.1])
    r, v = r0.copy(), L0 / mh
    dt = 1e-5
    for _ in range(int(0.3 / dt)):
        v = v + lam**2 * r * dt
        r = r + v * dt
    re, Le = alip_predict(r0, L0, mh, lam, 0.3)
    assert np.allclose(re, r, atol=1e-4)
    assert np.allclose(Le / mh, v, atol=1e-3)


def _lip_gait(n, length, width=0.22, T=0.4, h=0.985):
    feet = {"left": np.array([0, width / 2, 0.0]), "right": np.array([0, -width / 2, 0.0])}
    g = Gait(feet, 0.0, h, np.zeros(3), GaitTiming(settle=0.3, replan_dist=1.0))  # no re-anchoring
    for i in range(n):
        side = "left" if i % 2 == 0 else "right"
        k = i + 1 if i < n - 1 else n - 1
        g.append(
            Footstep(
                side,
                np.array([length * k, (width / 2) * (1 if side == "left" else -1), 0.0]),
                0.0,
                T,
            ),
            0.0,
        )
    return g


def _simulate_lip(g, dv0, absolute=True):
    """Point-mass LIP stepping on the gait's reference with the ALIP law; returns per-step
    velocity errors against the reference at the end of each step."""
    mh, lam = 47.2 * g.h, g.omega
    t, dt = 0.0, 1e-3
    while g.phase != "single":
        g.update(t)
        t += dt
    c, v, _ = g.com_ref(t)
    c, v = c[:2].copy(), v[:2] + dv0
    p = g.feet[g.stance_side][:2].copy()
    errs = []
    while g.phase == "single" and g.queue:
        st, t0 = g.current, t
        f = g.planned(st)[:2]
        while t - t0 < st.T - 1e-9:
            cr, vr, _ = g.com_ref(t)
            if t - t0 < 0.8 * st.T:
                f, _ = alip_foothold(
                    c,
                    p,
                    mh * v,
                    cr[:2],
                    g.feet[g.stance_side][:2],
                    mh * vr[:2],
                    st.T - (t - t0),
                    g.next_T(),
                    mh,
                    lam,
                    g.planned(st)[:2],
                    0.0,
                    st.side,
                    REACH,
                    absolute=absolute,
                )
            v = v + lam**2 * (c - p) * dt
            c = c + v * dt
            t += dt
        _, vr, _ = g.com_ref(t - 1e-9)
        errs.append(np.linalg.norm(v - vr[:2]))
        g.touchdown(t, np.array([f[0], f[1], 0.0]))
        p = f
    return errs


@pytest.mark.parametrize("dv0", [(0.0, 0.1), (0.15, 0.0), (-0.1, -0.08)])
def test_alip_is_deadbeat_on_the_lip(dv0):
    errs = _simulate_lip(_lip_gait(8, 0.25), np.array(dv0))
    assert errs[0] > 0.02  # the perturbation is visible at the end of the first step
    assert max(errs[1:]) < 0.01  # and gone one step later


def test_alip_unperturbed_keeps_planned_footholds():
    g = _lip_gait(6, 0.3)
    mh, lam = 47.2 * g.h, g.omega
    t = 0.0
    while g.started < 3:
        g.update(t)
        if g.phase == "single" and g.t_step(t) >= g.current.T - 1e-9:
            g.touchdown(t, g.planned(g.current))
        t += 1e-3
    c, v, _ = g.com_ref(t + 0.1)
    st = g.current
    p_st = g.feet[g.stance_side][:2]
    f, delta = alip_foothold(
        c[:2],
        p_st,
        mh * v[:2],
        c[:2],
        p_st,
        mh * v[:2],
        0.3,
        0.4,
        mh,
        lam,
        st.pos[:2],
        0.0,
        st.side,
        REACH,
    )
    assert np.allclose(f, st.pos[:2]) and np.allclose(delta, 0)


def test_heading_frame_transform_is_equivariant_and_clip_is_in_heading_frame():
    mh, lam = 46.5, 3.16
    args = dict(tau=0.2, Tn=0.4, mh=mh, lam=lam)
    c, p, L = np.array([0.1, 0.02]), np.array([0.0, -0.1]), mh * np.array([0.5, 0.2])
    cr, Lr = np.array([0.08, 0.0]), mh * np.array([0.4, 0.1])
    fp = np.array([0.35, 0.1])
    th = math.radians(22.5)
    R = np.array([[math.cos(th), -math.sin(th)], [math.sin(th), math.cos(th)]])
    f0, _ = alip_foothold(
        c, p, L, cr, p, Lr, args["tau"], args["Tn"], mh, lam, fp, 0.0, "left", REACH
    )
    f1, _ = alip_foothold(
        R @ c,
        R @ p,
        R @ L,
        R @ cr,
        R @ p,
        R @ Lr,
        args["tau"],
        args["Tn"],
        mh,
        lam,
        R @ fp,
        th,
        "left",
        REACH,
    )
    assert np.allclose(R @ f0, f1)
    tight = dict(REACH, sagittal=0.2)
    f2, _ = alip_foothold(
        R @ c, R @ p, R @ L, R @ cr, R @ p, R @ Lr, 0.2, 0.4, mh, lam, R @ fp, th, "left", tight
    )
    rel = R.T @ (f2 - R @ p)
    assert rel[0] == pytest.approx(0.2)


def test_cosine_blend_boundaries():
    assert cos_blend(0.0, 0.4) == (0.0, 0.0, 0.0)
    s, sd, _ = cos_blend(0.2, 0.4)
    assert s == pytest.approx(0.5) and sd == pytest.approx(0.5 * math.pi / 0.4)
    assert cos_blend(0.5, 0.4)[0] == 1.0
