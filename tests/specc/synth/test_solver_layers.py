"""The under-approximated Y layers of the realizability fixpoint (specc.synth.solver: a layer
without a recycled start takes one step up from the previous layer's X, and a stalled Y is
confirmed by exact layers): the same winning region as the exact layers and as the explicit
brute-force solver, on random games, with the approximation actually taken."""

import sys
import time
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.randgames import random_game  # noqa: E402

from specc.bdd import new_manager  # noqa: E402
from specc.ir import InitMode  # noqa: E402
from specc.synth import SynthOptions, solve, solver  # noqa: E402
from specc.synth.limits import Limits  # noqa: E402
from specc.synth.options import resolve_auto  # noqa: E402


@pytest.fixture(autouse=True)
def approximate_every_layer(monkeypatch):
    """Random games are small: their X descents are short, and the engine's threshold would
    leave most of them exact. The approximation's soundness does not depend on it."""
    monkeypatch.setattr(solver, "APPROX_MIN_STEPS", 1)


def fixpoints(game):
    """Z with and without the approximation, in one manager."""
    opts = resolve_auto(game, SynthOptions(strategy="none", progress=False))
    mgr = new_manager("cudd")
    rel = solver.Relations(game, mgr, opts)
    out = []
    for approx in (True, False):
        solver.APPROX_LAYERS = approx
        try:
            lim = Limits(opts, mgr, time.perf_counter())
            out.append(solver.gr1_fixpoint(rel, opts, lim, record=False, early_exit=False))
        finally:
            solver.APPROX_LAYERS = True
    return out


def test_approximated_layers_reach_the_exact_region():
    approximated = stalled = 0
    for seed in range(400):
        game = random_game(seed, max_side=12)
        fa, fe = fixpoints(game)
        assert fa.Z == fe.Z, game.name
        assert fe.approx_steps == 0
        approximated += fa.approx_steps > 0
        stalled += fa.stalls > 0
    # not vacuous: many games took the short cut, and some needed the exact layer after it
    assert approximated >= 20 and stalled >= 3, (approximated, stalled)


@pytest.mark.parametrize("mode", list(InitMode))
def test_realizability_only_agrees_with_brute_force(mode):
    names = None
    for seed in range(150):
        game = random_game(seed ^ 0xA11, max_side=12)
        names = [v.name for v in game.inputs] + [v.name for v in game.outputs]
        bf = BruteForce(game, mode)
        res = solve(game, SynthOptions(init=mode, strategy="none", progress=False))
        assert res.realizable == bf.realizable(), (game.name, mode)
        assert res.count_winning() == len(bf.winning), (game.name, mode)
        for x, y in bf.states:
            assert res.is_winning(dict(zip(names, x + y))) == bf.is_winning(x, y), game.name
