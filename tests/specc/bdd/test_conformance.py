"""Conformance suite of the BDD interface, run against every backend."""

import itertools

import pytest

from specc.bdd import BACKENDS, Manager, new_manager


@pytest.fixture(params=BACKENDS)
def mgr(request):
    m = new_manager(request.param)
    m.declare("a", "b", "c", "d")
    return m


def truth(mgr, u, names=("a", "b", "c", "d")):
    """Truth table of u by substitution of constants (independent of the operators)."""
    rows = []
    for vals in itertools.product((False, True), repeat=len(names)):
        r = mgr.let(dict(zip(names, vals)), u)
        assert r in (mgr.true, mgr.false)
        rows.append(r == mgr.true)
    return rows


def table(f, n=4):
    return [bool(f(*vals)) for vals in itertools.product((False, True), repeat=n)]


def test_constants_and_vars(mgr):
    assert mgr.true != mgr.false
    assert ~mgr.true == mgr.false
    assert truth(mgr, mgr.var("b")) == table(lambda a, b, c, d: b)
    assert mgr.vars == ("a", "b", "c", "d")
    mgr.declare("a")  # idempotent
    assert mgr.vars == ("a", "b", "c", "d")


def test_boolean_ops(mgr):
    a, b, c = mgr.var("a"), mgr.var("b"), mgr.var("c")
    assert truth(mgr, a & ~b) == table(lambda a, b, c, d: a and not b)
    assert truth(mgr, a | c) == table(lambda a, b, c, d: a or c)
    assert truth(mgr, mgr.xor(a, b)) == table(lambda a, b, c, d: a != b)
    assert truth(mgr, mgr.iff(a, b)) == table(lambda a, b, c, d: a == b)
    assert truth(mgr, mgr.implies(a, b)) == table(lambda a, b, c, d: (not a) or b)
    assert truth(mgr, mgr.ite(a, b, c)) == table(lambda a, b, c, d: b if a else c)
    assert truth(mgr, mgr.conj([a, b, c])) == table(lambda a, b, c, d: a and b and c)
    assert truth(mgr, mgr.disj([a, b, c])) == table(lambda a, b, c, d: a or b or c)
    assert mgr.conj([]) == mgr.true and mgr.disj([]) == mgr.false


def test_quantifiers_and_fused_products(mgr):
    a, b, c, d = (mgr.var(x) for x in "abcd")
    u = (a & b) | (c & ~d)
    v = mgr.xor(b, c) | d
    assert truth(mgr, mgr.exist(["b"], u)) == table(lambda a, b, c, d: a or (c and not d))
    assert truth(mgr, mgr.forall(["c"], u)) == table(lambda a, b, c, d: a and b)
    assert mgr.and_exists(u, v, ["b", "c"]) == mgr.exist(["b", "c"], u & v)
    assert mgr.or_forall(u, v, ["a", "d"]) == mgr.forall(["a", "d"], u | v)
    assert mgr.exist([], u) == u


def test_rename_and_let(mgr):
    a, b, c = mgr.var("a"), mgr.var("b"), mgr.var("c")
    u = a & ~b
    assert mgr.rename(u, {"a": "c"}) == c & ~b
    # simultaneous swap
    assert mgr.rename(u, {"a": "b", "b": "a"}) == b & ~a
    assert mgr.let({"a": True}, u) == ~b
    assert mgr.let({"a": c}, u) == c & ~b


def test_count_and_pick(mgr):
    a, b, c = mgr.var("a"), mgr.var("b"), mgr.var("c")
    u = a | b
    assert mgr.count(u, ["a", "b"]) == 3
    assert mgr.count(u, ["a", "b", "c"]) == 6
    assert mgr.count(mgr.false, ["a"]) == 0
    with pytest.raises(ValueError):
        mgr.count(u & c, ["a", "b"])
    assert mgr.pick_min(u, ["a", "b"]) == {"a": False, "b": True}
    assert mgr.pick_min(u, ["b", "a"]) == {"b": False, "a": True}
    assert mgr.pick_min(mgr.false, ["a"]) is None
    got = list(mgr.pick_iter(u, ["a", "b"]))
    assert got == [{"a": False, "b": True}, {"a": True, "b": False}, {"a": True, "b": True}]


def test_sizes_and_order(mgr):
    a, b = mgr.var("a"), mgr.var("b")
    u = a & b
    assert mgr.dag_size(u) >= 2
    assert mgr.node_count() >= 1
    assert mgr.peak_nodes() >= 1
    assert mgr.order() == ["a", "b", "c", "d"]
    assert mgr.level_of("c") == 2 and mgr.var_at_level(2) == "c"
    mgr.reorder({"d": 0, "c": 1, "b": 2, "a": 3})
    assert mgr.order() == ["d", "c", "b", "a"]
    assert truth(mgr, u) == table(lambda a, b, c, d: a and b)
    mgr.set_reordering(False)
    assert not mgr.reordering()
    mgr.reorder()  # sifting keeps functions intact
    assert truth(mgr, u) == table(lambda a, b, c, d: a and b)


