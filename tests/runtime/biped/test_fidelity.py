"""The Digit-fidelity model and what it demands of the runtime: closed chains as QP rows,
springs held rigid, joint-space torque bounds behind gears, feet as sites, mirrored legs.

Oracles: MuJoCo's own constraint rows (efc_J / efc_pos), finite differences, the full QP
formulation (wbc_full: qdd, tau, corner pyramids and chain forces as variables), MuJoCo's
applied actuator forces, and the simulator's state in closed loop."""

import mujoco
import numpy as np
import pytest

from runtime.biped import fidelity as F
from runtime.biped import plan as P
from runtime.biped.pose import standing_pose
from runtime.biped.robot import FIDELITY_MODEL, load
from runtime.biped.walker import Walker
from runtime.biped.wbc import KD_EQ, KP_EQ, WBC, Tasks
from runtime.biped.wbc_full import FullWBC


def test_generated_model_is_current_and_digit_like():
    assert F.MODEL_PATH.read_text() == F.build_xml()
    m = mujoco.MjModel.from_xml_path(str(FIDELITY_MODEL))
    assert (m.nq, m.nv, m.nu, m.neq) == (61, 54, 20, 6)
    assert 47.0 <= m.body_subtreemass[1] <= 49.0
    assert all(m.eq_type[e] == mujoco.mjtEq.mjEQ_CONNECT for e in range(m.neq))
    assert not any(m.sensor_type[i] == mujoco.mjtSensor.mjSENS_TOUCH for i in range(m.nsensor))
    gears = {m.actuator(a).name: m.actuator_gear[a, 0] for a in range(m.nu)}
    assert (
        gears["left-hip-pitch"] == 16 and gears["left-hip-roll"] == 80 and gears["left-toe-A"] == 50
    )
    assert m.actuator_ctrlrange[m.actuator("left-knee").id, 1] == pytest.approx(12.5)
    stiff = {m.joint(j).name: m.jnt_stiffness[j] for j in range(m.njnt) if m.jnt_stiffness[j] > 0}
    assert set(stiff) == {f"{s}-{k}" for s in ("left", "right") for k in ("shin", "heel-spring")}


@pytest.fixture(scope="module")
def robot():
    r = load(FIDELITY_MODEL)
    standing_pose(r)
    return r


def test_loader_on_agility_names_without_a_map(robot):
    r = robot
    assert {f.name for f in r.feet.values()} == {"left-foot", "right-foot"}
    assert all(f.touch_adr is None for f in r.feet.values())  # contact from contact forces
    assert r.joints["left_hip_roll"] == mujoco.mj_name2id(
        r.m, mujoco.mjtObj.mjOBJ_JOINT, "left-hip-roll"
    )
    assert len(r.springs) == 4 and r.eq.rows == 18
    assert r.tau_hi[0] == pytest.approx(80 * 1.4)  # joint torque = gear x motor ctrlrange
    unused = " ".join(r.warnings)
    assert "'imu-gyro'" in unused and "'left-knee-pos'" in unused
    assert r.param_source["pelvis_height"] == "model"
    # the right leg mirrors the left with every hinge sign flipped
    assert r.mirror and all(sign == -1.0 for _, sign in r.mirror.values())


def test_standing_pose_closes_every_chain_and_mirrors_the_legs(robot):
    r = robot
    m, d = r.m, r.d
    ne = r.eq.rows
    J, e, dr = np.zeros((ne, m.nv)), np.zeros(ne), np.zeros(ne)
    r.eq.evaluate(d, J, e, dr)
    assert np.abs(e).max() < 1e-7
    for dof in r.springs:
        j = int(np.nonzero(m.jnt_dofadr == dof)[0][0])
        assert abs(d.qpos[m.jnt_qposadr[j]] - m.qpos_spring[m.jnt_qposadr[j]]) < 1e-7
    inv = {int(m.jnt_dofadr[j]): j for j in range(m.njnt)}
    for ldof, (rdof, sign) in r.mirror.items():
        ql, qr = d.qpos[m.jnt_qposadr[inv[ldof]]], d.qpos[m.jnt_qposadr[inv[rdof]]]
        assert qr == pytest.approx(sign * ql, abs=1e-6)
    for s in ("left", "right"):
        p, R = r.sole(s)
        assert abs(p[2]) < 1e-7 and np.allclose(R, np.eye(3), atol=1e-6)
    com = r.com()
    mid = 0.5 * (r.sole_point("left") + r.sole_point("right"))
    assert com[:2] == pytest.approx(mid[:2], abs=1e-6)


