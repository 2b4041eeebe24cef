"""The oracles themselves: the checker rejects broken strategies and counterstrategies (so a
passing check means something), accepts the brute-force solver's strategies and the engine's
counterstrategies, and its cycle test is the exact GR(1) one (a sub-cycle that misses a goal is
caught even when its SCC visits every goal somewhere)."""

import dataclasses
import sys
from pathlib import Path

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.checker import check  # noqa: E402
from oracles.randgames import random_game  # noqa: E402

from specc.ir import (  # noqa: E402
    Clause,
    ExplicitStrategy,
    Game,
    Iff,
    Implies,
    InitMode,
    Node,
    Not,
    Var,
    Variable,
)
from specc.ir.types import BoolType, Owner  # noqa: E402
from specc.synth import SynthOptions, solve  # noqa: E402

E = Variable("e", BoolType(), Owner.ENV)
S = Variable("s", BoolType(), Owner.SYS)


def game(**sections):
    return Game("hand", (E, S), **{k: tuple(Clause(x) for x in v) for k, v in sections.items()})


def strat(kind, nodes, initial):
    return ExplicitStrategy(
        kind,
        (E,),
        (S,),
        [Node(k, 0, (a,), (b,), tuple(succ)) for k, (a, b, succ) in enumerate(nodes)],
        tuple(initial),
    )


def test_brute_force_strategies_pass_and_mutants_fail():
    n_checked = n_mutants = 0
    for seed in range(60):
        g = random_game(seed)
        for mode in InitMode:
            bf = BruteForce(g, mode)
            if not bf.realizable():
                continue
            st = bf.strategy()
            assert check(g, st, mode) == [], (seed, mode)
            n_checked += 1
            # mutant 1: drop an initial node whose env state has no other initial node
            ins = [st.nodes[t].inputs for t in st.initial]
            for t in st.initial:
                if ins.count(st.nodes[t].inputs) == 1 and mode is InitMode.SLUGS:
                    m = dataclasses.replace(st, initial=tuple(x for x in st.initial if x != t))
                    assert check(g, m, mode) != []
                    n_mutants += 1
                    break
            # mutant 2: drop one successor of a node that has some
            for n in st.nodes:
                if n.successors:
                    nodes = list(st.nodes)
                    nodes[n.id] = dataclasses.replace(n, successors=n.successors[1:])
                    assert check(g, dataclasses.replace(st, nodes=nodes), mode) != []
                    n_mutants += 1
                    break
            # mutant 3: a second successor for one env move (a copy of the first successor)
            for n in st.nodes:
                if n.successors:
                    nodes = list(st.nodes)
                    copy = dataclasses.replace(nodes[n.successors[0]], id=len(nodes))
                    nodes.append(copy)
                    nodes[n.id] = dataclasses.replace(n, successors=n.successors + (copy.id,))
                    assert check(g, dataclasses.replace(st, nodes=nodes), mode) != []
                    n_mutants += 1
                    break
    assert n_checked >= 20 and n_mutants >= 40


def test_sub_cycle_missing_a_goal_is_caught():
    # node 0: s=0; env move e'=0 stays in node 0, e'=1 goes to node 1 (s=1), which returns.
    nodes = [(0, 0, [0, 1]), (1, 1, [0, 1])]
    st = strat("strategy", nodes, [0, 1])
    no_assumption = game(sys_liveness=[Var("s")])
    # the SCC {0, 1} satisfies the goal on some edge, but the self-loop 0 -> 0 never does
    assert any("never system liveness" in p for p in check(no_assumption, st))
    # with the assumption GF e, the self-loop (e stays 0) violates the assumption: fine
    with_assumption = game(sys_liveness=[Var("s")], env_liveness=[Var("e")])
    assert check(with_assumption, st) == []


def test_transition_and_initial_problems_are_caught():
    g = game(
        sys_safety=[Iff(Var("s", True), Var("e", True))],
        sys_liveness=[Var("s")],
        env_liveness=[Var("e")],
    )
    good = strat("strategy", [(0, 0, [0, 1]), (1, 1, [0, 1])], [0, 1])
    assert check(g, good) == []
    bad_answer = strat("strategy", [(0, 0, [0, 1]), (1, 0, [0, 1])], [0, 1])
    assert any("SYS_TRANS" in p for p in check(g, bad_answer))
    missing_move = strat("strategy", [(0, 0, [0]), (1, 1, [0, 1])], [0, 1])
    assert any("0 successors" in p for p in check(g, missing_move))
    assert any("no initial node" in p for p in check(g, dataclasses.replace(good, initial=(0,))))
    # robotics reading: every allowed initial state needs a node: (e=0, s=1) has none
    assert any("allowed initial state" in p for p in check(g, good, InitMode.ROBOTICS))


