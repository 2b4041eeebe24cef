"""Whole-body control: a QP over the joint torques alone, solved with Clarabel.

The robot's dynamics ``M qdd + h = B tau + Jc^T w + E^T lam`` carry closed chains (rows
``E qdd = -Edot qd``, see ``equality.py``), passive springs and stance-foot contacts. The QP
keeps only what the inequalities act on, the joint torques, by eliminating the rest exactly:

1. **Closed chains -> reduced coordinates** (``Reduction``): the base, the actuated joints (and,
   with ``springs="model"``, the springs) are the coordinates ``u``; every other joint follows
   from the chain rows, ``qd = G(q) u`` and ``qdd = G udd + qdd_p`` (``qdd_p`` the chain's drift,
   with Baumgarte feedback on the residual). With ``springs="rigid"`` each spring is held at
   its current deflection (a row ``qdd_spring = 0``): its torque is carried by the structure.
   Projecting with ``G^T`` removes the chain forces ``lam``: ``Mr udd + hr = Sr tau + Jr^T w``.
2. **Contacts -> wrench as a function of torque**: each stance sole must not accelerate
   (``Jr udd = -drift``), which fixes the contact wrench ``w = W tau + w0`` and then
   ``udd = U tau + u0``.
3. **QP over tau** (nu variables): weighted task accelerations + a small torque regulariser;
   inequalities: the contact wrench cone of each rectangular sole (16 rows per foot, the exact
   image of four corner friction pyramids, Caron et al. 2015) and ``tau_lo <= tau <= tau_hi``
   (joint torques: gear x gain x ctrlrange). Commands are written back in actuator units.

One Clarabel solver per contact mode is built once with a fixed dense pattern; each tick
updates the values in place (``solver.update``). ``python -m runtime.biped.bench`` measures
this against the full formulation (``wbc_full.py``: qdd, tau, friction-cone coefficients and
chain forces as variables), lever by lever.
"""

from __future__ import annotations

import time

import clarabel
import mujoco
import numpy as np
import scipy.sparse as sp

MODES = {"double": ("left", "right"), "left": ("left",), "right": ("right",)}
KP_EQ, KD_EQ = 400.0, 40.0  # Baumgarte feedback on the chain residuals (1/s^2, 1/s)
K_CONTACT = 20.0  # stance-sole velocity damping (1/s)
TAU_REG = 1e-5


def settings(**kw) -> clarabel.DefaultSettings:
    s = clarabel.DefaultSettings()
    s.verbose = False
    s.presolve_enable = False
    s.equilibrate_enable = False
    s.max_iter = 60
    s.tol_gap_abs = s.tol_gap_rel = s.tol_feas = 1e-6
    s.max_threads = 1
    for k, v in kw.items():
        setattr(s, k, v)
    return s


def cwc(half, mu) -> np.ndarray:
    """H (16 x 6): H @ (f, tau) <= 0 iff the wrench at the centre of a rectangular sole
    (half sizes X, Y; sole frame: x forward, z normal) is a sum of corner forces inside the
    linearised friction pyramid |fx|, |fy| <= mu fz."""
    X, Y = float(half[0]), float(half[1])
    rows = [
        [1, 0, -mu, 0, 0, 0],
        [-1, 0, -mu, 0, 0, 0],
        [0, 1, -mu, 0, 0, 0],
        [0, -1, -mu, 0, 0, 0],
        [0, 0, -Y, 1, 0, 0],
        [0, 0, -Y, -1, 0, 0],
        [0, 0, -X, 0, 1, 0],
        [0, 0, -X, 0, -1, 0],
    ]
    for s1 in (1, -1):
        for s2 in (1, -1):
            # tau_z >= -mu (X+Y) fz + |Y fx - mu tx| + |X fy - mu ty|
            rows.append([s1 * Y, s2 * X, -mu * (X + Y), -s1 * mu, -s2 * mu, -1])
            # tau_z <= mu (X+Y) fz - |Y fx + mu tx| - |X fy + mu ty|
            rows.append([s1 * Y, s2 * X, -mu * (X + Y), s1 * mu, s2 * mu, 1])
    return np.array(rows, float)


