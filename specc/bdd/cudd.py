"""The ``dd.cudd`` backend (CUDD): the default and the fast one.

Adds to the shared operations CUDD's fused relational products (AndAbstract, its dual), its
shared node count, groups for sifting, a choice of reordering heuristic and counters cheap
enough to poll after every fixpoint step (``specc.bdd.cudd_capi``).
"""

from __future__ import annotations

import sys
import warnings
from collections.abc import Iterable, Sequence

from specc.bdd import cudd_capi
from specc.bdd.common import DDManager, names_set


def _import_dd_cudd():
    """``dd.cudd`` without networkx. dd imports networkx if it can, for its graph export only
    (``dd._utils.import_module``), which specc never calls; it costs every process about 0.28
    CPU s (measured: ``import dd.cudd`` 0.35 s over a bare interpreter, 0.07 s without it).
    A ``None`` entry in ``sys.modules`` makes that import fail, as if networkx were absent."""
    if "networkx" in sys.modules:
        import dd.cudd

        return dd.cudd
    sys.modules["networkx"] = None  # type: ignore[assignment]
    try:
        import dd.cudd
    finally:
        del sys.modules["networkx"]
    return dd.cudd


_dd = _import_dd_cudd()


class CuddManager(DDManager):
    backend = "cudd"

    def __init__(self, memory: int | None = None):
        super().__init__(_dd.BDD(memory_estimate=memory) if memory else _dd.BDD())
        self._ptr = None  # CUDD's DdManager pointer, read on first use

    def _cudd_ptr(self):
        if self._ptr is None:
            self._ptr = cudd_capi.manager_pointer(self._bdd) or 0
        return self._ptr

    def and_exists(self, u, v, names):
        names = names_set(names)
        if not names:
            return u & v
        return _dd.and_exists(u, v, names)

    def or_forall(self, u, v, names):
        names = names_set(names)
        if not names:
            return u | v
        return _dd.or_forall(u, v, names)

    def depends_on(self, nodes: Sequence, names: Iterable[str]) -> list[bool]:
        """``exists names. u != u`` in CUDD (one C call per node): building each clause's
        support as a set of names was a tenth of the build of a 13,000-clause ``.slugsin``."""
        names = names_set(names)
        if not self._cudd_ptr() or not names:
            return super().depends_on(nodes, names)
        cube = self._bdd.cube(names)  # held (referenced) while the calls run
        return cudd_capi.depends_on(self._ptr, [int(u) - 2 for u in nodes], int(cube) - 2)

    def shared_size(self, nodes: Iterable) -> int:
        nodes = list(nodes)
        return _dd.count_nodes(nodes) if nodes else 0

    def live_nodes(self) -> int:
        """CUDD: keys - dead, no side effects (the death row's nodes count as live).

        ``node_count`` (``len``) first empties CUDD's death row: called after every fixpoint
        step that made AMBA 3 twice as slow."""
        if self._cudd_ptr():
            return cudd_capi.live_nodes(self._ptr)
        return len(self._bdd)

    def cheap_polls(self) -> bool:
        return bool(self._cudd_ptr())

    def peak_nodes(self) -> int:
        st = self.statistics()
        return int(st.get("peak_live_nodes", st.get("n_nodes", 0)))

    def statistics(self) -> dict:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return dict(self._bdd.statistics())

    def set_reordering(self, on: bool, method: str = "group-sift") -> bool:
        """``dd.cudd`` always enables group sifting; another ``method``
        (``cudd_capi.REORDER_METHODS``) goes through CUDD's ``Cudd_AutodynEnable``. False when
        the method could not be set (group sifting stays on then)."""
        self._bdd.configure(reordering=bool(on))
        if on and method != "group-sift":
            if not self._cudd_ptr():
                return False
            cudd_capi.set_reorder_method(self._ptr, method)
        return True

    def reorder_at(self, nodes: int) -> bool:
        if not self._cudd_ptr():
            return False
        cudd_capi.set_next_reordering(self._ptr, nodes)
        return True

    def reorderings(self) -> int:
        if self._cudd_ptr():
            return cudd_capi.reorderings(self._ptr)
        return int(self.statistics().get("n_reorderings", 0))

    def reorder(self, order: dict[str, int] | None = None) -> None:
        if order is None:
            self._bdd.reorder()
        else:
            _dd.reorder(self._bdd, order)

    def group(self, names: Sequence[str]) -> None:
        if len(names) > 1:
            lv = [self.level_of(n) for n in names]
            if sorted(lv) == list(range(min(lv), min(lv) + len(lv))):
                self._bdd.group({names[lv.index(min(lv))]: len(names)})
