"""The flat node list of a formula DAG (specc.bitblast.dag) and the word relations read from it
(specc.bitblast.order.relations), each against a direct definition on random DAGs."""

import random

from specc.bitblast.dag import dag_nodes
from specc.bitblast.order import relations
from specc.ir import And, Cmp, Const, Not, Or, Var, Xor
from specc.ir.expr import postorder, variables


def random_dag(rng, names, n_nodes, n_roots):
    """Nodes built bottom-up from shared operands (a hash-consed file's shape)."""
    pool = [Var(x, p) for x in names for p in (False, True)] + [Const(True)]
    for _ in range(n_nodes):
        k = rng.randrange(5)
        a, b = rng.choice(pool), rng.choice(pool)
        if k == 0:
            pool.append(Not(a))
        elif k == 1:
            pool.append(And((a, b)))
        elif k == 2:
            pool.append(Or((a, b, rng.choice(pool))))
        elif k == 3:
            pool.append(Xor(a, b))
        else:
            pool.append(Cmp("<", a, b))
    return rng.sample(pool[len(names) :], n_roots)


def test_every_node_once_after_its_children():
    rng = random.Random(3)
    for _ in range(20):
        roots = random_dag(rng, ["a", "b", "c"], 60, 8)
        nodes = dag_nodes(roots)
        expect = {id(n) for r in roots for n in postorder(r)}
        assert len(nodes) == len(expect) == len({id(n) for n in nodes})
        assert {id(n) for n in nodes} == expect
        pos = {id(n): k for k, n in enumerate(nodes)}
        assert all(pos[id(c)] < pos[id(n)] for n in nodes for c in n.children())


def test_the_kept_list_belongs_to_the_same_roots_only():
    rng = random.Random(4)
    r1 = random_dag(rng, ["a", "b"], 30, 4)
    r2 = random_dag(rng, ["a", "b"], 30, 4)
    n1 = dag_nodes(r1)
    assert dag_nodes(list(r1)) is n1  # the same roots, in a new list
    assert {id(n) for n in dag_nodes(r2)} == {id(n) for r in r2 for n in postorder(r)}
    assert {id(n) for n in dag_nodes(r1[:2])} == {id(n) for r in r1[:2] for n in postorder(r)}


def test_deep_nesting_without_recursion():
    e, b = Var("a"), Var("b")
    for k in range(100_000):
        e = Not(e) if k % 2 else And((e, b))
    nodes = dag_nodes([e])
    assert nodes[-1] is e and len(nodes) == 100_002


def test_relations_count_the_distinct_nodes_over_exactly_two_words():
    rng = random.Random(5)
    # x@ and y@ are SLUGS bit groups (any node relates them), u and w word-level variables
    # (only an order comparison relates them)
    word_of = {"x@0.0.3": "x@", "x@1": "x@", "y@0.0.3": "y@", "u": "u", "w": "w"}
    names = list(word_of) + ["free"]
    for _ in range(30):
        roots = random_dag(rng, names, 80, 10)
        expect: dict = {}
        for n in {id(n): n for r in roots for n in postorder(r)}.values():
            words = sorted({word_of[x] for x, _ in variables(n) if x in word_of})
            if len(words) != 2:
                continue
            groups = any(w.endswith("@") for w in words)
            if groups or (isinstance(n, Cmp) and n.op == "<"):
                expect[tuple(words)] = expect.get(tuple(words), 0) + 1
        assert relations(roots, word_of) == expect