def test_two_successors_for_one_move_are_rejected():
    """A strategy answers each environment move once, a counterstrategy has one successor per
    system answer: a second successor (even an allowed one) is a problem, not a spare."""
    g = game(sys_liveness=[Var("s")])  # any answer is allowed
    good = strat("strategy", [(0, 1, [0, 2]), (0, 1, [0, 2]), (1, 1, [0, 2])], [0, 2])
    assert check(g, good) == []
    # node 0 answers the move e'=0 twice (s'=1 via node 0, s'=0 via node 1): both are legal
    two = strat("strategy", [(0, 1, [0, 1, 2]), (0, 0, [0, 2]), (1, 1, [0, 2])], [0, 2])
    assert any("env move (0,) has 2 successors, want 1" in p for p in check(g, two))
    # the same successor listed twice
    twice = strat("strategy", [(0, 1, [0, 0, 2]), (0, 1, [0, 2]), (1, 1, [0, 2])], [0, 2])
    assert any("has 2 successors, want 1" in p for p in check(g, twice))
    # a counterstrategy with two successors for the system's answer s'=0
    h = game(sys_safety=[Implies(Var("s", True), Var("e", True))], sys_liveness=[Var("s")])
    cs = strat("counterstrategy", [(0, 0, [2]), (0, 1, [2]), (0, 0, [2])], [0, 1])
    assert check(h, cs) == []
    cs2 = strat("counterstrategy", [(0, 0, [2, 3]), (0, 1, [2]), (0, 0, [2]), (0, 0, [2])], [0, 1])
    assert any("system answer (0,) has 2 successors, want 1" in p for p in check(h, cs2))


def test_engine_counterstrategies_pass_and_mutants_fail():
    """The brute force builds strategies only, so counterstrategies come from the engine on the
    random games it cannot win: each passes, and fails with a second successor for one system
    answer (a copy of a successor) or with a successor dropped."""
    n_mutated = 0
    for seed in range(60):
        g = random_game(seed)
        for mode in InitMode:
            if BruteForce(g, mode).realizable():
                continue
            res = solve(g, SynthOptions(init=mode, strategy="explicit", progress=False))
            cs = res.strategy
            assert not res.realizable and cs.kind == "counterstrategy", (seed, mode)
            assert check(g, cs, mode) == [], (seed, mode)
            n = next((n for n in cs.nodes if n.successors), None)
            if n is None:
                continue  # the system is stuck at once: no answer to mutate
            copy = dataclasses.replace(cs.nodes[n.successors[0]], id=len(cs.nodes))
            twice = list(cs.nodes) + [copy]
            twice[n.id] = dataclasses.replace(n, successors=n.successors + (copy.id,))
            assert check(g, dataclasses.replace(cs, nodes=twice), mode) != [], (seed, mode)
            dropped = list(cs.nodes)
            dropped[n.id] = dataclasses.replace(n, successors=n.successors[1:])
            assert check(g, dataclasses.replace(cs, nodes=dropped), mode) != [], (seed, mode)
            n_mutated += 1
    assert n_mutated >= 8, n_mutated  # 11 of the 64 counterstrategies have a successor


def test_counterstrategy_checks():
    # the system may raise s only together with the environment's e; GF s is the only goal
    g = game(sys_safety=[Implies(Var("s", True), Var("e", True))], sys_liveness=[Var("s")])
    # env picks e=0 initially and forever; the system's answers: s'=0 only
    cs = strat("counterstrategy", [(0, 0, [2]), (0, 1, [2]), (0, 0, [2])], [0, 1])
    assert check(g, cs) == []
    assert BruteForce(g).realizable() is False
    # an env liveness GF e makes the same counterstrategy violate the assumptions
    g2 = game(
        sys_safety=[Implies(Var("s", True), Var("e", True))],
        sys_liveness=[Var("s")],
        env_liveness=[Var("e")],
    )
    assert any("never satisfies environment liveness" in p for p in check(g2, cs))
    # a missing initial system choice, and an env move that ENV_TRANS forbids
    assert any("has no node" in p for p in check(g, dataclasses.replace(cs, initial=(0,))))
    g3 = game(
        env_safety=[Var("e", True)],
        sys_safety=[Implies(Var("s", True), Var("e", True))],
        sys_liveness=[Not(Var("s"))],
    )
    assert any("violates ENV_TRANS" in p for p in check(g3, cs))
    # a counterstrategy whose cycle lets the system visit every goal
    g4 = game(sys_liveness=[Not(Var("s"))])
    assert any("satisfies every system liveness" in p for p in check(g4, cs))


def test_brute_force_dead_ends():
    # the system has no legal answer when e' is true: realizable only if the env can avoid it
    g = game(sys_safety=[Not(Var("e", True))])
    assert BruteForce(g).realizable() is False
    g2 = game(env_safety=[Not(Var("e", True))], sys_safety=[Not(Var("e", True))])
    assert BruteForce(g2).realizable() is True
    # an environment without legal moves loses everywhere
    g3 = game(
        env_safety=[Var("e", True), Not(Var("e", True))],
        sys_liveness=[Var("s")],
        sys_safety=[Not(Var("s", True))],
    )
    bf = BruteForce(g3)
    assert bf.realizable() and len(bf.winning) == 4