class Reduction:
    """qd = G u, qdd = G udd + qdd_p over the robot's dofs (indices relative to r.dofs)."""

    def __init__(self, r, springs: str = "rigid"):
        self.r = r
        m = r.m
        self.off = int(r.dofs[0])
        n = len(r.dofs)
        self.n = n
        rel = lambda x: np.asarray(x, int) - self.off  # noqa: E731
        base = np.arange(6)
        act = np.sort(rel(r.act_dof))
        spr = rel(r.springs)
        ind = [base, act] + ([spr] if springs == "model" else [])
        self.locked = spr if springs == "rigid" else np.zeros(0, int)
        # dofs no chain row touches and no lock holds are coordinates too (free passive joints)
        J = np.zeros((r.eq.rows, m.nv))
        e, dr = np.zeros(r.eq.rows), np.zeros(r.eq.rows)
        d0 = mujoco.MjData(m)
        mujoco.mj_forward(m, d0)
        if r.eq.rows:
            r.eq.evaluate(d0, J, e, dr)
        touched = np.abs(J[:, r.dofs]).max(axis=0) > 1e-12 if r.eq.rows else np.zeros(n, bool)
        rest = [x for x in range(n) if x not in set(np.concatenate(ind).tolist())]
        free = [x for x in rest if not touched[x] and x not in set(self.locked.tolist())]
        self.ind = np.concatenate(ind + [np.array(free, int)]).astype(int)
        self.dep = np.array(sorted(set(rest) - set(free)), int)
        self.nr = len(self.ind)
        self.G = np.zeros((n, self.nr))
        self.G[self.ind, np.arange(self.nr)] = 1.0
        self.qdd_p = np.zeros(n)
        self.rows = r.eq.rows + len(self.locked)
        self.C = np.zeros((self.rows, m.nv))
        self._e = np.zeros(r.eq.rows)
        self._drift = np.zeros(r.eq.rows)
        self._rhs = np.zeros(self.rows)
        for i, x in enumerate(self.locked):
            self.C[r.eq.rows + i, x + self.off] = 1.0
        # actuator a drives u coordinate ucol[a]
        pos = {int(x): i for i, x in enumerate(self.ind)}
        self.ucol = np.array([pos[int(x)] for x in rel(r.act_dof)], int)
        if len(self.dep):
            self.update(d0)
            CD = self.C[:, self.dep + self.off]
            sv = np.linalg.svd(CD, compute_uv=False)
            self.rank_deficient = bool(sv[-1] < 1e-9 * max(sv[0], 1.0))
        else:
            self.rank_deficient = False

    def update(self, d) -> None:
        if not len(self.dep):
            return
        r = self.r
        ne = r.eq.rows
        if ne:
            r.eq.evaluate(d, self.C[:ne], self._e, self._drift)
        qd = d.qvel
        self._rhs[:ne] = -self._drift - KP_EQ * self._e - KD_EQ * (self.C[:ne] @ qd)
        if len(self.locked):
            self._rhs[ne:] = 0.0
        cols = self.C[:, self.off : self.off + self.n]
        CD = cols[:, self.dep]
        CI = cols[:, self.ind]
        if getattr(self, "rank_deficient", False):
            Pinv = np.linalg.pinv(CD, rcond=1e-9)
        else:
            Pinv = CD.T @ np.linalg.inv(CD @ CD.T)
        self.G[self.dep] = -Pinv @ CI
        self.qdd_p[self.dep] = Pinv @ self._rhs