def test_export_matches_function(mgr):

    a, b, c, d = (mgr.var(x) for x in "abcd")
    fs = [(a & ~b) | c, ~((a & ~b) | c), mgr.xor(a, d), mgr.true, mgr.false, ~c]
    exp = mgr.export(fs)
    for k, f in enumerate(fs):
        node, neg = exp.roots[k]
        for vals in itertools.product((False, True), repeat=4):
            env = dict(zip("abcd", vals))
            # walk the arrays
            n, ng = node, neg
            while n != 0:
                lev = exp.pos[n]
                name = exp.names[lev]
                if env[name]:
                    n, ng = exp.hi[n], ng ^ exp.hi_neg[n]
                else:
                    n, ng = exp.lo[n], ng ^ exp.lo_neg[n]
            assert (not ng) == (mgr.let(env, f) == mgr.true)


def test_unknown_backend():
    with pytest.raises(ValueError):
        new_manager("nope")


@pytest.mark.parametrize("backend", ["cudd", "autoref"])
def test_copy_to_another_manager_keeps_the_function(backend):
    """Oracle: the truth table over every assignment, before and after the copy."""
    a, b = new_manager(backend), new_manager(backend)
    a.declare("x", "y", "z")
    b.declare("z", "w")  # different order, a variable a lacks
    u = (a.var("x") & ~a.var("y")) | a.var("z")
    v = a.copy_to(u, b)
    for xs in itertools.product([False, True], repeat=3):
        env = dict(zip("xyz", xs))
        assert (a.let(env, u) == a.true) == (b.let(env, v) == b.true)


@pytest.mark.parametrize("method", ["lazy-sift", "sift-converge", "group-sift"])
def test_reordering_methods_keep_functions(method):
    """CUDD's heuristic is set through its C API (dd.cudd only offers group sifting); the
    status CUDD reports is the one asked for, and sifting under it keeps every function."""
    import ctypes

    from specc.bdd import REORDER_METHODS, cudd_capi

    mgr = new_manager("cudd")
    names = [f"v{i}" for i in range(8)]
    mgr.declare(*names)
    xs = [mgr.var(n) for n in names]
    f = (xs[0] & xs[7]) | (xs[1] & xs[6]) | (xs[2] & xs[5]) | (xs[3] & xs[4])
    before = mgr.count(f, names)
    assert mgr.set_reordering(True, method)
    if method != "group-sift":
        lib = cudd_capi.library()
        lib.Cudd_ReorderingStatus.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_int)]
        word = ctypes.sizeof(ctypes.c_void_p)
        ptr = ctypes.c_void_p.from_address(id(mgr.raw) + 3 * word).value
        status = ctypes.c_int()
        assert lib.Cudd_ReorderingStatus(ptr, ctypes.byref(status)) == 1
        assert status.value == REORDER_METHODS[method]
    g = mgr.true
    for k in range(200):  # enough work to trigger automatic reordering
        g = g & (xs[k % 8] | ~xs[(3 * k + 1) % 8] | xs[(5 * k + 2) % 8])
    mgr.reorder()
    assert mgr.count(f, names) == before
    assert mgr.reordering()


def test_live_nodes_and_reorderings(mgr):
    """``live_nodes`` counts what is referenced (and never shrinks a live function's nodes
    below its DAG); ``reorderings`` counts CUDD's reorderings (0 on autoref)."""
    xs = [mgr.var(n) for n in ("a", "b", "c", "d")]
    u = (xs[0] & xs[3]) | (xs[1] & xs[2])
    assert mgr.live_nodes() >= mgr.dag_size(u) - 1
    n0 = mgr.reorderings()
    mgr.reorder()
    assert mgr.reorderings() == (n0 + 1 if mgr.backend == "cudd" else 0)
    assert truth(mgr, u) == table(lambda a, b, c, d: (a and d) or (b and c))


def test_cheap_polls_only_through_cudds_counters(mgr):
    # on dd.cudd the manager pointer is read (its layout checked) and the counters are direct
    assert mgr.cheap_polls() == (mgr.backend == "cudd")


def test_every_backend_implements_the_protocol(mgr):
    """Each backend module's manager has every operation of ``specc.bdd.protocol.Manager``
    (a method missing from one backend would fail here, not deep in the solver)."""
    assert isinstance(mgr, Manager)
    members = [m for m in vars(Manager) if not m.startswith("_")]
    assert {"and_exists", "set_reordering", "export", "copy_to"} <= set(members)
    for m in members:
        assert hasattr(mgr, m), m


def test_depends_on_matches_the_truth_table(mgr):
    """``depends_on`` against its definition: a node depends on a set of variables iff
    flipping one of them changes its truth table (enumerated by substitution), for every
    Boolean function of three variables and every set of them; complemented nodes included."""
    names = ("a", "b", "c")
    nodes = []
    for rows in itertools.product((False, True), repeat=8):
        u = mgr.false
        for vals, on in zip(itertools.product((False, True), repeat=3), rows):
            if on:
                u = u | mgr.conj(mgr.var(n) if v else ~mgr.var(n) for n, v in zip(names, vals))
        nodes.append(u)
    for k in range(len(names) + 1):
        for qs in itertools.combinations(names, k):
            expect = []
            for u in nodes:
                t = truth(mgr, u)
                dep = False
                for q in qs:
                    i = 3 - names.index(q)  # bit of q in the row index (a is the most significant)
                    dep |= any(t[r] != t[r ^ (1 << i)] for r in range(16))
                expect.append(dep)
            assert mgr.depends_on(nodes, qs) == expect
