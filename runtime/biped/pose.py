"""Standing pose: inverse kinematics that keeps every closed chain closed.

Damped Gauss-Newton on all of the robot's joints (ball joints through ``mj_integratePos``) with
the base held upright at the requested height. Residual rows: each sole flat on z = 0 at its
lateral place (6 per foot), every equality constraint (``equality.py``: a rod that comes apart
is an error, not a posture), every passive spring at its rest angle, and a weak pull toward the
seed posture (the model's ``qpos0`` with the map's ``nominal`` angles; the right leg's seed is
the mirror of the left's in the model's own sign convention, see ``robot._mirror``), which picks
the knee branch. Joint ranges are respected (the step is clamped into them). The base is lowered
from the seed's own height to the target in stages, so the solution stays on the seed's branch.
The soles' forward position follows the CoM during the iterations, so the CoM ends above the
middle of the feet; the robot is then placed with that middle at x = y = 0.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from runtime.errors import RuntimeFault

from .robot_data import SIDES, Robot


def _rot_err(R, Rd):
    M = Rd @ R.T
    return 0.5 * np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]])


def seed(r: Robot) -> np.ndarray:
    """qpos0 with the map's nominal angles; a leg joint that sits at (within 10% of) an end of
    its range at qpos0 (a straight knee at its stop) is seeded 25% into the range instead, so
    the IK bends it the way the range allows."""
    m = r.m
    q = m.qpos0.copy()
    legs = set(r.leg_dofs["left"].tolist()) | set(r.leg_dofs["right"].tolist())
    for j in range(m.njnt):
        if not m.jnt_limited[j] or int(m.jnt_type[j]) != mujoco.mjtJoint.mjJNT_HINGE:
            continue
        if int(m.jnt_dofadr[j]) not in legs:
            continue
        lo, hi = m.jnt_range[j]
        a = int(m.jnt_qposadr[j])
        span = hi - lo
        if q[a] - lo < 0.1 * span:
            q[a] = lo + 0.25 * span
        elif hi - q[a] < 0.1 * span:
            q[a] = hi - 0.25 * span
    for adr, v in r.nominal.items():
        q[adr] = v
    return q


def _limits(r: Robot):
    m = r.m
    out = []
    for j in range(m.njnt):
        if m.jnt_limited[j] and int(m.jnt_type[j]) in (
            mujoco.mjtJoint.mjJNT_HINGE,
            mujoco.mjtJoint.mjJNT_SLIDE,
        ):
            if m.jnt_bodyid[j] in r.bodies:
                out.append((int(m.jnt_qposadr[j]), *m.jnt_range[j]))
    return out


def solve(
    r: Robot,
    pelvis_z: float,
    width: float,
    q0=None,
    iters: int = 60,
    tol: float = 1e-9,
    center: bool = True,
):
    """One IK solve at a fixed pelvis height (base at x = y = 0); with ``center`` the soles'
    x target follows the CoM, so the CoM ends above their middle. Returns (qpos, residual)."""
    m, d = r.m, r.d
    nv = m.nv
    q = (seed(r) if q0 is None else q0).copy()
    qs = seed(r)
    qb = r.qbase
    q[qb : qb + 3] = [0.0, 0.0, pelvis_z]
    q[qb + 3 : qb + 7] = [1.0, 0.0, 0.0, 0.0]
    free = r.dofs[6:]
    hinge_q = []
    hinge_v = []
    for j in range(m.njnt):
        if int(m.jnt_type[j]) in (mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE):
            if m.jnt_dofadr[j] in set(free.tolist()):
                hinge_q.append(int(m.jnt_qposadr[j]))
                hinge_v.append(int(m.jnt_dofadr[j]))
    hinge_q, hinge_v = np.array(hinge_q), np.array(hinge_v)
    col = {v: i for i, v in enumerate(free)}
    hv = np.array([col[v] for v in hinge_v])
    spr_q = np.array([m.jnt_qposadr[np.nonzero(m.jnt_dofadr == s)[0][0]] for s in r.springs], int)
    spr_c = np.array([col[s] for s in r.springs], int)
    lim = _limits(r)
    neq = r.eq.rows
    Je, ee, de = np.zeros((neq, nv)), np.zeros(neq), np.zeros(neq)
    jp, jr = np.zeros((3, nv)), np.zeros((3, nv))
    res = math.inf
    for _ in range(iters):
        d.qpos[:] = q
        d.qvel[:] = 0.0
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        rows, errs = [], []
        x_c = d.subtree_com[r.root][0] - q[qb] if center else 0.0  # feet below the CoM
        for s in SIDES:
            f = r.feet[s]
            p, R = r.sole(s)
            target = np.array([x_c, width / 2 if s == "left" else -width / 2, 0.0])
            mujoco.mj_jac(m, d, jp, jr, p, f.body)
            rows += [jp[:, free], jr[:, free]]
            errs += [target - p, _rot_err(R, np.eye(3))]
        if neq:
            r.eq.evaluate(d, Je, ee, de)
            rows.append(Je[:, free])
            errs.append(-ee)
        if len(spr_q):
            Js = np.zeros((len(spr_q), len(free)))
            Js[np.arange(len(spr_q)), spr_c] = 1.0
            rows.append(Js)
            errs.append(m.qpos_spring[spr_q] - q[spr_q])
        J = np.vstack(rows)
        e = np.concatenate(errs)
        res = float(np.linalg.norm(e))
        if res < tol:
            break
        # task step (damped least squares), posture pull only in the task's null space
        JJt = J @ J.T + 1e-9 * np.eye(len(e))
        Jpinv = J.T @ np.linalg.inv(JJt)
        post = np.zeros(len(free))
        post[hv] = 0.5 * (qs[hinge_q] - q[hinge_q])
        dq = np.zeros(nv)
        dq[free] = Jpinv @ e + post - Jpinv @ (J @ post)
        mujoco.mj_integratePos(m, q, dq, 1.0)
        for adr, lo, hi in lim:
            q[adr] = min(max(q[adr], lo), hi)
    return q, res


def standing_pose(
    r: Robot, pelvis_z: float | None = None, width: float | None = None, stages: int = 6
) -> np.ndarray:
    """The standing qpos (also set into ``r.d`` with zero velocity, forward computed)."""
    m, d = r.m, r.d
    pelvis_z = r.params.pelvis_height if pelvis_z is None else pelvis_z
    width = r.params.step_width if width is None else width
    q0 = seed(r)
    d.qpos[:] = q0
    mujoco.mj_kinematics(m, d)
    z_seed = float(d.xpos[r.root][2] - min(r.sole_point(s)[2] for s in SIDES))
    q = q0
    for z in np.linspace(z_seed, pelvis_z, stages)[1:] if stages > 1 else [pelvis_z]:
        q, res = solve(r, float(z), width, q)
    q, res = solve(r, pelvis_z, width, q, iters=200)
    if res > 1e-6:
        raise RuntimeFault(
            "RT0106",
            f"no standing pose with the pelvis at {pelvis_z:.3f} m and the feet {width:.3f} m "
            f"apart (IK residual {res:.2e})",
            "set params.pelvis_height / params.step_width in the joint map",
        )
    d.qpos[:] = q
    mujoco.mj_kinematics(m, d)
    mid = 0.5 * (r.sole_point("left") + r.sole_point("right"))
    q[r.qbase] -= mid[0]  # the feet's middle (and the CoM above it) at x = y = 0
    q[r.qbase + 1] -= mid[1]
    d.qpos[:] = q
    d.qvel[:] = 0.0
    mujoco.mj_forward(m, d)
    return q


def max_pelvis_height(r: Robot) -> float:
    """Highest pelvis height with flat feet (the IK still converges), by stepping up."""
    width = r.params.step_width
    d = r.d
    q = seed(r)
    d.qpos[:] = q
    mujoco.mj_kinematics(r.m, d)
    z = float(d.xpos[r.root][2] - min(r.sole_point(s)[2] for s in SIDES))
    q, res = solve(r, z, width, q, iters=200, center=False)
    if res > 1e-6:
        raise RuntimeFault(
            "RT0106",
            "cannot place the feet flat below the hips from the model's qpos0",
            "set params.pelvis_height in the joint map",
        )
    best = z
    for _ in range(60):
        z1 = best * 1.01
        q1, res = solve(r, z1, width, q, iters=80, center=False)
        if res > 1e-6:
            break
        best, q = z1, q1
    return best
