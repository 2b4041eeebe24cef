"""ALIP model-predictive foot placement over the next N footsteps (casadi QP).

The closed-form law (``controller.alip_foothold``) makes the angular momentum about the next
contact reach its reference at the end of the next step, then clips the foothold to the
leg's reach: when the clip is active the correction is lost. Here the same ALIP model (state
``r = c - p``, ``L = m h v``-like, both 2-D and decoupled per axis; ``r, L`` after ``t``:
``[r; L] <- [[cosh, sinh/(m h lam)], [m h lam sinh, cosh]] [r; L]``; at a touchdown ``r`` jumps
by the step and ``L`` is kept) is rolled over the rest of the current step and the next N
steps, and the N footholds are chosen together:

    min  sum_k |L_k - L_ref_k|^2 / (m h)^2  +  w_f sum_k |f_k - f_plan_k|^2
    s.t. each step inside the leg's reach in its own heading frame (sagittal +-s, lateral
         [lo, hi] on its side) and each foothold at least ``b_safety`` inside every keep-out
         half-plane ``n . f <= d``

with ``L_ref_k`` the same model rolled from the reference state over the planned footholds
(so on plan the answer is the plan, as for the closed form). Like Gibson et al. (2022), who ran
an ALIP MPC on Digit. The QP is built once per horizon length with casadi (parameters:
states, footholds, step times, headings, reach, keep-out) and solved with its ``qrqp``.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np


class AlipMPC:
    def __init__(
        self, mh: float, lam: float, horizon: int = 2, keepout: int = 2, w_f: float = 1e-2
    ):
        self.mh, self.lam, self.N, self.K, self.w_f = (
            float(mh),
            float(lam),
            int(horizon),
            int(keepout),
            w_f,
        )
        self._solvers = {}

    def _build(self, N: int):
        K = self.K
        mh, lam = self.mh, self.lam
        f = ca.SX.sym("f", 2, N)
        P = ca.SX.sym("p", 4 + 4 + 2 + 2 + 2 * N + (N + 1) + N + 3 + N + 3 * K + 1)
        it = iter(range(P.shape[0]))

        def take(n):
            idx = [next(it) for _ in range(n)]
            return P[idx[0] : idx[-1] + 1]

        x_now, x_ref, p0, p0r = take(4), take(4), take(2), take(2)
        fplan = ca.reshape(take(2 * N), 2, N)
        Ts, heads, reach, sides = take(N + 1), take(N), take(3), take(N)
        ko = ca.reshape(take(3 * K), 3, K)
        b_safety = take(1)

        def roll(x, p_st, feet):
            r, L = x[0:2], x[2:4]
            out = []
            for k in range(N + 1):
                c, s = ca.cosh(lam * Ts[k]), ca.sinh(lam * Ts[k])
                r, L = r * c + L * s / (mh * lam), mh * lam * s * r + L * c
                out.append(L)
                if k < N:  # touchdown of foothold k: r measured from the new contact
                    c_pos = p_st + r
                    p_st = feet[:, k]
                    r = c_pos - p_st
            return out

        Lm, Lr = roll(x_now, p0, f), roll(x_ref, p0r, fplan)
        J = sum(ca.sumsqr(Lm[k] - Lr[k]) for k in range(1, N + 1)) / mh**2
        g = []
        for k in range(N):
            J += self.w_f * ca.sumsqr(f[:, k] - fplan[:, k])
            prev = p0 if k == 0 else f[:, k - 1]
            ch, sh = ca.cos(heads[k]), ca.sin(heads[k])
            rel = f[:, k] - prev
            rx, ry = ch * rel[0] + sh * rel[1], -sh * rel[0] + ch * rel[1]
            g += [rx - reach[0], -rx - reach[0], reach[1] - sides[k] * ry, sides[k] * ry - reach[2]]
            g += [ko[0, j] * f[0, k] + ko[1, j] * f[1, k] - ko[2, j] + b_safety for j in range(K)]
        g = ca.vertcat(*g)
        opts = {
            "error_on_fail": False,
            "print_iter": False,
            "print_header": False,
            "print_info": False,
        }
        S = ca.qpsol(
            f"alip_mpc_{N}", "qrqp", {"x": ca.reshape(f, -1, 1), "p": P, "f": J, "g": g}, opts
        )
        return S, g.shape[0]

    def solve(
        self, x_now, x_ref, p0, p0_ref, f_plan, Ts, headings, reach, sides, keepout=(), b_safety=0.0
    ):
        """Footholds (N x 2) for the next N = len(f_plan) <= horizon steps, or None.

        x_now, x_ref: (r_x, r_y, L_x, L_y) of the robot about ``p0`` and of the reference
        about ``p0_ref``; Ts: remaining time of the current step, then each step's T;
        reach: (sagittal, lateral min, lateral max); sides: +1 for a left foot, -1 right;
        keepout: up to ``keepout`` half-planes (n_x, n_y, d) meaning n . f <= d."""
        N = len(f_plan)
        if N not in self._solvers:
            self._solvers[N] = self._build(N)
        S, ng = self._solvers[N]
        ko = np.zeros((self.K, 3))
        ko[:, 2] = 1e6  # unused half-planes never bind
        for j, h in enumerate(list(keepout)[: self.K]):
            ko[j] = h
        p = np.concatenate(
            [
                x_now,
                x_ref,
                p0,
                p0_ref,
                np.asarray(f_plan, float).T.ravel(order="F"),
                Ts,
                headings,
                reach,
                sides,
                ko.T.ravel(order="F"),
                [b_safety],
            ]
        )
        res = S(p=p, lbg=-np.inf, ubg=0.0)
        if not S.stats()["success"]:
            return None
        return np.asarray(res["x"]).reshape(N, 2)


def half_plane_clearance(f, keepout) -> float:
    """Smallest d - n . f over the half-planes (negative: inside the keep-out margin)."""
    return min((h[2] - h[0] * f[0] - h[1] * f[1]) for h in keepout) if keepout else math.inf
