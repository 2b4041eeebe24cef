"""The BDD interface the engine (``specc.bitblast``, ``specc.synth``) is written against.

Nodes are the backend's own ``Function`` objects (reference counted by ``dd``); the Boolean
operators ``&``, ``|``, ``~`` and ``==`` on them work for every backend, so the hot loops of the
solver pay no wrapper cost. Everything that differs between backends (fused relational products,
renaming, reordering, statistics, graph export) goes through the manager.

Variable names are strings; quantified variable sets are iterables of names, or a prepared
``VarSet`` (``mgr.varset(names)``) that the solver builds once and reuses. One conformance suite
(``tests/specc/bdd``) runs against every backend.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from typing import Any, Protocol, runtime_checkable

Node = Any  # a backend's BDD node (``dd.cudd.Function``, ``dd.autoref.Function``)


class VarSet(tuple):
    """A prepared tuple of variable names (hashable, reusable)."""

    def __new__(cls, names):
        return super().__new__(cls, tuple(names))


@runtime_checkable
class Manager(Protocol):
    """A BDD manager: variables, Boolean operations, quantifiers, renaming, counting, order."""

    backend: str
    true: Node
    false: Node

    # variables
    def declare(self, *names: str) -> None:
        """Declare variables; each new one goes to the bottom of the current order."""

    @property
    def vars(self) -> tuple[str, ...]:
        """Declared variable names, in declaration order."""

    def var(self, name: str) -> Node: ...
    def const(self, value: bool) -> Node: ...

    # Boolean operations
    def not_(self, u: Node) -> Node: ...
    def and_(self, u: Node, v: Node) -> Node: ...
    def or_(self, u: Node, v: Node) -> Node: ...
    def xor(self, u: Node, v: Node) -> Node: ...
    def iff(self, u: Node, v: Node) -> Node: ...
    def implies(self, u: Node, v: Node) -> Node: ...
    def ite(self, c: Node, u: Node, v: Node) -> Node: ...
    def conj(self, items: Iterable[Node]) -> Node:
        """Balanced conjunction of many nodes (keeps intermediate BDDs small)."""

    def disj(self, items: Iterable[Node]) -> Node: ...

    # quantifiers and relational products
    def varset(self, names: Iterable[str]) -> VarSet: ...
    def exist(self, names: Iterable[str], u: Node) -> Node: ...
    def forall(self, names: Iterable[str], u: Node) -> Node: ...
    def and_exists(self, u: Node, v: Node, names: Iterable[str]) -> Node:
        """``exists names. u & v`` (one fused operation where the backend has it)."""

    def or_forall(self, u: Node, v: Node, names: Iterable[str]) -> Node:
        """``forall names. u | v`` (one fused operation where the backend has it)."""

    # substitution
    def rename(self, u: Node, mapping: dict[str, str]) -> Node:
        """Simultaneous variable renaming (e.g. unprimed -> primed)."""

    def let(self, assignment: dict, u: Node) -> Node:
        """Substitute Boolean constants or nodes for variables."""

    def support(self, u: Node) -> set[str]: ...
    def depends_on(self, nodes: Sequence[Node], names: Iterable[str]) -> list[bool]:
        """Per node, whether it depends on any of ``names`` (``support(u) & names``, for
        thousands of clauses at once)."""

    # models
    def count(self, u: Node, care: Sequence[str]) -> int:
        """Number of assignments to ``care`` (a superset of the support) satisfying ``u``."""

    def pick_min(self, u: Node, order: Sequence[str]) -> dict[str, bool] | None:
        """The lexicographically smallest satisfying assignment to ``order`` (False < True,
        first name most significant); None if ``u`` is false."""

    def pick_iter(self, u: Node, care: Sequence[str]) -> Iterator[dict[str, bool]]:
        """Every satisfying assignment to ``care``, in lexicographic order."""

    # sizes and statistics
    def dag_size(self, u: Node) -> int: ...
    def shared_size(self, nodes: Iterable[Node]) -> int: ...
    def node_count(self) -> int:
        """Nodes held by the manager (may have side effects, e.g. CUDD's death row)."""

    def live_nodes(self) -> int:
        """Referenced nodes; cheap enough to poll after every fixpoint step when
        ``cheap_polls()``."""

    def cheap_polls(self) -> bool:
        """Whether ``reorderings`` and ``live_nodes`` are cheap and free of side effects."""

    def peak_nodes(self) -> int: ...
    def statistics(self) -> dict: ...

    # variable order
    def level_of(self, name: str) -> int: ...
    def var_at_level(self, level: int) -> str: ...
    def order(self) -> list[str]:
        """Variable names from the top level down."""

    def set_reordering(self, on: bool, method: str = "group-sift") -> bool:
        """Dynamic reordering on or off; False when ``method`` could not be set."""

    def reorder_at(self, nodes: int) -> bool:
        """Under dynamic reordering, reorder first when the manager holds ``nodes`` nodes; False
        where the backend cannot (it reorders at its own threshold then)."""

    def reorderings(self) -> int:
        """How many times the variables were reordered so far."""

    def reordering(self) -> bool: ...
    def reorder(self, order: dict[str, int] | None = None) -> None:
        """Sift now (``order=None``), or impose ``order`` (name -> level)."""

    def group(self, names: Sequence[str]) -> None:
        """Keep ``names`` (adjacent levels) together during sifting, where supported."""

    def garbage_collect(self) -> None: ...

    # transfer and export
    def copy_to(self, u: Node, other: Manager) -> Node:
        """The same function in ``other`` (its missing variables declared at the bottom)."""

    def export(self, roots: Sequence[Node]) -> Any:
        """The graph below ``roots`` as flat arrays (``specc.bdd.exported.Exported``)."""

    @property
    def raw(self) -> Any:
        """The underlying ``dd`` manager (for tests and diagnostics only)."""
