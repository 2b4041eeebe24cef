"""One small BDD interface with two interchangeable backends.

``Manager(backend="cudd")`` wraps ``dd.cudd`` (CUDD, the default and the fast one);
``Manager(backend="autoref")`` wraps ``dd.autoref`` (pure Python, for cross-checking and for
machines without CUDD). The engine (``specc.bitblast``, ``specc.synth``) talks only to this
interface; one conformance suite (``tests/specc/bdd``) runs against both backends.

Nodes are the backend's own ``Function`` objects (reference counted by ``dd``); the Boolean
operators ``&``, ``|``, ``~`` and ``==`` on them work for both backends, so the hot loops
of the solver pay no wrapper cost. Everything that differs between the backends (fused relational
products, renaming, reordering, statistics, graph export) goes through the manager.

Variable names are strings; quantified variable sets are given as iterables of names, or as a
prepared ``VarSet`` (``mgr.varset(names)``), which the solver builds once and reuses.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence

__all__ = ["Manager", "BACKENDS", "Exported", "REORDER_METHODS"]

BACKENDS = ("cudd", "autoref")


class Manager:
    """A BDD manager: variables, Boolean operations, quantifiers, renaming, counting, order."""

    def __init__(self, backend: str = "cudd", memory: int | None = None):
        if backend not in BACKENDS:
            raise ValueError(f"unknown BDD backend {backend!r} (use one of {', '.join(BACKENDS)})")
        self.backend = backend
        if backend == "cudd":
            import dd.cudd as mod

            self._bdd = mod.BDD(memory_estimate=memory) if memory else mod.BDD()
            self._and_exists = mod.and_exists
            self._or_forall = mod.or_forall
            self._count_nodes = mod.count_nodes
        else:
            import dd.autoref as mod

            self._bdd = mod.BDD()
            self._and_exists = None
            self._or_forall = None
            self._count_nodes = None
        self._mod = mod
        self._ptr = None  # CUDD's DdManager pointer, read on first use (_cudd_ptr)
        self._names: list[str] = []
        self.true = self._bdd.true
        self.false = self._bdd.false

    # ---- variables -------------------------------------------------------------------------
    def declare(self, *names: str) -> None:
        """Declare variables; each new one goes to the bottom of the current order."""
        for n in names:
            if n not in self._bdd.vars:
                self._bdd.declare(n)
                self._names.append(n)

    @property
    def vars(self) -> tuple[str, ...]:
        """Declared variable names, in declaration order."""
        return tuple(self._names)

    def var(self, name: str):
        return self._bdd.var(name)

    def const(self, value: bool):
        return self.true if value else self.false

    # ---- Boolean operations ----------------------------------------------------------------
    @staticmethod
    def not_(u):
        return ~u

    @staticmethod
    def and_(u, v):
        return u & v

    @staticmethod
    def or_(u, v):
        return u | v

    def xor(self, u, v):
        return self._bdd.apply("xor", u, v)

    def iff(self, u, v):
        return self._bdd.apply("equiv", u, v)

    def implies(self, u, v):
        return ~u | v

    def ite(self, c, u, v):
        return self._bdd.ite(c, u, v)

    def conj(self, items: Iterable) -> object:
        """Balanced conjunction of many nodes (keeps intermediate BDDs small)."""
        return self._balanced(list(items), True)

    def disj(self, items: Iterable) -> object:
        return self._balanced(list(items), False)

    def _balanced(self, xs: list, is_and: bool):
        if not xs:
            return self.true if is_and else self.false
        while len(xs) > 1:
            nxt = []
            for k in range(0, len(xs) - 1, 2):
                nxt.append(xs[k] & xs[k + 1] if is_and else xs[k] | xs[k + 1])
            if len(xs) % 2:
                nxt.append(xs[-1])
            xs = nxt
        return xs[0]

    # ---- quantifiers and relational products -----------------------------------------------
    def varset(self, names: Iterable[str]) -> VarSet:
        return VarSet(names)

    def exist(self, names, u):
        names = _names(names)
        if not names:
            return u
        return self._bdd.exist(names, u)

    def forall(self, names, u):
        names = _names(names)
        if not names:
            return u
        return self._bdd.forall(names, u)

    def and_exists(self, u, v, names):
        """``exists names. u & v`` as one fused operation (CUDD's AndAbstract)."""
        names = _names(names)
        if not names:
            return u & v
        if self._and_exists is not None:
            return self._and_exists(u, v, names)
        return self._bdd.exist(names, u & v)

    def or_forall(self, u, v, names):
        """``forall names. u | v`` as one fused operation."""
        names = _names(names)
        if not names:
            return u | v
        if self._or_forall is not None:
            return self._or_forall(u, v, names)
        return self._bdd.forall(names, u | v)

    # ---- substitution ----------------------------------------------------------------------
    def rename(self, u, mapping: dict[str, str]):
        """Simultaneous variable renaming (e.g. unprimed -> primed); ``mapping`` name -> name."""
        if not mapping:
            return u
        return self._bdd.let(mapping, u)

    def let(self, assignment: dict, u):
        """Substitute Boolean constants (``bool``) or nodes for variables."""
        if not assignment:
            return u
        return self._bdd.let(assignment, u)

    def support(self, u) -> set[str]:
        return set(self._bdd.support(u))

    # ---- models ----------------------------------------------------------------------------
    def count(self, u, care: Sequence[str]) -> int:
        """Number of assignments to the variables ``care`` (a superset of the support)."""
        if u == self.false:
            return 0
        extra = self.support(u) - set(care)
        if extra:
            raise ValueError(f"count: support has variables outside care set: {sorted(extra)}")
        return int(self._bdd.count(u, nvars=len(care))) if care else 1

    def pick_min(self, u, order: Sequence[str]) -> dict[str, bool] | None:
        """The lexicographically smallest assignment to ``order`` (False < True, first name
        most significant) satisfying ``u``; None if ``u`` is false. Deterministic."""
        if u == self.false:
            return None
        out: dict[str, bool] = {}
        for n in order:
            v = self._bdd.var(n)
            lo = u & ~v
            if lo != self.false:
                u = lo
                out[n] = False
            else:
                u = u & v
                out[n] = True
        return out

    def pick_iter(self, u, care: Sequence[str]) -> Iterator[dict[str, bool]]:
        """All assignments to ``care`` satisfying ``u``, in lexicographic order of ``care``."""
        care = list(care)

        def rec(f, k, acc):
            if f == self.false:
                return
            if k == len(care):
                yield dict(acc)
                return
            for val in (False, True):
                acc[care[k]] = val
                yield from rec(self._bdd.let({care[k]: val}, f), k + 1, acc)
            del acc[care[k]]

        # depth is bounded by len(care) (number of bits), never by formula size
        yield from rec(u, 0, {})

    # ---- sizes and statistics --------------------------------------------------------------
    @staticmethod
    def dag_size(u) -> int:
        return u.dag_size

    def shared_size(self, nodes: Iterable) -> int:
        nodes = list(nodes)
        if not nodes:
            return 0
        if self._count_nodes is not None:
            return self._count_nodes(nodes)
        return (
            len(self._bdd.descendants(nodes))
            if hasattr(self._bdd, "descendants")
            else sum(u.dag_size for u in nodes)
        )

    def node_count(self) -> int:
        """Nodes currently held by the manager (live plus not yet collected, for CUDD).

        CUDD's count first empties its death row (recently freed nodes it could revive): called
        after every fixpoint step this made AMBA 3 twice as slow. Polling uses ``live_nodes``."""
        return len(self._bdd)

    def live_nodes(self) -> int:
        """Nodes in the unique table that are not dead (CUDD: keys - dead, no side effects;
        the death row's nodes count as live). Cheap enough to poll after every step."""
        if self.backend == "cudd" and self._cudd_ptr():
            lib = _cudd_lib()
            return int(lib.Cudd_ReadKeys(self._ptr)) - int(lib.Cudd_ReadDead(self._ptr))
        return len(self._bdd)

    def cheap_polls(self) -> bool:
        """Whether ``reorderings`` and ``live_nodes`` read CUDD's counters directly (cheap and
        free of side effects); otherwise they fall back to ``statistics()`` (about 0.5 ms) and
        ``len()`` (which empties CUDD's death row), too costly to call after every step."""
        return self.backend == "cudd" and bool(self._cudd_ptr())

    def _cudd_ptr(self):
        if self._ptr is None:
            self._ptr = _cudd_manager(self._bdd) or 0
        return self._ptr

    def peak_nodes(self) -> int:
        if self.backend == "cudd":
            st = self.statistics()
            return int(st.get("peak_live_nodes", st.get("n_nodes", 0)))
        return len(self._bdd)

    def statistics(self) -> dict:
        if self.backend == "cudd":
            import warnings

            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                return dict(self._bdd.statistics())
        return {"n_nodes": len(self._bdd)}

    # ---- variable order --------------------------------------------------------------------
    def level_of(self, name: str) -> int:
        return self._bdd.level_of_var(name)

    def var_at_level(self, level: int) -> str:
        return self._bdd.var_at_level(level)

    def order(self) -> list[str]:
        """Variable names from the top level down."""
        lv = self._bdd.var_levels
        return sorted(lv, key=lv.__getitem__)

    def set_reordering(self, on: bool, method: str = "group-sift") -> bool:
        """Turn automatic (dynamic) reordering on or off. ``method`` (CUDD only) names CUDD's
        heuristic (``REORDER_METHODS``); ``dd.cudd`` itself always enables group sifting, so
        another method goes through CUDD's C API (``Cudd_AutodynEnable`` on the manager pointer,
        see ``_cudd_manager``). Returns False when the method could not be set (group sifting
        stays on then)."""
        self._bdd.configure(reordering=bool(on))
        if on and self.backend == "cudd" and method != "group-sift":
            if not self._cudd_ptr():
                return False
            _cudd_lib().Cudd_AutodynEnable(self._ptr, REORDER_METHODS[method])
        return True

    def reorderings(self) -> int:
        """How many times the variables were reordered so far (0 for ``autoref``). Cheap: the
        solver polls it after every fixpoint step."""
        if self.backend != "cudd":
            return 0
        if self._cudd_ptr():
            return int(_cudd_lib().Cudd_ReadReorderings(self._ptr))
        return int(self.statistics().get("n_reorderings", 0))

    def reordering(self) -> bool:
        return bool(self._bdd.configure()["reordering"])

    def reorder(self, order: dict[str, int] | None = None) -> None:
        """Sift now (``order=None``), or impose ``order`` (name -> level)."""
        if order is None:
            self._bdd.reorder()
        else:
            self._mod.reorder(self._bdd, order) if self.backend == "cudd" else self._bdd.reorder(
                order
            )

    def group(self, names: Sequence[str]) -> None:
        """Keep ``names`` (adjacent levels) together during sifting, where supported (CUDD)."""
        if self.backend == "cudd" and len(names) > 1:
            lv = [self.level_of(n) for n in names]
            if sorted(lv) == list(range(min(lv), min(lv) + len(lv))):
                self._bdd.group({names[lv.index(min(lv))]: len(names)})

    def garbage_collect(self) -> None:
        if self.backend == "autoref":
            self._bdd.collect_garbage()

    # ---- transfer between managers ---------------------------------------------------------
    def copy_to(self, u, other: Manager):
        """The same function in ``other`` (its variables are declared there first, at the bottom
        of its order). Used to compare games solved in separate managers (``specc diff``)."""
        other.declare(*sorted(self.support(u)))
        return self._bdd.copy(u, other._bdd)

    # ---- graph export (for vectorised evaluation) ------------------------------------------
    def export(self, roots: Sequence) -> Exported:
        """The graph below ``roots`` as flat arrays (see ``Exported``)."""
        return Exported.build(self, roots)

    @property
    def raw(self):
        """The underlying ``dd`` manager (for tests and diagnostics only)."""
        return self._bdd


# CUDD's Cudd_ReorderingType values (cudd.h)
REORDER_METHODS = {
    "group-sift": 14,
    "sift": 4,
    "sift-converge": 5,
    "symmetric-sift": 6,
    "lazy-sift": 20,
}
_CUDD_C = {}


def _cudd_lib():
    """CUDD's C functions from the ``dd.cudd`` extension module (ctypes), loaded once."""
    import ctypes

    if "lib" not in _CUDD_C:
        import dd.cudd

        lib = ctypes.CDLL(dd.cudd.__file__)
        lib.Cudd_ReadSize.restype = ctypes.c_int
        lib.Cudd_ReadSize.argtypes = [ctypes.c_void_p]
        lib.Cudd_AutodynEnable.restype = None
        lib.Cudd_AutodynEnable.argtypes = [ctypes.c_void_p, ctypes.c_int]
        lib.Cudd_ReadReorderings.restype = ctypes.c_uint
        lib.Cudd_ReadReorderings.argtypes = [ctypes.c_void_p]
        for f in ("Cudd_ReadKeys", "Cudd_ReadDead"):
            getattr(lib, f).restype = ctypes.c_uint
            getattr(lib, f).argtypes = [ctypes.c_void_p]
        _CUDD_C["lib"] = lib
    return _CUDD_C["lib"]


def _cudd_manager(bdd):
    """The ``DdManager *`` of a ``dd.cudd.BDD``, or None when its layout is not the expected one.

    ``dd.cudd`` exports CUDD's C functions but not the manager pointer: it is the first field of
    the ``BDD`` object after the vtable pointer, followed by the ``vars`` attribute. That
    layout is checked (the next field must be ``bdd.vars`` itself, and CUDD must report as many
    variables as ``bdd.vars`` holds) before the pointer is returned."""
    import ctypes

    try:
        lib = _cudd_lib()
        word = ctypes.sizeof(ctypes.c_void_p)
        base = id(bdd) + 2 * word + word  # PyObject_HEAD, vtable pointer
        ptr = ctypes.c_void_p.from_address(base).value
        if not ptr or ctypes.c_void_p.from_address(base + word).value != id(bdd.vars):
            return None
        if lib.Cudd_ReadSize(ptr) != len(bdd.vars):
            return None
        return ptr
    except (OSError, AttributeError, ValueError, ImportError):
        return None


class VarSet(tuple):
    """A prepared tuple of variable names (hashable, reusable)."""

    def __new__(cls, names):
        return super().__new__(cls, tuple(names))


def _names(names):
    if isinstance(names, (set, frozenset)):
        return names
    return set(names)


class Exported:
    """A BDD graph as arrays, for vectorised evaluation of many assignments at once (numpy).

    Node 0 is the constant TRUE (regular); every other node ``k`` tests variable ``var[k]``
    (an index into ``names``) at position ``pos[k]`` in the manager's order at export time, with
    children ``lo[k]``/``hi[k]`` and complement flags ``lo_neg[k]``/``hi_neg[k]``. A root is a
    pair ``(node, negated)``. The value of an edge ``(k, neg)`` is ``neg XOR value(k)``.
    """

    def __init__(self, names, var, pos, lo, hi, lo_neg, hi_neg, roots):
        self.names = names
        self.var = var
        self.pos = pos
        self.lo = lo
        self.hi = hi
        self.lo_neg = lo_neg
        self.hi_neg = hi_neg
        self.roots = roots

    @classmethod
    def build(cls, mgr: Manager, roots: Sequence) -> Exported:
        import numpy as np

        order = mgr.order()
        level = {n: i for i, n in enumerate(order)}
        names = list(order)
        ids: dict[int, int] = {}
        var, pos, lo, hi, lon, hin = [-1], [len(order)], [0], [0], [False], [False]
        true_id = int(mgr.true)
        neg_true = int(mgr.false)
        ids[true_id] = 0

        def key(f):
            # identity of the regular node of f
            k = int(f)
            if f.negated:
                k = int(~f)
            return k

        out_roots = []
        for r in roots:
            # iterative DFS, children before parents
            stack = [r]
            while stack:
                f = stack[-1]
                k = key(f)
                if k in ids or k == neg_true:
                    stack.pop()
                    continue
                l, h = f.low, f.high
                pend = [c for c in (l, h) if key(c) not in ids]
                if pend:
                    stack.extend(pend)
                    continue
                stack.pop()
                ids[k] = len(var)
                var.append(level[f.var])
                pos.append(level[f.var])
                lo.append(ids[key(l)])
                lon.append(bool(l.negated) if l.var is not None else (l == mgr.false))
                hi.append(ids[key(h)])
                hin.append(bool(h.negated) if h.var is not None else (h == mgr.false))
            if r.var is None:
                out_roots.append((0, r == mgr.false))
            else:
                out_roots.append((ids[key(r)], bool(r.negated)))
        return cls(
            names,
            np.array(var),
            np.array(pos),
            np.array(lo),
            np.array(hi),
            np.array(lon, dtype=bool),
            np.array(hin, dtype=bool),
            out_roots,
        )
