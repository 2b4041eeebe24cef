"""The strategy table: ``<game>.strategy.json`` and its compact binary form ``<game>.strategy.bin``.

Both are pure functions of the explicit strategy, the game and the input hash (deterministic,
no timestamps, no paths). Format ``specc-strategy`` version 1.

JSON (one top-level key per line, keys sorted, one node per line, UTF-8, final newline)::

    {"compiler": "specc 0.1.0", "format": "specc-strategy", "version": 1,
     "game": NAME, "kind": "strategy" | "counterstrategy", "init_mode": "slugs" | "robotics",
     "semantics": TEXT, "source_sha256": HEX,
     "inputs": [Variable.to_json()...], "outputs": [...],      # values are integers
     "n_goals": K, "n_nodes": N, "n_edges": E,
     "node_fields": ["goal", "inputs", "outputs", "successors", "rank"],
     "initial": [node ids],
     "values": {name: value-table entry (specc.emit.values): what each integer means}
     "nodes": [[goal, [input values], [output values], [successor ids], rank], ...]}

Node ``i`` is ``nodes[i]``. Successors are sorted by their input tuple (lexicographic), then by
their output tuple. A strategy has at most one successor per input tuple; a controller starts
at the first node of ``initial`` whose inputs equal the observed inputs.

Binary (little-endian; every array 8-byte aligned; loadable with ``numpy.frombuffer``)::

    header   "<8sIIIIIIIIII32s" = magic b"SPECCSTB", version, header_bytes, kind (0 strategy,
             1 counterstrategy), n_inputs, n_outputs, n_nodes, n_edges, n_initial, n_goals,
             n_sections, raw SHA-256 of the input (32 bytes)
    sections n_sections x "<QQ" (offset, byte length) in this order:
      0 vars        int32[(n_inputs + n_outputs) * 5]: type (0 bool, 1 int, 2 enum), lo, hi,
                    name string index, first enum-value string index (-1 if not an enum)
      1 strings     UTF-8, each string NUL-terminated; 0 game, 1 compiler, 2 semantics,
                    3 init mode, then variable names and enum values
      2 goal        int32[n_nodes]
      3 rank        int32[n_nodes]
      4 node_inputs int32[n_nodes * n_inputs]   (row-major)
      5 node_outputs int32[n_nodes * n_outputs]
      6 succ_start  uint32[n_nodes + 1]          successors of i: succ[succ_start[i]:succ_start[i+1]]
      7 succ        uint32[n_edges]
      8 initial     uint32[n_initial]
"""

from __future__ import annotations

import hashlib
import json
import struct
from dataclasses import dataclass

import numpy as np

from specc import __version__
from specc.diagnostics import Diagnostic, SpeccError
from specc.ir import BoolType, EnumType, ExplicitStrategy, IntType, Variable

FORMAT = "specc-strategy"
VERSION = 1
MAGIC = b"SPECCSTB"
HEADER = struct.Struct("<8sIIIIIIIIII32s")
SECTION = struct.Struct("<QQ")
SECTION_NAMES = (
    "vars",
    "strings",
    "goal",
    "rank",
    "node_inputs",
    "node_outputs",
    "succ_start",
    "succ",
    "initial",
)
INT32_MIN, INT32_MAX = -(2**31), 2**31 - 1


def compiler_id() -> str:
    return f"specc {__version__}"


def _internal(msg: str) -> SpeccError:
    return SpeccError(
        Diagnostic(
            "E0702",
            f"malformed strategy from the engine: {msg}",
            help="this is a bug in specc's synthesis engine; please report it with the input",
        )
    )


