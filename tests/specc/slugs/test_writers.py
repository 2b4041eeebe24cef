"""Writers: read -> write -> read gives an equivalent game (explicit evaluator on random
assignments), sizes stay linear, verdicts survive the bit-level encoding, SLUGS JSON layout."""

import json
import random
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bench import bench_dir  # noqa: E402
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.equiv import compare, slugs_bits  # noqa: E402
from oracles.randgames import random_game  # noqa: E402

from specc.diagnostics import SpeccError  # noqa: E402
from specc.ir import (  # noqa: E402
    And,
    Clause,
    Cmp,
    Const,
    Game,
    InitMode,
    Ite,
    Or,
    Var,
    Variable,
)
from specc.ir.types import BoolType, EnumType, IntType, Owner  # noqa: E402
from specc.slugs import (  # noqa: E402
    parse_slugsin,
    parse_structuredslugs,
    read_slugsin,
    read_structuredslugs,
    strategy_to_slugs_json,
    write_slugsin,
    write_structuredslugs,
)


def _bench_files(patterns, max_size):
    bench = bench_dir()
    out = []
    for pat in patterns:
        out += [f for f in sorted((bench / "specs").rglob(pat)) if f.stat().st_size <= max_size]
    return out


@pytest.mark.parametrize(
    "max_size", [pytest.param(12_000), pytest.param(10**9, marks=pytest.mark.slow)]
)
def test_slugsin_round_trip_on_shared_files(max_size):
    rng = random.Random(1)
    files = _bench_files(["*.slugsin", "*.txt"], max_size)
    n = 0
    for f in files:
        try:
            g = read_slugsin(f)
        except SpeccError:
            continue  # unsupported sections (listed in test_bench_verdicts)
        g2 = parse_slugsin(write_slugsin(g), "rt.slugsin")
        assert [v.name for v in g2.inputs] == [v.name for v in g.inputs]
        assert [v.name for v in g2.outputs] == [v.name for v in g.outputs]
        assert compare(g, g2, rng, 25) == [], f.name
        n += 1
    assert n >= 25


@pytest.mark.parametrize(
    "max_size", [pytest.param(5_000), pytest.param(10**9, marks=pytest.mark.slow)]
)
def test_structured_round_trips_on_shared_files(max_size):
    rng = random.Random(2)
    for f in _bench_files(["*.structure*slugs"], max_size):
        g = read_structuredslugs(f)
        gb = parse_slugsin(write_slugsin(g))
        assert compare(g, gb, rng, 25, slugs_bits(g)) == [], f.name
        gs = parse_structuredslugs(write_structuredslugs(g))
        assert [(v.name, v.type) for v in gs.variables] == [(v.name, v.type) for v in g.variables]
        assert compare(g, gs, rng, 25) == [], f.name


@pytest.mark.parametrize("seed", range(60))
def test_random_games_round_trip(seed):
    g = random_game(seed, max_side=16, depth=4)
    rng = random.Random(seed)
    gb = parse_slugsin(write_slugsin(g))
    assert compare(g, gb, rng, 150, slugs_bits(g)) == []
    try:
        text = write_structuredslugs(g)
    except SpeccError as e:
        assert e.diagnostics[0].code == "E0120"  # integer if-then-else has no infix form
        assert "if-then-else" in e.diagnostics[0].message
        return
    gs = parse_structuredslugs(text)
    assert compare(g, gs, rng, 150) == []


@pytest.mark.parametrize("seed", range(25))
def test_bit_level_encoding_keeps_the_verdict(seed):
    """Domain constraints sit on the owner's side: the .slugsin game (with out-of-range bit
    patterns excluded by them) has the same verdict as the integer game, in both readings."""
    g = random_game(seed + 500, max_side=6, depth=3)
    gb = parse_slugsin(write_slugsin(g))
    for mode in InitMode:
        assert BruteForce(g, mode).realizable() == BruteForce(gb, mode).realizable(), mode


