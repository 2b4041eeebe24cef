"""The generated-C sweep (runtime/psp/csweep.py) against the numpy sweep: every row bit-identical, on random
steps with every cost term and safety condition the C code has (tracking penalty, v_band, c4,
turning steps, the relaxed leg-crossing plan), and ``decide`` / ``ranked`` the same decisions
either way. The numpy sweep is itself pinned to the scalar loop and to brute force over
``specc.rom.plan_step`` (test_decision.py)."""

import math
from dataclasses import replace
from itertools import islice

import numpy as np
import pytest

from runtime.psp import TABLE_III, TABLE_III_STEERING, csweep
from runtime.psp import decision as D

ROBOT = {
    "v_apex": [0.2, 0.7],
    "v_max": 1.0,
    "dy1": 0.1,
    "dy2": 0.14,
    "h_apex": 0.985,
    "g": 9.81,
    "heading_changes": [-22.5, 0, 22.5],
}
TRACKED, TRACKED_STEERING = D.params_from_robot(ROBOT, b_safety=0.3)
PARAMS = [
    TABLE_III,
    TABLE_III_STEERING,
    TRACKED,
    TRACKED_STEERING,
    replace(TRACKED, v_band=(0.3, 0.5), c_band=2.0),
    replace(TABLE_III, c4=2.0, W_d=0.3, v_inc=0.007),
]


def _cases(n, seed):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        turn = rng.random() < 0.5
        yield (
            float(rng.choice([0.1, 0.21, 0.31, 0.42, 0.52, 0.7])),
            float(rng.uniform(0.15, 0.75)),
            float(rng.uniform(-0.1, 0.25)),
            float(rng.uniform(0.02, 0.25)),
            int(rng.choice([-1, 1])),
            float(rng.choice([-22.5, 22.5, -45.0, 10.0])) if turn else 0.0,
        )


@pytest.fixture(scope="module")
def kernel():
    k = csweep.kernel()
    if k is None:
        pytest.skip("no C compiler: the numpy sweep runs (nothing to compare)")
    return k


def _same(a, b):
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and a.tobytes() == b.tobytes()
    return a == b or (a is None and b is None)


@pytest.mark.parametrize("k", range(len(PARAMS)))
@pytest.mark.parametrize("cross", [False, True])
def test_every_row_is_bit_identical(kernel, k, cross):
    p = PARAMS[k]
    n_safe = 0
    for c in _cases(100, k):
        st = D._start(*c[:6], p.omega)
        if st is None:
            continue
        a = D._numpy_sweep(st, c[4], p, cross)
        b = kernel.sweep(st, c[4], p, cross, *D._samples(p)[:2], D.TRACK_PENALTY)
        assert len(a) == len(b)
        for j, (x, y) in enumerate(zip(a, b)):
            assert _same(x, y), (j, c)
        _, i, n_ok = kernel.evaluate(st, c[4], p, cross, *D._samples(p)[:2], D.TRACK_PENALTY)
        assert (i, n_ok) == (int(a[1].argmin()), int(a[2].sum())), c
        n_safe += int(a[2].any())
    assert n_safe > 15  # the cases exercise safe samples, not only rejections


@pytest.mark.parametrize("k", range(len(PARAMS)))
def test_decide_and_ranked_agree_with_numpy(kernel, k):
    p = PARAMS[k]
    for c in _cases(60, 100 + k):
        D._SWEEPS.clear()
        fast = D.decide(*c, p=p)
        ranked_fast = list(islice(D.ranked(*c, p=p), 12))
        try:
            csweep.use("numpy")
            D._SWEEPS.clear()
            slow = D.decide(*c, p=p)
            ranked_slow = list(islice(D.ranked(*c, p=p), 12))
        finally:
            csweep.use("c")
        assert repr(fast) == repr(slow), c  # repr: signed zeros and NaNs compare too
        assert repr(ranked_fast) == repr(ranked_slow), c
        if fast is not None:
            assert ranked_fast[0] == fast
            assert math.isfinite(fast.cost)


@pytest.mark.parametrize("k", [2, 3, 4])
def test_the_loops_decision_equals_the_scalar_loop(k):
    """The TAMP loop's parameters (Proposition V.1 penalty, the 2 b_safety width bound, v_band)
    through the default kernel against ``decide_loop``, Algorithm 1 written one sample at a
    time with ``math``: the same sample, the same plan."""
    p = PARAMS[k]
    found = 0
    for c in _cases(200, 300 + k):
        D._SWEEPS.clear()
        a, b = D.decide(*c, p=p), D.decide_loop(*c, p=p)
        assert (a is None) == (b is None), c
        if a is None:
            continue
        found += 1
        assert a.n_viable == b.n_viable, c
        if a.index != b.index:  # only a floating-point tie may differ
            assert a.cost == pytest.approx(b.cost, abs=1e-9), c
            continue
        for f in ("v_apex_n", "cost", "x_switch", "t_fhws", "t_shws", "dy1_n", "dy2_n"):
            assert getattr(a, f) == pytest.approx(getattr(b, f), abs=1e-9), (f, c)
        assert a.violation == pytest.approx(b.violation, abs=1e-9), c
    assert found > 30


def test_the_generated_argmin_is_numpys():
    """The comparison chain the generated code uses for Algorithm 1's argmin, on costs with
    ties, infinities and NaNs (numpy takes the first minimum, or the first NaN)."""
    ca = pytest.importorskip("casadi")  # the code generator (an optional dependency)
    n = 9
    x = ca.SX.sym("c", n)
    f = ca.Function("f", [x], [csweep.argmin_fold(x, n)])
    rng = np.random.default_rng(3)
    pool = [0.0, 1.0, 1.0, 2.5, math.inf, math.nan, 0.5]
    for _ in range(400):
        c = rng.choice(pool, n)
        assert int(f(c)) == int(np.argmin(c)), c


def test_the_memo_answers_what_a_fresh_evaluation_does():
    """decide and ranked from the memo (filled past its size, so entries are evicted too) are
    the decisions of a fresh evaluation, in either kernel."""
    p = TRACKED_STEERING
    cases = list(_cases(2 * D.MEMO, 7))

    def both(c):
        return D.decide(*c, p=p), list(islice(D.ranked(*c, p=p), 6))

    D._SWEEPS.clear()
    warm = [both(c) for c in cases]
    again = [both(c) for c in reversed(cases)][::-1]
    assert len(D._SWEEPS) <= D.MEMO
    fresh = []
    for c in cases:
        D._SWEEPS.clear()
        fresh.append(both(c))
    assert repr(warm) == repr(again) == repr(fresh)
    assert sum(d is not None for d, _ in fresh) > 20
