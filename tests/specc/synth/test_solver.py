"""The GR(1) engine on hand-made games with closed-form answers, both backends, both init
readings; strategies checked by the independent checker in tests/oracles."""

import sys
from pathlib import Path

import pytest

from specc.diagnostics import SpeccError
from specc.ir import (
    FALSE,
    And,
    Arith,
    BoolType,
    Clause,
    Cmp,
    Const,
    Game,
    Iff,
    Implies,
    InitMode,
    IntType,
    Not,
    Or,
    Owner,
    Var,
    Variable,
)
from specc.synth import SynthOptions, solve

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from oracles.checker import check  # noqa: E402

ENV, SYS = Owner.ENV, Owner.SYS
BACKENDS = ("cudd", "autoref")


def C(e):
    return Clause(e)


def eq(a, b):
    return Cmp("==", a, b if not isinstance(b, int) else Const(b))


def counter_game(n, lo=0):
    """The system counts y = lo..lo+n-1 cyclically; goal: y at its maximum."""
    y = Variable("y", IntType(lo, lo + n - 1), SYS)
    nxt = Or(
        (
            And((eq(Var("y"), lo + n - 1), eq(Var("y", True), lo))),
            And(
                (
                    Cmp("<", Var("y"), Const(lo + n - 1)),
                    eq(Var("y", True), Arith("+", Var("y"), Const(1))),
                )
            ),
        )
    )
    return Game(
        "counter",
        (y,),
        sys_init=(C(eq(Var("y"), lo)),),
        sys_safety=(C(nxt),),
        sys_liveness=(C(eq(Var("y"), lo + n - 1)),),
    )


def follow_game(env_live: bool, goal_primed=False):
    """The system copies the environment's bit (it sees x'); goal: y. Realizable iff the
    environment must set x infinitely often."""
    x = Variable("x", BoolType(), ENV)
    y = Variable("y", BoolType(), SYS)
    return Game(
        "follow",
        (x, y),
        sys_safety=(C(Iff(Var("y", True), Var("x", True))),),
        env_liveness=(C(Var("x")),) if env_live else (),
        sys_liveness=(C(Var("y", True) if goal_primed else Var("y")),),
    )


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("n,lo", [(1, 0), (3, 0), (5, -2), (8, 3)])
def test_counter(backend, n, lo):
    g = counter_game(n, lo)
    r = solve(g, SynthOptions(backend=backend))
    assert r.realizable
    assert r.count_winning() == n  # every in-range value is winning, out-of-range bits excluded
    assert r.is_winning({"y": lo}) and not r.is_winning({"y": lo + n})
    assert len(r.strategy) == n
    assert check(g, r.strategy, InitMode.SLUGS) == []
    assert [nd.outputs for nd in r.strategy.nodes] == [(lo + k,) for k in range(n)]


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("mode", list(InitMode))
@pytest.mark.parametrize("primed", [False, True])
def test_follow(backend, mode, primed):
    g = follow_game(True, primed)
    r = solve(g, SynthOptions(backend=backend, init=mode))
    assert r.realizable and r.count_winning() == 4
    assert check(g, r.strategy, mode) == []
    g = follow_game(False, primed)
    r = solve(g, SynthOptions(backend=backend, init=mode))
    assert not r.realizable
    assert r.strategy.kind == "counterstrategy"
    assert check(g, r.strategy, mode) == []
    # the environment keeps x false forever
    assert all(nd.inputs == (0,) for nd in r.strategy.nodes[len(r.strategy.initial) :])


@pytest.mark.parametrize("backend", BACKENDS)
def test_dead_ends(backend):
    x = Variable("x", BoolType(), ENV)
    y = Variable("y", BoolType(), SYS)
    # the system has no legal move: it loses
    g = Game("sysdead", (x, y), sys_safety=(C(FALSE),))
    r = solve(g, SynthOptions(backend=backend))
    assert not r.realizable and r.count_winning() == 0
    assert check(g, r.strategy) == []
    # the environment has no legal move: it loses
    g = Game(
        "envdead", (x, y), env_safety=(C(FALSE),), sys_safety=(C(FALSE),), sys_liveness=(C(FALSE),)
    )
    r = solve(g, SynthOptions(backend=backend))
    assert r.realizable and r.count_winning() == 4
    assert check(g, r.strategy) == []
    # a dead end only after the environment moves to x: the environment wins by moving there
    g = Game("late", (x, y), sys_safety=(C(Implies(Var("x", True), FALSE)),))
    r = solve(g, SynthOptions(backend=backend))
    assert not r.realizable and check(g, r.strategy) == []
    g2 = Game(
        "late2",
        (x, y),
        env_safety=(C(Not(Var("x", True))),),
        sys_safety=(C(Implies(Var("x", True), FALSE)),),
    )
    assert solve(g2, SynthOptions(backend=backend)).realizable


