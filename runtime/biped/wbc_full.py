"""The whole-body QP in its full form: the reference the production QP (``wbc.py``) is
checked and measured against.

Variables ``x = [qdd (n), tau (nu), beta (16 per stance sole), lam (chain rows)]`` over the
robot's n dofs: joint accelerations, joint torques, the coefficients of the four corner
friction pyramids' edges (|fx|, |fy| <= mu fz, the same cone as ``wbc.cwc``) and the chain
forces. Equalities: the dynamics ``M qdd + h = B tau + sum_i Jc_i^T F_i beta + E^T lam``, each
stance sole ``Jc qdd = -drift``, each chain row ``E qdd = -Edot qd - Baumgarte`` (with locked
springs as rows ``qdd_spring = 0``). Inequalities: ``beta >= 0``, ``tau_lo <= tau <= tau_hi``.
Same cost as ``wbc.WBC`` (tasks on qdd, ``TAU_REG |tau|^2``) plus 1e-9 on the other variables.

``reduced=True`` is the first lever of ``bench.py``: the chains eliminated through
``wbc.Reduction`` (variables ``[udd, tau, beta]``), contacts and torques still explicit.
"""

from __future__ import annotations

import clarabel
import mujoco
import numpy as np
import scipy.sparse as sp

from .wbc import K_CONTACT, KD_EQ, KP_EQ, MODES, TAU_REG, Reduction, settings


