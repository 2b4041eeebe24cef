"""Loading ``<game>.strategy.json`` / ``<game>.strategy.bin`` (format specc-strategy v1) and
running the table in Python. Standalone: imports nothing from the compiler (numpy only)."""

from __future__ import annotations

import json
import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from runtime.strategy.errors import ArtifactError

FORMAT = "specc-strategy"
VERSION = 1
MAGIC = b"SPECCSTB"
HEADER = struct.Struct("<8sIIIIIIIIII32s")
SECTION = struct.Struct("<QQ")
N_SECTIONS = 9
INT32_MIN, INT32_MAX = -(2**31), 2**31 - 1


@dataclass(frozen=True)
class VarInfo:
    name: str
    type: str  # "bool" | "int" | "enum"
    lo: int
    hi: int
    values: tuple[str, ...] | None = None  # enum value names
    # what each value means, from strategy.json's "values" table (map cells [row, col], None for
    # "not visible", goal names); None where the value is its own meaning
    meanings: tuple | None = None

    @classmethod
    def from_json(cls, d: dict, table: dict | None = None) -> VarInfo:
        t = d["type"]
        m = None
        if table and table.get("meaning") not in (None, "value") and "values" in table:
            m = tuple(tuple(x) if isinstance(x, list) else x for x in table["values"])
        if t == "bool":
            return cls(d["name"], "bool", 0, 1)
        if t == "int":
            return cls(d["name"], "int", int(d["lo"]), int(d["hi"]), meanings=m)
        if t == "enum":
            vals = tuple(d["values"])
            return cls(d["name"], "enum", 0, len(vals) - 1, vals, meanings=m)
        raise ArtifactError(f"unknown variable type {t!r}")

    @property
    def size(self) -> int:
        return self.hi - self.lo + 1

    def encode(self, value) -> int:
        """An integer value; enum values may be given by name, Booleans as bool."""
        if self.type == "enum" and isinstance(value, str):
            try:
                return (self.values or ()).index(value)
            except ValueError:
                from runtime.strategy.errors import InputDomainError

                raise InputDomainError(f"{self.name}: unknown value {value!r}") from None
        if isinstance(value, (bool, np.bool_)):
            return int(value)
        if isinstance(value, (int, np.integer)):
            return int(value)
        raise TypeError(f"{self.name}: expected an integer value, got {type(value).__name__}")

    def decode(self, value: int):
        """The value as the spec and ``specc diff`` spell it: a map cell ``(row, col)``, ``not
        visible``, a goal or enum name, a bool, else the integer."""
        if self.meanings is not None and 0 <= value - self.lo < len(self.meanings):
            m = self.meanings[value - self.lo]
            if m is None:
                return "not visible"
            return "(" + ", ".join(str(x) for x in m) + ")" if isinstance(m, tuple) else m
        if self.type == "enum":
            return (self.values or ())[value]
        if self.type == "bool":
            return bool(value)
        return value


@dataclass
class StrategyTable:
    game: str
    kind: str
    compiler: str
    source_sha256: str
    semantics: str
    init_mode: str
    inputs: tuple[VarInfo, ...]
    outputs: tuple[VarInfo, ...]
    n_goals: int
    goal: np.ndarray
    rank: np.ndarray
    node_inputs: np.ndarray  # int32[n, ni]
    node_outputs: np.ndarray  # int32[n, no]
    succ_start: np.ndarray  # uint32[n+1]
    succ: np.ndarray  # uint32[e]
    initial: np.ndarray  # uint32[i]

    @property
    def n_nodes(self) -> int:
        return int(self.goal.shape[0])

    def validate(self) -> None:
        n, ni, no = self.n_nodes, len(self.inputs), len(self.outputs)
        if self.node_inputs.shape != (n, ni) or self.node_outputs.shape != (n, no):
            raise ArtifactError("node value arrays have the wrong shape")
        if (
            self.succ_start.shape != (n + 1,)
            or int(self.succ_start[0]) != 0
            or int(self.succ_start[-1]) != self.succ.shape[0]
            or np.any(np.diff(self.succ_start.astype(np.int64)) < 0)
        ):
            raise ArtifactError("successor index is inconsistent")
        if self.succ.size and int(self.succ.max()) >= n:
            raise ArtifactError("successor id out of range")
        if self.initial.size and int(self.initial.max()) >= n:
            raise ArtifactError("initial node id out of range")
        for k, v in enumerate(self.inputs):
            col = self.node_inputs[:, k]
            if col.size and (col.min() < v.lo or col.max() > v.hi):
                raise ArtifactError(f"input {v.name}: value out of domain in the table")
        for k, v in enumerate(self.outputs):
            col = self.node_outputs[:, k]
            if col.size and (col.min() < v.lo or col.max() > v.hi):
                raise ArtifactError(f"output {v.name}: value out of domain in the table")


