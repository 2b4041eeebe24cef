"""A few primal active-set steps for a small dense QP, returned only with a KKT certificate.

``min 1/2 x' P x + q' x  s.t.  A x <= b`` (P positive definite). Start from the unconstrained
minimiser; take the rows it violates as the working set W, solve the equality-constrained
problem on W (range-space form: ``S lam = A_W x0 - b_W``, ``S = A_W P^-1 A_W'``,
``x = x0 - P^-1 A_W' lam``), drop the row with the most negative multiplier or add the most
violated row, and repeat a few times. The answer is returned only when it satisfies the KKT
conditions of the whole problem (every row within ``tol``, the working rows met with
equality, every multiplier ``>= -tol``; stationarity holds by construction): it is then the
QP's unique solution, whatever path led to it. Otherwise (degenerate working sets,
too many changes) the caller falls back to the interior-point solver.

Why: on the Digit-fidelity model the sole's centre of pressure sits at an edge in about half
of the control ticks, so the unconstrained shortcut alone fails there and Clarabel (10
interior-point iterations) dominates the tick; one or two working-set steps usually certify.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import lapack


def certified_qp(P, q, A, b, max_iter: int = 6, tol: float = 1e-9):
    """(x, steps) with x the certified minimiser, or (None, steps)."""
    L, info = lapack.dpotrf(P, lower=1)
    if info:
        return None, 0
    x0 = lapack.dpotrs(L, -q, lower=1)[0]
    scale = tol * (1.0 + np.abs(b))
    slack = A @ x0 - b - scale  # > 0: violated
    worst = int(slack.argmax())
    if slack[worst] <= 0.0:
        return x0, 0
    W = [worst]
    for step in range(1, max_iter + 1):
        iw = np.array(W)  # an index array gathers faster than a list
        Aw = A[iw]
        Y = lapack.dpotrs(L, Aw.T, lower=1)[0]  # P^-1 A_W'
        C, info = lapack.dpotrf(Aw @ Y, lower=1)
        if info:  # dependent rows in the working set
            return None, step
        lam = lapack.dpotrs(C, Aw @ x0 - b[iw], lower=1)[0]
        lams = lam.tolist()  # a few multipliers: plain floats
        neg = min(range(len(lams)), key=lams.__getitem__)
        if lams[neg] < -tol * (1.0 + max(map(abs, lams))):
            W.pop(neg)
            if not W:
                return None, step
            continue
        x = x0 - Y @ lam
        viol = A @ x - b
        if any(abs(v) > s for v, s in zip(viol[iw].tolist(), scale[iw].tolist(), strict=True)):
            return None, step  # ill-conditioned S: the rows are not met
        slack = viol - scale
        worst = int(slack.argmax())
        if slack[worst] <= 0.0:
            return x, step
        if worst in W:
            return None, step
        W.append(worst)
    return None, max_iter
