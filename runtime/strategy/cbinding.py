"""ctypes binding of the generated C code (``<game>.c`` / a shared library built from it).

``CController(path)`` builds ``<game>.c`` into a shared library with the system C compiler
(``$CC``, default ``cc``; cached by content hash under ``build_dir``, default ``$SPECC_CACHE`` or
``~/.cache/specc``) and drives it through the C ABI: same interface and errors as the table.
"""

from __future__ import annotations

import ctypes
import hashlib
import json
import os
import shlex
import struct
import subprocess
import tempfile
from pathlib import Path

from runtime.strategy.controller import Controller
from runtime.strategy.errors import (
    BY_CODE,
    SPECC_E_DOMAIN,
    SPECC_OK,
    ArtifactError,
    StrategyError,
)
from runtime.strategy.table import VarInfo

CFLAGS = ("-std=c99", "-O2", "-fPIC", "-shared")
PEEK_MEMO = 4096  # peeked (state, inputs) kept per controller before the memo starts over


def default_build_dir() -> Path:
    return Path(os.environ.get("SPECC_CACHE") or Path.home() / ".cache" / "specc")


def build_shared(c_path, build_dir=None, extra_flags=()) -> Path:
    """Compile ``<game>.c`` (its header beside it) to a shared library; cached by content."""
    c_path = Path(c_path)
    try:
        src = c_path.read_bytes()
        hdr = c_path.with_suffix(".h").read_bytes()
    except OSError as e:
        raise ArtifactError(f"{c_path}: cannot read generated C: {e}") from None
    cc = shlex.split(os.environ.get("CC", "cc"))
    flags = list(CFLAGS) + list(extra_flags)
    h = hashlib.sha256(src + b"\0" + hdr + b"\0" + " ".join(cc + flags).encode()).hexdigest()[:20]
    build_dir = Path(build_dir) if build_dir else default_build_dir()
    build_dir.mkdir(parents=True, exist_ok=True)
    out = build_dir / f"lib{c_path.stem}-{h}.so"
    if out.exists():
        return out
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp", dir=build_dir)
    os.close(fd)
    try:
        r = subprocess.run(
            cc + flags + ["-I", str(c_path.parent), str(c_path), "-o", tmp],
            capture_output=True,
            text=True,
        )
        if r.returncode != 0:
            raise ArtifactError(f"{c_path}: C compiler failed:\n{r.stderr}")
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return out


def _names(lib, sym: str) -> list[str]:
    arr = (ctypes.c_char_p * 1_000_000).in_dll(lib, sym)
    out = []
    i = 0
    while (name := arr[i]) is not None:
        out.append(name.decode("utf-8"))
        i += 1
    return out


