"""Whole-body control: a QP over the joint torques alone, solved with Clarabel.

The robot's dynamics ``M qdd + h = B tau + K' f`` carry rigid rows ``K qdd = -kd``: the
stance soles (6 rows each, not accelerating, with velocity damping), the closed chains (rows
``E qdd = -Edot qd`` with Baumgarte feedback on the residual, see ``equality.py``) and, with
``springs="rigid"`` (the default, chosen by measurement, see README), one row per passive
spring holding it at its present deflection (its torque carried by the structure). The QP
keeps only what the inequalities act on, the joint torques, by eliminating the rest exactly:

1. **Accelerations and constraint forces -> affine in tau.** With ``(K M^-1 K') f = -(K M^-1
   (B tau - h) + kd)`` (one Cholesky) and ``qdd = M^-1 (B tau - h + K' f)`` both are affine in
   tau. Every product needed is a block of one Gram matrix ``X X'`` with ``X = D^-1/2 L'^-T
   [K; B'; -h'; J]`` (J: the task rows; posture rows are B' rows), one call of MuJoCo's half
   solve with its sparse (tree-structured) factor ``M = L' D L``. The contact wrench is the
   soles' part of f. (``gram=False``, and posture on unactuated dofs: ``Yt = [K; B'; -h']
   M^-1`` by ``mj_solveM`` and the products from it.) The ``Jdot qd`` terms of the soles and
   of the chain anchors, the soles' poses and velocities come from one call of generated C
   (``bias.py``).
2. **QP over tau** (nu variables): weighted task accelerations + a small torque regulariser;
   inequalities: the contact wrench cone of each rectangular sole (16 rows per foot, the exact
   image of four corner friction pyramids, Caron et al. 2015) and ``tau_lo <= tau <= tau_hi``
   (joint torques: gear x gain x ctrlrange). Commands are written back in actuator units.

``wbc_reduced.py`` computes the same QP another way (reduced coordinates ``qd = G u`` from
``Reduction`` below, a dense Cholesky of ``G' M G``, then the contact wrench): it was the
production assembly before and is now the tests' second computation and a lever of
``bench.py``. One Clarabel solver per contact mode is built once with a fixed dense pattern;
each tick updates the values in place (``solver.update``); when the unconstrained minimiser,
or a few working-set steps from it, satisfy the KKT conditions of every row, Clarabel is not
called. ``python -m runtime.biped.bench`` measures this against the full formulation
(``wbc_full.py``: qdd, tau, friction-cone coefficients and chain forces as variables), lever
by lever.
"""

from __future__ import annotations

import time

import clarabel
import mujoco
import numpy as np
import scipy.sparse as sp
from scipy.linalg import lapack, qr

from .active_set import certified_qp
from .bias import PointBias

MODES = {"double": ("left", "right"), "left": ("left",), "right": ("right",)}
KP_EQ, KD_EQ = 400.0, 40.0  # Baumgarte feedback on the chain residuals (1/s^2, 1/s)
K_CONTACT = 20.0  # stance-sole velocity damping (1/s)
TAU_REG = 1e-5
KMAX = 12  # task rows stacked under [K; B'; -h'] for the Gram assembly (more: solveM path)


def settings(**kw) -> clarabel.DefaultSettings:
    s = clarabel.DefaultSettings()
    s.verbose = False
    s.presolve_enable = False
    s.equilibrate_enable = False
    s.max_iter = 60
    s.tol_gap_abs = s.tol_gap_rel = s.tol_feas = 1e-6
    s.max_threads = 1
    s.iterative_refinement_enable = False  # measured: same iterations and solution, 2x faster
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


def _pivoted_rank(A):
    """(rank, column order) of A by column-pivoted QR: the first ``rank`` columns of the
    order are independent."""
    _, R, piv = qr(A, mode="economic", pivoting=True)
    diag = np.abs(np.diag(R))
    return int(np.sum(diag > 1e-9 * max(diag[0], 1.0))), piv


