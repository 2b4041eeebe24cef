import math

import numpy as np
import pytest

from runtime.biped import plan as P
from runtime.biped.controller import alip_foothold, alip_predict, cos_blend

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


def _simulate_lip(pl, dv0, heading_of_frame=0.0, absolute=True):
    """Point-mass LIP stepping with the ALIP law; returns per-step velocity errors at the end."""
    mh, lam = 47.2 * pl.h, pl.omega
    i = int(round(pl.t_switch[0] / pl.dt))
    c, v = pl.com[i, :2].copy(), pl.vel[i, :2] + dv0
    p = pl.stance_pos[0][:2].copy()
    dt = 1e-3
    errs = []
    for k in range(len(pl.steps) - 1):
        st = pl.steps[k]
        for j in range(int(round(st.T / dt))):
            cr, vr, _ = P.ref_at(pl, pl.t_switch[k] + j * dt)
            if j < 0.8 * st.T / dt:
                f, _ = alip_foothold(
                    c,
                    p,
                    mh * v,
                    cr[:2],
                    pl.stance_pos[k][:2],
                    mh * vr[:2],
                    st.T - j * dt,
                    pl.steps[k + 1].T,
                    mh,
                    lam,
                    st.pos[:2],
                    heading_of_frame,
                    st.side,
                    REACH,
                    absolute=absolute,
                )
            v = v + lam**2 * (c - p) * dt
            c = c + v * dt
        cr, vr, _ = P.ref_at(pl, pl.t_switch[k] + st.T)
        errs.append(np.linalg.norm(v - vr[:2]))
        p = f
    return errs


@pytest.mark.parametrize("dv0", [(0.0, 0.1), (0.15, 0.0), (-0.1, -0.08)])
def test_alip_is_deadbeat_on_the_lip(dv0):
    pl = P.build_reference(P.straight(8, 0.25, 0.22, 0.4, 0.985))
    errs = _simulate_lip(pl, np.array(dv0))
    assert errs[0] > 0.02  # the perturbation is visible at the end of the first step
    assert max(errs[1:]) < 0.01  # and gone one step later


def test_alip_unperturbed_keeps_planned_footholds():
    pl = P.build_reference(P.straight(6, 0.3, 0.22, 0.4, 0.985))
    mh, lam = 47.2 * pl.h, pl.omega
    k = 2
    i = int(round((pl.t_switch[k] + 0.1) / pl.dt))
    c, v = pl.com[i, :2], pl.vel[i, :2]
    f, delta = alip_foothold(
        c,
        pl.stance_pos[k][:2],
        mh * v,
        c,
        pl.stance_pos[k][:2],
        mh * v,
        0.3,
        0.4,
        mh,
        lam,
        pl.steps[k].pos[:2],
        0.0,
        pl.steps[k].side,
        REACH,
    )
    assert np.allclose(f, pl.steps[k].pos[:2]) and np.allclose(delta, 0)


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


def test_reference_is_lip_consistent_and_stops():
    pl = P.build_reference(P.straight(8, 0.3, 0.22, 0.4, 0.985))
    w2 = pl.omega**2
    mid = slice(100, len(pl.t) - 100)
    acc_fd = np.gradient(pl.vel[:, 0], pl.dt)
    e = np.abs(acc_fd[mid] - w2 * (pl.com[mid, 0] - pl.zmp[mid, 0]))
    # exact except at the ZMP jumps of the step switches (finite differences straddle them)
    assert np.percentile(e, 98) < 0.02
    assert np.linalg.norm(pl.vel[-1, :2]) < 1e-3
    assert pl.com[-1, 0] == pytest.approx(pl.steps[-1].pos[0], abs=1e-3)
