"""C99 code of a strategy table: ``<game>.h`` and ``<game>.c`` (templates are package data).

ABI (see templates/strategy.h.in, the documentation users read):
``SPECC_<GAME>_N_INPUTS``, ``SPECC_<GAME>_N_OUTPUTS``, NULL-terminated name arrays, domain
arrays, ``specc_<game>_state`` (8 bytes, opaque), ``specc_<game>_init`` / ``specc_<game>_step``
returning ``SPECC_OK`` (0) or ``SPECC_E_NULL`` (1), ``SPECC_E_DOMAIN`` (2),
``SPECC_E_ASSUMPTION`` (3), ``SPECC_E_UNINIT`` (4); on error the state and outputs are unchanged.
No malloc, no mutable globals; compiles with ``-std=c99 -Wall -Wextra -Werror -pedantic``.
"""

from __future__ import annotations

import hashlib
import re
from importlib import resources
from typing import Protocol

import numpy as np

from specc.diagnostics import Diagnostic, SpeccError
from specc.emit.table import INT32_MAX, INT32_MIN, VERSION, Table, compiler_id
from specc.emit.value_text import macro_suffixes
from specc.ir import BoolType, EnumType, Variable

ERROR_CODES = {
    "SPECC_OK": 0,
    "SPECC_E_NULL": 1,
    "SPECC_E_DOMAIN": 2,
    "SPECC_E_ASSUMPTION": 3,
    "SPECC_E_UNINIT": 4,
}


# the generated lookup tries the direct index first when it hits for at least this share of the
# table's edges (else binary search only); see specc/emit/README.md for the measurements
DIRECT_INDEX_MIN_PCT = 50


class Variables(Protocol):
    """What the C header's documentation reads: a table's (or a BDD strategy's) variables."""

    @property
    def inputs(self) -> tuple[Variable, ...]: ...
    @property
    def outputs(self) -> tuple[Variable, ...]: ...


def _template(name: str) -> str:
    return (resources.files("specc.emit") / "templates" / name).read_text("utf-8")


def _fill(text: str, values: dict) -> str:
    def sub(m):
        k = m.group(1)
        if k not in values:
            raise KeyError(f"template placeholder @{k}@ has no value")
        return str(values[k])

    return re.sub(r"@([a-z_A-Z]+)@", sub, text)


def c_string(s: str) -> str:
    """A C string literal: printable ASCII kept, the rest as octal escapes; ``?`` escaped so no
    trigraph can form (they are on in -std=c99)."""
    out = ['"']
    for b in s.encode("utf-8"):
        c = chr(b)
        if c in '"\\?':
            out.append("\\" + c)
        elif 32 <= b < 127:
            out.append(c)
        else:
            out.append(f"\\{b:03o}")
    out.append('"')
    return "".join(out)


def c_comment(s: str) -> str:
    """Text safe inside a /* */ comment (ASCII, no comment terminators, no trigraphs)."""
    s = s.encode("ascii", "backslashreplace").decode("ascii")
    return s.replace("*/", "* /").replace("/*", "/ *").replace("??", "?\\?")


def _wrap(text: str) -> str:
    """A long comment paragraph wrapped to 96 columns, continuation lines starting with ` * `."""
    import textwrap

    return "\n *   ".join(textwrap.wrap(text, 84, break_on_hyphens=False))


def c_int(v: int) -> str:
    if v == INT32_MIN:
        return "(-2147483647 - 1)"
    return f"({v})" if v < 0 else str(v)


def _uint_type(max_value: int) -> str:
    if max_value < 2**8:
        return "uint8_t"
    if max_value < 2**16:
        return "uint16_t"
    if max_value < 2**32:
        return "uint32_t"
    return "uint64_t"


def _int_type(lo: int, hi: int) -> str:
    if -128 <= lo and hi <= 127:
        return "int8_t"
    if -32768 <= lo and hi <= 32767:
        return "int16_t"
    return "int32_t"


def _array(values, per_line: int = 16, suffix: str = "") -> str:
    vals = [f"{int(v)}{suffix}" for v in values]
    if not vals:
        vals = ["0"]  # C99 has no zero-length arrays: one padding entry, never read
    lines = []
    for i in range(0, len(vals), per_line):
        lines.append("    " + ", ".join(vals[i : i + per_line]) + ",")
    return "\n".join(lines) + "\n"


def radices(inputs: tuple[Variable, ...]) -> list[int]:
    return [len(v.domain) for v in inputs]


