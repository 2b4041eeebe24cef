"""The shipped specs (specs/*.spec, specs/*.structuredslugs) whose games are small enough for
explicit enumeration: the engine agrees with the brute-force solver on the verdict and the
winning region in both init readings, and its strategies pass the checker."""

import math
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.checker import check  # noqa: E402

from specc.ir import InitMode  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
MAX_STATES = 1000
QUICK = {"corridor.spec", "patrol.spec", "warehouse.spec", "corridor.structuredslugs"}
FILES = sorted((ROOT / "specs").glob("*.spec")) + sorted((ROOT / "specs").glob("*.structuredslugs"))
PARAMS = [
    pytest.param(p, id=p.name, marks=[] if p.name in QUICK else [pytest.mark.slow]) for p in FILES
]  # the others take long to lower (action games, belief maps)


@pytest.mark.parametrize("path", PARAMS)
def test_small_shipped_games(path):
    from specc.pipeline import load_games
    from specc.synth import SynthOptions, solve

    games = load_games(str(path))
    small = [g for g in games if math.prod(len(v.domain) for v in g.variables) <= MAX_STATES]
    if not small:
        pytest.skip(f"every game of {path.name} has more than {MAX_STATES} states")
    for g in small:
        names = [v.name for v in g.inputs] + [v.name for v in g.outputs]
        for mode in InitMode:
            bf = BruteForce(g, mode)
            res = solve(g, SynthOptions(init=mode, strategy="explicit", progress=False))
            assert res.realizable == bf.realizable(), (g.name, mode)
            for x, y in bf.states:
                assert res.is_winning(dict(zip(names, x + y))) == bf.is_winning(x, y)
            assert check(g, res.strategy, mode) == [], (g.name, mode)
