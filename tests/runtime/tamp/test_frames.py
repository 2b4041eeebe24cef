"""Fine frames and game selection against the locomotion stage's composition (the oracle)."""

import random

import pytest

from runtime.tamp import frames as F
from runtime.tamp.keyframes import FineState, hand_over
from runtime.tamp.world import load_world
from specc.domain.model import Locomotion
from specc.locomotion import compose as C
from specc.locomotion.model import build_model

SIDES = ("N", "E", "S", "W")


@pytest.fixture(scope="module")
def model():
    return build_model(Locomotion(fine_cells=16, step_lengths=(0.21, 0.42), b_safety=0.4), 2.7)


def test_relative_turns_match(model):
    for entry in SIDES:
        for ex in SIDES:
            assert F.relative_turn(entry, ex) == C.relative_turn(entry, ex)


def test_canonical_frames_match_the_compiler(model):
    rng = random.Random(3)
    for _ in range(400):
        entry = rng.choice(SIDES)
        fx, fy = rng.randrange(-3, 19), rng.randrange(-3, 19)
        h = rng.randrange(model.H)
        assert F.to_canonical(model.N, model.H, entry, fx, fy, h) == C.to_canonical(
            model, entry, fx, fy, h
        )
        assert F.from_canonical(model.N, model.H, entry, fx, fy, h) == C.from_canonical(
            model, entry, fx, fy, h
        )
        assert F.from_canonical(
            model.N, model.H, entry, *F.to_canonical(model.N, model.H, entry, fx, fy, h)
        ) == (fx, fy, h)


def test_hand_over_matches_the_compiler(model):
    """Crossing into the exit cell and re-entering its canonical frame: the runtime's absolute
    bookkeeping (shift the cell, rotate for the new entry side) equals the compiler's."""
    w = None
    rng = random.Random(5)
    for _ in range(300):
        entry = rng.choice(SIDES)
        turn = rng.choice(("straight", "left", "right", "back"))
        ex_can = C.TURNS[turn]
        # a canonical state beyond the canonical exit edge
        dr, dc = {"N": (-1, 0), "E": (0, 1), "S": (1, 0), "W": (0, -1)}[ex_can]
        fx = rng.randrange(model.N) + dc * rng.randrange(1, 3)
        fy = rng.randrange(model.N) + dr * rng.randrange(1, 3)
        fx = fx if dc == 0 else (model.N + rng.randrange(2) if dc > 0 else -1 - rng.randrange(2))
        fy = fy if dr == 0 else (model.N + rng.randrange(2) if dr > 0 else -1 - rng.randrange(2))
        h = rng.randrange(model.H)
        want = C.hand_over(model, turn, fx, fy, h)
        # the runtime: absolute state, absolute exit side, then canonical for the new entry
        ax, ay, ah = F.from_canonical(model.N, model.H, entry, fx, fy, h)
        exit_abs = SIDES[
            (SIDES.index(C.OPPOSITE[entry]) + ("straight", "right", "back", "left").index(turn)) % 4
        ]
        assert F.relative_turn(entry, exit_abs) == turn
        w = w or type("W", (), {"fine": type("F", (), {"N": model.N})})()
        cell, entry2, s2 = hand_over(w, FineState((5, 5), ax, ay, ah, 0, 0, 0), exit_abs)
        got = F.to_canonical(model.N, model.H, entry2, s2.fx, s2.fy, s2.h)
        assert got == want


def test_select_game_serves_what_the_compiler_would(small_dir):
    w = load_world(small_dir / "world.json")
    keys = [(g.turn, g.dz_exit) for g in w.action_games]
    for entry in SIDES:
        for ex in SIDES:
            if ex == entry:  # a reversal: the small robot has no U-turn game, and both say so
                with pytest.raises(KeyError):
                    F.select_game(w, entry, ex, 0.0)
                with pytest.raises(KeyError):
                    C.select_game(keys, entry, ex, 0.0)
                continue
            g = F.select_game(w, entry, ex, 0.0)
            assert w.action_games.index(g) == C.select_game(keys, entry, ex, 0.0)
    with pytest.raises(KeyError):
        F.select_game(w, "S", "N", 0.1)  # the small scene is flat


@pytest.mark.parametrize("N,H", [(16, 16), (7, 8), (5, 4)])
def test_closed_form_rotations_equal_the_iterated_quarter_turns(N, H):
    """canonical_maps (the loop's per-keyframe rotations) against to_/from_canonical, inside
    the cell and beyond its edges."""
    rng = random.Random(N * H)
    for entry in SIDES:
        to_c, from_c = F.canonical_maps(N, H, entry)
        for _ in range(200):
            fx, fy, h = rng.randrange(-2 * N, 3 * N), rng.randrange(-2 * N, 3 * N), rng.randrange(H)
            assert to_c(fx, fy, h) == F.to_canonical(N, H, entry, fx, fy, h)
            assert from_c(fx, fy, h) == F.from_canonical(N, H, entry, fx, fy, h)
