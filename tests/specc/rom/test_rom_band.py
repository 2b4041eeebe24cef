"""specc.rom.band: the two apex-speed bands against the runtime's scalar Algorithm 1
(``runtime.psp.decision.decide_loop``, one Python iteration per sample) and against a brute-force
search of the fast band."""

import math
import random
from dataclasses import replace

import numpy as np
import pytest

from runtime.psp.decision import DecisionParams, decide_loop
from specc import rom
from specc.domain.model import Locomotion
from specc.rom.band import _keys


def _executable(loco, d, v, dy2, h, st, band):
    """Algorithm 1 over the grid velocities of ``band`` only, with the two-feet width limit."""
    p = DecisionParams(
        v_min=band[0],
        v_max=band[1],
        v_switch_max=loco.v_max,
        h_apex=loco.h_apex,
        g=loco.g,
        track=(loco.b_safety, 0.0, math.inf),
    )
    return decide_loop(d, v, 0.1, dy2, st, h, p) is not None


def _robot(seed):
    rng = random.Random(seed)
    return replace(
        Locomotion(),
        step_lengths=tuple(sorted(rng.sample([0.18, 0.21, 0.26, 0.32, 0.38, 0.44], 3))),
        v_apex_min=round(rng.uniform(0.18, 0.24), 2),
        v_apex_max=round(rng.uniform(0.5, 0.62), 2),
        b_safety=round(rng.uniform(0.4, 0.55), 2),
        heading_changes=(-20.0, 0.0, 20.0),
    )


@pytest.mark.parametrize("seed", [0, 1])
def test_sound_successions_against_scalar_algorithm_1(seed):
    """Listed: from every grid velocity of the source band and every sampled dy2 Algorithm 1
    restricted to the target band has a safe sample; unlisted: some start has none."""
    loco = _robot(seed)
    b = rom.speed_bands(loco, n_dy2=3)
    assert b is not None
    dy2s = np.linspace(*b.dy2, 3)
    grid = rom.velocity_grid(loco.v_apex_min, loco.v_apex_max)
    for d, h, st in _keys(loco):
        for x in (rom.SLOW, rom.FAST):
            src, dst = b.band(x), b.band(rom.band_target(h, st))
            starts = [float(v) for v in grid if src[0] - 1e-9 <= v <= src[1] + 1e-9]
            every = all(_executable(loco, d, v, float(y), h, st, dst) for v in starts for y in dy2s)
            listed = (d, h, st, x, rom.band_target(h, st)) in b.sound
            assert listed == every, (d, h, st, x, src, dst)


def _brute_fast_band(loco, b, n_dy2):
    """The fast band by exhaustive search: the most allowed successions, widest, lowest."""
    w = rom.omega_from_h(loco.h_apex, loco.g)
    grid = rom.velocity_grid(loco.v_apex_min, loco.v_apex_max)
    dy2 = np.linspace(*rom.dy2_band(loco), n_dy2)
    keys = _keys(loco)
    ok = {
        k: rom.safe_plans(
            k[0],
            grid[:, None, None],
            dy2[None, :, None],
            grid[None, None, :],
            w,
            loco.v_max,
            loco.b_safety,
            k[1],
            k[2],
        )
        for k in keys
    }

    def sound(k, X, Y):
        xs = (grid >= X[0] - 1e-9) & (grid <= X[1] + 1e-9)
        ys = (grid >= Y[0] - 1e-9) & (grid <= Y[1] + 1e-9)
        return bool(ok[k][xs][:, :, ys].any(axis=2).all())

    best = None
    n = len(grid)
    for c in range(n):
        for e in range(c, n):
            bands = {rom.SLOW: b.slow, rom.FAST: (grid[c], grid[e])}
            count = sum(
                sound(
                    k2, bands[rom.band_target(k1[1], k1[2])], bands[rom.band_target(k2[1], k2[2])]
                )
                for k1 in keys
                for k2 in keys
                if k2[2] == -k1[2]
            )
            score = (count, e - c, -c)
            if best is None or score > best[0]:
                best = (score, (round(float(grid[c]), 9), round(float(grid[e]), 9)))
    return best[1]


def test_fast_band_is_the_brute_force_choice():
    loco = replace(_robot(3), v_apex_min=0.3, v_apex_max=0.52)
    b = rom.speed_bands(loco, n_dy2=3)
    assert b.fast == _brute_fast_band(loco, b, 3)


def test_table_iii_bands_alternate_like_eqs_8_9():
    """Table III: turns towards the stance foot only from the fast band and with short steps,
    away from it from the slow band with every length (the paper's tiny / medium rule)."""
    b = rom.speed_bands(Locomotion())
    assert b.slow[1] < b.fast[0]
    for st in (1, -1):
        h_towards = 22.5 * st
        assert b.lengths(h_towards, st, rom.SLOW) == ()
        towards = b.lengths(h_towards, st, rom.FAST)
        away = b.lengths(-h_towards, st, rom.SLOW)
        assert towards and min(towards) == 0.21 and max(towards) < max(away)
        assert away == tuple(Locomotion().step_lengths)
        assert b.lengths(0.0, st, rom.FAST) and b.lengths(0.0, st, rom.SLOW)
    lo, hi = b.band(rom.band_target(0.0, 1))
    assert lo <= b.v_start <= hi
