"""The one controller interface the runtime uses, and its table implementation.

    ctl.init(inputs) -> outputs     start at the first initial node with these inputs
    ctl.step(inputs) -> outputs     follow the successor with these inputs
    ctl.peek(inputs) -> outputs     what step would answer, without moving (lookahead)
    ctl.peek_init(inputs) -> outputs  what init would answer, without starting
    ctl.node, ctl.goal              current node id / goal index (None before init)
    ctl.reset()                     forget the state (step then raises NotInitialised)

``inputs`` is a sequence of values in ``ctl.inputs`` order or a mapping name -> value (enum
values by index or name, Booleans as bool or 0/1); outputs are a tuple of ints in ``ctl.outputs``
order (``ctl.named(outputs)`` gives a dict of source-level values). A rejected call raises
``InputDomainError``, ``AssumptionViolation`` or ``NotInitialised`` (``.code`` is the C error
code) and leaves the state unchanged.
"""

from __future__ import annotations

import bisect
from collections.abc import Mapping, Sequence

from runtime.strategy.errors import (
    AssumptionViolation,
    InputDomainError,
    NotInitialised,
)
from runtime.strategy.table import StrategyTable, VarInfo, input_keys


class Controller:
    inputs: tuple[VarInfo, ...] = ()
    outputs: tuple[VarInfo, ...] = ()
    game: str = ""
    source_sha256: str = ""
    backend: str = ""

    def init(self, inputs) -> tuple[int, ...]:
        raise NotImplementedError

    def step(self, inputs) -> tuple[int, ...]:
        raise NotImplementedError

    def peek(self, inputs) -> tuple[int, ...]:
        """The outputs ``step(inputs)`` would return; the state stays where it is."""
        raise NotImplementedError

    def peek_init(self, inputs) -> tuple[int, ...]:
        """The outputs ``init(inputs)`` would return; the state stays where it is."""
        raise NotImplementedError

    def reset(self) -> None:
        raise NotImplementedError

    @property
    def node(self) -> int | None:
        raise NotImplementedError

    @property
    def goal(self) -> int | None:
        raise NotImplementedError

    def named(self, outputs: Sequence[int]) -> dict:
        return {v.name: v.decode(y) for v, y in zip(self.outputs, outputs)}

    def _coerce(self, inputs) -> tuple[int, ...]:
        """Integer input tuple; InputDomainError if a value is outside its domain."""
        if type(inputs) is tuple and len(inputs) == len(self.inputs):
            # the fast path of loops that already speak integers in input order
            for v, x in zip(self.inputs, inputs):
                if type(x) is not int or not v.lo <= x <= v.hi:
                    break
            else:
                return inputs
        if isinstance(inputs, Mapping):
            missing = [v.name for v in self.inputs if v.name not in inputs]
            extra = sorted(set(inputs) - {v.name for v in self.inputs})
            if missing or extra:
                raise ValueError(f"inputs: missing {missing}, unknown {extra}")
            seq = [inputs[v.name] for v in self.inputs]
        else:
            seq = list(inputs)
            if len(seq) != len(self.inputs):
                raise ValueError(f"expected {len(self.inputs)} inputs, got {len(seq)}")
        out = []
        for v, x in zip(self.inputs, seq):
            x = v.encode(x)
            if not v.lo <= x <= v.hi:
                raise InputDomainError(f"input {v.name} = {x} outside its domain {v.lo}..{v.hi}")
            out.append(x)
        return tuple(out)


class TableController(Controller):
    """Runs a ``StrategyTable`` in Python (binary search over each node's sorted successors)."""

    backend = "table"

    def __init__(self, table: StrategyTable):
        if table.kind != "strategy":
            raise ValueError(f"game {table.game!r}: a {table.kind} cannot drive the system")
        self.table = table
        self.inputs, self.outputs = table.inputs, table.outputs
        self.game, self.source_sha256 = table.game, table.source_sha256
        keys = input_keys(table.node_inputs, table.inputs)
        self._succ = table.succ.tolist()
        self._start = table.succ_start.tolist()
        self._succ_key = [keys[s] for s in self._succ]
        self._init: dict[int, int] = {}
        for s in table.initial.tolist():
            self._init.setdefault(keys[s], s)
        self._out = [tuple(r) for r in table.node_outputs.tolist()]
        self._goal = table.goal.tolist()
        self._node: int | None = None
        self._domains = tuple((v.lo, v.hi, v.size) for v in self.inputs)

    def _key(self, inputs) -> int:
        """The mixed-radix key of ``inputs`` (``input_keys``' order); an integer tuple inside the
        domains is checked and keyed in one pass, anything else goes through ``_coerce``."""
        if type(inputs) is tuple and len(inputs) == len(self._domains):
            k = 0
            for (lo, hi, size), x in zip(self._domains, inputs):
                if type(x) is not int or not lo <= x <= hi:
                    break
                k = k * size + (x - lo)
            else:
                return k
        k = 0
        for (lo, _, size), x in zip(self._domains, self._coerce(inputs)):
            k = k * size + (x - lo)
        return k

    def _initial(self, inputs) -> int:
        key = self._key(inputs)
        node = self._init.get(key)
        if node is None:
            raise AssumptionViolation(f"no initial state of {self.game!r} has inputs {inputs!r}")
        return node

    def init(self, inputs) -> tuple[int, ...]:
        self._node = self._initial(inputs)
        return self._out[self._node]

    def peek_init(self, inputs) -> tuple[int, ...]:
        return self._out[self._initial(inputs)]

    def _successor(self, inputs) -> int:
        if self._node is None:
            raise NotInitialised(f"{self.game!r}: step before init")
        key = self._key(inputs)
        lo, hi = self._start[self._node], self._start[self._node + 1]
        i = bisect.bisect_left(self._succ_key, key, lo, hi)
        if i == hi or self._succ_key[i] != key:
            raise AssumptionViolation(
                f"{self.game!r}: inputs {inputs!r} violate the environment assumptions from node "
                f"{self._node}"
            )
        return self._succ[i]

    def step(self, inputs) -> tuple[int, ...]:
        self._node = self._successor(inputs)
        return self._out[self._node]

    def peek(self, inputs) -> tuple[int, ...]:
        return self._out[self._successor(inputs)]

    def reset(self) -> None:
        self._node = None

    @property
    def node(self) -> int | None:
        return self._node

    @property
    def goal(self) -> int | None:
        return None if self._node is None else self._goal[self._node]

    def allowed_inputs(self) -> list[tuple[int, ...]]:
        """The input tuples the assumptions allow from the current node (for tests, simulation)."""
        if self._node is None:
            return []
        lo, hi = self._start[self._node], self._start[self._node + 1]
        ins = self.table.node_inputs
        return [tuple(ins[s].tolist()) for s in self._succ[lo:hi]]
