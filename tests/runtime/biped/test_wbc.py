import mujoco
import numpy as np
import pytest

from runtime.biped.robot import load_default, standing_pose
from runtime.biped.wbc import WBC, _skew


@pytest.fixture()
def robot():
    r = load_default()
    standing_pose(r, 1.04, foot_y=0.11)
    # settle onto the contacts
    for _ in range(5):
        mujoco.mj_step(r.m, r.d)
    mujoco.mj_forward(r.m, r.d)
    return r


def _tasks(w, a_com):
    J = w.com_jac()
    return [(J, np.zeros(3), a_com, 10.0)]


def test_double_support_qp_is_physically_consistent(robot):
    r = robot
    w = WBC(r)
    a_com = np.array([0.5, 0.0, 0.0])
    post = (np.array([r.dadr["left_shoulder_pitch"]]), np.zeros(1), np.array([1e-3]))
    tau, x = w.solve("double", _tasks(w, a_com), post)
    assert x is not None
    qp = w.qps["double"]
    qdd, beta, lam = x[qp.iq], x[qp.ib], x[qp.il]
    assert np.all(np.abs(tau) <= r.tau_max + 1e-6)
    assert np.all(beta >= -1e-7)
    # independent dynamics residual: M qdd (mj_mulM) + bias - B tau - sum J_c^T f - E^T lam
    Mq = np.zeros(r.nv)
    mujoco.mj_mulM(r.m, r.d, Mq, qdd)
    gen = r.B @ tau + r.eq_rows.T @ lam
    jacp = np.zeros((3, r.nv))
    k = 0
    forces = []
    for s in ("left", "right"):
        b = r.foot[s]
        R = r.d.xmat[b].reshape(3, 3)
        for c in r.sole_corners[s]:
            pc = r.d.xpos[b] + R @ c
            mujoco.mj_jac(r.m, r.d, jacp, None, pc, b)
            f = qp.G @ beta[4 * k : 4 * k + 4]
            forces.append(f)
            gen += jacp.T @ f
            k += 1
    res = Mq + r.d.qfrc_bias - r.d.qfrc_passive - gen
    assert np.abs(res).max() < 1e-4 * (1 + np.abs(gen).max())
    # friction pyramid (mu = 0.7) and total vertical force ~ weight + m * a_z
    F = np.sum(forces, axis=0)
    for f in forces:
        assert abs(f[0]) <= 0.7 * f[2] + 1e-6 and abs(f[1]) <= 0.7 * f[2] + 1e-6
    assert F[2] == pytest.approx(r.mass * 9.81, rel=0.02)
    assert F[0] == pytest.approx(r.mass * 0.5, rel=0.05)
    # the requested CoM acceleration is achieved by the QP ...
    assert w.com_jac() @ qdd == pytest.approx(a_com, abs=0.02)
    # ... and in MuJoCo: 0.1 s of closed loop at 500 Hz changes the CoM velocity by ~0.05 m/s
    mujoco.mj_subtreeVel(r.m, r.d)
    v0 = r.d.subtree_linvel[r.root][0]
    for _ in range(50):
        tau, _ = w.solve("double", _tasks(w, a_com), post)
        r.d.ctrl[:] = tau
        mujoco.mj_step(r.m, r.d)
        mujoco.mj_step(r.m, r.d)
        mujoco.mj_forward(r.m, r.d)
    mujoco.mj_subtreeVel(r.m, r.d)
    assert r.d.subtree_linvel[r.root][0] - v0 == pytest.approx(0.05, abs=0.015)


def test_sparsity_pattern_is_fixed_across_updates(robot):
    r = robot
    w = WBC(r)
    post = (np.array([r.dadr["left_knee"]]), np.zeros(1), np.array([1e-3]))
    w.solve("left", _tasks(w, np.zeros(3)), post)
    qp = w.qps["left"]
    nnz_a = int(qp.A_mask_T.sum())
    solver = qp.solver
    r.d.qpos[7:] += 0.02
    mujoco.mj_forward(r.m, r.d)
    tau, x = w.solve("left", _tasks(w, np.array([0.1, 0.0, 0.0])), post)
    assert qp.solver is solver and int(qp.A_mask_T.sum()) == nnz_a
    assert x is not None
    # single support: only the left foot carries load
    assert len(x) == r.nv + r.nu + 16 + r.eq_rows.shape[0]


def test_skew():
    a, b = np.array([1.0, 2.0, 3.0]), np.array([-0.5, 0.2, 0.9])
    assert np.allclose(_skew(a) @ b, np.cross(a, b))
