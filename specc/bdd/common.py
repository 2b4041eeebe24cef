"""What every ``dd`` backend shares: the operations of ``specc.bdd.protocol.Manager`` that
``dd.cudd`` and ``dd.autoref`` spell alike. A backend module subclasses ``DDManager`` and
overrides what it does differently (fused products, counters, reordering)."""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence

from specc.bdd.exported import Exported
from specc.bdd.protocol import Manager, VarSet


def names_set(names):
    if isinstance(names, (set, frozenset)):
        return names
    return set(names)


class DDManager:
    """A ``specc.bdd.protocol.Manager`` over a ``dd`` BDD object ``self._bdd``."""

    backend = ""

    def __init__(self, bdd):
        self._bdd = bdd
        self._names: list[str] = []
        self.true = bdd.true
        self.false = bdd.false

    # ---- variables -------------------------------------------------------------------------
    def declare(self, *names: str) -> None:
        for n in names:
            if n not in self._bdd.vars:
                self._bdd.declare(n)
                self._names.append(n)

    @property
    def vars(self) -> tuple[str, ...]:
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
        names = names_set(names)
        if not names:
            return u
        return self._bdd.exist(names, u)

    def forall(self, names, u):
        names = names_set(names)
        if not names:
            return u
        return self._bdd.forall(names, u)

    def and_exists(self, u, v, names):
        names = names_set(names)
        if not names:
            return u & v
        return self._bdd.exist(names, u & v)

    def or_forall(self, u, v, names):
        names = names_set(names)
        if not names:
            return u | v
        return self._bdd.forall(names, u | v)

    # ---- substitution ----------------------------------------------------------------------
    def rename(self, u, mapping: dict[str, str]):
        if not mapping:
            return u
        return self._bdd.let(mapping, u)

    def let(self, assignment: dict, u):
        if not assignment:
            return u
        return self._bdd.let(assignment, u)

    def support(self, u) -> set[str]:
        return set(self._bdd.support(u))

    def depends_on(self, nodes: Sequence, names: Iterable[str]) -> list[bool]:
        names = set(names)
        return [bool(self.support(u) & names) for u in nodes]

    # ---- models ----------------------------------------------------------------------------
    def count(self, u, care: Sequence[str]) -> int:
        if u == self.false:
            return 0
        extra = self.support(u) - set(care)
        if extra:
            raise ValueError(f"count: support has variables outside care set: {sorted(extra)}")
        return int(self._bdd.count(u, nvars=len(care))) if care else 1

    def pick_min(self, u, order: Sequence[str]) -> dict[str, bool] | None:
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
        return (
            len(self._bdd.descendants(nodes))
            if hasattr(self._bdd, "descendants")
            else sum(u.dag_size for u in nodes)
        )

    def node_count(self) -> int:
        return len(self._bdd)

    def live_nodes(self) -> int:
        return len(self._bdd)

    def cheap_polls(self) -> bool:
        return False

    def peak_nodes(self) -> int:
        return len(self._bdd)

    def statistics(self) -> dict:
        return {"n_nodes": len(self._bdd)}

    # ---- variable order --------------------------------------------------------------------
    def level_of(self, name: str) -> int:
        return self._bdd.level_of_var(name)

    def var_at_level(self, level: int) -> str:
        return self._bdd.var_at_level(level)

    def order(self) -> list[str]:
        lv = self._bdd.var_levels
        return sorted(lv, key=lv.__getitem__)

    def set_reordering(self, on: bool, method: str = "group-sift") -> bool:
        self._bdd.configure(reordering=bool(on))
        return True

    def reorder_at(self, nodes: int) -> bool:
        return False

    def reorderings(self) -> int:
        return 0

    def reordering(self) -> bool:
        return bool(self._bdd.configure()["reordering"])

    def reorder(self, order: dict[str, int] | None = None) -> None:
        self._bdd.reorder(order)

    def group(self, names: Sequence[str]) -> None:
        pass

    def garbage_collect(self) -> None:
        pass

    # ---- transfer between managers and export ----------------------------------------------
    def copy_to(self, u, other: Manager):
        other.declare(*sorted(self.support(u)))
        return self._bdd.copy(u, other.raw)

    def export(self, roots: Sequence) -> Exported:
        return Exported.build(self, roots)

    @property
    def raw(self):
        return self._bdd
