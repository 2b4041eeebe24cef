"""Controllable regions: the fast synthesis equals a naive fixpoint, post boxes are sound
against integration, and the closed loop reaches T_OWS from every sampled start."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from runtime.psp.regions import (
    Grid,
    RegionParams,
    _hulls,
    composes,
    composition_gaps,
    synthesize_half,
    synthesize_step,
)
from runtime.psp.table1 import _propagate, run_table, simulate

COARSE = RegionParams(hx=0.01, hv=0.02, omega_step=0.1, tau=0.06, substeps=3)


def naive_half(grid, x_foot, target, candidates, p):
    """C_{k+1} = C_k U {B : exists w: box(Post(B, w)) within C_k} (or the target at a
    sub-sample instant), written with explicit loops over cells and corners."""
    omegas = p.omegas()
    dom = candidates | target
    region = target.copy()

    def box(i, j, w, t):
        c, s = math.cosh(w * t), math.sinh(w * t)
        xs, vs = [], []
        for x in (grid.x_lo + i * grid.hx, grid.x_lo + (i + 1) * grid.hx):
            for v in (grid.v_lo + j * grid.hv, grid.v_lo + (j + 1) * grid.hv):
                u = x - x_foot
                xs.append(x_foot + c * u + s / w * v)
                vs.append(w * s * u + c * v)
        ddx = s / w * p.dist_v + (c - 1) * p.dist_x
        ddv = (c - 1) * p.dist_v + s * w * p.dist_x
        i0 = math.floor((min(xs) - ddx - grid.x_lo) / grid.hx)
        i1 = math.floor((max(xs) + ddx - grid.x_lo) / grid.hx)
        j0 = math.floor((min(vs) - ddv - grid.v_lo) / grid.hv)
        j1 = math.floor((max(vs) + ddv - grid.v_lo) / grid.hv)
        if i0 < 0 or j0 < 0 or i1 >= grid.nx or j1 >= grid.nv:
            return None
        return i0, i1, j0, j1

    def inside(b, m):
        return b is not None and m[b[0] : b[1] + 1, b[2] : b[3] + 1].all()

    cells = [
        (i, j)
        for i in range(grid.nx)
        for j in range(grid.nv)
        if candidates[i, j] and not target[i, j]
    ]
    for i, j in cells:
        if any(
            inside(box(i, j, w, p.tau * m / p.substeps), target)
            for w in omegas
            for m in range(1, p.substeps + 1)
        ):
            region[i, j] = True
    while True:
        new = [
            (i, j)
            for i, j in cells
            if not region[i, j]
            and any(
                inside(box(i, j, w, p.tau), region) and inside(box(i, j, w, p.tau), dom)
                for w in omegas
            )
        ]
        if not new:
            return region
        for c in new:
            region[c] = True


def test_fast_synthesis_equals_naive_fixpoint():
    d, (vlo, vhi) = 0.3, (0.3, 0.6)
    g = Grid(-0.05, COARSE.hx, 40, 0.04, COARSE.hv, 60)
    rng = np.random.default_rng(0)
    for x_foot, target in (
        (d, g.box_mask(d - 0.02, d + 0.02, vlo, vhi)),
        (0.0, g.box_mask(0.12, 0.2, 0.5, 0.9)),
    ):
        cand = rng.random((g.nx, g.nv)) < 0.9
        for sweep in (True, False):
            p = RegionParams(**{**COARSE.__dict__, "sweep": sweep})
            fast = synthesize_half(g, x_foot, target, cand | target, p)
            slow = naive_half(g, x_foot, target, cand | target, p)
            assert fast.region.sum() > target.sum() + 20
            assert np.array_equal(fast.region, slow)
            # each admitted cell's control maps into strictly earlier layers or the target
            assert (fast.control[fast.region & ~target] >= 0).all()


def test_post_boxes_contain_integrated_states():
    p = RegionParams()
    g = Grid(-0.03, p.hx, 300, 0.04, p.hv, 320)
    rng = np.random.default_rng(1)
    for _ in range(60):
        i, j = int(rng.integers(20, 280)), int(rng.integers(50, 300))
        w = float(rng.choice(p.omegas()))
        xf = float(rng.choice([0.0, 0.416]))
        uc = np.array([g.x_lo + (i + 0.5) * g.hx - xf])
        vc = np.array([g.v_lo + (j + 0.5) * g.hv])
        ok, i0, i1, j0, j1 = _hulls(g, xf, uc, vc, [w], p.tau, p)
        if not ok[0, 0]:
            continue
        for _ in range(5):
            x0 = g.x_lo + (i + rng.random()) * g.hx
            v0 = g.v_lo + (j + rng.random()) * g.hv
            knots = rng.uniform(-1, 1, (4, 2)) * [p.dist_x, p.dist_v]

            def f(t, s, knots=knots, w=w, xf=xf):
                k = min(int(t / p.tau * 4), 3)  # piecewise-constant disturbance
                return [s[1] + knots[k, 1], w * w * (s[0] + knots[k, 0] - xf)]

            r = solve_ivp(
                f, (0, p.tau), [x0, v0], method="DOP853", rtol=1e-11, atol=1e-12, max_step=p.tau / 8
            )
            xe, ve = r.y[:, -1]
            ie, je = g.cell(xe, ve)
            assert i0[0, 0] <= ie <= i1[0, 0] and j0[0, 0] <= je <= j1[0, 0]


def test_propagate_matches_integration():
    rng = np.random.default_rng(2)
    for _ in range(20):
        x, v, xf = rng.uniform(-0.1, 0.4), rng.uniform(0.2, 1.0), rng.choice([0.0, 0.4])
        w, t = rng.uniform(2.8, 3.5), rng.uniform(0.001, 0.1)
        xt, vt = rng.uniform(-0.01, 0.01), rng.uniform(-0.02, 0.02)
        r = solve_ivp(
            lambda _, s, vt=vt, w=w, xt=xt, xf=xf: [s[1] + vt, w * w * (s[0] + xt - xf)],
            (0, t),
            [x, v],
            method="DOP853",
            rtol=1e-12,
            atol=1e-13,
        )
        assert np.allclose(_propagate(x, v, xf, w, t, xt, vt), r.y[:, -1], atol=1e-10)


@pytest.fixture(scope="module")
def step416():
    return synthesize_step(0.416, (0.45, 0.7))


def test_composition_and_closed_loop_without_jumps(step416):
    reg = step416
    assert reg.composable and reg.t_switch.sum() > 100
    assert reg.coverage((-0.01, 0.01), (0.45, 0.7)) > 0.9
    rng = np.random.default_rng(3)
    g = reg.fhws.grid
    cells = np.argwhere(reg.fhws.region & ~reg.fhws.target)
    for _ in range(150):  # any start in C_FHWS, bounded disturbance: guaranteed to reach T_OWS
        i, j = cells[rng.integers(len(cells))]
        x0 = g.x_lo + (i + rng.random()) * g.hx
        v0 = g.v_lo + (j + rng.random()) * g.hv
        out, info = simulate(reg, x0, v0, 1e9, (0.0, 0.0), rng, noise=True)
        assert out == "controller", (x0, v0, info)


def test_corollary_iv6_composition(step416):
    # T_OWS of a step into [0.45, 0.7] lies in C_FHWS of the same transition repeated, except
    # the top velocity row: from v_apex = 0.7 a disturbance may cross the v_apex,max tangent
    # manifold that bounds T_switch
    gaps = composition_gaps(step416, step416)
    n = int(step416.shws.target.sum())
    assert len(gaps) < 0.05 * n
    assert all(v > 0.7 - 0.01 for _, v in gaps)
    assert composes(step416, step416) == (not gaps)
    narrow = synthesize_step(0.416, (0.45, 0.69))
    assert composes(narrow, step416)


def test_table1_smoke():
    rows = run_table(runs=30, seed=1, d_values=(0.416,), margins=((0.45, 0.7),))
    r = rows[0]
    assert r["controller"] + r["recovered"] + r["failed"] == 30
    assert r["with_recovery_pct"] >= r["controller_pct"] > 50