def input_keys(node_inputs: np.ndarray, inputs: tuple[Variable, ...]) -> list[int]:
    """Mixed-radix keys of input rows (first input most significant): key order is the
    lexicographic order of the tuples. Python ints, exact."""
    keys = [0] * node_inputs.shape[0]
    if not inputs:
        return keys
    cols = node_inputs.T.tolist()
    for k, v in enumerate(inputs):
        r, lo = len(v.domain), v.domain.start
        col = cols[k]
        keys = [key * r + (x - lo) for key, x in zip(keys, col)]
    return keys


def var_doc(t: Variables) -> str:
    lines = []
    for label, arr, vs in (("in", "inputs", t.inputs), ("out", "outputs", t.outputs)):
        lines.append(f" * {arr}:")
        if not vs:
            lines.append(" *   (none)")
        for i, v in enumerate(vs):
            if isinstance(v.type, EnumType):
                dom = "enum " + ", ".join(f"{j} = {n}" for j, n in enumerate(v.type.values))
            else:
                dom = str(v.type) if not isinstance(v.type, BoolType) else "bool (0, 1)"
            lines.append(f" *   {label}[{i}] {v.name}: {dom}")
    return c_comment("\n".join(lines)) + "\n"


def _index_macros(cname: str, t: Variables) -> str:
    """``SPECC_<GAME>_IN_<VAR>`` / ``_OUT_<VAR>`` positions (skipped where names collide)."""
    up = cname.upper()
    lines, seen = [], set()
    for label, vs in (("IN", t.inputs), ("OUT", t.outputs)):
        for i, v in enumerate(vs):
            m = f"SPECC_{up}_{label}_" + re.sub(r"[^0-9A-Za-z_]", "_", v.name).upper()
            if m in seen:
                continue
            seen.add(m)
            lines.append(f"#define {m} {i}")
    values = getattr(t, "values", None) or {}
    for v in t.inputs + t.outputs:  # what the integers mean: SPECC_<GAME>_<VAR>_<VALUE>
        var = re.sub(r"[^0-9A-Za-z_]", "_", v.name).upper()
        for suffix, x in macro_suffixes(values[v.name]) if v.name in values else ():
            m = f"SPECC_{up}_{var}_{suffix}"
            if m not in seen:
                seen.add(m)
                lines.append(f"#define {m} {c_int(x)}")
    return ("\n".join(lines) + "\n") if lines else ""