@dataclass
class Table:
    """A validated, canonically ordered strategy table (numpy arrays)."""

    game: str
    kind: str
    inputs: tuple[Variable, ...]
    outputs: tuple[Variable, ...]
    n_goals: int
    goal: np.ndarray  # int32[n]
    rank: np.ndarray  # int32[n]
    node_inputs: np.ndarray  # int32[n, ni]
    node_outputs: np.ndarray  # int32[n, no]
    succ_start: np.ndarray  # uint32[n+1]
    succ: np.ndarray  # uint32[e]
    initial: np.ndarray  # uint32[i]
    # the value table entries of the inputs and outputs (specc.emit.values), by name
    values: dict | None = None

    @property
    def n_nodes(self) -> int:
        return int(self.goal.shape[0])

    @property
    def n_edges(self) -> int:
        return int(self.succ.shape[0])

    def successors(self, i: int) -> np.ndarray:
        return self.succ[self.succ_start[i] : self.succ_start[i + 1]]


def _check_domain(v: Variable) -> None:
    d = v.domain
    if d.start < INT32_MIN or d.stop - 1 > INT32_MAX:
        raise SpeccError(
            Diagnostic(
                "E0703",
                f"variable {v.name!r} has domain {d.start}..{d.stop - 1}, which does not fit "
                "the artifacts' 32-bit integers",
                span=v.span,
                help="narrow the variable's range to -2^31..2^31-1",
            )
        )


def build_table(strategy: ExplicitStrategy, game_name: str, n_goals: int) -> Table:
    """Validate ``strategy`` and put it in canonical form (successors sorted by inputs, outputs)."""
    ni, no = len(strategy.inputs), len(strategy.outputs)
    for v in strategy.inputs + strategy.outputs:
        _check_domain(v)
    nodes = strategy.nodes
    n = len(nodes)
    goal = np.zeros(n, dtype=np.int32)
    rank = np.zeros(n, dtype=np.int32)
    node_in = np.zeros((n, ni), dtype=np.int32)
    node_out = np.zeros((n, no), dtype=np.int32)
    in_lo = [v.domain.start for v in strategy.inputs]
    in_hi = [v.domain.stop - 1 for v in strategy.inputs]
    out_lo = [v.domain.start for v in strategy.outputs]
    out_hi = [v.domain.stop - 1 for v in strategy.outputs]
    for i, nd in enumerate(nodes):
        if nd.id != i:
            raise _internal(f"node at position {i} has id {nd.id}")
        if len(nd.inputs) != ni or len(nd.outputs) != no:
            raise _internal(f"node {i} has {len(nd.inputs)} inputs and {len(nd.outputs)} outputs")
        for k, x in enumerate(nd.inputs):
            if not in_lo[k] <= x <= in_hi[k]:
                raise _internal(f"node {i}: input {strategy.inputs[k].name} = {x} out of domain")
        for k, y in enumerate(nd.outputs):
            if not out_lo[k] <= y <= out_hi[k]:
                raise _internal(f"node {i}: output {strategy.outputs[k].name} = {y} out of domain")
        goal[i] = nd.goal
        rank[i] = nd.rank
        node_in[i] = nd.inputs
        node_out[i] = nd.outputs
    succ_start = np.zeros(n + 1, dtype=np.uint32)
    succ: list[int] = []
    for i, nd in enumerate(nodes):
        for s in nd.successors:
            if not 0 <= s < n:
                raise _internal(f"node {i} has successor {s} out of range")
        ss = sorted(set(nd.successors), key=lambda s: (nodes[s].inputs, nodes[s].outputs, s))
        if strategy.kind == "strategy":
            for a, b in zip(ss, ss[1:]):
                if nodes[a].inputs == nodes[b].inputs:
                    raise _internal(
                        f"node {i} has two successors ({a}, {b}) for the same inputs "
                        f"{nodes[a].inputs}"
                    )
        succ.extend(ss)
        succ_start[i + 1] = len(succ)
    initial = list(strategy.initial)
    for s in initial:
        if not 0 <= s < n:
            raise _internal(f"initial node {s} out of range")
    return Table(
        game=game_name,
        kind=strategy.kind,
        inputs=tuple(strategy.inputs),
        outputs=tuple(strategy.outputs),
        n_goals=int(n_goals),
        goal=goal,
        rank=rank,
        node_inputs=node_in,
        node_outputs=node_out,
        succ_start=succ_start,
        succ=np.asarray(succ, dtype=np.uint32),
        initial=np.asarray(initial, dtype=np.uint32),
    )


