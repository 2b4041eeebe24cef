"""The plain baseline of ``specc bench`` (bench/baseline.py) decides realizability as the
brute-force solver does, on random games with both outcomes, and agrees with the engine: its
ratios compare two correct solvers."""

import sys
from pathlib import Path

from bench.baseline import solve_plain
from specc.synth import SynthOptions, solve

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # tests/ (for oracles)
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.randgames import random_game  # noqa: E402


def test_plain_baseline_decides_like_brute_force():
    verdicts = []
    for seed in range(40):
        g = random_game(seed)
        got = solve_plain(g)
        want = BruteForce(g).realizable()
        assert got["realizable"] == want, seed
        assert got["realizable"] == solve(g, SynthOptions(strategy="none")).realizable
        assert got["cpre_steps"] >= 1 and got["peak_nodes"] > 0
        verdicts.append(want)
    assert any(verdicts) and not all(verdicts)  # both outcomes were exercised