def test_init_readings_differ():
    """y = 1 initially loses (the system must keep y = 1 forever, goal y = 0); SLUGS' reading
    lets the system choose y = 0, the robotics reading requires both initial states to win."""
    y = Variable("y", BoolType(), SYS)
    x = Variable("x", BoolType(), ENV)
    g = Game(
        "init",
        (x, y),
        sys_safety=(C(Implies(Var("y"), Var("y", True))),),
        sys_liveness=(C(Not(Var("y"))),),
    )
    r = solve(g, SynthOptions(init=InitMode.SLUGS))
    assert r.realizable and check(g, r.strategy, InitMode.SLUGS) == []
    assert [nd.outputs for nd in r.strategy.nodes if nd.id in r.strategy.initial] == [(0,), (0,)]
    r = solve(g, SynthOptions(init=InitMode.ROBOTICS))
    assert not r.realizable
    assert check(g, r.strategy, InitMode.ROBOTICS) == []
    assert r.losing_initial_examples(5) == [{"x": 0, "y": 1}, {"x": 1, "y": 1}]
    assert r.winning_examples(2) == [{"x": 0, "y": 0}, {"x": 1, "y": 0}]
    # SLUGS reading fails when for some x no y wins
    g = Game(
        "init2",
        (x, y),
        sys_init=(C(Iff(Var("y"), Var("x"))),),
        sys_safety=(C(Implies(Var("y"), Var("y", True))),),
        sys_liveness=(C(Not(Var("y"))),),
    )
    r = solve(g, SynthOptions())
    assert not r.realizable and r.losing_initial_examples(3) == [{"x": 1}]
    assert check(g, r.strategy, InitMode.SLUGS) == []


def two_goal_game(bias):
    """A robot on a line 0..4 must visit 0 and 4; the environment may block (b) the robot from
    moving, but must unblock infinitely often."""
    b = Variable("b", BoolType(), ENV)
    p = Variable("p", IntType(0, 4), SYS)
    move = Or(
        (
            eq(Var("p", True), Var("p")),
            And(
                (
                    Not(Var("b", True)),
                    Or(
                        (
                            eq(Var("p", True), Arith("+", Var("p"), Const(1))),
                            eq(Var("p", True), Arith("-", Var("p"), Const(1))),
                        )
                    ),
                )
            ),
        )
    )
    return Game(
        "line",
        (b, p),
        sys_init=(C(eq(Var("p"), 2)),),
        sys_safety=(C(move),),
        env_liveness=(C(Not(Var("b"))),),
        sys_liveness=(C(eq(Var("p"), 0)), C(eq(Var("p"), 4))),
    )


@pytest.mark.parametrize("bias", [False, True])
@pytest.mark.parametrize("backend", BACKENDS)
def test_two_goals_and_bias(backend, bias):
    g = two_goal_game(bias)
    r = solve(g, SynthOptions(backend=backend, bias_for_action=bias))
    assert r.realizable and r.count_winning() == 10
    assert check(g, r.strategy) == []
    # symbolic strategy and table agree on every reachable edge
    sym = r.symbolic
    nodes = r.strategy.nodes
    for nd in nodes:
        for s in nd.successors:
            m = nodes[s]
            assert sym.step(nd.goal, nd.inputs, nd.outputs, m.inputs) == (m.outputs, m.goal)
    for k in r.strategy.initial:
        assert sym.initial(nodes[k].inputs) == (nodes[k].outputs, 0)
    assert sym.initial((5,)) is None  # out of domain
    if bias:
        # with bias the robot walks whenever it is not blocked: from p=2 unblocked it moves
        start = nodes[r.strategy.initial[0]]
        nxt = [nodes[s] for s in start.successors if nodes[s].inputs == (0,)][0]
        assert nxt.outputs != start.outputs


def test_backends_agree_on_strategies():
    g = two_goal_game(False)
    a = solve(g, SynthOptions(backend="cudd")).strategy
    b = solve(g, SynthOptions(backend="autoref")).strategy
    assert a.nodes == b.nodes and a.initial == b.initial


def test_strategy_none_and_symbolic():
    g = two_goal_game(False)
    r = solve(g, SynthOptions(strategy="none"))
    assert r.realizable and r.strategy is None and r.symbolic is None
    r = solve(g, SynthOptions(strategy="symbolic"))
    assert r.strategy is None and r.symbolic is not None and r.stats["strategy_nodes"] > 0
    g = follow_game(False)
    r = solve(g, SynthOptions(strategy="none"))
    assert not r.realizable and r.strategy is None
    assert r.count_winning() == 0  # completes the fixpoint lazily after the early exit


def test_limits_raise_clear_errors():
    g = counter_game(64)
    with pytest.raises(SpeccError) as e:
        solve(g, SynthOptions(timeout=0.0))
    assert "timed out" in str(e.value) and e.value.exit_code == 2
    with pytest.raises(SpeccError) as e:
        solve(g, SynthOptions(node_limit=5))
    assert "node limit" in str(e.value)
    with pytest.raises(SpeccError):
        solve(g, SynthOptions(strategy="bogus"))


def test_invalid_game_is_a_diagnostic():
    y = Variable("y", BoolType(), SYS)
    g = Game("bad", (y,), sys_safety=(C(Var("nope")),))
    with pytest.raises(SpeccError):
        solve(g)
