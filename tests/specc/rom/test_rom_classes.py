"""specc.rom.classes against the runtime's scalar Algorithm 1 (``runtime.psp.decision.decide_loop``,
one Python iteration per sample, written independently of the numpy closed forms)."""

import math
import random
from dataclasses import replace

import numpy as np
import pytest

from runtime.psp.decision import DecisionParams, decide_loop
from specc import rom
from specc.domain.model import Locomotion

W = math.sqrt(9.81 / 0.985)


def _params(loco, lo, hi):
    """Algorithm 1 over the grid velocities lo..hi only, with the two-feet width limit."""
    return DecisionParams(
        v_min=lo,
        v_max=hi,
        v_switch_max=loco.v_max,
        h_apex=loco.h_apex,
        g=loco.g,
        track=(loco.b_safety, 0.0, math.inf),
    )


def _executable(loco, d, v, dy2, h, st, lo, hi):
    return decide_loop(d, v, 0.1, dy2, st, h, _params(loco, lo, hi)) is not None


def test_safe_plans_is_algorithm_1s_safety():
    rng = random.Random(14)
    loco = Locomotion()
    agree = 0
    for _ in range(1500):
        d = rng.choice(loco.step_lengths)
        h = rng.choice((-22.5, 0.0, 22.5))
        st = rng.choice((1, -1))
        vc, vn = rng.uniform(0.2, 0.7), rng.uniform(0.2, 0.7)
        dy2 = rng.uniform(0.05, 0.2)
        got = bool(rom.safe_plans(d, vc, dy2, vn, W, loco.v_max, loco.b_safety, h, st))
        want = _executable(loco, d, vc, dy2, h, st, vn, vn)
        assert got == want, (d, h, st, vc, vn, dy2)
        agree += got
    assert 150 < agree < 1350  # both outcomes are exercised


def test_speed_classes_partition_the_grid():
    cls = rom.speed_classes(0.2, 0.7)
    assert cls[0][0] == 0.2 and cls[-1][1] == 0.7 and len(cls) == 5
    grid = rom.velocity_grid(0.2, 0.7)
    assert [rom.class_of(float(v), cls) for v in grid] == sorted(
        rom.class_of(float(v), cls) for v in grid
    )
    assert all(rom.class_of(float(v), cls) is not None for v in grid)
    assert rom.class_of(0.75, cls) is None


@pytest.mark.parametrize("seed", [0, 1])
def test_class_transitions_are_sound_and_exact(seed):
    """Brute force on a random robot: a listed target class has a safe sample from every
    velocity of the class and every sampled dy2 of the band; an unlisted one misses some."""
    rng = random.Random(seed)
    loco = replace(
        Locomotion(),
        step_lengths=tuple(sorted(rng.sample([0.18, 0.24, 0.3, 0.36, 0.44], 2))),
        v_apex_min=round(rng.uniform(0.15, 0.25), 2),
        v_apex_max=round(rng.uniform(0.55, 0.75), 2),
        b_safety=round(rng.uniform(0.35, 0.55), 2),
        dy2_d=round(rng.uniform(0.11, 0.15), 2),
        heading_changes=(-20.0, 0.0, 20.0),
    )
    cls = rom.speed_classes(loco.v_apex_min, loco.v_apex_max, n=4)
    trans = rom.class_transitions(loco, cls, n_dy2=3)
    grid = rom.velocity_grid(loco.v_apex_min, loco.v_apex_max)
    dy2s = np.linspace(*rom.dy2_band(loco), 3)
    assert len(trans) == len(loco.step_lengths) * 3 * 2 * len(cls)
    for (d, h, st, c), targets in trans.items():
        vs = [float(v) for v in grid if rom.class_of(float(v), cls) == c]
        for j, (lo, hi) in enumerate(cls):
            every = all(_executable(loco, d, v, float(y), h, st, lo, hi) for v in vs for y in dy2s)
            assert every == (j in targets), (d, h, st, c, j)


def test_table_iii_turns_need_planned_speeds():
    """The module docstring's numbers, checked on Algorithm 1 directly: over the band D, a
    0.21 m turn towards the stance foot is executable from v >= 0.32 m/s only, one away from it
    from v <= 0.48 m/s only (0.45 and 0.54 m/s for 0.42 m steps); the class transitions agree
    (a class lists a target iff every velocity in it is in the executable range)."""
    loco = Locomotion()
    lo, hi = rom.dy2_band(loco)
    assert (round(lo, 3), round(hi, 3)) == (0.092, 0.153)  # v_max tan / w, v_min / (w tan)
    band = np.linspace(lo, hi, 7)
    grid = [round(float(v), 2) for v in rom.velocity_grid(0.2, 0.7)]

    def executable(d, st):
        return [
            v
            for v in grid
            if all(_executable(loco, d, v, float(y), 22.5, st, 0.2, 0.7) for y in band)
        ]

    towards, away = executable(0.21, 1), executable(0.21, -1)  # left turn, left/right stance
    assert towards == [v for v in grid if v >= 0.32] and away == [v for v in grid if v <= 0.48]
    assert executable(0.42, 1)[0] == 0.45 and executable(0.42, -1)[-1] == 0.54
    cls = rom.speed_classes(0.2, 0.7)
    trans = rom.class_transitions(loco, cls)
    for c, (vlo, vhi) in enumerate(cls):
        assert bool(trans[(0.21, 22.5, 1, c)]) == (vlo >= 0.32)
        assert bool(trans[(0.21, 22.5, -1, c)]) == (vhi <= 0.48)
