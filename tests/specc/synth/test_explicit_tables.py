"""Explicit tables (issue 2): every edge of the table is the symbolic strategy's own answer
(``SymbolicStrategy.step``, CUDD cofactors and ``pick_min``: a path that shares nothing with the
numpy walk), both walks of ``build_explicit`` (joint x'/y' enumeration for wide-input nodes,
per-move enumeration otherwise) give the same table, and the table passes the independent
checker. Counterstrategies under the robotics reading start from every losing initial state
(compared with the brute-force solver)."""

import itertools
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bench import bench_dir  # noqa: E402
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.checker import check  # noqa: E402
from oracles.evaluate import compile_conj, state_values  # noqa: E402
from oracles.randgames import random_game  # noqa: E402

import specc.synth.strategy as strategy_mod  # noqa: E402
from specc.ir import InitMode  # noqa: E402
from specc.synth import SynthOptions, solve  # noqa: E402


def table(s):
    return (s.initial, [(n.goal, n.rank, n.inputs, n.outputs, n.successors) for n in s.nodes])


def assert_edges_follow_symbolic(res, mode):
    sym, strat = res.symbolic, res.strategy
    nodes = strat.nodes
    for t in strat.initial:
        n = nodes[t]
        assert n.goal == 0
        if mode is InitMode.SLUGS:
            assert sym.initial(n.inputs) == (n.outputs, 0), n
    for n in nodes:
        xs = [nodes[c].inputs for c in n.successors]
        assert xs == sorted(xs) and len(set(xs)) == len(xs), n  # sorted by x', one node each
        for c in n.successors:
            m = nodes[c]
            assert sym.step(n.goal, n.inputs, n.outputs, m.inputs) == (m.outputs, m.goal), (n, m)


def solve_both_walks(game, mode, monkeypatch):
    out = []
    for branching in (0, 10**9):  # 0: always joint; huge: always per move
        monkeypatch.setattr(strategy_mod, "JOINT_BRANCHING", branching)
        out.append(solve(game, SynthOptions(init=mode, strategy="explicit", progress=False)))
    return out


@settings(
    max_examples=150,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=list(HealthCheck),
)
@given(seed=st.integers(min_value=0, max_value=2**31 - 1))
def test_random_tables_follow_symbolic_strategy(seed):
    game = random_game(seed ^ 0x7AB1E)
    with pytest.MonkeyPatch.context() as mp:
        for mode in InitMode:
            a, b = solve_both_walks(game, mode, mp)
            assert a.realizable == b.realizable
            assert table(a.strategy) == table(b.strategy), (game.name, mode)
            assert check(game, a.strategy, mode) == [], (game.name, mode)
            if a.realizable:
                assert_edges_follow_symbolic(a, mode)


def test_amba_table_follows_symbolic_strategy(monkeypatch):
    """A wide-input spec (7 environment bits, ~74 moves per node) takes the joint walk."""
    from specc.slugs import read_slugsin

    path = bench_dir() / "specs" / "amba_gr1" / "amba_gr1_2.slugsin"
    game = read_slugsin(str(path))
    ins, outs = [v.name for v in game.inputs], [v.name for v in game.outputs]
    a, b = solve_both_walks(game, InitMode.SLUGS, monkeypatch)
    assert a.realizable
    assert table(a.strategy) == table(b.strategy)
    sym, nodes = a.symbolic, a.strategy.nodes
    # one node per memory state (goal, inputs, outputs): no state is walked twice
    assert len({(n.goal, n.inputs, n.outputs) for n in nodes}) == len(nodes)
    # on a sample of nodes (all 2.6M edges through CUDD cofactors would take minutes): the
    # successors are exactly the environment moves ENV_TRANS allows (the explicit evaluator, in
    # the order of the moves), each answered as the symbolic strategy answers
    env_trans = compile_conj(game.env_safety)
    moves = list(itertools.product(*[tuple(v.domain) for v in game.inputs]))
    for n in nodes[::97]:
        here = state_values(dict(zip(ins, n.inputs)) | dict(zip(outs, n.outputs)))
        allowed = [x2 for x2 in moves if env_trans(here | state_values({}, dict(zip(ins, x2))))]
        assert [nodes[c].inputs for c in n.successors] == allowed, n.id
        for c in n.successors:
            m = nodes[c]
            assert sym.step(n.goal, n.inputs, n.outputs, m.inputs) == (m.outputs, m.goal)


@settings(
    max_examples=150,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=list(HealthCheck),
)
@given(seed=st.integers(min_value=0, max_value=2**31 - 1))
def test_robotics_counterstrategy_starts_from_every_losing_initial_state(seed):
    game = random_game(seed ^ 0xC0DE)
    bf = BruteForce(game, InitMode.ROBOTICS)
    if bf.realizable():
        return
    res = solve(game, SynthOptions(init=InitMode.ROBOTICS, strategy="explicit", progress=False))
    assert not res.realizable
    cs = res.strategy
    assert check(game, cs, InitMode.ROBOTICS) == []
    got = [(cs.nodes[t].inputs, cs.nodes[t].outputs) for t in cs.initial]
    losing = sorted(bf.states[s] for s in bf.init_sys if s not in bf.winning)
    assert got == losing, game.name