def generate_c(t: Table, cname: str, *, source_sha256: str, semantics: str) -> dict[str, bytes]:
    """``{"<cname>.h": ..., "<cname>.c": ...}`` for a strategy table."""
    if t.kind != "strategy":
        raise ValueError("C code is generated for strategies only")
    ni, no, n = len(t.inputs), len(t.outputs), t.n_nodes
    space = 1
    for r in radices(t.inputs):
        space *= r
    if space <= 2**32:
        key_t, key_suffix = "uint32_t", "u"
    elif space <= 2**64:
        key_t, key_suffix = "uint64_t", "u"
    else:
        raise SpeccError(
            Diagnostic(
                "E0704",
                f"game {t.game!r}: the input space ({space.bit_length()} bits) is too large "
                "for the C table form (at most 64 bits of inputs)",
                help="use --strategy-form bdd, or split the inputs over several games",
            )
        )
    keys = input_keys(t.node_inputs, t.inputs)
    succ = t.succ.tolist()
    succ_key = [keys[s] for s in succ]
    # the direct index pays when it hits for most edges (bench/NOTES.md)
    starts_l = t.succ_start.tolist()
    hits = 0
    for i in range(n):
        a, b = starts_l[i], starts_l[i + 1]
        if a < b:
            k0 = succ_key[a]
            hits += sum(1 for j in range(a, b) if succ_key[j] - k0 == j - a)
    direct_pct = (100 * hits // len(succ)) if succ else 100
    direct = 1 if direct_pct >= DIRECT_INDEX_MIN_PCT else 0
    # initial lookup: first initial node for each key, in the order of `initial`
    first: dict[int, int] = {}
    for s in t.initial.tolist():
        first.setdefault(keys[s], s)
    init_keys = sorted(first)
    init_nodes = [first[k] for k in init_keys]
    out_lo = min([v.domain.start for v in t.outputs], default=0)
    out_hi = max([v.domain.stop - 1 for v in t.outputs], default=0)
    magic = (
        int.from_bytes(hashlib.sha256(f"{t.game}\0{source_sha256}".encode()).digest()[:4], "little")
        | 1
    )

    up = cname.upper()
    # key computation, unrolled over the inputs
    if ni == 0:
        key_code = "    (void)in;\n    *key = 0;\n    return SPECC_OK;"
    else:
        kl = [f"    specc_{cname}_key_t k = 0;"]
        for i, v in enumerate(t.inputs):
            lo, hi = v.domain.start, v.domain.stop - 1
            conds = []
            if lo > INT32_MIN:
                conds.append(f"in[{i}] < {c_int(lo)}")
            if hi < INT32_MAX:
                conds.append(f"in[{i}] > {c_int(hi)}")
            if conds:
                kl.append(
                    f"    if ({' || '.join(conds)}) {{\n        return SPECC_E_DOMAIN;\n    }}"
                )
            digit = f"(specc_{cname}_key_t)((int64_t)in[{i}] - (int64_t){c_int(lo)})"
            r = len(v.domain)
            if i == 0:
                kl.append(f"    k = {digit};")
            elif r > 1:
                kl.append(f"    k = k * (specc_{cname}_key_t)UINT64_C({r}) + {digit};")
        kl.append("    *key = k;\n    return SPECC_OK;")
        key_code = "\n".join(kl)
    if n == 0:
        valid_code = "    (void)state;\n    return 0;"
    else:
        valid_code = (
            f"    return state->opaque_[0] < SPECC_{up}_N_NODES &&\n"
            f"           state->opaque_[1] == (state->opaque_[0] ^ SPECC_{up}_MAGIC_);"
        )
    if no == 0:
        out_code = f"    (void)out;\n    (void)specc_{cname}_node_out_;"
    else:
        out_code = (
            f"    const specc_{cname}_out_t *row = "
            f"&specc_{cname}_node_out_[(size_t)node * SPECC_{up}_N_OUTPUTS];\n"
            f"    size_t i;\n"
            f"    for (i = 0; i < SPECC_{up}_N_OUTPUTS; ++i) {{\n"
            f"        out[i] = (int32_t)row[i];\n    }}"
        )

    def names(vs):
        return ", ".join([c_string(v.name) for v in vs] + ["NULL"])

    def bounds(vs, hi):
        return ", ".join([c_int(v.domain.stop - 1 if hi else v.domain.start) for v in vs] + ["0"])

    values = {
        "cname": cname,
        "CNAME": up,
        "game_c": c_comment(t.game),
        "generator": compiler_id(),
        "sha": source_sha256,
        "format_version": VERSION,
        "n_nodes": n,
        "n_goals": t.n_goals,
        "n_inputs": ni,
        "n_outputs": no,
        "form": "table",
        "state_size": 8,
        "state_words": 2,
        "form_doc": f"table form, {n} nodes.",
        "state_doc": "the current strategy node",
        "semantics_c": _wrap(c_comment(semantics)),
        "var_doc": var_doc(t),
        "index_macros": _index_macros(cname, t),
        "key_t": key_t,
        "node_t": _uint_type(max(n - 1, 0)),
        "out_t": _int_type(out_lo, out_hi),
        "goal_t": _uint_type(max(int(t.goal.max()) if n else 0, 0)),
        "magic": magic,
        "n_init": len(init_keys),
        "input_names": names(t.inputs),
        "output_names": names(t.outputs),
        "input_min": bounds(t.inputs, False),
        "input_max": bounds(t.inputs, True),
        "output_min": bounds(t.outputs, False),
        "output_max": bounds(t.outputs, True),
        "len_start": n + 1,
        "len_edges": max(len(succ), 1),
        "len_out": max(n * no, 1),
        "len_nodes": max(n, 1),
        "len_init": max(len(init_keys), 1),
        "succ_start": _array(t.succ_start.tolist(), 12, "u"),
        "succ_key": _array(succ_key, 12 if key_t == "uint32_t" else 6, key_suffix),
        "succ_node": _array(succ, 16, "u"),
        "node_out": _array(t.node_outputs.reshape(-1).tolist(), 24),
        "node_goal": _array(t.goal.tolist(), 32, "u"),
        "init_key": _array(init_keys, 12, key_suffix),
        "init_node": _array(init_nodes, 16, "u"),
        "direct_index": direct,
        "direct_pct": direct_pct,
        "direct_onoff": "on" if direct else "off",
        "key_code": key_code,
        "valid_code": valid_code,
        "out_code": out_code,
        "null_in": " || in == NULL" if ni else "",
        "null_out": " || out == NULL" if no else "",
    }
    if key_t == "uint64_t":
        values["succ_key"] = _array(succ_key, 6, "u").replace("u,", "ull,")
        values["init_key"] = _array(init_keys, 6, "u").replace("u,", "ull,")
    h = _fill(_template("strategy.h.in"), values)
    c = _fill(_template("strategy.c.in"), values)
    return {f"{cname}.h": h.encode("ascii"), f"{cname}.c": c.encode("ascii")}