class _ModeQP:
    """Clarabel problem of one contact mode over tau, fixed dense pattern."""

    def __init__(self, r, feet, mu, s):
        self.feet = feet
        nu = r.nu
        self.nc = 16 * len(feet)
        self.H = {f: cwc(r.feet[f].half, mu) for f in feet}
        self.nrow = self.nc + 2 * nu
        self.A = np.zeros((self.nrow, nu))
        self.A[self.nc : self.nc + nu] = np.eye(nu)
        self.A[self.nc + nu :] = -np.eye(nu)
        self.b = np.zeros(self.nrow)
        self.b[self.nc : self.nc + nu] = r.tau_hi
        self.b[self.nc + nu :] = -r.tau_lo
        self.P = np.zeros((nu, nu))
        self.q = np.zeros(nu)
        self.triu = np.triu_indices(nu)
        # CSC of the dense upper triangle of P and of dense A: column-major value order
        self.P_order = np.lexsort((self.triu[0], self.triu[1]))
        self.A_mask = np.ones((self.nrow, nu), bool)
        self.A_mask[self.nc :] = False
        self.A_mask[self.nc + np.arange(nu), np.arange(nu)] = True
        self.A_mask[self.nc + nu + np.arange(nu), np.arange(nu)] = True
        self.settings = s
        self.solver = None
        self.cones = [clarabel.NonnegativeConeT(self.nrow)]

    def _P_values(self):
        i, j = self.triu
        return self.P[i, j][self.P_order]

    def _A_values(self):
        return self.A.T[self.A_mask.T]

    def solve(self):
        if self.solver is None:
            i, j = self.triu
            Pm = sp.csc_matrix((self.P[i, j], (i, j)), shape=self.P.shape)
            Pm.sort_indices()
            rows, cols = np.nonzero(self.A_mask)
            Am = sp.csc_matrix((self.A[rows, cols], (rows, cols)), shape=self.A.shape)
            Am.sort_indices()
            self.solver = clarabel.DefaultSolver(Pm, self.q, Am, self.b, self.cones, self.settings)
        else:
            self.solver.update(P=self._P_values(), q=self.q, A=self._A_values(), b=self.b)
        return self.solver.solve()