def test_equality_rows_are_mujocos_and_the_drift_is_exact(robot):
    r = robot
    m = r.m
    d = mujoco.MjData(m)
    d.qpos[:] = r.d.qpos
    d.qpos[r.m.jnt_qposadr[r.joints["left_knee"]]] += 0.1
    d.qvel[:] = np.random.default_rng(0).normal(0, 0.5, m.nv)
    mujoco.mj_forward(m, d)
    ne = r.eq.rows
    J, e, dr = np.zeros((ne, m.nv)), np.zeros(ne), np.zeros(ne)
    r.eq.evaluate(d, J, e, dr)
    assert np.abs(J - d.efc_J[: ne * m.nv].reshape(ne, m.nv)).max() < 1e-12
    assert np.abs(e - d.efc_pos[:ne]).max() < 1e-12 and np.abs(e).max() > 1e-4
    eps = 1e-6
    d2 = mujoco.MjData(m)
    d2.qpos[:] = d.qpos
    mujoco.mj_integratePos(m, d2.qpos, d.qvel, eps)
    mujoco.mj_forward(m, d2)
    J2 = np.zeros_like(J)
    r.eq.evaluate(d2, J2, np.zeros(ne), np.zeros(ne))
    assert np.abs((J2 - J) / eps @ d.qvel - dr).max() < 1e-4 * (1 + np.abs(dr).max())


def _capture(w, until):
    cap = {}
    solve = w.ctl.wbc.solve

    def spy(mode, tasks, post):
        cap["args"] = (
            mode,
            Tasks.of(
                w.model.nv,
                [(tasks.J[: tasks.k], tasks.jd[: tasks.k], tasks.a[: tasks.k], tasks.w[: tasks.k])],
            ),
            post,
        )
        return solve(mode, tasks, post)

    w.ctl.wbc.solve = spy
    while w.data.time < until:
        w.tick()
    w.ctl.wbc.solve = solve
    return cap["args"]


def _mujoco_chain_rows(m, d, scratch, eps=1e-5):
    """MuJoCo's own equality rows at the state of d: Jacobian and residual from efc_J /
    efc_pos (every equality row the model has, whatever the runtime loaded), and the drift
    Jdot qd by a central difference of efc_J along qd."""
    assert not mujoco.mj_isSparse(m)
    ne, nv = d.ne, m.nv

    def rows(h):
        scratch.qpos[:], scratch.qvel[:] = d.qpos, d.qvel
        mujoco.mj_integratePos(m, scratch.qpos, d.qvel, h)
        mujoco.mj_forward(m, scratch)
        assert scratch.ne == ne
        return scratch.efc_J[: ne * nv].reshape(ne, nv).copy(), scratch.efc_pos[:ne].copy()

    J, e = rows(0.0)
    Jp, Jm = rows(eps)[0], rows(-eps)[0]
    return J, e, (Jp - Jm) / (2 * eps) @ d.qvel


def _spring_dofs(m):
    """Dofs of passive springs, from the model alone: stiff hinges no actuator drives."""
    driven = {int(m.jnt_dofadr[m.actuator_trnid[a, 0]]) for a in range(m.nu)}
    dofs = [int(m.jnt_dofadr[j]) for j in range(m.njnt) if m.jnt_stiffness[j] > 0]
    return np.array([x for x in dofs if x not in driven], int)


@pytest.fixture(scope="module")
def walked():
    """2.5 s on the Digit-fidelity model: stand, shift, three steps, the QP's prediction
    checked each tick against MuJoCo's chain rows and the model's spring joints, and the QP's
    chain drift against MuJoCo's (central difference)."""
    w = Walker(FIDELITY_MODEL)
    for st in P.straight(4, 0.3, w.robot.params.step_width, 0.4).steps:
        w.append(st)
    r, m, d, wbc = w.robot, w.model, w.data, w.ctl.wbc
    chain_res, spring_acc, z, drift_err, drift = [], [], [], [], []
    z0 = w.state.com[2]
    solve = wbc.solve
    sl = slice(r.dofs[0], r.dofs[-1] + 1)
    springs = _spring_dofs(m)
    assert len(springs) == 4 and m.neq == 6
    scratch = mujoco.MjData(m)

    def checked(mode, tasks, post):
        out = solve(mode, tasks, post)
        qdd = np.zeros(m.nv)
        qdd[sl] = wbc.predicted(out[1])[0]
        # every equality row MuJoCo has, at the acceleration level with the QP's Baumgarte
        # feedback, in the QP's own prediction
        J, e, dr = _mujoco_chain_rows(m, d, scratch)
        assert len(e) == 18
        # the QP's own Jdot qd of the chain rows (a QP without them has none: MuJoCo's)
        own = wbc._drift if wbc._drift.shape == dr.shape else dr
        chain_res.append(np.abs(J @ qdd + own + KP_EQ * e + KD_EQ * (J @ d.qvel)).max())
        drift_err.append(np.abs(own - dr).max())
        drift.append(np.abs(dr).max())
        spring_acc.append(np.abs(qdd[springs]).max())
        return out

    wbc.solve = checked
    while d.time < 2.5 and not w.fallen:
        w.tick()
        z.append(w.state.com[2] - z0)
    w.drift = np.array(drift_err), np.array(drift)
    return w, np.array(chain_res), np.array(spring_acc), np.array(z)


