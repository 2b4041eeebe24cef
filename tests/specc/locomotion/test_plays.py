"""Must-show (4): random plays of the synthesized action strategies against random
nondeterministic outcomes (nominal / forward / backward, lateral shift after a turn).

The environment's moves come from ``loco_oracles.step_cells`` (the step in metres rounded to fine
cells, written from the stated semantics, not from the game's tables); a strategy that has no
answer to such a move fails the play, so the game's motion table is checked too. Checked with
independent geometry: the centre of the waypoint's fine cell, in metres, never comes closer than
b_safety to a neighbouring coarse cell that may hold an obstacle (every neighbour but the entry
and the exit cell), never enters another neighbour, and reaches the requested (exit) cell within
K steps, K = the attractor depth of the game's initial states computed on the explicit model (the
engine's strategy follows the attractor layers, so it needs at most that many steps). Plays are
chained across cells with the hand-over of ``specc.locomotion.compose``: every final state maps
to an initial state of the next game.
"""

from __future__ import annotations

import random

import pytest
from loco_oracles import EXIT, SIDE, clearance, coarse_of, step_cells

from specc import synth  # noqa: E402
from specc.locomotion.discrete import LAT, TND
from specc.locomotion.explicit import ExplicitGame
from specc.locomotion.game import action_game


def solve_symbolic(game):
    res = synth.solve(game, synth.SynthOptions(strategy="symbolic", progress=False))
    assert res.realizable
    return res


class Runner:
    def __init__(self, model, turns):
        self.m = model
        self.games, self.res, self.bound = {}, {}, {}
        for t in turns:
            g = action_game(model, t)
            self.games[t] = g
            self.res[t] = solve_symbolic(g)
            eg = ExplicitGame(model, t)
            eg.solve()
            self.bound[t] = eg.max_initial_rank()

    def play(self, turn, start, rng, stats):
        """One coarse move from env state ``start`` (dict); returns the final env state."""
        m, g, sym = self.m, self.games[turn], self.res[turn].symbolic
        names_in = [v.name for v in g.inputs]
        names_out = [v.name for v in g.outputs]
        x = dict(start)
        first = sym.initial(tuple(x[n] for n in names_in))
        assert first is not None, ("no initial action", turn, x)
        y, mem = first
        ys = dict(zip(names_out, y))
        ex = EXIT[turn]
        for step in range(1, self.bound[turn] + 1):
            u, d = ys["dth"], ys["d"]
            assert u in m.turn_units
            h2 = (x["h"] + u) % m.H
            after_turn = u == 0 and x["last_turn"] != 0
            t = rng.choice(TND)
            l = rng.choice(LAT) if after_turn else "none"
            stats[(t, l)] = stats.get((t, l), 0) + 1
            dx, dy = step_cells(m.step_lengths[d], h2 * m.g_deg, m.c, t, l)
            x2 = dict(
                tnd=TND.index(t),
                lat=LAT.index(l),
                st=1 - x["st"],
                last_d=d,
                last_turn=u,
                h=h2,
                fx=x["fx"] + dx,
                fy=x["fy"] + dy,
            )
            nxt = sym.step(mem, tuple(x[n] for n in names_in), y, tuple(x2[n] for n in names_in))
            assert nxt is not None, ("strategy has no answer", turn, x, ys, x2)
            y, mem = nxt
            ys = dict(zip(names_out, y))
            x = x2
            cell = coarse_of(x["fx"], x["fy"], m.N)
            gap = clearance(x["fx"], x["fy"], m.N, m.cell_size, ex)
            stats["min_clearance"] = min(stats.get("min_clearance", gap), gap)
            assert gap >= m.b_safety - 1e-9, x
            assert cell in ((0, 0), SIDE[ex]), ("entered a neighbour that was not requested", x)
            if cell == SIDE[ex]:
                stats["steps"] = stats.get("steps", []) + [step]
                stats.setdefault("moves", {}).setdefault(turn, 0)
                stats["moves"][turn] += 1
                return x
        raise AssertionError(f"{turn}: exit cell not reached within {self.bound[turn]} steps")

    def chain(self, turns, rng, stats):
        m = self.m
        fx, fy, h = rng.choice(sorted(m.entry_states()))
        st = rng.randrange(2)
        # a game starts after a keyframe that leaves the robot in the band it assumes
        firsts = sorted(m.entry_turns[st]) if m.entry_turns is not None else list(m.turn_units)
        x = dict(
            tnd=0,
            lat=0,
            st=st,
            last_d=rng.randrange(len(m.step_lengths)),
            last_turn=rng.choice(firsts),
            h=h,
            fx=fx,
            fy=fy,
        )
        for turn in turns:
            x = self.play(turn, x, rng, stats)
            fx, fy, h = m.hand_over(EXIT[turn], x["fx"], x["fy"], x["h"])
            assert (fx, fy, h) in m.entry_states()
            x = dict(x, tnd=0, lat=0, fx=fx, fy=fy, h=h)


@pytest.fixture(scope="module")
def straight_runner(small_model):
    return Runner(small_model, ["straight"])