class WBC:
    """Whole-body QP controller; ``solve(mode, tasks, posture)`` after ``mj_step1``."""

    def __init__(self, r, mu: float | None = None, springs: str | None = None, **solver_kw):
        self.r = r
        mu = r.params.mu if mu is None else mu
        self.red = Reduction(r, springs or r.params.springs)
        s = settings(**solver_kw)
        self.qps = {k: _ModeQP(r, feet, mu, s) for k, feet in MODES.items()}
        m = r.m
        self.n = len(r.dofs)
        self.off = int(r.dofs[0])
        self.sl = slice(self.off, self.off + self.n)
        self.M = np.zeros((m.nv, m.nv))
        self.S = np.zeros((self.red.nr, r.nu))  # u rows driven by each actuator
        self.S[self.red.ucol, np.arange(r.nu)] = 1.0
        self._jp = np.zeros((3, m.nv))
        self._jr = np.zeros((3, m.nv))
        self._jdp = np.zeros((3, m.nv))
        self._jdr = np.zeros((3, m.nv))
        self.solve_times: list[float] = []
        self.fail = 0
        self.last_tau = np.zeros(r.nu)
        self.last = {}
        self.passive_fn = None  # override of the passive forces the QP sees (tests)

    # --- kinematic helpers ---------------------------------------------------------------
    def body_jac(self, body, point):
        """6 x nv Jacobian (translation, rotation) of a point on a body, and Jdot qd."""
        m, d = self.r.m, self.r.d
        J = np.empty((6, m.nv))
        mujoco.mj_jac(m, d, J[:3], J[3:], point, body)
        mujoco.mj_jacDot(m, d, self._jdp, self._jdr, point, body)
        return J, np.concatenate([self._jdp @ d.qvel, self._jdr @ d.qvel])

    def com_jac(self):
        J = np.empty((3, self.r.m.nv))
        mujoco.mj_jacSubtreeCom(self.r.m, self.r.d, J, self.r.root)
        return J

    # --- the QP --------------------------------------------------------------------------
    def solve(self, mode, tasks, posture):
        """tasks: list of (J (k x nv), Jdot_qd (k), a_des (k), weight (k or scalar));
        posture: (dofs, a_des, weights) joint accelerations. Returns (ctrl, tau)."""
        r = self.r
        m, d = r.m, r.d
        sl = self.sl
        red = self.red
        qp = self.qps[mode]
        red.update(d)
        G, qdd_p = red.G, red.qdd_p
        mujoco.mj_fullM(m, d, self.M)
        M = self.M[sl, sl]
        passive = d.qfrc_passive[sl] if self.passive_fn is None else self.passive_fn(d)[sl]
        MG = M @ G
        Mr = G.T @ MG
        hr = G.T @ (d.qfrc_bias[sl] - passive + M @ qdd_p)
        # stance soles: 6 rows each (world-frame point and rotation)
        Jc, dc = [], []
        for f in qp.feet:
            p = r.sole_point(f)
            J, jd = self.body_jac(r.feet[f].body, p)
            Jn = J[:, sl]
            Jc.append(Jn)
            dc.append(jd + Jn @ qdd_p + K_CONTACT * (J @ d.qvel))
        Jc = np.vstack(Jc)
        Jcr = Jc @ G
        dc = np.concatenate(dc)
        nu = r.nu
        rhs = np.hstack([self.S, Jcr.T, hr[:, None]])
        X = np.linalg.solve(Mr, rhs)  # Mr^-1 [S, Jr^T, hr]
        MiS, MiJ, Mih = X[:, :nu], X[:, nu : nu + Jcr.shape[0]], X[:, -1]
        Lam = np.linalg.inv(Jcr @ MiJ)
        W = -Lam @ (Jcr @ MiS)
        w0 = -Lam @ (dc - Jcr @ Mih)
        U = MiS + MiJ @ W
        u0 = MiJ @ w0 - Mih
        GU = G @ U
        g0 = G @ u0 + qdd_p
        P, q = qp.P, qp.q
        P[:] = 0.0
        q[:] = 0.0
        for J, jd, a, w in tasks:
            w = np.broadcast_to(np.asarray(w, float), (J.shape[0],))
            Js = J[:, sl]
            R = Js @ GU
            res = Js @ g0 + jd - a
            Rw = R * w[:, None]
            P += R.T @ Rw
            q += Rw.T @ res
        dofs, a_post, w_post = posture
        rel = np.asarray(dofs) - self.off
        R = GU[rel]
        Rw = R * w_post[:, None]
        P += R.T @ Rw
        q += Rw.T @ (g0[rel] - a_post)
        P[np.diag_indices(nu)] += TAU_REG
        k = 0
        for i, f in enumerate(qp.feet):
            _, Rs = r.sole(f)
            H = qp.H[f]
            Hw = np.hstack([H[:, :3] @ Rs.T, H[:, 3:] @ Rs.T])
            qp.A[k : k + 16] = Hw @ W[6 * i : 6 * i + 6]
            qp.b[k : k + 16] = -Hw @ w0[6 * i : 6 * i + 6]
            k += 16
        t0 = time.perf_counter()
        res = qp.solve()
        self.solve_times.append(time.perf_counter() - t0)
        if "Solved" not in str(res.status):
            self.fail += 1
            return self.last_tau / r.gain, self.last_tau
        tau = np.asarray(res.x).copy()
        self.last_tau = tau
        self.last = {
            "W": W,
            "w0": w0,
            "U": U,
            "u0": u0,
            "G": G,
            "qdd_p": qdd_p,
            "iters": res.iterations,
        }
        return tau / r.gain, tau

    def predicted(self, tau):
        """Joint accelerations (robot dofs) and contact wrenches the QP model predicts for tau
        at the last solved state."""
        L = self.last
        udd = L["U"] @ tau + L["u0"]
        return L["G"] @ udd + L["qdd_p"], L["W"] @ tau + L["w0"]