class Tasks:
    """Task rows ``J qdd + jd -> a`` with weights ``w``, stacked in preallocated arrays that
    the controller fills every tick (``clear`` then ``rows(k)`` per task)."""

    def __init__(self, nv: int, kmax: int = 12):
        self.J = np.zeros((kmax, nv))
        self.jd = np.zeros(kmax)
        self.a = np.zeros(kmax)
        self.w = np.zeros(kmax)
        self.k = 0

    def clear(self) -> None:
        self.k = 0

    def rows(self, n: int) -> slice:
        s = slice(self.k, self.k + n)
        self.k += n
        return s

    @classmethod
    def of(cls, nv: int, items) -> Tasks:
        """From (J, jd, a, w) tuples (tests and tools)."""
        t = cls(nv, sum(len(it[2]) for it in items))
        for J, jd, a, w in items:
            k = t.rows(len(a))
            t.J[k], t.jd[k], t.a[k], t.w[k] = J, jd, a, w
        return t


class Reduction:
    """qd = G u, qdd = G udd + qdd_p over the robot's dofs (rows: robot dofs, in order).

    Coordinates u: the floating base, the actuated joints, the springs when they are modelled,
    every dof no chain row touches (e.g. a rod's spin about its own axis) and every internal
    mobility the chain rows leave (found by column-pivoted QR at qpos0), each with its own
    dynamics. Locked springs (``springs="rigid"``) have G row 0 and qdd_p 0: the QP's model
    holds them at their present deflection. The remaining joints follow the chains,
    ``E_dep qd_dep = -E_ind qd_ind`` with ``E_dep`` square and invertible."""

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
        ne = r.eq.rows
        self.E = np.zeros((ne, m.nv))
        self._e = np.zeros(ne)
        self._drift = np.zeros(ne)
        d0 = mujoco.MjData(m)
        mujoco.mj_forward(m, d0)
        if ne:
            r.eq.evaluate(d0, self.E, self._e, self._drift)
        touched = np.abs(self.E[:, r.dofs]).max(axis=0) > 1e-12 if ne else np.zeros(n, bool)
        taken = set(np.concatenate(ind).tolist()) | set(self.locked.tolist())
        rest = [x for x in range(n) if x not in taken]
        free = [x for x in rest if not touched[x]]
        cand = np.array([x for x in rest if touched[x]], int)
        self.redundant = False
        dep = cand
        if len(cand):
            rank, piv = _pivoted_rank(self.E[:, cand + self.off])
            dep = np.sort(cand[piv[:rank]])
            free += sorted(cand[piv[rank:]].tolist())  # the chains' internal mobility
            self.redundant = rank < ne
        self.ind = np.concatenate([*ind, np.array(free, int)]).astype(int)
        self.dep = dep
        self.nr = len(self.ind)
        self.G = np.zeros((n, self.nr))
        self.G[self.ind, np.arange(self.nr)] = 1.0
        self.qdd_p = np.zeros(n)
        pos = {int(x): i for i, x in enumerate(self.ind)}
        self.ucol = np.array([pos[int(x)] for x in rel(r.act_dof)], int)  # u of each actuator
        self._dep_abs = self.dep + self.off
        self._ind_abs = self.ind + self.off

    def update(self, d) -> None:
        if not len(self.dep):
            return
        r = self.r
        E = self.E
        r.eq.per_tick(d, E, self._e, self._drift)
        rhs = -self._drift - KP_EQ * self._e - KD_EQ * (E @ d.qvel)
        B = np.empty((len(rhs), self.nr + 1))
        B[:, : self.nr] = E[:, self._ind_abs]
        B[:, -1] = rhs
        CD = E[:, self._dep_abs]
        if self.redundant:  # more rows than the chains' rank: least squares (consistent)
            X = np.linalg.lstsq(CD, B, rcond=None)[0]
        else:
            X = lapack.dgesv(CD, B)[2]
        self.G[self.dep] = -X[:, : self.nr]
        self.qdd_p[self.dep] = X[:, -1]