class CController(Controller):
    """Drives ``specc_<game>_init/step`` of a generated C strategy through ctypes."""

    backend = "c"

    def __init__(self, path, *, cname: str | None = None, build_dir=None, extra_flags=()):
        path = Path(path)
        if path.suffix == ".c":
            so = build_shared(path, build_dir, extra_flags)
            cname = cname or path.stem
            meta = path.with_name(f"{path.stem}.strategy.json")
        else:
            so = path
            if cname is None:
                raise ValueError("cname is required when loading a shared library directly")
            meta = None
        self.library_path = so
        self.cname = cname
        try:
            lib = ctypes.CDLL(str(so))
        except OSError as e:
            raise ArtifactError(f"{so}: cannot load: {e}") from None
        self._lib = lib
        p = f"specc_{cname}_"
        try:
            lib[p + "state_words"]
        except AttributeError:
            raise ArtifactError(
                f"{so}: no specc_{cname}_* symbols (a generated strategy for a "
                f"game named {cname!r} expected)"
            ) from None
        in_names = _names(lib, p + "input_names")
        out_names = _names(lib, p + "output_names")
        ni, no = len(in_names), len(out_names)
        self._ni, self._no = ni, no
        imin = (ctypes.c_int32 * (ni + 1)).in_dll(lib, p + "input_min")
        imax = (ctypes.c_int32 * (ni + 1)).in_dll(lib, p + "input_max")
        omin = (ctypes.c_int32 * (no + 1)).in_dll(lib, p + "output_min")
        omax = (ctypes.c_int32 * (no + 1)).in_dll(lib, p + "output_max")
        self.source_sha256 = bytes((ctypes.c_char * 65).in_dll(lib, p + "spec_sha256"))[:64].decode(
            "ascii"
        )
        inputs = [VarInfo(n, "int", imin[i], imax[i]) for i, n in enumerate(in_names)]
        outputs = [VarInfo(n, "int", omin[i], omax[i]) for i, n in enumerate(out_names)]
        self.game = cname
        if meta is not None and meta.is_file():
            try:
                head = _json_head(meta)
                if head.get("source_sha256") == self.source_sha256:
                    inputs = [VarInfo.from_json(v) for v in head["inputs"]]
                    outputs = [VarInfo.from_json(v) for v in head["outputs"]]
                    self.game = head.get("game", cname)
            except (OSError, ValueError, KeyError):
                pass
        self.inputs, self.outputs = tuple(inputs), tuple(outputs)
        for name in ("init", "step"):
            f = getattr(lib, p + name)
            f.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
            f.restype = ctypes.c_int
        for name in ("node", "goal"):
            f = getattr(lib, p + name)
            f.argtypes = [ctypes.c_void_p]
            f.restype = ctypes.c_int32
        self._init_f, self._step_f = getattr(lib, p + "init"), getattr(lib, p + "step")
        self._node_f, self._goal_f = getattr(lib, p + "node"), getattr(lib, p + "goal")
        words = ctypes.c_uint32.in_dll(lib, p + "state_words").value
        # the C arrays live in bytearrays: struct packs the inputs and unpacks the outputs, a
        # slice saves and restores the state (a peek), each far cheaper than ctypes indexing
        self._state_bytes = bytearray(4 * words)
        self._state = (ctypes.c_uint32 * words).from_buffer(self._state_bytes)
        self._in_bytes = bytearray(4 * max(ni, 1))
        self._in = (ctypes.c_int32 * max(ni, 1)).from_buffer(self._in_bytes)
        self._out_bytes = bytearray(4 * max(no, 1))
        self._out = (ctypes.c_int32 * max(no, 1)).from_buffer(self._out_bytes)
        self._pack = struct.Struct(f"{ni}i").pack_into
        self._unpack = struct.Struct(f"{no}i").unpack_from
        self._peeked: dict = {}  # (init?, state, inputs) -> outputs
        self._addr = (
            ctypes.addressof(self._state),
            ctypes.addressof(self._in),
            ctypes.addressof(self._out),
        )

    def _call(self, f, inputs) -> tuple[int, ...]:
        """One call of init/step. The C code checks every input's domain itself, so an integer
        tuple goes straight in; anything else, and a refused domain, goes through ``_coerce``
        (the table's conversions and its error message)."""
        try:
            if type(inputs) is not tuple:
                raise TypeError
            self._pack(self._in_bytes, 0, *inputs)
        except (TypeError, struct.error):
            self._pack(self._in_bytes, 0, *self._coerce(inputs))
        rc = f(*self._addr)
        if rc != SPECC_OK:
            if rc == SPECC_E_DOMAIN:
                self._coerce(inputs)  # raises InputDomainError naming the variable
            exc = BY_CODE.get(rc, StrategyError)
            e = exc(
                f"{self.game!r}: specc_{self.cname}_{f.__name__.rsplit('_', 1)[-1]} "
                f"returned {rc} for inputs {inputs!r}"
            )
            e.code = rc
            raise e
        return self._unpack(self._out_bytes)

    def call_raw(self, which: str, values) -> tuple[int, tuple[int, ...]]:
        """Call init/step with raw int32 values (no domain check in Python): (code, outputs)."""
        for i, v in enumerate(values):
            self._in[i] = v
        f = self._init_f if which == "init" else self._step_f
        rc = f(*self._addr)
        return rc, self._unpack(self._out_bytes)

    def init(self, inputs) -> tuple[int, ...]:
        return self._call(self._init_f, inputs)

    def step(self, inputs) -> tuple[int, ...]:
        return self._call(self._step_f, inputs)

    def _peek(self, f, inputs) -> tuple[int, ...]:
        """``f``'s outputs from the current state, which stays. The generated code is a function
        of (state, inputs), so the answers are memoised on them: a decision with lookahead
        peeks at the same predicted state for several candidates."""
        saved = bytes(self._state_bytes)
        key = (f is self._init_f, saved, inputs) if type(inputs) is tuple else None
        out = self._peeked.get(key)
        if out is not None:
            return out
        try:
            out = self._call(f, inputs)
        finally:
            self._state_bytes[:] = saved
        if key is not None:
            if len(self._peeked) >= PEEK_MEMO:
                self._peeked.clear()
            self._peeked[key] = out
        return out

    def peek(self, inputs) -> tuple[int, ...]:
        return self._peek(self._step_f, inputs)

    def peek_init(self, inputs) -> tuple[int, ...]:
        return self._peek(self._init_f, inputs)

    def reset(self) -> None:
        self._state_bytes[:] = bytes(len(self._state_bytes))

    @property
    def state_words(self) -> tuple[int, ...]:
        return tuple(self._state)

    @property
    def node(self) -> int | None:
        n = self._node_f(self._state)
        return None if n < 0 else n

    @property
    def goal(self) -> int | None:
        g = self._goal_f(self._state)
        return None if g < 0 else g


def _json_head(path: Path) -> dict:
    """The header fields of a strategy JSON without its nodes (the emitter writes one top-level
    key per line and the nodes one per line between ``"nodes":[`` and ``]``, so the node lines
    are cut out as one slice instead of being parsed)."""
    text = path.read_text(encoding="utf-8")
    i = text.find('\n"nodes":[')
    if i >= 0:
        start = i + len('\n"nodes":[')
        if not text.startswith(("]", "\n]"), start):
            end = text.find("\n]", start)
            if end >= 0:
                text = text[:start] + text[end + 1 :]
    return json.loads(text)