def test_enums_are_written_as_integers():
    E = EnumType(("red", "green", "blue"))
    v = Variable("light", E, Owner.ENV)
    w = Variable("go", BoolType(), Owner.SYS)
    g = Game(
        "enum",
        (v, w),
        sys_safety=(
            Clause(
                Or(
                    (
                        Cmp("!=", Var("light", True), Const(0, E)),
                        Cmp("==", Var("go", True), Const(False)),
                    )
                )
            ),
        ),
        sys_liveness=(Clause(Var("go")),),
    )
    text = write_structuredslugs(g)
    assert "# light: enum 0=red, 1=green, 2=blue" in text and "light:0...2" in text
    gs = parse_structuredslugs(text)
    assert gs.variables[0].type == IntType(0, 2)
    assert compare(g, gs, random.Random(0), 100) == []
    gb = parse_slugsin(write_slugsin(g))
    assert compare(g, gb, random.Random(0), 100, slugs_bits(g)) == []
    assert "## Variable limits: 0<=light'<=2" in write_slugsin(g)


def _shared_chain(n):
    x, y = Var("a"), Var("c", True)
    e = x
    for _ in range(n):
        e = And((e, Or((e, y))))  # tree expansion doubles at every level
    return e


def test_sizes_are_linear_and_writers_iterative():
    a = Variable("a", BoolType(), Owner.ENV)
    c = Variable("c", BoolType(), Owner.SYS)
    n = 1500
    g = Game("dag", (a, c), sys_safety=(Clause(_shared_chain(n)),))
    text = write_slugsin(g)
    assert len(text) < 60 * n
    gb = parse_slugsin(text)
    assert compare(g, gb, random.Random(0), 20) == []
    with pytest.raises(SpeccError) as ei:
        write_structuredslugs(g)
    assert ei.value.diagnostics[0].code == "E0120"
    big = And(tuple(Var("a") if k % 2 else Var("c", True) for k in range(100_000)))
    g2 = Game("wide", (a, c), sys_safety=(Clause(big),))
    assert len(write_slugsin(g2)) < 20 * 100_000
    assert len(write_structuredslugs(g2)) < 10 * 100_000


def test_integer_arithmetic_is_exact_in_slugsin():
    x = Variable("x", IntType(-3, 4), Owner.ENV)
    y = Variable("y", IntType(0, 5), Owner.SYS)
    from specc.ir import Arith

    e = And(
        (
            Cmp("==", Arith("-", Var("x"), Var("y", True)), Const(-8)),
            Cmp("<", Arith("*", Const(-3), Var("x", True)), Arith("+", Var("y"), Const(1))),
        )
    )
    ite = Cmp(">=", Ite(Var("x", True), Arith("-", Var("y"), Const(2)), Const(-7)), Var("x"))
    g = Game("arith", (x, y), sys_safety=(Clause(e), Clause(ite)))
    gb = parse_slugsin(write_slugsin(g))
    assert compare(g, gb, random.Random(5), 400, slugs_bits(g)) == []


def test_unwritable_names_are_refused():
    g = Game("bad", (Variable("a b", BoolType(), Owner.ENV),))
    with pytest.raises(SpeccError):
        write_slugsin(g)
    with pytest.raises(SpeccError):
        write_structuredslugs(g)
    g = Game(
        "clash", (Variable("x", IntType(0, 3), Owner.ENV), Variable("x@1", BoolType(), Owner.SYS))
    )
    with pytest.raises(SpeccError):
        write_slugsin(g)


def test_slugs_json_layout_and_bits():
    bench = bench_dir()
    g = read_structuredslugs(bench / "specs" / "corridor.structuredslugs")
    st = BruteForce(g).strategy()
    text = strategy_to_slugs_json(st, g)
    assert text.startswith(
        '{"version": 0,\n "slugs": "0.0.1",\n\n "variables": ["blocked", '
        '"pos@0.0.3", "pos@1"],\n\n "nodes": {\n"0": {\n\t"rank": '
    )
    assert text.endswith("}}\n")
    d = json.loads(text)
    assert sorted(d) == ["nodes", "slugs", "variables", "version"]
    assert list(d["nodes"]) == [str(k) for k in range(len(st.nodes))]
    for node in st.nodes:
        j = d["nodes"][str(node.id)]
        assert j["trans"] == list(node.successors) and j["rank"] == node.goal
        blocked, b0, b1 = j["state"]
        assert (blocked, b0 + 2 * b1) == (node.inputs[0], node.outputs[0])
    with pytest.raises(SpeccError):
        strategy_to_slugs_json(st, Game("other", ()))