class _ModeQP:
    """The QP of one contact mode over tau: ``min 1/2 tau' P tau + q' tau, A tau <= b``.

    ``fast``: first the unconstrained minimiser ``-P^-1 q`` and, when it violates rows, a few
    working-set steps (``active_set.certified_qp``); either is used only with a KKT
    certificate for every row (then it is the QP's unique solution). Otherwise Clarabel, on a
    fixed dense pattern built once, values updated in place. (Tried and dropped: certifying the
    previous tick's active set; on the Digit-fidelity model it held in 3% of the ticks: the
    sole's cone rows are active in degenerate groups, rank <= 6 in wrench space, and the set
    changes from tick to tick. As the *start* of the working-set steps it cut the Clarabel
    fallbacks by a third, but the torques of those ticks then differ within Clarabel's
    tolerance where the double-support QP is nearly flat, and the walks moved: see README.)"""

    def __init__(self, r, feet, mu, s, fast=True, rebuild=False, max_steps=6):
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
        self.Pdiag = self.P.reshape(-1)[:: nu + 1]  # a view of P's diagonal
        self.q = np.zeros(nu)
        i, j = np.triu_indices(nu)
        order = np.lexsort((i, j))  # CSC: column-major
        self._Pi, self._Pj = i[order], j[order]
        mask = np.ones((self.nrow, nu), bool)
        mask[self.nc :] = False
        mask[self.nc + np.arange(nu), np.arange(nu)] = True
        mask[self.nc + nu + np.arange(nu), np.arange(nu)] = True
        self._Ar, self._Ac = np.nonzero(mask.T)[::-1]  # column-major order
        self.settings = s
        self.fast = fast
        self.max_steps = max_steps  # working-set steps before Clarabel (0: unconstrained only)
        self.steps = 0
        self.rebuild = rebuild  # a new Clarabel solver every call (a lever of bench.py)
        self.solver = None
        self.cones = [clarabel.NonnegativeConeT(self.nrow)]
        self.iters = 0
        self.calls = 0  # Clarabel calls
        self.ticks = 0

    def solve(self):
        self.ticks += 1
        if self.fast:
            x, self.steps = certified_qp(self.P, self.q, self.A, self.b, self.max_steps)
            if x is not None:
                self.iters = 0
                return x
        self.calls += 1
        Pv = self.P[self._Pi, self._Pj]
        Av = self.A[self._Ar, self._Ac]
        if self.solver is None or self.rebuild:
            n = len(self.q)
            Pm = sp.csc_matrix((Pv, (self._Pi, self._Pj)), shape=(n, n))
            Am = sp.csc_matrix((Av, (self._Ar, self._Ac)), shape=self.A.shape)
            self.solver = clarabel.DefaultSolver(Pm, self.q, Am, self.b, self.cones, self.settings)
        else:
            self.solver.update(P=Pv, q=self.q, A=Av, b=self.b)
        res = self.solver.solve()
        self.iters = res.iterations
        if "Solved" not in str(res.status):
            return None
        return np.asarray(res.x).copy()


