"""Whole-body control as a QP solved with Clarabel.

Decision variables x = [qdd (nv), tau (nu), beta (16 per stance foot), lam (neq)].

Equalities (zero cone)
  M qdd - B tau - sum_i J_i^T G_i beta_i - E^T lam = -(c - passive)     floating-base dynamics
  J_foot qdd = -Jdot_foot qd - k v_foot                                  each stance foot (6 rows)
  E qdd = -kp e - kd edot                                                 tarsus-knee couplings
Inequalities (nonnegative cone)
  beta >= 0   (4 sole corners x 4 edges of a linearised friction pyramid, mu_qp)
  -tau_max <= tau <= tau_max
Cost: sum_k w_k |J_k qdd + Jdot_k qd - a_k|^2 + reg (tasks: CoM, torso orientation, swing foot,
joint posture).

One solver per contact mode ('double', 'left', 'right'); each keeps a FIXED sparsity pattern built
once (dense blocks with explicit zeros), and only the value arrays are updated each tick.
"""

from __future__ import annotations

import time

import clarabel
import mujoco
import numpy as np
import scipy.sparse as sp

TOL = {"gap": 1e-6, "feas": 1e-6, "equilibrate": False}
MODES = {"double": ("left", "right"), "left": ("left",), "right": ("right",)}


def _skew(v):
    return np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


class _ModeQP:
    def __init__(self, r, feet, mu):
        self.r = r
        self.feet = feet
        nv, nu, neq = r.nv, r.nu, r.eq_rows.shape[0]
        self.nv, self.nu, self.neq = nv, nu, neq
        self.nb = 16 * len(feet)
        self.n = nv + nu + self.nb + neq
        self.iq = slice(0, nv)
        self.it = slice(nv, nv + nu)
        self.ib = slice(nv + nu, nv + nu + self.nb)
        self.il = slice(nv + nu + self.nb, self.n)
        self.neq_rows = nv + 6 * len(feet) + neq
        self.nin = self.nb + 2 * nu
        self.m_rows = self.neq_rows + self.nin
        # pyramid basis (world frame, flat ground normal +z)
        G = []
        for t in ([1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0]):
            g = np.array([0.0, 0.0, 1.0]) + mu * np.array(t, float)
            G.append(g / np.linalg.norm(g))
        self.G = np.array(G).T  # 3x4
        # masks for the fixed pattern
        A = np.zeros((self.m_rows, self.n), bool)
        A[0:nv, self.iq] = True
        A[0:nv, self.it] = r.B != 0
        A[0:nv, self.ib] = True
        if neq:
            A[0:nv, self.il] = r.eq_rows.T != 0
        row = nv
        for _ in feet:
            A[row : row + 6, self.iq] = True
            row += 6
        if neq:
            A[row : row + neq, self.iq] = r.eq_rows != 0
            row += neq
        A[row : row + self.nb, self.ib] = np.eye(self.nb, dtype=bool)
        row += self.nb
        A[row : row + nu, self.it] = np.eye(nu, dtype=bool)
        A[row + nu : row + 2 * nu, self.it] = np.eye(nu, dtype=bool)
        self.A_mask_T = A.T.copy()
        Pm = np.zeros((self.n, self.n), bool)
        Pm[self.iq, self.iq] = np.triu(np.ones((nv, nv), bool))
        Pm[np.arange(self.n), np.arange(self.n)] = True
        self.P_mask_T = Pm.T.copy()
        self.A = np.zeros((self.m_rows, self.n))
        self.P = np.zeros((self.n, self.n))
        self.b = np.zeros(self.m_rows)
        self.q = np.zeros(self.n)
        # constant parts
        row = self.neq_rows
        self.A[row : row + self.nb, self.ib] = -np.eye(self.nb)
        row += self.nb
        self.A[row : row + nu, self.it] = np.eye(nu)
        self.A[row + nu : row + 2 * nu, self.it] = -np.eye(nu)
        self.b[row : row + nu] = r.tau_max
        self.b[row + nu : row + 2 * nu] = r.tau_max
        self.A[0:nv, self.it] = -r.B
        if neq:
            self.A[0:nv, self.il] = -r.eq_rows.T
            self.A[nv + 6 * len(feet) : nv + 6 * len(feet) + neq, self.iq] = r.eq_rows
        # constant regularisation of tau, beta, lam (the qdd block is rewritten each tick)
        self.diag_q = np.arange(nv)
        for sl, w in ((self.it, 1e-5), (self.ib, 1e-7), (self.il, 1e-8)):
            idx = np.arange(sl.start, sl.stop)
            self.P[idx, idx] = w
        self.cones = [clarabel.ZeroConeT(self.neq_rows), clarabel.NonnegativeConeT(self.nin)]
        s = clarabel.DefaultSettings()
        s.verbose = False
        s.presolve_enable = False
        s.max_iter = 60
        s.tol_gap_abs = TOL["gap"]
        s.tol_gap_rel = TOL["gap"]
        s.tol_feas = TOL["feas"]
        s.equilibrate_enable = TOL["equilibrate"]
        self.settings = s
        self.solver = None
        self._rows_A = None

    def _csc(self, dense, mask_T, shape):
        # CSC with the full mask pattern (explicit zeros kept)
        rows_per_col = [np.nonzero(mask_T[c])[0] for c in range(shape[1])]
        indptr = np.zeros(shape[1] + 1, np.int64)
        indptr[1:] = np.cumsum([len(x) for x in rows_per_col])
        indices = np.concatenate(rows_per_col).astype(np.int64)
        data = dense.T[mask_T]
        return sp.csc_matrix((data, indices, indptr), shape=shape)

    def solve(self):
        Pd = self.P.T[self.P_mask_T]
        Ad = self.A.T[self.A_mask_T]
        if self.solver is None:
            P = self._csc(self.P, self.P_mask_T, (self.n, self.n))
            A = self._csc(self.A, self.A_mask_T, (self.m_rows, self.n))
            self.solver = clarabel.DefaultSolver(P, self.q, A, self.b, self.cones, self.settings)
        else:
            self.solver.update(P=Pd, q=self.q, A=Ad, b=self.b)
        return self.solver.solve()


