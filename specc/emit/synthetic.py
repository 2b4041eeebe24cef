"""Synthetic explicit strategies (random, reproducible) for tests and benchmarks of the emitters.

They exercise the table formats and the C code at any size without the engine; they are not
the solution of any game (the equivalence tests on real specs use ``specc.synth``)."""

from __future__ import annotations

import random

from specc.ir import BoolType, EnumType, ExplicitStrategy, IntType, Node, Owner, Variable


def default_variables(
    n_bool_in=2, int_in=(-3, 4), n_bool_out=1, enum_out=("a", "b", "c"), int_out=(0, 300)
):
    ins = [Variable(f"x{i}", BoolType(), Owner.ENV) for i in range(n_bool_in)]
    if int_in:
        ins.append(Variable("xi", IntType(*int_in), Owner.ENV))
    outs = [Variable(f"y{i}", BoolType(), Owner.SYS) for i in range(n_bool_out)]
    if enum_out:
        outs.append(Variable("ye", EnumType(tuple(enum_out)), Owner.SYS))
    if int_out:
        outs.append(Variable("yi", IntType(*int_out), Owner.SYS))
    return tuple(ins), tuple(outs)


def random_strategy(
    n_nodes: int,
    seed: int = 0,
    *,
    inputs=None,
    outputs=None,
    branching: float = 0.5,
    n_goals: int = 2,
    n_initial: int = 4,
    dead_ends: float = 0.02,
) -> ExplicitStrategy:
    """A random strategy: every node's successors cover a random subset (about ``branching``)
    of the input tuples that occur, one successor per tuple; a few nodes are dead ends."""
    rng = random.Random(seed)
    if inputs is None or outputs is None:
        inputs, outputs = default_variables()
    in_doms = [v.domain for v in inputs]
    out_doms = [v.domain for v in outputs]
    node_in = [tuple(rng.choice(d) for d in in_doms) for _ in range(n_nodes)]
    node_out = [tuple(rng.choice(d) for d in out_doms) for _ in range(n_nodes)]
    by_input: dict[tuple, list[int]] = {}
    for i, x in enumerate(node_in):
        by_input.setdefault(x, []).append(i)
    tuples = sorted(by_input)
    nodes = []
    for i in range(n_nodes):
        succ = []
        if rng.random() >= dead_ends:
            for x in tuples:
                if rng.random() < branching:
                    succ.append(rng.choice(by_input[x]))
            if not succ:
                succ.append(rng.randrange(n_nodes))
        succ.sort(key=lambda s: (node_in[s], s))
        nodes.append(
            Node(
                id=i,
                goal=rng.randrange(n_goals),
                inputs=node_in[i],
                outputs=node_out[i],
                successors=tuple(succ),
            )
        )
    initial = tuple(rng.sample(range(n_nodes), min(n_initial, n_nodes)))
    return ExplicitStrategy("strategy", tuple(inputs), tuple(outputs), nodes, initial)


class FakeResult:
    """The parts of ``specc.synth.SynthResult`` the emitters read."""

    def __init__(self, game, strategy, realizable=True, symbolic=None, stats=None):
        self.game, self.strategy, self.realizable = game, strategy, realizable
        self.symbolic, self.stats = symbolic, stats or {}


def fake_result(strategy: ExplicitStrategy, name: str = "synthetic", n_goals: int = 2):
    from specc.ir import TRUE, Clause, Game

    game = Game(
        name=name,
        variables=tuple(strategy.inputs) + tuple(strategy.outputs),
        sys_liveness=tuple(Clause(TRUE) for _ in range(n_goals)),
    )
    return FakeResult(
        game,
        strategy,
        realizable=strategy.kind == "strategy",
        stats={"strategy_nodes": len(strategy)},
    )
