"""A model's equality constraints as configuration-dependent rows ``J(q) qdd = -Jdot qd``.

Closed kinematic chains (Digit's achilles rod and toe rods are ``connect`` constraints, a
coupled tarsus is a ``joint`` constraint, a rigidly attached part is a ``weld``) must enter the
whole-body QP: dropping one lets the QP command motions the mechanism cannot make. Each
active constraint gives, at the current state, its residual ``e`` (k), Jacobian ``J`` (k x nv)
and velocity-product term ``Jdot qd`` (k). ``evaluate`` computes all three from the anchors
(``mj_jac`` / ``mj_jacDot``); ``per_tick`` is the per-tick path: the Jacobian and residual of
``connect`` and ``joint`` rows are MuJoCo's own (``efc_J`` / ``efc_pos`` of the equality rows,
which the tests check equal the anchors'), the drift from ``mj_jacDot`` on the anchors, or,
for the QP, from the anchors' ``Jdot qd`` in one generated kernel (``anchor_points``,
``anchor_drift``, ``bias.py``). Other
types (tendon, flex, distance) are refused with ``RT0104``: a constraint the runtime cannot
represent is never silently dropped.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from runtime.errors import RuntimeFault

_KIND = {
    int(mujoco.mjtEq.mjEQ_CONNECT): ("connect", 3),
    int(mujoco.mjtEq.mjEQ_WELD): ("weld", 6),
    int(mujoco.mjtEq.mjEQ_JOINT): ("joint", 1),
}
_SITE = int(mujoco.mjtObj.mjOBJ_SITE)


@dataclass(frozen=True)
class Equality:
    index: int  # row in m.eq_*
    kind: str  # "connect" | "weld" | "joint"
    name: str
    rows: int
    row0: int  # first row in the stacked constraint rows


def _quat_err(q1, q2):
    """Rotation vector (world frame) taking orientation q2 to q1 (small-angle form)."""
    dq = np.empty(4)
    mujoco.mju_mulQuat(dq, np.array([q2[0], -q2[1], -q2[2], -q2[3]]), q1)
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
        row = 0
        for e in range(m.neq):
            name = m.eq(e).name or f"#{e}"
            kind = int(m.eq_type[e])
            if kind not in _KIND:
                raise RuntimeFault(
                    "RT0104",
                    f"equality constraint '{name}' is of type "
                    f"{mujoco.mjtEq(kind).name.removeprefix('mjEQ_').lower()}, which the "
                    "whole-body controller cannot represent",
                    "closed chains must be connect, weld or joint constraints; a constraint is "
                    "never dropped silently",
                )
            if not m.eq_active0[e]:
                self.inactive.append(name)
                continue
            label, k = _KIND[kind]
            self.items.append(Equality(e, label, name, k, row))
            row += k
        self.rows = row
        self.has_weld = any(it.kind == "weld" for it in self.items)
        # anchors of connect/weld rows: (body, site or -1, offset in the body frame)
        self._anch = []
        for it in self.items:
            if it.kind == "joint":
                continue
            k = it.index
            for which in (1, 2):
                oid = int(m.eq_obj1id[k] if which == 1 else m.eq_obj2id[k])
                if int(m.eq_objtype[k]) == _SITE:
                    self._anch.append((it, which, int(m.site_bodyid[oid]), oid, np.zeros(3)))
                    continue
                data = m.eq_data[k]
                if it.kind == "connect":
                    off = data[0:3] if which == 1 else data[3:6]
                else:  # weld: data[0:3] the anchor on body2, data[3:6] its place on body1
                    off = data[3:6] if which == 1 else data[0:3]
                self._anch.append((it, which, oid, -1, np.array(off, float)))
        self._joints = []
        for it in self.items:
            if it.kind != "joint":
                continue
            k = it.index
            j1, j2 = int(m.eq_obj1id[k]), int(m.eq_obj2id[k])
            self._joints.append(
                (
                    it.row0,
                    int(m.jnt_qposadr[j1]),
                    int(m.jnt_dofadr[j1]),
                    int(m.jnt_qposadr[j2]) if j2 >= 0 else -1,
                    int(m.jnt_dofadr[j2]) if j2 >= 0 else -1,
                    np.array(m.eq_data[k, :5], float),
                )
            )
        self.has_joint_rows = bool(self._joints)
        # vectorised per-tick drift of the body-anchored connect rows
        fast = [
            (it, w, b, o) for it, w, b, site, o in self._anch if it.kind == "connect" and site < 0
        ]
        self._fast_ok = len(fast) == len(self._anch)
        if self._fast_ok and fast:
            self._fb = np.array([b for _, _, b, _ in fast], int)
            self._fo = np.array([o for _, _, _, o in fast], float)
            self._fbuf = np.zeros((len(fast), 3, m.nv))
            self._fjobs = [(self._fbuf[i], int(b)) for i, b in enumerate(self._fb)]
            self._fsign = np.zeros((self.rows, 3 * len(fast)))
            for i, (it, w, _, _) in enumerate(fast):
                for c in range(3):
                    self._fsign[it.row0 + c, 3 * i + c] = 1.0 if w == 1 else -1.0
        self._jdp = np.zeros((3, m.nv))
        self._jdr = np.zeros((3, m.nv))
        self._jp = np.zeros((3, m.nv))
        self._jr = np.zeros((3, m.nv))

    # ------------------------------------------------------------------ helpers
    def _point(self, d, body, site, off):
        if site >= 0:
            return d.site_xpos[site].copy()
        return d.xpos[body] + d.xmat[body].reshape(3, 3) @ off

    def _joint_rows(self, d, J, e, drift):
        m = self.m
        for row, qa1, da1, qa2, da2, a in self._joints:
            if J is not None:
                J[row] = 0.0
                J[row, da1] = 1.0
            q1 = d.qpos[qa1] - m.qpos0[qa1]
            if qa2 >= 0:
                x = d.qpos[qa2] - m.qpos0[qa2]
                xd = d.qvel[da2]
                poly = a[0] + x * (a[1] + x * (a[2] + x * (a[3] + x * a[4])))
                ddpoly = 2 * a[2] + x * (6 * a[3] + x * 12 * a[4])
                if J is not None:
                    J[row, da2] = -(a[1] + x * (2 * a[2] + x * (3 * a[3] + x * 4 * a[4])))
                drift[row] = -ddpoly * xd * xd
            else:
                poly = a[0]
                drift[row] = 0.0
            if e is not None:
                e[row] = q1 - poly

    # ------------------------------------------------------------------ evaluation
    def evaluate(self, d: mujoco.MjData, J: np.ndarray, e: np.ndarray, drift: np.ndarray):
        """Fill J (rows x nv), e (rows) and drift = Jdot qd (rows) from the anchors, at the
        state of ``d`` (kinematics and velocities computed: after ``mj_step1`` /
        ``mj_forward``)."""
        m = self.m
        J[:] = 0.0
        drift[:] = 0.0
        self._joint_rows(d, J, e, drift)
        quats = {}
        for it, which, body, site, off in self._anch:
            p = self._point(d, body, site, off)
            rot = it.kind == "weld"
            mujoco.mj_jac(m, d, self._jp, self._jr if rot else None, p, body)
            mujoco.mj_jacDot(m, d, self._jdp, self._jdr if rot else None, p, body)
            s = 1.0 if which == 1 else -1.0
            r = it.row0
            J[r : r + 3] += s * self._jp
            drift[r : r + 3] += s * (self._jdp @ d.qvel)
            if which == 1:  # anchors come in order: e = p1 - p2
                e[r : r + 3] = p
            else:
                e[r : r + 3] -= p
            if rot:
                J[r + 3 : r + 6] += s * self._jr
                drift[r + 3 : r + 6] += s * (self._jdr @ d.qvel)
                q = np.empty(4)
                if site >= 0:
                    mujoco.mju_mat2Quat(q, d.site_xmat[site])
                else:
                    q[:] = d.xquat[body]
                quats[(it.index, which)] = q
        for it in self.items:
            if it.kind == "weld":
                rel = np.empty(4)
                mujoco.mju_mulQuat(rel, quats[(it.index, 2)], m.eq_data[it.index, 6:10])
                e[it.row0 + 3 : it.row0 + 6] = _quat_err(quats[(it.index, 1)], rel)

    def anchor_points(self):
        """(bodies, offsets, signs) of the body-anchored connect anchors, with ``drift = signs
        @ [Jdot qd of each anchor (linear)] + the joint rows' drift`` (``anchor_drift``), or
        None when some anchor is a site or a weld (then ``drift_only``)."""
        if not self._fast_ok:
            return None
        if not self._anch:
            return [], np.zeros((0, 3)), np.zeros((self.rows, 0))
        return self._fb.tolist(), self._fo, self._fsign

    def anchor_drift(self, d: mujoco.MjData, rows: np.ndarray, drift: np.ndarray) -> None:
        """drift = ``rows`` (the anchors' part, ``signs @ lin``) + the joint rows' drift."""
        drift[:] = rows
        if self._joints:
            self._joint_rows(d, None, None, drift)

    def drift_only(self, d: mujoco.MjData, drift: np.ndarray) -> None:
        """drift = Jdot qd (the per-tick path; no Jacobians built)."""
        m = self.m
        drift[:] = 0.0
        self._joint_rows(d, None, None, drift)
        if self._fast_ok:
            if not self._anch:
                return
            b = self._fb
            pts = d.xpos[b] + np.einsum("kij,kj->ki", d.xmat[b].reshape(-1, 3, 3), self._fo)
            for (rows, body), p in zip(self._fjobs, pts, strict=True):
                mujoco.mj_jacDot(m, d, rows, None, p, body)
            drift += self._fsign @ (self._fbuf.reshape(-1, m.nv) @ d.qvel)
            return
        for it, which, body, site, off in self._anch:
            p = self._point(d, body, site, off)
            rot = it.kind == "weld"
            mujoco.mj_jacDot(m, d, self._jdp, self._jdr if rot else None, p, body)
            s = 1.0 if which == 1 else -1.0
            drift[it.row0 : it.row0 + 3] += s * (self._jdp @ d.qvel)
            if rot:
                drift[it.row0 + 3 : it.row0 + 6] += s * (self._jdr @ d.qvel)

    def per_tick(self, d: mujoco.MjData, J: np.ndarray, e: np.ndarray, drift) -> None:
        """The per-tick path: MuJoCo's equality rows of ``efc_J`` / ``efc_pos`` (computed by
        ``mj_step1``) when they are all there and dense, else ``evaluate``. ``drift=None``:
        the caller has its own drift (only J and e are filled)."""
        m = self.m
        if self.has_weld or d.ne != self.rows or mujoco.mj_isSparse(m):
            self.evaluate(d, J, e, np.zeros(self.rows) if drift is None else drift)
            return
        nv = m.nv
        J[:] = d.efc_J[: self.rows * nv].reshape(self.rows, nv)
        e[:] = d.efc_pos[: self.rows]
        if drift is not None:
            self.drift_only(d, drift)