def test_closed_chains_are_rows_of_the_qp(walked):
    """Fails when the chains are dropped: the QP then commands motions the rods forbid (its
    prediction violates the rows) and the robot collapses in the first second."""
    w, chain_res, _, z = walked
    assert chain_res.max() < 1e-6
    assert not w.fallen and len(w.touchdowns) == 3
    assert np.abs(z).max() < 0.01


def test_chain_drift_is_mujocos(walked):
    """The QP's chain drift Edot qd (the anchors' Jdot qd from the generated kernel, bias.py)
    equals MuJoCo's own (a central difference of efc_J along qd) at every tick of the walk."""
    w, *_ = walked
    err, size = w.drift
    assert err.max() < 1e-6 * (1 + size.max()) and size.max() > 0.5


def test_springs_are_held_rigid_in_the_qp(walked):
    """Fails when the springs are treated as the plain passive joints the MJCF has (the QP then
    leans on their deflection: the CoM sinks and the robot falls within 1.3 s)."""
    w, _, spring_acc, z = walked
    assert spring_acc.max() < 1e-9
    m, d = w.model, w.data
    adr = [m.jnt_qposadr[np.nonzero(m.jnt_dofadr == s)[0][0]] for s in _spring_dofs(m)]
    defl = np.abs(d.qpos[adr] - m.qpos_spring[adr])
    assert 1e-4 < defl.max() < 0.05  # they do deflect, under load, a little
    assert not w.fallen and z.min() > -0.01
    for td in w.touchdowns:
        assert np.linalg.norm(td.pos[:2] - td.planned[:2]) < 0.03


def test_torque_bounds_are_gear_times_ctrlrange_and_commands_are_motor_units(robot):
    """Ask for an impossible CoM acceleration: some joint torque reaches gear x ctrlrange
    exactly, no command leaves ctrlrange, and MuJoCo applies the QP's torques unclamped.
    A mis-scaled bound (ctrlrange alone, or gear x gear x ctrlrange) fails one of the three."""
    r = load(FIDELITY_MODEL)
    standing_pose(r)
    m, d = r.m, r.d
    w = WBC(r)
    tasks = Tasks.of(m.nv, [(r.com_jac(), np.zeros(3), np.array([0.0, 0.0, 40.0]), 100.0)])
    post = (np.sort(r.act_dof), np.zeros(r.nu), np.full(r.nu, 1e-3))
    ctrl, tau = w.solve("double", tasks, post)
    lim = np.abs(m.actuator_gear[:, 0]) * np.abs(m.actuator_ctrlrange).min(axis=1)
    assert np.max(np.abs(tau) / lim) == pytest.approx(1.0, abs=1e-4)
    assert np.all(np.abs(ctrl) <= np.abs(m.actuator_ctrlrange[:, 1]) * (1 + 1e-6))
    d.ctrl[:] = ctrl
    mujoco.mj_forward(m, d)
    assert d.qfrc_actuator[r.act_dof] == pytest.approx(tau, abs=1e-6 * lim.max())


def test_torque_qp_equals_the_full_formulation():
    """The production QP (torques only: accelerations, contact wrenches and chain forces
    eliminated) and the full QP with all of them as variables give the same torques."""
    w = Walker(FIDELITY_MODEL)
    for st in P.straight(4, 0.3, w.robot.params.step_width, 0.4).steps:
        w.append(st)
    steps = []
    for t in (0.5, 1.2, 1.45, 1.7):
        mode, tasks, post = _capture(w, t)
        _, a = WBC(w.robot, fast=False).solve(mode, tasks, post)
        if t in (0.5, 1.45):
            _, b = FullWBC(w.robot).solve(mode, tasks, post)
            assert np.abs(a - b).max() < 0.2 + 2e-3 * np.abs(a).max(), mode
        # the production path (unconstrained or certified working set, else Clarabel):
        # feasible and at least as good as Clarabel's answer (the objective is nearly flat
        # along the feet's internal forces in double support, so torques may differ there)
        fast = WBC(w.robot)
        _, c = fast.solve(mode, tasks, post)
        qp = fast.qps[mode]
        fc, fa = (0.5 * x @ qp.P @ x + qp.q @ x for x in (c, a))
        assert np.all(qp.A @ c <= qp.b + 1e-7 * (1 + np.abs(qp.b)))
        assert fc <= fa + 1e-7 * (1 + abs(fa)), mode
        steps.append(qp.steps)
    assert max(steps) > 0  # some of these states have binding rows
