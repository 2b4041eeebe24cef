"""The solver's transition clusters (``specc.synth.solver._clusters``).

Under dynamic reordering each side's safety clauses are conjoined in a balanced tree, and a
product above the cluster bound is not formed: its two operands stay separate clusters. No game
of the default suite has a product that reaches the real bound (5,000 nodes), so these tests
lower it until the split branch runs: the clusters must still conjoin to the whole relation,
and the engine on split relations must agree with the brute-force solver."""

import sys
from pathlib import Path

import pytest

from specc.bdd import new_manager
from specc.ir import InitMode
from specc.synth import SynthOptions, solve
from specc.synth import solver as solver_mod
from specc.synth.options import resolve_auto

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.checker import check  # noqa: E402
from oracles.randgames import random_game  # noqa: E402


def _parts(mgr, n=8):
    """Relations between two words a and b (each part a small BDD, the product a large one:
    a_i <-> b_(n-1-i) under the declared order a0..a(n-1) b0..b(n-1))."""
    a = [f"a{i}" for i in range(n)]
    b = [f"b{i}" for i in range(n)]
    mgr.declare(*a, *b)
    parts = [mgr.iff(mgr.var(a[i]), mgr.var(b[n - 1 - i])) for i in range(n)]
    parts += [mgr.var(a[i]) | mgr.var(b[i]) for i in range(0, n, 3)]
    return parts


@pytest.mark.parametrize("limit", [1, 4, 16, 64, 10**6])
def test_clusters_conjoin_to_the_relation(limit):
    mgr = new_manager("cudd")
    parts = _parts(mgr)
    clusters = solver_mod._clusters(mgr, parts, limit)
    assert mgr.conj(clusters) == mgr.conj(parts)
    # a cluster is one of the clauses, or a product that fits the bound
    assert all(c in parts or c.dag_size <= limit for c in clusters)
    if limit == 10**6:
        assert len(clusters) == 1  # every product fits: the monolithic conjunction
    else:
        assert len(clusters) > 1, limit  # the split branch ran


def _split(game, limit, monkeypatch):
    """The relations the engine builds for ``game`` under dynamic reordering with ``limit``."""
    monkeypatch.setattr(solver_mod, "CLUSTER_NODES", limit)
    opts = resolve_auto(game, SynthOptions(reorder="dynamic", progress=False))
    mgr = new_manager(opts.backend)
    mgr.set_reordering(True)
    return solver_mod.Relations(game, mgr, opts)


SEEDS = range(40)


def test_split_relations_solve_like_the_brute_force(monkeypatch):
    split_games = 0
    for seed in SEEDS:
        game = random_game(seed ^ 0xC1)
        rel = _split(game, 3, monkeypatch)
        mgr = rel.mgr
        if len(rel.env_clusters) + len(rel.sys_clusters) > 2:
            split_games += 1
        assert mgr.conj(rel.env_clusters) == mgr.conj(rel.env_parts)
        assert mgr.conj(rel.sys_clusters) == mgr.conj(rel.sys_parts)
        for mode in InitMode:
            bf = BruteForce(game, mode)
            res = solve(game, SynthOptions(init=mode, reorder="dynamic", progress=False))
            assert res.realizable == bf.realizable(), (game.name, mode)
            assert res.count_winning() == len(bf.winning), (game.name, mode)
            assert check(game, res.strategy, mode) == [], (game.name, mode)
    assert split_games >= len(SEEDS) // 4  # the split branch ran on many games