def _agree(m, turn, g, res, seed, samples=300):
    """Same verdict and the same winning states (sampled) from two independent solvers."""
    eg = ExplicitGame(m, turn)
    eg.solve()
    assert eg.realizable() and res.realizable
    rng = random.Random(seed)
    off = m.margin
    n_win = n = 0
    while n < samples:
        s = {v.name: rng.choice(list(v.domain)) for v in g.variables}
        if not eg.inside[s["fy"] + off, s["fx"] + off]:
            # outside the allowed set the engine may win by an environment dead end; in the
            # exit cell the explicit model stops while the GR(1) play goes on (its next state
            # must cross again, in the band the next game starts in)
            continue
        lti, ui = eg.units.index(s["last_turn"]), eg.units.index(s["dth"])
        n += 1
        want = bool(eg.win[s["fy"] + off, s["fx"] + off, s["h"], s["st"], lti, s["d"], ui])
        assert res.is_winning(s) == want, s
        n_win += want
    assert 0 < n_win < n  # both kinds were sampled


def test_engine_and_explicit_model_agree_on_the_winning_region(small_model, straight_runner):
    r = straight_runner
    _agree(small_model, "straight", r.games["straight"], r.res["straight"], 5)


def test_random_plays_straight_small(straight_runner):
    r = straight_runner
    rng = random.Random(1)
    stats = {}
    for _ in range(12):
        r.chain(["straight"] * 4, rng, stats)
    assert len(stats["steps"]) == 48
    assert max(stats["steps"]) <= r.bound["straight"]
    assert stats.get(("forward", "none")) and stats.get(("backward", "none"))


@pytest.mark.slow
def test_random_plays_all_moves_small(small_model):
    r = Runner(small_model, ["straight", "left", "right"])
    rng = random.Random(2)
    stats = {}
    for _ in range(30):
        r.chain([rng.choice(["straight", "left", "right"]) for _ in range(6)], rng, stats)
    assert any(k[1] != "none" for k in stats if isinstance(k, tuple))  # lateral shifts happened


@pytest.fixture(scope="module")
def uturn_model():
    """Table III with 16 x 16 fine cells (0.219 m) per 3.5 m cell, without the keyframe
    library's rules (every keyframe executable, as for a robot whose lateral kernel admits them
    all): a cheap model whose entry contract survives the U-turn, for the U-turn game's
    encoding. (With the library no shipped robot can turn back inside a cell.)"""
    from dataclasses import replace

    from specc.domain.model import Locomotion
    from specc.locomotion.compose import ALL_TURNS, entry_contract
    from specc.locomotion.model import build_model

    m = replace(build_model(Locomotion(fine_cells=16), 3.5), turn_rules=(), entry_turns=None)
    E, _ = entry_contract(m, turns=ALL_TURNS)
    assert E
    return m


@pytest.fixture(scope="module")
def uturn_runner(uturn_model):
    return Runner(uturn_model, ["back", "left"])


def test_engine_and_explicit_model_agree_on_the_u_turn(uturn_model, uturn_runner):
    r = uturn_runner
    _agree(uturn_model, "back", r.games["back"], r.res["back"], 6)


def test_random_plays_u_turn(uturn_model, uturn_runner):
    """U-turns chained with the other moves: the robot leaves through the side it entered,
    keeping b_safety from the three other sides and the four diagonal neighbours."""
    m, r = uturn_model, uturn_runner
    rng = random.Random(4)
    stats = {}
    for _ in range(8):
        r.chain(["back", rng.choice(["back", "left"]), "back"], rng, stats)
    assert stats["moves"]["back"] >= 16
    assert stats["min_clearance"] >= m.b_safety - 1e-9


@pytest.fixture(scope="module")
def paper_model():
    from specc.domain.model import Locomotion
    from specc.locomotion.compose import entry_contract
    from specc.locomotion.model import build_model

    m = build_model(Locomotion())
    E, _ = entry_contract(m)  # the compiler's contract: no U-turn fits with the library
    assert E
    return m


@pytest.mark.slow
def test_random_plays_paper_26x26(paper_model):
    """The paper's parameters (Table III, 26 x 26), the three relative moves it has games for,
    300 coarse moves (``pytest -m slow -k paper tests/specc/locomotion/test_plays.py``)."""
    turns = ["straight", "left", "right"]
    r = Runner(paper_model, turns)
    rng = random.Random(3)
    stats = {}
    for _ in range(50):
        r.chain([rng.choice(turns) for _ in range(6)], rng, stats)
    assert len(stats["steps"]) == 300
    assert set(stats["moves"]) == set(turns)
    assert max(stats["steps"]) <= max(r.bound.values())
    assert stats["min_clearance"] >= paper_model.b_safety - 1e-9
    for outcome in [
        ("forward", "none"),
        ("backward", "none"),
        ("nominal", "left"),
        ("nominal", "right"),
    ]:
        assert stats.get(outcome), outcome
    print(
        "plays:",
        len(stats["steps"]),
        "moves",
        stats["moves"],
        "steps max",
        max(stats["steps"]),
        "min clearance",
        round(stats["min_clearance"], 3),
        {
            f"{t}/{l}": v
            for (t, l), v in sorted(k for k in stats.items() if isinstance(k[0], tuple))
        },
    )
