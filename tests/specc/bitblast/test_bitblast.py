"""Bit-blasting against an independent evaluator of IR expressions on every assignment."""

import itertools
import random
import sys

import pytest

from specc.bdd import BACKENDS, new_manager
from specc.bitblast import ORDERS, BitBlaster
from specc.diagnostics import SpeccError
from specc.ir import (
    And,
    Arith,
    BoolType,
    Cmp,
    Const,
    EnumType,
    Iff,
    Implies,
    IntType,
    Ite,
    Not,
    Or,
    Owner,
    Var,
    Variable,
    Xor,
)

VARS = (
    Variable("b", BoolType(), Owner.ENV),
    Variable("x", IntType(-3, 2), Owner.ENV),
    Variable("y", IntType(0, 4), Owner.SYS),
    Variable("e", EnumType(("r", "g", "bl")), Owner.SYS),
)


def evaluate(node, env):
    """Reference semantics: exact integers, Python truthiness for Booleans (recursive; small)."""
    if isinstance(node, Const):
        return node.value
    if isinstance(node, Var):
        return env[(node.name, node.primed)]
    if isinstance(node, Not):
        return not evaluate(node.arg, env)
    if isinstance(node, And):
        return all(evaluate(a, env) for a in node.args)
    if isinstance(node, Or):
        return any(evaluate(a, env) for a in node.args)
    if isinstance(node, Implies):
        return (not evaluate(node.lhs, env)) or bool(evaluate(node.rhs, env))
    if isinstance(node, Iff):
        return evaluate(node.lhs, env) == evaluate(node.rhs, env)
    if isinstance(node, Xor):
        return evaluate(node.lhs, env) != evaluate(node.rhs, env)
    if isinstance(node, Ite):
        return evaluate(node.then, env) if evaluate(node.cond, env) else evaluate(node.other, env)
    if isinstance(node, Cmp):
        a, b = int(evaluate(node.lhs, env)), int(evaluate(node.rhs, env))
        return {"==": a == b, "!=": a != b, "<": a < b, "<=": a <= b, ">": a > b, ">=": a >= b}[
            node.op
        ]
    if isinstance(node, Arith):
        a, b = int(evaluate(node.lhs, env)), int(evaluate(node.rhs, env))
        return {"+": a + b, "-": a - b, "*": a * b}[node.op]
    raise TypeError(node)


def rand_int(rng, depth):
    if depth <= 0 or rng.random() < 0.3:
        k = rng.random()
        if k < 0.35:
            return Const(rng.randint(-7, 7))
        v = rng.choice(VARS[1:])
        return Var(v.name, rng.random() < 0.3)
    k = rng.random()
    if k < 0.5:
        return Arith(rng.choice("+-"), rand_int(rng, depth - 1), rand_int(rng, depth - 1))
    if k < 0.75:
        return Arith("*", rand_int(rng, depth - 1), Const(rng.randint(-3, 3)))
    return Ite(rand_bool(rng, depth - 1), rand_int(rng, depth - 1), rand_int(rng, depth - 1))


def rand_bool(rng, depth):
    if depth <= 0 or rng.random() < 0.2:
        if rng.random() < 0.2:
            return Const(rng.random() < 0.5)
        return Var("b", rng.random() < 0.3)
    k = rng.random()
    if k < 0.4:
        return Cmp(
            rng.choice(("==", "!=", "<", "<=", ">", ">=")),
            rand_int(rng, depth - 1),
            rand_int(rng, depth - 1),
        )
    if k < 0.55:
        return Not(rand_bool(rng, depth - 1))
    if k < 0.7:
        return rng.choice((And, Or))(tuple(rand_bool(rng, depth - 1) for _ in range(3)))
    return rng.choice((Implies, Iff, Xor))(rand_bool(rng, depth - 1), rand_bool(rng, depth - 1))


def all_envs():
    doms = [(v.name, list(v.domain)) for v in VARS]
    keys = [(n, p) for n, _ in doms for p in (False, True)]
    ranges = [d for _, d in doms for _ in (0, 1)]
    for vals in itertools.product(*ranges):
        yield dict(zip(keys, vals))


ENVS = list(all_envs())


def bdd_value(bb, u, env):
    a = {}
    for (name, primed), val in env.items():
        a.update(bb.assignment({name: val}, primed))
    r = bb.mgr.let(a, u)
    assert r in (bb.mgr.true, bb.mgr.false)
    return r == bb.mgr.true


@pytest.mark.parametrize("backend", BACKENDS)
def test_random_formulas_match_reference(backend):
    rng = random.Random(7 if backend == "cudd" else 8)
    mgr = new_manager(backend)
    bb = BitBlaster(mgr, VARS)
    envs = rng.sample(ENVS, 300)
    for _ in range(60 if backend == "cudd" else 25):
        f = rand_bool(rng, 3)
        u = bb.lower(f)
        for env in envs:
            assert bdd_value(bb, u, env) == bool(evaluate(f, env)), f