def load_json(path) -> StrategyTable:
    try:
        doc = json.loads(Path(path).read_text("utf-8"))
    except (OSError, ValueError) as e:
        raise ArtifactError(f"{path}: cannot read strategy table: {e}") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise ArtifactError(f"{path}: not a {FORMAT} file")
    if doc.get("version") != VERSION:
        raise ArtifactError(
            f"{path}: format version {doc.get('version')} (this runtime reads version {VERSION})"
        )
    try:
        fields = doc["node_fields"]
        ig, ii, io, isu = (fields.index(f) for f in ("goal", "inputs", "outputs", "successors"))
        ir = fields.index("rank") if "rank" in fields else None
        tables = doc.get("values") or {}
        inputs = tuple(VarInfo.from_json(v, tables.get(v["name"])) for v in doc["inputs"])
        outputs = tuple(VarInfo.from_json(v, tables.get(v["name"])) for v in doc["outputs"])
        nodes = doc["nodes"]
        n = len(nodes)
        goal = np.fromiter((nd[ig] for nd in nodes), dtype=np.int32, count=n)
        rank = np.fromiter(
            ((nd[ir] if ir is not None else 0) for nd in nodes), dtype=np.int32, count=n
        )
        node_in = np.array([nd[ii] for nd in nodes], dtype=np.int64).reshape(n, len(inputs))
        node_out = np.array([nd[io] for nd in nodes], dtype=np.int64).reshape(n, len(outputs))
        lens = np.fromiter((len(nd[isu]) for nd in nodes), dtype=np.int64, count=n)
        succ_start = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(lens, out=succ_start[1:])
        succ_start = succ_start.astype(np.uint32)
        succ = np.fromiter((s for nd in nodes for s in nd[isu]), dtype=np.int64)
        if succ.size and (succ.min() < 0 or succ.max() >= n):
            raise ArtifactError(f"{path}: successor id out of range")
        initial = np.asarray(doc["initial"], dtype=np.int64)
        if initial.size and (initial.min() < 0 or initial.max() >= max(n, 1)):
            raise ArtifactError(f"{path}: initial node id out of range")
        t = StrategyTable(
            game=doc["game"],
            kind=doc["kind"],
            compiler=doc["compiler"],
            source_sha256=doc["source_sha256"],
            semantics=doc["semantics"],
            init_mode=doc["init_mode"],
            inputs=inputs,
            outputs=outputs,
            n_goals=int(doc["n_goals"]),
            goal=goal,
            rank=rank,
            node_inputs=node_in.astype(np.int32),
            node_outputs=node_out.astype(np.int32),
            succ_start=succ_start,
            succ=succ.astype(np.uint32),
            initial=initial.astype(np.uint32),
        )
    except ArtifactError:
        raise
    except (KeyError, TypeError, ValueError, IndexError, OverflowError) as e:
        raise ArtifactError(f"{path}: malformed strategy table ({type(e).__name__}: {e})") from None
    t.validate()
    return t


def load_bin(path) -> StrategyTable:
    try:
        data = Path(path).read_bytes()
    except OSError as e:
        raise ArtifactError(f"{path}: cannot read: {e}") from None
    return parse_bin(data, str(path))


