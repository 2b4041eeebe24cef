"""Property test (issue 2, must-show 4 and 3): on random small games the symbolic engine
(specc.synth.solve) and the explicit brute-force solver (tests/oracles/bruteforce.py, no shared
code) agree on the verdict and on the whole winning region, in both init readings, and every
explicit strategy or counterstrategy the engine produces passes the independent checker."""

import sys
import time
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.checker import check  # noqa: E402
from oracles.randgames import random_game  # noqa: E402

from specc.ir import InitMode  # noqa: E402
from specc.synth import SynthOptions, solve  # noqa: E402

N_GAMES = 500
SEEN = {"games": 0, True: 0, False: 0, "strategies": 0, "counterstrategies": 0, "t0": None}


def run_one(game):
    names = [v.name for v in game.inputs] + [v.name for v in game.outputs]
    for mode in InitMode:
        bf = BruteForce(game, mode)
        res = solve(game, SynthOptions(init=mode, strategy="explicit", progress=False))
        want = bf.realizable()
        assert res.realizable == want, (game.name, mode)
        for x, y in bf.states:
            assert res.is_winning(dict(zip(names, x + y))) == bf.is_winning(x, y), (
                game.name,
                mode,
                x,
                y,
            )
        assert res.count_winning() == len(bf.winning), (game.name, mode)
        for ex in res.winning_examples(3):
            assert bf.is_winning(
                tuple(ex[n] for n in names[: len(game.inputs)]),
                tuple(ex[n] for n in names[len(game.inputs) :]),
            )
        assert res.strategy is not None, (game.name, mode)
        assert res.strategy.kind == ("strategy" if want else "counterstrategy")
        problems = check(game, res.strategy, mode)
        assert problems == [], (game.name, mode, problems[:3])
        SEEN[want] += 1
        SEEN["strategies" if want else "counterstrategies"] += 1
    SEEN["games"] += 1


@settings(
    max_examples=N_GAMES,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=list(HealthCheck),
)
@given(seed=st.integers(min_value=0, max_value=2**31 - 1))
def test_engine_agrees_with_brute_force(seed):
    if SEEN["t0"] is None:
        SEEN["t0"] = time.perf_counter()
    run_one(random_game(seed))


def test_random_games_cover_both_verdicts():
    """Not vacuous: the generator yields realizable and unrealizable games in both readings,
    with dead ends, transition goals and integers (checked on a fixed sample)."""
    verdicts = {True: 0, False: 0}
    for seed in range(40):
        g = random_game(seed)
        for mode in InitMode:
            verdicts[BruteForce(g, mode).realizable()] += 1
    assert verdicts[True] >= 15 and verdicts[False] >= 15, verdicts


def teardown_module(module):
    if SEEN["games"]:
        print(
            f"\noracle property test: {SEEN['games']} games, {SEEN['strategies']} strategies "
            f"and {SEEN['counterstrategies']} counterstrategies checked, "
            f"{time.perf_counter() - SEEN['t0']:.1f} s"
        )


@settings(
    max_examples=120,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=list(HealthCheck),
)
@given(seed=st.integers(min_value=0, max_value=2**31 - 1))
def test_options_keep_strategies_correct(seed):
    """--bias-for-action, the autoref backend, the interleaved and word static orders and the symbolic
    strategy (unrolled by the oracle and checked) on random games; verdicts equal the brute
    force's."""
    from oracles.checker import unroll_symbolic

    game = random_game(seed ^ 0x5EED)
    bf = BruteForce(game, InitMode.SLUGS)
    want = bf.realizable()
    for opts in (
        SynthOptions(strategy="explicit", bias_for_action=True, progress=False),
        SynthOptions(strategy="explicit", backend="autoref", progress=False),
        SynthOptions(strategy="explicit", order="interleave", reorder="off", progress=False),
        SynthOptions(strategy="explicit", order="words", reorder="off", progress=False),
    ):
        res = solve(game, opts)
        assert res.realizable == want, (game.name, opts)
        assert check(game, res.strategy, InitMode.SLUGS) == [], (game.name, opts)
        if want:
            assert res.symbolic is not None
            st_, problems = unroll_symbolic(game, res.symbolic)
            assert problems == [], (game.name, opts, problems[:3])
            assert check(game, st_, InitMode.SLUGS) == [], (game.name, opts)