class WBC:
    """Whole-body QP controller. Call ``solve(mode, tasks)`` after ``mj_step1``-level kinematics."""

    def __init__(self, r, mu=0.7, ctrl_dt=0.002):
        self.r = r
        self.qps = {k: _ModeQP(r, feet, mu) for k, feet in MODES.items()}
        nv = r.nv
        self.M = np.zeros((nv, nv))
        self.jacp = np.zeros((3, nv))
        self.jacr = np.zeros((3, nv))
        self.jdp = np.zeros((3, nv))
        self.jdr = np.zeros((3, nv))
        self.Jcom = np.zeros((3, nv))
        self.solve_times = []
        self.fail = 0
        self.last_tau = np.zeros(r.nu)

    # --- kinematic helpers -------------------------------------------------------------
    def body_jac(self, body, point):
        m, d = self.r.m, self.r.d
        J = np.empty((6, m.nv))
        Jd = np.empty((6, m.nv))
        mujoco.mj_jac(m, d, J[:3], J[3:], point, body)
        mujoco.mj_jacDot(m, d, Jd[:3], Jd[3:], point, body)
        return J, Jd @ d.qvel

    def com_jac(self):
        mujoco.mj_jacSubtreeCom(self.r.m, self.r.d, self.Jcom, self.r.root)
        return self.Jcom.copy()

    def sole_point(self, side):
        d = self.r.d
        b = self.r.foot[side]
        return d.xpos[b] + d.xmat[b].reshape(3, 3) @ self.r.sole_center[side]

    # --- the QP ------------------------------------------------------------------------
    def solve(self, mode, tasks, posture):
        """tasks: list of (J (k x nv), Jdot_qd (k), a_des (k), weight (k or scalar)).
        posture: (dofs, a_des, weights) joint-space acceleration targets."""
        r = self.r
        m, d = r.m, r.d
        qp = self.qps[mode]
        nv = r.nv
        mujoco.mj_fullM(m, d, self.M)
        A, b = qp.A, qp.b
        A[0:nv, qp.iq] = self.M
        b[0:nv] = -(d.qfrc_bias - d.qfrc_passive)
        row = nv
        col = qp.ib.start
        for side in qp.feet:
            bid = r.foot[side]
            p = self.sole_point(side)
            J, Jdqd = self.body_jac(bid, p)
            A[row : row + 6, qp.iq] = J
            v = J @ d.qvel
            b[row : row + 6] = -Jdqd - 20.0 * v
            row += 6
            R = d.xmat[bid].reshape(3, 3)
            for c in r.sole_corners[side]:
                pc = d.xpos[bid] + R @ c
                Jp = J[:3] + _skew(p - pc) @ J[3:]
                A[0:nv, col : col + 4] = -(Jp.T @ qp.G)
                col += 4
        neq = r.eq_rows.shape[0]
        if neq:
            e = np.array([d.qpos[q1] - (c0 + c1 * d.qpos[q2]) for q1, q2, c0, c1 in r.eq_pairs])
            ed = r.eq_rows @ d.qvel
            b[row : row + neq] = -400.0 * e - 40.0 * ed
        # cost
        P, q = qp.P, qp.q
        q[:] = 0.0
        H = np.zeros((nv, nv))
        g = np.zeros(nv)
        for J, jdqd, a, w in tasks:
            w = np.broadcast_to(np.asarray(w, float), (J.shape[0],))
            Jw = J * w[:, None]
            H += J.T @ Jw
            g -= Jw.T @ (a - jdqd)
        dofs, a_post, w_post = posture
        H[dofs, dofs] += w_post
        g[dofs] -= w_post * a_post
        H[qp.diag_q, qp.diag_q] += 1e-6
        P[qp.iq, qp.iq] = np.triu(H)
        q[qp.iq] = g
        t0 = time.perf_counter()
        res = qp.solve()
        self.solve_times.append(time.perf_counter() - t0)
        st = str(res.status)
        if "Solved" not in st:
            self.fail += 1
            return self.last_tau, None
        x = np.asarray(res.x)
        tau = x[qp.it].copy()
        self.last_tau = tau
        return tau, x