def parse_bin(data: bytes, where: str = "<bytes>") -> StrategyTable:
    if len(data) < HEADER.size:
        raise ArtifactError(f"{where}: too short for a strategy table")
    (magic, version, header_bytes, kind, ni, no, n, e, n_init, n_goals, n_sec, sha) = (
        HEADER.unpack_from(data, 0)
    )
    if magic != MAGIC:
        raise ArtifactError(f"{where}: not a specc binary strategy table")
    if version != VERSION:
        raise ArtifactError(
            f"{where}: binary format version {version} (this runtime reads {VERSION})"
        )
    if (
        n_sec != N_SECTIONS
        or header_bytes != HEADER.size + SECTION.size * n_sec
        or len(data) < header_bytes
    ):
        raise ArtifactError(f"{where}: bad section table")
    secs = [SECTION.unpack_from(data, HEADER.size + SECTION.size * k) for k in range(n_sec)]
    for off, ln in secs:
        if off + ln > len(data):
            raise ArtifactError(f"{where}: section beyond the end of the file")
    expect = [
        (ni + no) * 5 * 4,
        None,
        n * 4,
        n * 4,
        n * ni * 4,
        n * no * 4,
        (n + 1) * 4,
        e * 4,
        n_init * 4,
    ]
    for k, ((_off, ln), want) in enumerate(zip(secs, expect)):
        if want is not None and ln != want:
            raise ArtifactError(f"{where}: section {k} has {ln} bytes, expected {want}")

    def arr(k, dtype):
        off, ln = secs[k]
        return np.frombuffer(data, dtype=dtype, count=ln // np.dtype(dtype).itemsize, offset=off)

    off, ln = secs[1]
    raw = data[off : off + ln].split(b"\0")[:-1]
    try:
        strings = [s.decode("utf-8") for s in raw]
        recs = arr(0, "<i4").reshape(ni + no, 5)
        vars_ = []
        for typ, lo, hi, name_idx, first in recs.tolist():
            name = strings[name_idx]
            if typ == 0:
                vars_.append(VarInfo(name, "bool", 0, 1))
            elif typ == 1:
                vars_.append(VarInfo(name, "int", lo, hi))
            elif typ == 2:
                vars_.append(VarInfo(name, "enum", 0, hi, tuple(strings[first : first + hi + 1])))
            else:
                raise ArtifactError(f"{where}: unknown variable type code {typ}")
        game, compiler, semantics, init_mode = strings[:4]
    except (IndexError, UnicodeDecodeError, ValueError) as ex:
        raise ArtifactError(f"{where}: bad string table ({ex})") from None
    t = StrategyTable(
        game=game,
        kind="strategy" if kind == 0 else "counterstrategy",
        compiler=compiler,
        source_sha256=sha.hex(),
        semantics=semantics,
        init_mode=init_mode,
        inputs=tuple(vars_[:ni]),
        outputs=tuple(vars_[ni:]),
        n_goals=n_goals,
        goal=arr(2, "<i4"),
        rank=arr(3, "<i4"),
        node_inputs=arr(4, "<i4").reshape(n, ni),
        node_outputs=arr(5, "<i4").reshape(n, no),
        succ_start=arr(6, "<u4"),
        succ=arr(7, "<u4"),
        initial=arr(8, "<u4"),
    )
    t.validate()
    return t


def load_table(path) -> StrategyTable:
    p = str(path)
    if p.endswith(".bin"):
        return load_bin(p)
    return load_json(p)


def input_keys(node_inputs: np.ndarray, inputs) -> list[int]:
    """Mixed-radix keys (first input most significant), Python ints: key order = tuple order."""
    keys = [0] * node_inputs.shape[0]
    cols = node_inputs.T.tolist() if inputs else []
    for k, v in enumerate(inputs):
        r, lo = v.size, v.lo
        keys = [key * r + (x - lo) for key, x in zip(keys, cols[k])]
    return keys