@pytest.mark.parametrize("order", ORDERS)
def test_orders_and_layout(order):
    mgr = new_manager("cudd")
    bb = BitBlaster(mgr, VARS, order)
    assert bb.bits["y"] == ["y#0", "y#1", "y#2"] and bb.pbits["y"] == ["y#0'", "y#1'", "y#2'"]
    lv = {n: mgr.level_of(n) for n in mgr.vars}
    if order == "blocked":
        # each bit followed by its primed copy, variables contiguous in declaration order
        assert mgr.order()[:4] == ["b#0", "b#0'", "x#0", "x#0'"]
    if order == "split":
        assert max(lv[b] for b in bb.all_bits(False)) < min(lv[b] for b in bb.all_bits(True))
    if order == "env_first":
        assert max(lv[b] for v in VARS[:2] for b in bb.bits[v.name]) < lv["y#0"]


def test_domain_constraints_and_cubes():
    mgr = new_manager("cudd")
    bb = BitBlaster(mgr, VARS)
    y = VARS[2]
    assert mgr.count(bb.domain(y), bb.bits["y"]) == 5
    assert mgr.count(bb.domain(y, True), bb.pbits["y"]) == 5
    assert bb.domain(VARS[0]) == mgr.true
    x = VARS[1]
    assert mgr.count(bb.domain(x), bb.bits["x"]) == 6
    for val in range(-3, 3):
        cube = bb.value_cube(x, val)
        a = bb.assignment({"x": val})
        assert mgr.let(a, cube) == mgr.true
        assert bb.decode(a, [x]) == (val,)
        assert mgr.count(cube, bb.bits["x"]) == 1
    assert bb.value_cube(x, 5) == mgr.false


def test_variable_equality_and_arith_are_exact():
    mgr = new_manager("cudd")
    bb = BitBlaster(mgr, VARS)
    # x + y never wraps: x + y == 7 is unsatisfiable (max 2 + 4), x + y == -3 has one model
    dom = bb.domain(VARS[1]) & bb.domain(VARS[2])
    assert bb.lower(Cmp("==", Arith("+", Var("x"), Var("y")), Const(7))) & dom == mgr.false
    assert (
        mgr.count(
            bb.lower(Cmp("==", Arith("+", Var("x"), Var("y")), Const(6))) & dom,
            bb.bits["x"] + bb.bits["y"],
        )
        == 1
    )
    u = (
        bb.lower(Cmp("==", Arith("+", Var("x"), Var("y")), Const(-3)))
        & bb.domain(VARS[1])
        & bb.domain(VARS[2])
    )
    assert mgr.count(u, bb.bits["x"] + bb.bits["y"]) == 1
    # x' == x: bitwise, one model per value
    u = bb.lower(Cmp("==", Var("x", True), Var("x"))) & bb.domain(VARS[1])
    assert mgr.count(u, bb.bits["x"] + bb.pbits["x"]) == 6


def test_errors_are_diagnostics():
    mgr = new_manager("cudd")
    bb = BitBlaster(mgr, VARS)
    with pytest.raises(SpeccError):
        bb.lower(Arith("*", Var("x"), Var("y")))
    with pytest.raises(SpeccError):
        bb.lower(Var("x"))  # integer where a condition is expected
    with pytest.raises(SpeccError):
        bb.lower(Var("nope"))


def test_100k_conjuncts_and_deep_chains_do_not_recurse():
    vs = tuple(Variable(f"v{k}", BoolType(), Owner.SYS) for k in range(20)) + VARS
    mgr = new_manager("cudd")
    bb = BitBlaster(mgr, vs)
    n = 100_000
    lits = [Var(f"v{k % 20}", k % 3 == 0) if k % 7 else Not(Var(f"v{k % 20}")) for k in range(n)]
    cmps = [Cmp("<=", Var("y"), Const(k)) for k in range(5)]  # shared: lowered once each
    f = And(tuple(Or((lit, cmps[k % 5])) for k, lit in enumerate(lits)))
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(1000)
    try:
        u = bb.lower(f)
        # a chain 50,000 deep: Implies(c0, Implies(c1, ...))
        g = Var("b")
        for k in range(50_000):
            g = Implies(Var(f"v{k % 20}"), g) if k % 2 else Not(Not(g))
        w = bb.lower(g)
    finally:
        sys.setrecursionlimit(old)
    assert u != mgr.false and w != mgr.false
    # reference value at one assignment: all v true, y = 0  ->  every Or holds via y <= k%5
    a = {
        b: True
        for k in range(20)
        for b in bb.assignment({f"v{k}": 1}) | bb.assignment({f"v{k}": 1}, True)
    }
    a.update(bb.assignment({"y": 0}))
    assert mgr.let(a, mgr.exist(set(mgr.support(u)) - set(a), u)) == mgr.true


def test_shared_dag_lowered_once():
    mgr = new_manager("cudd")
    bb = BitBlaster(mgr, VARS)
    e = Cmp("<", Var("x"), Var("y"))
    for _ in range(200):  # tree size 2^200, DAG size 200
        e = And((e, Or((e, Var("b")))))
    assert bb.lower(e) == bb.lower(Cmp("<", Var("x"), Var("y")))
