"""A model's equality constraints as configuration-dependent rows ``J(q) qdd = -Jdot qd``.

Closed kinematic chains (Digit's achilles rod and toe rods are ``connect`` constraints, a
coupled tarsus is a ``joint`` constraint, a rigidly attached part is a ``weld``) must enter the
whole-body QP: dropping one lets the QP command motions the mechanism cannot make. Each
active constraint gives, at the current state, its residual ``e`` (k), Jacobian ``J`` (k x nv)
and velocity-product term ``Jdot qd`` (k), from the anchors (``mj_jac`` / ``mj_jacDot``), so
that the drift is known exactly. MuJoCo's own rows (``efc_J`` of the equality rows) span the
same space; the tests compare the two. Other types (tendon, flex, distance) are refused with
``R0104``: a constraint the runtime cannot represent is never silently dropped.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from runtime.errors import RuntimeFault

_ROWS = {mujoco.mjtEq.mjEQ_CONNECT: 3, mujoco.mjtEq.mjEQ_WELD: 6, mujoco.mjtEq.mjEQ_JOINT: 1}


@dataclass(frozen=True)
class Equality:
    index: int  # row in m.eq_*
    kind: str  # "connect" | "weld" | "joint"
    name: str
    rows: int


def _quat_err(q1, q2):
    """Rotation vector of q2^-1 q1 (small-angle: 2 * vector part), world frame via q2."""
    dq = np.empty(4)
    qc = np.array([q2[0], -q2[1], -q2[2], -q2[3]])
    mujoco.mju_mulQuat(dq, qc, q1)
    if dq[0] < 0:
        dq = -dq
    R2 = np.empty(9)
    mujoco.mju_quat2Mat(R2, q2)
    return R2.reshape(3, 3) @ (2.0 * dq[1:])


class Equalities:
    """The active equality constraints of a model, evaluated on an MjData."""

    def __init__(self, m: mujoco.MjModel):
        self.m = m
        self.items: list[Equality] = []
        self.inactive: list[str] = []
        for e in range(m.neq):
            name = m.eq(e).name or f"#{e}"
            kind = int(m.eq_type[e])
            if kind not in _ROWS:
                raise RuntimeFault(
                    "R0104",
                    f"equality constraint '{name}' is of type "
                    f"{mujoco.mjtEq(kind).name.removeprefix('mjEQ_').lower()}, which the "
                    "whole-body controller cannot represent",
                    "closed chains must be connect, weld or joint constraints; a constraint is "
                    "never dropped silently",
                )
            if not m.eq_active0[e]:
                self.inactive.append(name)
                continue
            label = {3: "connect", 6: "weld", 1: "joint"}[_ROWS[kind]]
            self.items.append(Equality(e, label, name, _ROWS[kind]))
        self.rows = sum(it.rows for it in self.items)
        self._jp = np.zeros((3, m.nv))
        self._jr = np.zeros((3, m.nv))
        self._jp2 = np.zeros((3, m.nv))
        self._jr2 = np.zeros((3, m.nv))

    def _anchor(self, d, e, which):
        """(body, world point, world quat) of one side of a connect/weld."""
        m = self.m
        oid = int(m.eq_obj1id[e] if which == 1 else m.eq_obj2id[e])
        if m.eq_objtype[e] == mujoco.mjtObj.mjOBJ_SITE:
            b = int(m.site_bodyid[oid])
            q = np.empty(4)
            mujoco.mju_mat2Quat(q, d.site_xmat[oid])
            return b, d.site_xpos[oid].copy(), q
        b = oid
        data = m.eq_data[e]
        if m.eq_type[e] == mujoco.mjtEq.mjEQ_CONNECT:
            off = data[0:3] if which == 1 else data[3:6]
        else:  # weld: data[0:3] anchor on body2, data[3:6] its relative position on body1
            off = data[3:6] if which == 1 else data[0:3]
        p = d.xpos[b] + d.xmat[b].reshape(3, 3) @ off
        return b, p, d.xquat[b].copy()

    def _point(self, d, b, p, jp, jr, rot=False):
        mujoco.mj_jac(self.m, d, jp, jr if rot else None, p, b)
        jdp = np.zeros((3, self.m.nv))
        jdr = np.zeros((3, self.m.nv))
        mujoco.mj_jacDot(self.m, d, jdp, jdr if rot else None, p, b)
        return jdp @ d.qvel, (jdr @ d.qvel if rot else None)

    def evaluate(self, d: mujoco.MjData, J: np.ndarray, e: np.ndarray, drift: np.ndarray):
        """Fill J (rows x nv), e (rows) and drift = Jdot qd (rows) at the state of ``d``
        (kinematics and velocities computed, e.g. after ``mj_step1`` or ``mj_forward``)."""
        m = self.m
        r = 0
        J[:] = 0.0
        for it in self.items:
            k = it.index
            if it.kind == "joint":
                j1, j2 = int(m.eq_obj1id[k]), int(m.eq_obj2id[k])
                a = m.eq_data[k, :5]
                q1 = d.qpos[m.jnt_qposadr[j1]] - m.qpos0[m.jnt_qposadr[j1]]
                J[r, m.jnt_dofadr[j1]] = 1.0
                if j2 >= 0:
                    x = d.qpos[m.jnt_qposadr[j2]] - m.qpos0[m.jnt_qposadr[j2]]
                    xd = d.qvel[m.jnt_dofadr[j2]]
                    poly = a[0] + x * (a[1] + x * (a[2] + x * (a[3] + x * a[4])))
                    dpoly = a[1] + x * (2 * a[2] + x * (3 * a[3] + x * 4 * a[4]))
                    ddpoly = 2 * a[2] + x * (6 * a[3] + x * 12 * a[4])
                    J[r, m.jnt_dofadr[j2]] -= dpoly
                    drift[r] = -ddpoly * xd * xd
                else:
                    poly = a[0]
                    drift[r] = 0.0
                e[r] = q1 - poly
                r += 1
                continue
            b1, p1, q1 = self._anchor(d, k, 1)
            b2, p2, q2 = self._anchor(d, k, 2)
            rot = it.kind == "weld"
            a1, w1 = self._point(d, b1, p1, self._jp, self._jr, rot)
            a2, w2 = self._point(d, b2, p2, self._jp2, self._jr2, rot)
            J[r : r + 3] = self._jp - self._jp2
            e[r : r + 3] = p1 - p2
            drift[r : r + 3] = a1 - a2
            if rot:
                J[r + 3 : r + 6] = self._jr - self._jr2
                rel = np.empty(4)
                mujoco.mju_mulQuat(rel, q2, m.eq_data[k, 6:10])  # body2 frame moved by relpose
                e[r + 3 : r + 6] = _quat_err(q1, rel)
                drift[r + 3 : r + 6] = w1 - w2
            r += it.rows
