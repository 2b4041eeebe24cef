"""Whole-body QP: its contact cone, its reduced coordinates and its physics, against MuJoCo.

Oracles: non-negative least squares over corner-pyramid coefficients (the cone), MuJoCo's own
forward dynamics after the QP's torques are applied (the physics), the chain Jacobians."""

import mujoco
import numpy as np
import pytest
from scipy.optimize import nnls

from runtime.biped.pose import standing_pose
from runtime.biped.robot import FIDELITY_MODEL, load
from runtime.biped.wbc import WBC, Reduction, Tasks, cwc


def test_cwc_is_the_image_of_the_corner_pyramids():
    """Sole wrench cone = sums of four corner forces with |fx|, |fy| <= mu fz."""
    half, mu = (0.11, 0.05), 0.7
    H = cwc(half, mu)
    rng = np.random.default_rng(3)
    corners = [np.array([sx * half[0], sy * half[1], 0.0]) for sx in (1, -1) for sy in (1, -1)]
    gens = []
    for c in corners:
        for t in ([1, 1], [-1, 1], [1, -1], [-1, -1]):
            f = np.array([mu * t[0], mu * t[1], 1.0])
            gens.append(np.concatenate([f, np.cross(c, f)]))
    Gm = np.array(gens).T  # 6 x 16 generators
    for _ in range(200):  # sound: every generated wrench is inside
        w = Gm @ rng.uniform(0, 1, 16)
        assert np.all(H @ w <= 1e-9 * np.abs(w).max())
    inside = outside = 0
    for _ in range(400):  # complete: every wrench inside is generated (nnls residual 0)
        w = np.concatenate([rng.normal(0, 0.5, 2), [1.0], rng.normal(0, 0.06, 3)])
        _, res = nnls(Gm, w)
        if np.all(H @ w <= 0):
            inside += 1
            assert res < 1e-8
        else:
            outside += 1
            assert res > 1e-9
    assert inside > 30 and outside > 30


def _standing(model=None):
    r = load(model)
    standing_pose(r)
    for _ in range(20):
        mujoco.mj_step(r.m, r.d)
    mujoco.mj_forward(r.m, r.d)
    return r


@pytest.fixture()
def standing():
    return _standing()


def _solve(r, w, a_com, mode="double"):
    post = (np.sort(r.act_dof), np.zeros(r.nu), np.full(r.nu, 1e-2))
    tasks = Tasks.of(r.m.nv, [(r.com_jac(), np.zeros(3), a_com, 10.0)])
    return w.solve(mode, tasks, post)


def test_qp_prediction_matches_mujoco_one_tick(standing):
    r = standing
    w = WBC(r)
    a_com = np.array([0.4, -0.2, 0.3])
    ctrl, tau = _solve(r, w, a_com)
    assert np.all(tau <= r.tau_hi + 1e-6) and np.all(tau >= r.tau_lo - 1e-6)
    qdd, wrench = w.predicted(tau)
    # total contact force = m (g + a_com) (the QP's own books balance)
    F = wrench[0:3] + wrench[6:9]
    assert F == pytest.approx(r.mass * (np.array([0, 0, 9.81]) + a_com), rel=0.02, abs=2.0)
    assert r.com_jac()[:, r.dofs] @ qdd == pytest.approx(a_com, abs=0.02)
    # in MuJoCo (soft contacts and chains: compare over 0.1 s of closed loop at 500 Hz, which
    # averages out the constraints' fast modes) the CoM velocity changes by a_com * 0.1 s
    mujoco.mj_subtreeVel(r.m, r.d)
    v0 = r.d.subtree_linvel[r.root].copy()
    for _ in range(50):
        ctrl, tau = _solve(r, w, a_com)
        assert np.all(np.abs(ctrl) <= np.abs(r.m.actuator_ctrlrange).max(axis=1) + 1e-9)
        r.d.ctrl[:] = ctrl
        mujoco.mj_step(r.m, r.d)
        mujoco.mj_step(r.m, r.d)
        mujoco.mj_forward(r.m, r.d)
    mujoco.mj_subtreeVel(r.m, r.d)
    assert r.d.subtree_linvel[r.root] - v0 == pytest.approx(0.1 * a_com, abs=0.012)


def _chain_residual(r, qpos):
    d = mujoco.MjData(r.m)
    d.qpos[:] = qpos
    mujoco.mj_forward(r.m, d)
    J, e, dr = np.zeros((r.eq.rows, r.m.nv)), np.zeros(r.eq.rows), np.zeros(r.eq.rows)
    r.eq.evaluate(d, J, e, dr)
    return e


@pytest.mark.parametrize("model", [None, FIDELITY_MODEL], ids=["simple", "fidelity"])
def test_reduced_coordinates_respect_the_chain(model):
    """Every motion qd = G u keeps the chains closed: E G = 0 on the rows the reduction uses,
    and (independently of them) moving the configuration along a column of G changes the
    anchors' residual only to second order, while moving one dependent joint alone opens the
    chain to first order (simple model: a joint coupling; Digit-fidelity: six connects)."""
    r = _standing(model)
    red = Reduction(r, r.params.springs)
    red.update(r.d)
    assert r.eq.rows and len(red.dep)
    sl = slice(red.off, red.off + red.n)
    assert np.abs(red.E[:, sl] @ red.G).max() < 1e-9
    e0 = _chain_residual(r, r.d.qpos)
    eps = 1e-4
    for k in range(red.nr):
        v = np.zeros(r.m.nv)
        v[sl] = red.G[:, k] / max(1.0, np.abs(red.G[:, k]).max())
        q = r.d.qpos.copy()
        mujoco.mj_integratePos(r.m, q, v, eps)
        assert np.abs(_chain_residual(r, q) - e0).max() < 50 * eps**2, k
    v = np.zeros(r.m.nv)
    v[red.dep[0] + red.off] = 1.0
    q = r.d.qpos.copy()
    mujoco.mj_integratePos(r.m, q, v, eps)
    assert np.abs(_chain_residual(r, q) - e0).max() > 0.01 * eps