class WBC:
    """Whole-body QP controller; ``solve(mode, tasks, posture)`` after ``mj_step1``."""

    def __init__(
        self,
        r,
        mu: float | None = None,
        springs: str | None = None,
        fast: bool = True,
        rebuild: bool = False,
        max_steps: int = 6,
        gram: bool = True,
        kernel: bool = True,
        **solver_kw,
    ):
        self.r = r
        m = r.m
        self.gram = gram
        mu = r.params.mu if mu is None else mu
        springs = springs or r.params.springs
        if springs not in ("rigid", "model"):
            raise ValueError(f"springs must be 'rigid' or 'model', not {springs!r}")
        s = settings(**solver_kw)
        self.qps = {
            k: _ModeQP(r, feet, mu, s, fast, rebuild, max_steps) for k, feet in MODES.items()
        }
        nv, nu = m.nv, r.nu
        self.off = int(r.dofs[0])
        self.sl = slice(self.off, self.off + len(r.dofs))
        locked = np.asarray(r.springs, int) if springs == "rigid" else np.zeros(0, int)
        # chain rows: all of them, or a maximal independent subset when they are redundant
        ne = r.eq.rows
        self._E, self._e, self._drift = np.zeros((ne, nv)), np.zeros(ne), np.zeros(ne)
        self._rows = np.arange(ne)
        if ne:
            d0 = mujoco.MjData(m)
            mujoco.mj_forward(m, d0)
            r.eq.evaluate(d0, self._E, self._e, self._drift)
            rank, piv = _pivoted_rank(self._E[:, r.dofs].T)
            self._rows = np.sort(piv[:rank])
        self._all_rows = len(self._rows) == ne
        self.ne = len(self._rows)
        # per mode: Z = [K; B'; -h'] (K: sole rows, chain rows, spring locks), Yt = Z M^-1
        self._Z, self._Yt, self._kd, self._R, self._HR = {}, {}, {}, {}, {}
        for k, feet in MODES.items():
            nc = 6 * len(feet)
            nk = nc + self.ne + len(locked)
            Z = np.zeros((nk + nu + 1 + KMAX, nv))  # then the task rows (Gram assembly)
            Z[nc + self.ne + np.arange(len(locked)), locked] = 1.0
            Z[nk + np.arange(nu), r.act_dof] = 1.0
            self._Z[k], self._Yt[k], self._kd[k] = Z, np.zeros_like(Z), np.zeros(nk)
            self._R[k] = np.zeros((nc, nc))
            H = np.zeros((16 * len(feet), nc))
            for i, side in enumerate(feet):
                H[16 * i : 16 * i + 16, 6 * i : 6 * i + 6] = self.qps[k].H[side]
            self._HR[k] = H
        self._Rx = np.zeros((KMAX + 1 + 2 * nu, nu + 1))  # task, posture rows [tau | 1]
        self._wv = np.zeros(KMAX + 1 + 2 * nu)
        # Jdot qd of both soles and (when they are body-anchored connects) the chain anchors:
        # one call of generated C per tick (bias.py)
        anchors = r.eq.anchor_points() if ne else None
        self._anchors = anchors is not None
        self._anchors_only = self._anchors and not r.eq.has_joint_rows
        ab, ao, signs = anchors or ([], np.zeros((0, 3)), None)
        sides = list(r.feet)
        self._foot_row = {f: i for i, f in enumerate(sides)}
        self._bias = PointBias(
            m,
            [r.feet[f].body for f in sides] + list(ab),
            np.vstack([[r.feet[f].p for f in sides], ao]),
            None if signs is None else np.hstack([np.zeros((ne, 3 * len(sides))), signs]),
            [r.feet[f].R for f in sides] + [np.eye(3)] * len(ab),
            compiled=kernel,
        )
        self._act = [int(x) for x in r.act_dof]
        self._perm, self._perm_dofs = None, None  # posture dofs -> B' rows (Gram assembly)
        self.solve_times: list[float] = []
        self.fail = 0
        self.last_tau = np.zeros(nu)
        self.last = {}
        self.passive_fn = None  # override of the passive forces the QP sees (tests)

    # --- the QP --------------------------------------------------------------------------
    def solve(self, mode, tasks, posture):
        """tasks: ``Tasks`` (rows J qdd + jd -> a, weights w); posture: (dofs, a_des, weights)
        joint accelerations. Returns (ctrl in actuator units, tau in joint N m).

        ``M qdd + h = B tau + K' f`` with the rigid rows ``K qdd = -kd`` (stance soles, closed
        chains with Baumgarte feedback, locked springs): with ``Yt = [K; B'; -h'] M^-1``
        (MuJoCo's sparse factor of M, one call), ``(K M^-1 K') f = -(K M^-1 (B tau - h) + kd)``
        and ``qdd = M^-1 (B tau - h + K' f)``, both affine in tau."""
        r = self.r
        m, d = r.m, r.d
        qp = self.qps[mode]
        nu = r.nu
        Z, Yt, kd, Rb = self._Z[mode], self._Yt[mode], self._kd[mode], self._R[mode]
        nc, ne = 6 * len(qp.feet), self.ne
        nk = len(kd)
        bias, chain = self._bias(d)  # Jdot qd of both soles and every chain anchor
        pose, vel = self._bias.pose, self._bias.vel  # the soles' centres, frames, velocities
        for i, f in enumerate(qp.feet):  # stance soles: world-frame point and rotation rows
            j, i6 = self._foot_row[f], 6 * i
            mujoco.mj_jac(m, d, Z[i6 : i6 + 3], Z[i6 + 3 : i6 + 6], pose[j, :3], r.feet[f].body)
            kd[i6 : i6 + 6] = bias[j] + K_CONTACT * vel[j]  # with velocity damping
            Rt = pose[j, 3:].reshape(3, 3).T
            Rb[i6 : i6 + 3, i6 : i6 + 3] = Rt
            Rb[i6 + 3 : i6 + 6, i6 + 3 : i6 + 6] = Rt
        if ne:
            E = Z[nc : nc + ne] if self._all_rows else self._E
            if self._anchors:
                r.eq.per_tick(d, E, self._e, None)
                r.eq.anchor_drift(d, chain, self._drift)
            else:
                r.eq.per_tick(d, E, self._e, self._drift)
            # E qd: the anchors' velocity differences, or (joint rows) the product
            Eqd = self._bias.rows_vel if self._anchors_only else E @ d.qvel
            rows = self._drift + KP_EQ * self._e + KD_EQ * Eqd
            if self._all_rows:
                kd[nc : nc + ne] = rows
            else:
                kd[nc : nc + ne] = rows[self._rows]
                Z[nc : nc + ne] = E[self._rows]
        passive = d.qfrc_passive if self.passive_fn is None else self.passive_fn(d)
        np.subtract(passive, d.qfrc_bias, out=Z[nk + nu])
        n0 = nk + nu + 1
        k = tasks.k
        dofs, a_post, w_post = posture
        perm = self._posture_perm(dofs) if self.gram and k <= KMAX else None
        if perm is not None:
            # Gram assembly: X = D^-1/2 L'^-T [K; B'; -h'; J] (MuJoCo's half solve, M = L'DL),
            # then every product the QP needs is a block of X X' = [..] M^-1 [..]'
            n = n0 + k
            Z[n0:n] = tasks.J[:k]
            X = Yt[:n]
            mujoco.mj_solveM2(m, d, X, Z[:n], np.sqrt(d.qLDiagInv))
            Gx = X @ X[:n0].T  # (n, n0): [K; B'; -h'; J] M^-1 [K; B'; -h']'
            G2 = Gx[:n0, :nk]
        else:
            mujoco.mj_solveM(m, d, Yt[:n0], Z[:n0])
            G2 = Yt[:n0] @ Z[:nk].T  # [K M^-1 K'; B' M^-1 K'; -h' M^-1 K']
        G2[-1] += kd
        # f = -Fn [tau; 1], Fn = (K M^-1 K')^-1 [K M^-1 B | K M^-1 (-h) + kd]: Cholesky and the
        # inverse of its factor (two products are cheaper than OpenBLAS's triangular solves
        # with many right-hand sides at these sizes, measured)
        Lk, info = lapack.dpotrf(G2[:nk], lower=1)
        Li, info2 = lapack.dtrtri(Lk, lower=1)
        info += info2
        Fn = Li.T @ (Li @ G2[nk:].T)
        # task rows and posture rows as R tau + res with weights w
        nr = k + len(dofs) + 1
        if nr > len(self._Rx):
            self._Rx, self._wv = np.zeros((nr, nu + 1)), np.zeros(nr)
        Rx, wv = self._Rx[:nr], self._wv[:nr]
        if perm is not None:
            # rows nk.. of X X': posture (the B' rows: qdd of the actuated dofs), the -h' row
            # (weight 0), the tasks; qdd = M^-1 [B | -h] - M^-1 K' Fn on each
            Gr = Gx[nk:n]
            np.subtract(Gr[:, nk:], Gr[:, :nk] @ Fn, out=Rx)
            QDt = None
            j0 = nu + 1
            Rx[:nu, nu] -= a_post[perm]
            wv[:nu] = w_post[perm]
        else:
            QDt = Yt[nk:n0] - Fn.T @ Yt[:nk]  # qdd = QDt' [tau; 1]
            j0 = len(dofs) + 1
            Rx[: j0 - 1] = QDt.take(dofs, axis=1).T
            Rx[: j0 - 1, nu] -= a_post
            Rx[j0 - 1] = 0.0
            wv[: j0 - 1] = w_post
            np.matmul(tasks.J[:k], QDt.T, out=Rx[j0:])
        wv[j0 - 1] = 0.0  # an unused row
        Rx[j0:, nu] += tasks.jd[:k] - tasks.a[:k]
        wv[j0:] = tasks.w[:k]
        Rw = Rx[:, :nu] * wv[:, None]
        PQ = Rw.T @ Rx
        qp.P[:] = PQ[:, :nu]
        qp.Pdiag += TAU_REG
        qp.q[:] = PQ[:, nu]
        # the soles' cones (sole frame) on the world-frame wrench w = -Fn[:nc] [tau; 1]
        C = (self._HR[mode] @ Rb) @ Fn[:nc]
        nh = 16 * len(qp.feet)
        np.negative(C[:, :nu], out=qp.A[:nh])
        qp.b[:nh] = C[:, nu]
        t0 = time.perf_counter()
        tau = qp.solve() if not info else None
        self.solve_times.append(time.perf_counter() - t0)
        if tau is None:
            self.fail += 1
            return self.last_tau / r.gain, self.last_tau
        self.last_tau = tau
        self.last = {"QDt": QDt, "Fn": Fn, "nc": nc, "Z": Z[:n0], "iters": qp.iters}
        return tau / r.gain, tau

    def _posture_perm(self, dofs):
        """The posture rows as the B' rows of the Gram assembly: ``perm`` with
        ``dofs[perm[i]] == act_dof[i]``, or None when the posture is not exactly the actuated
        dofs (then the solveM path)."""
        if dofs is not self._perm_dofs:
            where = {int(x): j for j, x in enumerate(dofs)}
            ok = len(where) == len(dofs) == self.r.nu and all(x in where for x in self._act)
            self._perm = np.array([where[x] for x in self._act], int) if ok else None
            self._perm_dofs = dofs
        return self._perm

    def predicted(self, tau):
        """Joint accelerations (robot dofs) and contact wrenches the QP model predicts for tau
        at the last solved state (before the simulation steps on)."""
        L = self.last
        nu = len(tau)
        f = -(L["Fn"][:, :nu] @ tau + L["Fn"][:, nu])
        if L["QDt"] is not None:
            qdd = L["QDt"][:nu].T @ tau + L["QDt"][nu]
        else:  # M qdd = B tau - h + K' f
            Z, nk = L["Z"], len(f)
            rhs = Z[nk : nk + nu].T @ tau + Z[-1] + Z[:nk].T @ f
            qdd = np.zeros_like(rhs)
            mujoco.mj_solveM(self.r.m, self.r.d, qdd.reshape(1, -1), rhs.reshape(1, -1))
        return qdd[self.sl], f[: L["nc"]]
