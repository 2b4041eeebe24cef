"""The symbolic strategy in ranked form answers as its determinised BDDs do.

``SymbolicStrategy.step`` and ``initial`` pick from the ranked targets (first target answering
the move, then the lexicographically smallest outputs); ``strategies`` and ``init_bdd`` are the
per-goal relations determinised by ``lexmin``. Here every winning state and every legal move of
small random games (inside the winning region and outside it) is asked of both: the BDD's answer is read off by trying the output tuples in
lexicographic order (brute force over the domains, no ``pick_min``), and the game's goal test
decides the memory. Both target orders (with and without bias for action) are covered.
"""

import itertools
import sys
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.randgames import random_game  # noqa: E402

from specc.synth import SynthOptions, solve  # noqa: E402


def _tuples(vars_):
    return list(itertools.product(*(list(v.domain) for v in vars_)))


def _holds(mgr, bb, u, vals: dict) -> bool:
    """u at source-level values (names ending in ' are the next values)."""
    now = {k: x for k, x in vals.items() if not k.endswith("'")}
    nxt = {k[:-1]: x for k, x in vals.items() if k.endswith("'")}
    return mgr.let(bb.assignment(now) | bb.assignment(nxt, True), u) == mgr.true


def _named(vars_, vals, prime=""):
    return {v.name + prime: x for v, x in zip(vars_, vals)}


def _bdd_answer(sym, j, x, y, x2):
    """The smallest y' (lexicographic) with S_j(x, y, x', y'), or None."""
    rel = sym.rel
    mgr, bb = rel.mgr, rel.bb
    for y2 in _tuples(sym.outputs):  # itertools.product: lexicographic order
        vals = _named(sym.inputs, x) | _named(sym.outputs, y) | _named(sym.inputs, x2, "'")
        vals |= _named(sym.outputs, y2, "'")
        if _holds(mgr, bb, sym.strategies[j], vals):
            return y2, vals
    return None


@settings(
    max_examples=120,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=list(HealthCheck),
)
@given(seed=st.integers(min_value=0, max_value=2**31 - 1), bias=st.booleans())
def test_ranked_answers_equal_determinised_bdds(seed, bias):
    game = random_game(seed ^ 0x5EED)
    res = solve(game, SynthOptions(strategy="symbolic", bias_for_action=bias, progress=False))
    if not res.realizable:
        return
    sym = res.symbolic
    rel = sym.rel
    mgr, bb = rel.mgr, rel.bb
    for x in _tuples(sym.inputs):
        got = sym.initial(x)
        want = None
        if _holds(mgr, bb, rel.env_init, _named(sym.inputs, x)):
            for y in _tuples(sym.outputs):
                if _holds(mgr, bb, sym.init_bdd, _named(sym.inputs, x) | _named(sym.outputs, y)):
                    want = (y, 0)
                    break
        assert got == want, (game.name, x)
    for x, y in itertools.product(_tuples(sym.inputs), _tuples(sym.outputs)):
        for x2 in _tuples(sym.inputs):
            env = _named(sym.inputs, x) | _named(sym.outputs, y) | _named(sym.inputs, x2, "'")
            legal = _holds(mgr, bb, rel.env_trans, env)
            for j in range(sym.n_goals):
                got = sym.step(j, x, y, x2)
                if not legal:
                    assert got is None
                    continue
                ans = _bdd_answer(sym, j, x, y, x2)
                if ans is None:  # outside the winning region: no answer either way
                    assert got is None, (game.name, j, x, y, x2)
                    continue
                y2, vals = ans
                mem = (j + 1) % sym.n_goals if _holds(mgr, bb, rel.sys_live[j], vals) else j
                assert got == (y2, mem), (game.name, j, x, y, x2)


def test_determinised_bdds_are_built_on_demand():
    """``--strategy symbolic`` builds the ranked form only; ``strategies`` (the product
    SYS_TRANS & target, determinised) is computed when first asked for."""
    for seed in range(50):
        res = solve(random_game(seed), SynthOptions(strategy="symbolic", progress=False))
        if res.realizable and res.symbolic.n_goals:
            break
    sym = res.symbolic
    assert sym._strategies is None
    assert len(sym.strategies) == sym.n_goals and sym._strategies is not None
