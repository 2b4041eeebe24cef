"""specc.rom.kernel: the lateral viability kernel and its keyframe library.

Oracle: the runtime's scalar Algorithm 1 (``runtime.psp.decision.decide_loop``, one sample at a
time, the same closed forms written with ``math``). An adversary walks the library at random
(any keyframe the games may command after the last one); the planner must find, among the grid
velocities, one that ``decide_loop`` certifies safe and whose next state the kernel holds. A
kernel that is not closed, or a library that admits a keyframe the kernel cannot carry, gets
stuck.
"""

from __future__ import annotations

import random
from dataclasses import replace

import numpy as np
import pytest

from runtime.psp.decision import DecisionParams, decide_loop
from specc.domain.model import Locomotion
from specc.rom import FAST, SLOW, band_kind, band_target, lateral_kernel
from specc.rom.kernel import Y_INC, _fixpoint, _successors, from_dict
from specc.rom.limits import velocity_grid
from specc.rom.pendulum import omega_from_h

SMALL = Locomotion(step_lengths=(0.21, 0.42))


@pytest.fixture(scope="module")
def small_kernel():
    k = lateral_kernel(SMALL)
    assert k is not None
    return k


def _params(model, b_safety=None) -> DecisionParams:
    return DecisionParams(
        v_min=model.v_apex_min,
        v_max=model.v_apex_max,
        v_switch_max=model.v_max,
        h_apex=model.h_apex,
        g=model.g,
        track=None if b_safety is None else (b_safety, 0.0, np.inf),
    )


def _walk(model, k, seed, steps=150):
    """The adversary picks library keyframes; the planner picks any kernel-keeping sample
    certified by the scalar Algorithm 1. Returns the number of steps taken."""
    rng = random.Random(seed)
    p = _params(model, model.b_safety)
    v, dy2, stance, label = k.v_start, k.dy2_start, 1, FAST
    for n in range(steps):
        keys = [(d, h) for d, h, s, x in sorted(k.library) if s == stance and x == label]
        assert keys, ("the library is empty after", label, stance)
        d, h = rng.choice(keys)
        options = []
        for vn in velocity_grid(model.v_apex_min, model.v_apex_max):
            q = replace(p, v_min=float(vn), v_max=float(vn))
            dec = decide_loop(d, v, model.dy1_d, dy2, stance, h, q)
            if dec is not None and k.contains(
                band_target(h, stance), -stance, dec.v_apex_n, dec.dy2_n
            ):
                options.append(dec)
        assert options, (n, (d, h, stance), (v, dy2), "no kernel-keeping safe sample")
        dec = rng.choice(options)
        v, dy2, stance, label = dec.v_apex_n, dec.dy2_n, -stance, band_target(h, stance)
    return steps


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_kernel_carries_every_library_succession(small_kernel, seed):
    assert _walk(SMALL, small_kernel, seed) == 150


def test_the_library_keeps_a_straight_step_and_a_turn_each_way(small_kernel):
    k = small_kernel
    after = {x: {(d, h, s) for d, h, s, y in k.library if y == x} for x in (SLOW, FAST)}
    assert any(h == 0.0 for _, h, _ in after[FAST])
    for direction in (1.0, -1.0):
        assert any(h * direction > 0 for _, h, _ in after[FAST] | after[SLOW])
    # after a turn towards the stance foot only a turn away from it (eqs. (8)-(9) pairs)
    assert after[SLOW] and all(band_kind(h, s) == "away" for _, h, s in after[SLOW])


def test_a_towards_turn_then_a_straight_step_has_no_kernel():
    """Why the turns come in pairs: letting a straight step follow a towards turn (so that the
    next towards turn may come one straight step later) leaves no state at all."""
    m = SMALL
    w = omega_from_h(m.h_apex, m.g)
    grid = velocity_grid(m.v_apex_min, m.v_apex_max)
    ys = Y_INC * np.arange(int(2 * m.b_safety / Y_INC) + 1)
    straight = [(float(d), 0.0) for d in m.step_lengths]
    lib = {}
    for s in (1, -1):
        towards = [(0.21, h) for h in (22.5, -22.5) if band_kind(h, s) == "towards"]
        lib[(FAST, s)] = straight + towards
        lib[(SLOW, s)] = list(straight)
    succ = {
        (d, h, s): _successors(m, d, h, s, grid, ys, w) for (x, s), ks in lib.items() for d, h in ks
    }
    K = _fixpoint(lib, succ, (len(grid), len(ys)))
    assert not any(k.any() for k in K.values())
    lib = {key: list(straight) for key in lib}  # straight walking alone keeps a kernel
    assert all(k.any() for k in _fixpoint(lib, succ, (len(grid), len(ys))).values())


def test_the_kernel_round_trips_through_its_json_form(small_kernel):
    k = small_kernel
    back = from_dict(k.as_dict())
    assert back.library == k.library and back.v_start == k.v_start
    assert all(np.array_equal(back.sets[key], k.sets[key]) for key in k.sets)
