"""ALIP-MPC foot placement (casadi): the closed form when nothing binds, and the reach and
keep-out constraints kept when the closed form would break them.

Oracles: the closed-form ALIP law (an independent derivation), and the constraint geometry."""

import math

import numpy as np
import pytest

from runtime.biped.alip_mpc import AlipMPC, half_plane_clearance
from runtime.biped.controller import alip_foothold

MH, LAM = 47.2 * 0.985, math.sqrt(9.81 / 0.985)
REACH = (0.6, 0.05, 0.6)


def _case(rng, push=(0.0, 0.0)):
    c = rng.normal(0, 0.02, 2)
    v = np.array([0.3, 0.05]) + rng.normal(0, 0.04, 2) + push
    piv = np.array([0.0, -0.11])
    cr = c + rng.normal(0, 0.01, 2)
    vr = np.array([0.3, 0.0])
    return c, v, piv, cr, vr


@pytest.mark.parametrize("seed", range(4))
def test_unconstrained_mpc_is_the_closed_form(seed):
    rng = np.random.default_rng(seed)
    c, v, piv, cr, vr = _case(rng)
    fp = np.array([[0.3, 0.11], [0.6, -0.11]])
    reach = {"sagittal": REACH[0], "lateral": REACH[1:], "max_correction": 1.0}
    f_cf, _ = alip_foothold(
        c, piv, MH * v, cr, piv, MH * vr, 0.2, 0.4, MH, LAM, fp[0], 0.0, "left", reach
    )
    for N in (1, 2):
        f = AlipMPC(MH, LAM, horizon=N).solve(
            np.r_[c - piv, MH * v],
            np.r_[cr - piv, MH * vr],
            piv,
            piv,
            fp[:N],
            np.array([0.2] + [0.4] * N),
            np.zeros(N),
            np.array(REACH),
            np.array([1.0, -1.0][:N]),
        )
        assert f[0] == pytest.approx(f_cf, abs=2e-4)


def test_on_plan_the_answer_is_the_plan():
    piv = np.array([0.0, -0.11])
    fp = np.array([[0.3, 0.11], [0.6, -0.11]])
    x = np.r_[np.array([0.05, 0.04]), MH * np.array([0.3, -0.02])]
    f = AlipMPC(MH, LAM).solve(
        x,
        x,
        piv,
        piv,
        fp,
        np.array([0.2, 0.4, 0.4]),
        np.zeros(2),
        np.array(REACH),
        np.array([1.0, -1.0]),
    )
    assert f == pytest.approx(fp, abs=1e-6)


def test_keepout_and_reach_hold_where_the_closed_form_steps_out():
    """A lateral push toward a wall at y = 0.28: the closed form puts the left foot past the
    wall's margin, the MPC keeps b_safety from it and every step inside the reach."""
    rng = np.random.default_rng(7)
    c, v, piv, cr, vr = _case(rng, push=(0.0, 0.35))
    fp = np.array([[0.3, 0.11], [0.6, -0.11]])
    wall, b = [(0.0, 1.0, 0.28)], 0.05
    reach = {"sagittal": REACH[0], "lateral": REACH[1:], "max_correction": 1.0}
    f_cf, _ = alip_foothold(
        c, piv, MH * v, cr, piv, MH * vr, 0.2, 0.4, MH, LAM, fp[0], 0.0, "left", reach
    )
    assert half_plane_clearance(f_cf, wall) < b - 0.02  # the closed form breaks the margin
    f = AlipMPC(MH, LAM).solve(
        np.r_[c - piv, MH * v],
        np.r_[cr - piv, MH * vr],
        piv,
        piv,
        fp,
        np.array([0.2, 0.4, 0.4]),
        np.zeros(2),
        np.array(REACH),
        np.array([1.0, -1.0]),
        wall,
        b,
    )
    for k, fk in enumerate(f):
        assert half_plane_clearance(fk, wall) >= b - 1e-6
        prev = piv if k == 0 else f[k - 1]
        rel = fk - prev
        side = 1.0 if k % 2 == 0 else -1.0
        assert (
            abs(rel[0]) <= REACH[0] + 1e-6 and REACH[1] - 1e-6 <= side * rel[1] <= REACH[2] + 1e-6
        )
    # the correction the wall forbids is carried by the other foot's next step
    assert f[1][1] > fp[1][1] + 0.01
