"""The whole-body QP over the torques, assembled in reduced coordinates (the closed chains
eliminated by ``wbc.Reduction``: ``qd = G u``), then the contact wrench, then the torques.

It was the production assembly before ``wbc.WBC`` (which eliminates accelerations and every
constraint force through MuJoCo's sparse factor of M instead); it stays as an independent
second computation of the same QP for the tests and as a lever of ``bench.py``.
"""

from __future__ import annotations

import time

import mujoco
import numpy as np
from scipy.linalg import lapack

from .wbc import K_CONTACT, MODES, TAU_REG, Reduction, _ModeQP, settings


class ReducedWBC:
    """The whole-body QP over tau assembled in reduced coordinates (``Reduction``)."""

    def __init__(
        self,
        r,
        mu: float | None = None,
        springs: str | None = None,
        fast: bool = True,
        rebuild: bool = False,
        max_steps: int = 6,
        **solver_kw,
    ):
        self.r = r
        mu = r.params.mu if mu is None else mu
        self.red = Reduction(r, springs or r.params.springs)
        s = settings(**solver_kw)
        self.qps = {
            k: _ModeQP(r, feet, mu, s, fast, rebuild, max_steps) for k, feet in MODES.items()
        }
        m = r.m
        self.n = len(r.dofs)
        self.off = int(r.dofs[0])
        self.sl = slice(self.off, self.off + self.n)
        self.M = np.zeros((m.nv, m.nv))
        self.S = np.zeros((self.red.nr, r.nu))  # u rows driven by each actuator
        self.S[self.red.ucol, np.arange(r.nu)] = 1.0
        self._Jc = {k: np.zeros((6 * len(f), m.nv)) for k, f in MODES.items()}
        self._diag = np.diag_indices(r.nu)
        self._jd6 = np.zeros((6, m.nv))
        self._Hw = np.zeros((16, 6))
        self._rel = {}
        self.solve_times: list[float] = []
        self.fail = 0
        self.last_tau = np.zeros(r.nu)
        self.last = {}
        self.passive_fn = None  # override of the passive forces the QP sees (tests)

    # --- the QP --------------------------------------------------------------------------
    def solve(self, mode, tasks, posture):
        """tasks: ``Tasks`` (rows J qdd + jd -> a, weights w); posture: (dofs, a_des, weights)
        joint accelerations. Returns (ctrl in actuator units, tau in joint N m)."""
        r = self.r
        m, d = r.m, r.d
        sl = self.sl
        red = self.red
        qp = self.qps[mode]
        nu = r.nu
        red.update(d)
        G, qdd_p = red.G, red.qdd_p
        mujoco.mj_fullM(m, d, self.M)
        M = self.M[sl, sl]
        passive = d.qfrc_passive[sl] if self.passive_fn is None else self.passive_fn(d)[sl]
        Mr = G.T @ (M @ G)
        hr = G.T @ (d.qfrc_bias[sl] - passive + M @ qdd_p)
        # stance soles: 6 rows each (world-frame point and rotation), not accelerating
        nc = 6 * len(qp.feet)
        Jc = self._Jc[mode]
        dc = np.empty(nc)
        soles = [r.sole(f) for f in qp.feet]
        for i, f in enumerate(qp.feet):
            J = Jc[6 * i : 6 * i + 6]
            b = r.feet[f].body
            mujoco.mj_jac(m, d, J[:3], J[3:], soles[i][0], b)
            mujoco.mj_jacDot(m, d, self._jd6[:3], self._jd6[3:], soles[i][0], b)
            dc[6 * i : 6 * i + 6] = self._jd6 @ d.qvel
        Jcs = Jc[:, sl]
        dc += Jcs @ qdd_p + K_CONTACT * (Jc @ d.qvel)
        Jcr = Jcs @ G
        rhs = np.empty((red.nr, nu + nc + 1))
        rhs[:, :nu] = self.S
        rhs[:, nu : nu + nc] = Jcr.T
        rhs[:, -1] = hr
        _, X, _ = lapack.dposv(Mr, rhs)  # Mr^-1 [S, Jr^T, hr]
        MiS, MiJ, Mih = X[:, :nu], X[:, nu : nu + nc], X[:, -1]
        rhs2 = np.empty((nc, nu + 1))
        rhs2[:, :nu] = Jcr @ MiS
        rhs2[:, -1] = dc - Jcr @ Mih
        _, Y, _ = lapack.dposv(Jcr @ MiJ, rhs2)
        W, w0 = -Y[:, :nu], -Y[:, -1]
        U = MiS + MiJ @ W
        u0 = MiJ @ w0 - Mih
        GU = G @ U
        g0 = G @ u0 + qdd_p
        # tasks and posture as rows R tau + res with weights w
        k = tasks.k
        Jt = tasks.J[:k, sl]
        dofs, a_post, w_post = posture
        rel = self._rel.get(id(dofs))
        if rel is None:
            rel = self._rel[id(dofs)] = np.asarray(dofs) - self.off
        R = np.vstack([Jt @ GU, GU[rel]])
        res = np.concatenate([Jt @ g0 + tasks.jd[:k] - tasks.a[:k], g0[rel] - a_post])
        Rw = R * np.concatenate([tasks.w[:k], w_post])[:, None]
        P = R.T @ Rw
        P[self._diag] += TAU_REG
        q = Rw.T @ res
        qp.P[:] = P
        qp.q[:] = q
        Hw = self._Hw
        for i, f in enumerate(qp.feet):  # the sole's cone, rotated into the world frame
            Rt = soles[i][1].T
            H = qp.H[f]
            Hw[:, :3] = H[:, :3] @ Rt
            Hw[:, 3:] = H[:, 3:] @ Rt
            qp.A[16 * i : 16 * i + 16] = Hw @ W[6 * i : 6 * i + 6]
            qp.b[16 * i : 16 * i + 16] = -Hw @ w0[6 * i : 6 * i + 6]
        t0 = time.perf_counter()
        tau = qp.solve()
        self.solve_times.append(time.perf_counter() - t0)
        if tau is None:
            self.fail += 1
            return self.last_tau / r.gain, self.last_tau
        self.last_tau = tau
        self.last = {"W": W, "w0": w0, "U": U, "u0": u0, "G": G, "qdd_p": qdd_p, "iters": qp.iters}
        return tau / r.gain, tau

    def predicted(self, tau):
        """Joint accelerations (robot dofs) and contact wrenches the QP model predicts for tau
        at the last solved state."""
        L = self.last
        udd = L["U"] @ tau + L["u0"]
        return L["G"] @ udd + L["qdd_p"], L["W"] @ tau + L["w0"]
