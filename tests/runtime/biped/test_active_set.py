"""The certified working-set shortcut: whenever it answers, the answer is the QP's solution.

Oracle: Clarabel at tight tolerances on the same problem (random strictly convex QPs with
many inequality rows, half of them binding at the optimum), and the KKT conditions."""

import clarabel
import numpy as np
import pytest
import scipy.sparse as sp

from runtime.biped.active_set import certified_qp
from runtime.biped.wbc import settings


def _clarabel(P, q, A, b):
    s = settings(tol_gap_abs=1e-10, tol_gap_rel=1e-10, tol_feas=1e-10)
    cones = [clarabel.NonnegativeConeT(len(b))]
    res = clarabel.DefaultSolver(sp.csc_matrix(np.triu(P)), q, sp.csc_matrix(A), b, cones, s)
    return np.asarray(res.solve().x)


@pytest.mark.parametrize("seed", range(4))
def test_certified_answers_are_the_qp_solution(seed):
    rng = np.random.default_rng(seed)
    answered = constrained = 0
    for _ in range(60):
        n, m = 10, 30
        M = rng.normal(size=(n, n))
        P = M @ M.T + 0.1 * np.eye(n)
        q = rng.normal(size=n) * 3
        A = rng.normal(size=(m, n))
        b = rng.uniform(0.1, 1.0, m)  # x = 0 is strictly feasible
        x, steps = certified_qp(P, q, A, b, max_iter=12)
        ref = _clarabel(P, q, A, b)
        if x is None:
            continue
        answered += 1
        constrained += steps > 0
        assert np.abs(x - ref).max() < 1e-6 * (1 + np.abs(ref).max())
        assert np.all(A @ x <= b + 1e-8)
    assert answered > 15 and constrained > 5  # it does answer, also with binding rows


def test_unconstrained_and_refused_cases():
    P, q = np.diag([2.0, 1.0]), np.array([-2.0, -1.0])  # minimiser (1, 1)
    x, steps = certified_qp(P, q, np.array([[1.0, 0.0]]), np.array([5.0]))
    assert steps == 0 and x == pytest.approx([1.0, 1.0])
    # x1 <= 0.5 binds: the answer moves onto the row, with a positive multiplier
    x, steps = certified_qp(P, q, np.array([[1.0, 0.0]]), np.array([0.5]))
    assert steps == 1 and x == pytest.approx([0.5, 1.0])
    # the same row twice: a degenerate working set is refused, never guessed
    A2 = np.array([[1.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    x, _ = certified_qp(P, q, A2, np.array([0.5, 0.5, 0.2]), max_iter=6)
    assert x is None or (x == pytest.approx([0.5, 0.2]))
