"""A keyframe's bookkeeping (runtime.tamp.keyframes) against a direct computation: the strategy's
input tuple from the codec's named inputs, and a step's outcome from rotating every candidate
cell into the canonical frame and back (iterated quarter turns, ``World.fine_centre``) instead
of the loop's memoised displacement tables."""

import math
import random

import pytest

from runtime.psp import ApexState
from runtime.tamp import frames as F
from runtime.tamp.artifacts import open_artifacts
from runtime.tamp.keyframes import LAT_SIGN, TND_SIGN, CoarseMove, FineState, codec_for

SIDES = ("N", "E", "S", "W")


@pytest.fixture(scope="module")
def arts(small_dir):
    return open_artifacts(small_dir, "table")


def _move(arts, rng):
    """A move of a random action game entered through a random side, at a random fine state."""
    w = arts.world
    f = w.fine
    game, entry = rng.choice(w.action_games), rng.choice(SIDES)
    cell = (rng.randrange(w.rows), rng.randrange(w.cols))
    fs = FineState(
        cell,
        rng.randrange(f.N),
        rng.randrange(f.N),
        rng.randrange(f.H),
        rng.randrange(2),
        rng.randrange(len(f.step_lengths)),
        rng.choice(f.turn_units),
    )
    return CoarseMove(w, arts.actions[game.game], game, entry, "N", fs, psp=None), fs


def _reference(move, fs, di, u, lat, est):
    """The outcome (tnd, lat, absolute state, centre, canonical cell, crossed) computed
    directly, candidate by candidate."""
    w, f, entry = move.world, move.world.fine, move.entry
    fx, fy, h = F.to_canonical(f.N, f.H, entry, fs.fx, fs.fy, fs.h)
    h2 = (h + u) % f.H
    after_turn = u == 0 and fs.last_turn != 0
    lats = (lat,) if lat else ((0, 1, 2) if after_turn else (0,))
    best = None
    for li in lats:
        lx, ly = f.unit[(h2 + LAT_SIGN[li] * f.H // 4) % f.H] if li else (0, 0)
        for ti, sgn in enumerate(TND_SIGN):
            cx = fx + f.nominal[h2][di][0] + sgn * f.unit[h2][0] + lx
            cy = fy + f.nominal[h2][di][1] + sgn * f.unit[h2][1] + ly
            ax, ay, ah = F.from_canonical(f.N, f.H, entry, cx, cy, h2)
            p = w.fine_centre(fs.cell, ax, ay)
            dist = math.hypot(p[0] - est[0], p[1] - est[1])
            if best is None or dist < best[0] - 1e-12:
                crossed = F.region(f.N, cx, cy) == move.exit_offset
                best = (dist, (ti, li, (ax, ay, ah), p, (cx, cy), crossed))
    return best[1]


def test_outcomes_equal_the_direct_rotation_of_every_candidate(arts):
    rng = random.Random(14)
    w = arts.world
    f = w.fine
    for _ in range(400):
        move, fs = _move(arts, rng)
        di, u = rng.randrange(len(f.step_lengths)), rng.choice(f.turn_units)
        lat = rng.choice((0, 0, 1, 2))
        centre = w.fine_centre(fs.cell, fs.fx, fs.fy)
        apex = ApexState(
            foot=(centre[0] + rng.uniform(-1, 1), centre[1] + rng.uniform(-1, 1), 0.0),
            heading=rng.uniform(-math.pi, math.pi),
            stance=rng.choice((1, -1)),
            dy1=rng.uniform(-0.2, 0.2),
            dy2=rng.uniform(0.05, 0.3),
        )
        err = (rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3))
        wp = apex.waypoint()
        est = (wp[0] + err[0], wp[1] + err[1])
        oc = move._outcome(di, u, lat, apex, err)
        ti, li, (ax, ay, ah), p, can, crossed = _reference(move, fs, di, u, lat, est)
        assert (oc.tnd, oc.lat, oc.centre, oc.estimate, oc.canonical, oc.crossed) == (
            ti,
            li,
            p,
            est,
            can,
            crossed,
        )
        assert oc.state == FineState(fs.cell, ax, ay, ah, 1 - fs.st, di, u)
        # the nominal cell the waypoint planner walks to: tnd nominal, no lateral shift
        assert move._nominal_centre(di, u) == w.fine_centre(fs.cell, *_nominal(move, fs, di, u))


def _nominal(move, fs, di, u):
    f = move.world.fine
    fx, fy, h = F.to_canonical(f.N, f.H, move.entry, fs.fx, fs.fy, fs.h)
    h2 = (h + u) % f.H
    nx, ny = f.nominal[h2][di]
    return F.from_canonical(f.N, f.H, move.entry, fx + nx, fy + ny, h2)[:2]


def test_input_tuples_equal_the_codecs_named_inputs(arts):
    rng = random.Random(15)
    w = arts.world
    f = w.fine
    for _ in range(300):
        move, fs = _move(arts, rng)
        tnd, lat = rng.randrange(3), rng.randrange(3)
        codec = codec_for(w, move.game.game)
        x, y, h = F.to_canonical(f.N, f.H, move.entry, fs.fx, fs.fy, fs.h)
        named = codec.inputs(x, y, h, tnd, lat, fs.st, fs.last_d, fs.last_turn)
        assert move._inputs(fs, tnd, lat) == tuple(named[v.name] for v in move.ctl.inputs)