class FullWBC:
    def __init__(
        self,
        r,
        mu: float | None = None,
        springs: str | None = None,
        reduced=False,
        rebuild=False,
        **solver_kw,
    ):
        self.r = r
        self.mu = r.params.mu if mu is None else mu
        springs = springs or r.params.springs
        self.red = Reduction(r, springs)
        self.reduced = reduced
        self.rebuild = rebuild  # build a new solver every tick (the no-in-place-update lever)
        self.settings = settings(**solver_kw)
        m = r.m
        self.n = len(r.dofs)
        self.off = int(r.dofs[0])
        self.sl = slice(self.off, self.off + self.n)
        self.M = np.zeros((m.nv, m.nv))
        self.B = np.zeros((self.n, r.nu))
        self.B[r.act_dof - self.off, np.arange(r.nu)] = 1.0  # tau: joint torques
        self.lock = self.red.locked
        self.solvers = {}
        self.solve_times = []
        self.fail = 0
        self.last_tau = np.zeros(r.nu)
        mu = self.mu
        self.edges = np.array([[mu * a, mu * b, 1.0] for a in (1, -1) for b in (1, -1)]).T  # 3x4

    def solve(self, mode, tasks, posture):
        import time

        r = self.r
        m, d = r.m, r.d
        sl, n, nu = self.sl, self.n, r.nu
        feet = MODES[mode]
        red = self.red
        red.update(d)
        mujoco.mj_fullM(m, d, self.M)
        M = self.M[sl, sl]
        h = d.qfrc_bias[sl] - d.qfrc_passive[sl]
        # chain rows (and spring locks) with their right-hand sides
        ne = r.eq.rows
        E = np.zeros((ne + len(self.lock), n))
        rhs_e = np.zeros(len(E))
        if ne:
            Ef = np.zeros((ne, m.nv))
            e, dr = np.zeros(ne), np.zeros(ne)
            r.eq.evaluate(d, Ef, e, dr)
            E[:ne] = Ef[:, sl]
            rhs_e[:ne] = -dr - KP_EQ * e - KD_EQ * (Ef @ d.qvel)
        E[ne + np.arange(len(self.lock)), self.lock] = 1.0
        # contacts: stance-sole rows and the corner generators' generalised forces
        Jc, dc, Gen = [], [], []
        jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        jdp, jdr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
        for f in feet:
            p, Rs = r.sole(f)
            b = r.feet[f].body
            mujoco.mj_jac(m, d, jp, jr, p, b)
            mujoco.mj_jacDot(m, d, jdp, jdr, p, b)
            J = np.vstack([jp, jr])
            Jc.append(J[:, sl])
            dc.append(np.concatenate([jdp @ d.qvel, jdr @ d.qvel]) + K_CONTACT * (J @ d.qvel))
            for c in r.feet[f].corners:
                pc = d.xpos[b] + d.xmat[b].reshape(3, 3) @ c
                mujoco.mj_jac(m, d, jp, None, pc, b)
                Gen.append(jp[:, sl].T @ (Rs @ self.edges))  # n x 4
        Jc, dc, Gen = np.vstack(Jc), np.concatenate(dc), np.hstack(Gen)
        nb = Gen.shape[1]
        # task cost on qdd
        k = tasks.k
        Jt = tasks.J[:k, sl]
        tgt = tasks.a[:k] - tasks.jd[:k]
        wt = tasks.w[:k]
        dofs, a_post, w_post = posture
        Jp = np.zeros((len(dofs), n))
        Jp[np.arange(len(dofs)), np.asarray(dofs) - self.off] = 1.0
        Jt = np.vstack([Jt, Jp])
        tgt = np.concatenate([tgt, a_post])
        wt = np.concatenate([wt, w_post])
        if self.reduced:
            G, qp_ = red.G, red.qdd_p
            nq = red.nr
            dyn_A = G.T @ np.hstack([M @ G, -self.B, -Gen])
            dyn_b = -G.T @ (h + M @ qp_)
            c_A = np.hstack([Jc @ G, np.zeros((len(dc), nu + nb))])
            c_b = -dc - Jc @ qp_
            Aeq = np.vstack([dyn_A, c_A])
            beq = np.concatenate([dyn_b, c_b])
            JtG = Jt @ G
            res0 = Jt @ qp_ - tgt
            nl = 0
        else:
            nq, nl = n, len(E)
            dyn = np.hstack([M, -self.B, -Gen, -E.T])
            c_A = np.hstack([Jc, np.zeros((len(dc), nu + nb + nl))])
            e_A = np.hstack([E, np.zeros((nl, nu + nb + nl))])
            Aeq = np.vstack([dyn, c_A, e_A])
            beq = np.concatenate([-h, -dc, rhs_e])
            JtG, res0 = Jt, -tgt
        nx = nq + nu + nb + nl
        P = np.full(nx, 1e-9)
        P[nq : nq + nu] = TAU_REG
        P = np.diag(P)
        Rw = JtG * wt[:, None]
        P[:nq, :nq] += JtG.T @ Rw
        q = np.zeros(nx)
        q[:nq] = Rw.T @ res0
        it, ib = slice(nq, nq + nu), slice(nq + nu, nq + nu + nb)
        Ain = np.zeros((nb + 2 * nu, nx))
        Ain[np.arange(nb), ib.start + np.arange(nb)] = -1.0
        Ain[nb + np.arange(nu), it.start + np.arange(nu)] = 1.0
        Ain[nb + nu + np.arange(nu), it.start + np.arange(nu)] = -1.0
        bin_ = np.concatenate([np.zeros(nb), r.tau_hi, -r.tau_lo])
        A = np.vstack([Aeq, Ain])
        b = np.concatenate([beq, bin_])
        Pm = sp.csc_matrix(np.triu(P))
        Am = sp.csc_matrix(A)
        cones = [clarabel.ZeroConeT(len(beq)), clarabel.NonnegativeConeT(len(bin_))]
        t0 = time.perf_counter()
        key = (Am.indptr.tobytes(), Am.indices.tobytes(), Pm.indptr.tobytes(), Pm.indices.tobytes())
        solver = self.solvers.get(mode)
        if solver is None or self.rebuild or solver[1] != key:
            s = clarabel.DefaultSolver(Pm, q, Am, b, cones, self.settings)
            self.solvers[mode] = (s, key)
        else:  # same pattern: update values in place
            s = solver[0]
            s.update(P=Pm.data, q=q, A=Am.data, b=b)
        res = s.solve()
        self.solve_times.append(time.perf_counter() - t0)
        if "Solved" not in str(res.status):
            self.fail += 1
            return self.last_tau / r.gain, self.last_tau
        x = np.asarray(res.x)
        tau = x[it].copy()
        self.last_tau = tau
        self.last = {"x": x, "nq": nq, "iters": res.iterations, "n_var": nx, "n_con": len(b)}
        return tau / r.gain, tau