def _dumps(x) -> str:
    return json.dumps(x, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def table_json(t: Table, *, source_sha256: str, semantics: str, init_mode: str) -> bytes:
    fields = ["goal", "inputs", "outputs", "successors", "rank"]
    head = {
        "compiler": compiler_id(),
        "format": FORMAT,
        "version": VERSION,
        "game": t.game,
        "kind": t.kind,
        "init_mode": init_mode,
        "semantics": semantics,
        "source_sha256": source_sha256,
        "inputs": [v.to_json() for v in t.inputs],
        "outputs": [v.to_json() for v in t.outputs],
        "n_goals": t.n_goals,
        "n_nodes": t.n_nodes,
        "n_edges": t.n_edges,
        "node_fields": fields,
        "initial": [int(x) for x in t.initial],
    }
    if t.values:
        head["values"] = {
            v.name: t.values[v.name] for v in t.inputs + t.outputs if v.name in t.values
        }
    goal, rank = t.goal.tolist(), t.rank.tolist()
    ins, outs = t.node_inputs.tolist(), t.node_outputs.tolist()
    starts, succ = t.succ_start.tolist(), t.succ.tolist()
    lines = []
    for i in range(t.n_nodes):
        lines.append(_dumps([goal[i], ins[i], outs[i], succ[starts[i] : starts[i + 1]], rank[i]]))
    parts = []
    keys = sorted(list(head) + ["nodes"])
    for k in keys:
        if k == "nodes":
            body = "[\n" + ",\n".join(lines) + "\n]" if lines else "[]"
            parts.append(f"{_dumps(k)}:{body}")
        else:
            parts.append(f"{_dumps(k)}:{_dumps(head[k])}")
    return ("{\n" + ",\n".join(parts) + "\n}\n").encode("utf-8")


def _var_record(v: Variable, strings: list[str]) -> list[int]:
    t = v.type
    name_idx = len(strings)
    strings.append(v.name)
    d = v.domain
    if isinstance(t, BoolType):
        return [0, 0, 1, name_idx, -1]
    if isinstance(t, IntType):
        return [1, d.start, d.stop - 1, name_idx, -1]
    assert isinstance(t, EnumType)
    first = len(strings)
    strings.extend(t.values)
    return [2, 0, len(t.values) - 1, name_idx, first]


def table_bin(t: Table, *, source_sha256: str, semantics: str, init_mode: str) -> bytes:
    strings = [t.game, compiler_id(), semantics, init_mode]
    recs: list[int] = []
    for v in t.inputs + t.outputs:
        recs.extend(_var_record(v, strings))
    for s in strings:
        if "\0" in s:
            raise _internal(f"NUL character in name {s!r}")
    blobs = [
        np.asarray(recs, dtype="<i4").tobytes(),
        b"".join(s.encode("utf-8") + b"\0" for s in strings),
        t.goal.astype("<i4").tobytes(),
        t.rank.astype("<i4").tobytes(),
        t.node_inputs.astype("<i4").tobytes(),
        t.node_outputs.astype("<i4").tobytes(),
        t.succ_start.astype("<u4").tobytes(),
        t.succ.astype("<u4").tobytes(),
        t.initial.astype("<u4").tobytes(),
    ]
    header_bytes = HEADER.size + SECTION.size * len(blobs)
    offset = (header_bytes + 7) & ~7
    table = []
    body = bytearray()
    for b in blobs:
        table.append(SECTION.pack(offset, len(b)))
        pad = (-len(b)) % 8
        body += b + b"\0" * pad
        offset += len(b) + pad
    sha = bytes.fromhex(source_sha256) if source_sha256 else b"\0" * 32
    head = HEADER.pack(
        MAGIC,
        VERSION,
        header_bytes,
        0 if t.kind == "strategy" else 1,
        len(t.inputs),
        len(t.outputs),
        t.n_nodes,
        t.n_edges,
        len(t.initial),
        t.n_goals,
        len(blobs),
        sha,
    )
    out = head + b"".join(table)
    out += b"\0" * ((-len(out)) % 8)
    return bytes(out + body)


def sha256_hex(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()
