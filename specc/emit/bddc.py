"""C code evaluated from the strategy BDDs (``--strategy-form bdd``), for strategies whose
explicit table would be too large.

Uses the engine's ``SymbolicStrategy`` (``result.symbolic``): its per-goal determinised
strategy relations ``strategies[j]`` (lexicographically smallest outputs, see
``specc.synth.strategy``), ``init_bdd``, and its game relations ``rel`` (``env_init``,
``env_trans``, ``sys_live``, the bit layout ``bb``). From them we build, with the engine's BDD
manager, the bit functions of the outputs (``y'_b = exists Y'. S_j & y'_b``), export one shared
graph (``Manager.export``) and emit it as a const array with a tiny evaluator. Same ABI as the
table form; the state holds the current values, the goal and a check word.
"""

from __future__ import annotations

import hashlib

from specc.diagnostics import Diagnostic, SpeccError
from specc.emit.c import (
    _array,
    _fill,
    _index_macros,
    _template,
    _wrap,
    c_comment,
    c_int,
    c_string,
    var_doc,
)
from specc.emit.table import INT32_MAX, INT32_MIN, VERSION, compiler_id


def _unavailable(why: str) -> SpeccError:
    return SpeccError(
        Diagnostic(
            "E0706",
            f"the BDD form of the C code is not available: {why}",
            help="use --strategy-form table",
        )
    )


class _TableView:
    """What ``var_doc``/``_index_macros`` read from a table."""

    def __init__(self, game, inputs, outputs):
        self.game, self.inputs, self.outputs = game, inputs, outputs


def bdd_program(symbolic):
    """(exported graph, roots, ybit roots, levels) from a SymbolicStrategy."""
    try:
        rel = symbolic.rel
        mgr, bb = rel.mgr, rel.bb
        strategies, init = list(symbolic.strategies), symbolic.init_bdd
        env_init, env_trans, live = rel.env_init, rel.env_trans, list(rel.sys_live)
        Y, Yp = list(rel.Y), list(rel.Yp)
    except AttributeError as e:
        raise _unavailable(f"the engine's symbolic strategy lacks {e.name!r}") from None
    ins, outs = tuple(symbolic.inputs), tuple(symbolic.outputs)
    ng = len(strategies)
    if len(live) != ng:
        live = (live * ng)[:ng] if live else [mgr.true] * ng
    roots = [env_init, mgr.exist(Y, init), env_trans]
    for j in range(ng):
        roots += [mgr.exist(Yp, strategies[j]), live[j]]
    ybits = [mgr.exist(Y, init & mgr.var(b)) for v in outs for b in bb.bits[v.name]]
    for j in range(ng):
        ybits += [mgr.exist(Yp, strategies[j] & mgr.var(b)) for v in outs for b in bb.pbits[v.name]]
    exp = mgr.export(roots + ybits)
    return exp, ins, outs, bb, ng, len(roots)


def generate_bdd_c(result, cname: str, *, source_sha256: str, semantics: str) -> dict[str, bytes]:
    sym = getattr(result, "symbolic", None)
    if sym is None:
        raise _unavailable("the engine returned no symbolic strategy")
    exp, ins, outs, bb, ng, n_roots = bdd_program(sym)
    for v in ins + outs:
        d = v.domain
        if d.start < INT32_MIN or d.stop - 1 > INT32_MAX:
            raise _unavailable(f"variable {v.name!r} does not fit 32 bits")
    level = {n: i for i, n in enumerate(exp.names)}
    nbits = len(exp.names)
    allowed = set()

    def bit_code(vars_, arr, primed):
        lines = []
        for k, v in enumerate(vars_):
            names = (bb.pbits if primed else bb.bits)[v.name]
            lo = v.domain.start
            lines.append(
                f"    {{\n        uint32_t d = (uint32_t)((int64_t){arr}[{k}] - "
                f"(int64_t){c_int(lo)});"
            )
            for i, n in enumerate(names):
                allowed.add(level[n])
                sh = f"(d >> {i})" if i else "d"
                lines.append(f"        bits[{level[n]}] = (uint8_t)({sh} & 1u);")
            lines.append("    }")
        if not vars_:
            lines.append(f"    (void)bits;\n    (void){arr};")
        return "\n".join(lines)

    bits_x = bit_code(ins, "x", False)
    bits_y = bit_code(outs, "y", False)
    bits_xp = bit_code(ins, "xp", True)
    bits_yp = bit_code(outs, "yp", True)
    # the graph: children before parents, only our bits tested
    var, lo, hi = exp.var.tolist(), exp.lo.tolist(), exp.hi.tolist()
    lon, hin = exp.lo_neg.tolist(), exp.hi_neg.tolist()
    flat = [0, 0, 0]
    for k in range(1, len(var)):
        if var[k] not in allowed:
            raise _unavailable(
                f"a strategy BDD tests {exp.names[var[k]]!r}, which is not a bit of a game variable"
            )
        if not (lo[k] < k and hi[k] < k):
            raise _unavailable("exported BDD is not in children-first order")
        flat += [var[k], (lo[k] << 1) | int(lon[k]), (hi[k] << 1) | int(hin[k])]
    edges = [(n << 1) | int(neg) for n, neg in exp.roots]
    roots, ybits = edges[:n_roots], edges[n_roots:]
    nyb = sum(len(bb.bits[v.name]) for v in outs)
    # outputs from bit functions
    oc, idx = [], 0
    for k, v in enumerate(outs):
        m = len(bb.bits[v.name])
        oc.append("    {\n        uint32_t v = 0u;")
        for i in range(m):
            oc.append(
                f"        if (specc_{cname}_eval_(specc_{cname}_ybit_[first + {idx}u], bits)) "
                f"{{\n            v |= (uint32_t)1u << {i};\n        }}"
            )
            idx += 1
        oc.append(
            f"        y[{k}] = (int32_t)((int64_t){c_int(v.domain.start)} + (int64_t)v);\n    }}"
        )
    if not outs:
        oc = [f"    (void)bits;\n    (void)first;\n    (void)y;\n    (void)specc_{cname}_ybit_;"]
    ni, no = len(ins), len(outs)
    dc = []
    for i, v in enumerate(ins):
        conds = []
        if v.domain.start > INT32_MIN:
            conds.append(f"in[{i}] < {c_int(v.domain.start)}")
        if v.domain.stop - 1 < INT32_MAX:
            conds.append(f"in[{i}] > {c_int(v.domain.stop - 1)}")
        if conds:
            dc.append(f"    if ({' || '.join(conds)}) {{\n        return 0;\n    }}")
    if not ni:
        dc.append("    (void)in;")
    dc.append("    return 1;")
    vv = []
    for k, v in enumerate(ins + outs):
        conds = []
        if v.domain.start > INT32_MIN:
            conds.append(f"(int32_t)w[{k}] < {c_int(v.domain.start)}")
        if v.domain.stop - 1 < INT32_MAX:
            conds.append(f"(int32_t)w[{k}] > {c_int(v.domain.stop - 1)}")
        if conds:
            vv.append(f"    if ({' || '.join(conds)}) {{\n        return 0;\n    }}")
    sc = [f"    w[{i}] = (uint32_t)x[{i}];" for i in range(ni)]
    sc += [f"    w[{ni + k}] = (uint32_t)y[{k}];\n    out[{k}] = y[{k}];" for k in range(no)]
    if not ni:
        sc.append("    (void)x;")
    if not no:
        sc.append("    (void)y;\n    (void)out;")
    lxy = [f"    x[{i}] = (int32_t)state->opaque_[{i}];" for i in range(ni)]
    lxy += [f"    y[{k}] = (int32_t)state->opaque_[{ni + k}];" for k in range(no)]
    magic = (
        int.from_bytes(
            hashlib.sha256(f"{result.game.name}\0bdd\0{source_sha256}".encode()).digest()[:4],
            "little",
        )
        | 1
    )
    words = ni + no + 2
    view = _TableView(result.game.name, ins, outs)
    n_nodes = len(result.strategy) if getattr(result, "strategy", None) is not None else 0

    def names(vs):
        return ", ".join([c_string(v.name) for v in vs] + ["NULL"])

    def bounds(vs, high):
        return ", ".join([c_int(v.domain.stop - 1 if high else v.domain.start) for v in vs] + ["0"])

    values = {
        "cname": cname,
        "CNAME": cname.upper(),
        "game_c": c_comment(result.game.name),
        "generator": compiler_id(),
        "sha": source_sha256,
        "format_version": VERSION,
        "n_nodes": n_nodes,
        "n_goals": ng,
        "n_inputs": ni,
        "n_outputs": no,
        "semantics_c": _wrap(c_comment(semantics)),
        "var_doc": var_doc(view),
        "index_macros": _index_macros(cname, view),
        "form": "bdd",
        "state_size": 4 * words,
        "state_words": words,
        "form_doc": f"BDD form, {len(var)} BDD nodes"
        + (f" (explicit strategy: {n_nodes} nodes)." if n_nodes else "."),
        "state_doc": "the current inputs, outputs, goal",
        "magic": magic,
        "nbits": nbits,
        "w_goal": ni + no,
        "w_check": ni + no + 1,
        "input_names": names(ins),
        "output_names": names(outs),
        "input_min": bounds(ins, False),
        "input_max": bounds(ins, True),
        "output_min": bounds(outs, False),
        "output_max": bounds(outs, True),
        "bdd_nodes": len(var),
        "len_bdd": len(flat),
        "bdd": _array(flat, 15, "u"),
        "len_root": len(roots),
        "roots": _array(roots, 12, "u"),
        "len_ybit": max(len(ybits), 1),
        "ybits": _array(ybits, 12, "u"),
        "ybits_per": nyb,
        "domain_code": "\n".join(dc),
        "bits_x": bits_x,
        "bits_y": bits_y,
        "bits_xp": bits_xp,
        "bits_yp": bits_yp,
        "outputs_code": "\n".join(oc),
        "valid_values": "\n".join(vv),
        "set_code": "\n".join(sc),
        "load_xy": "\n".join(lxy),
        "null_in": " || in == NULL" if ni else "",
        "null_out": " || out == NULL" if no else "",
    }
    h = _fill(_template("strategy.h.in"), values)
    c = _fill(_template("strategy_bdd.c.in"), values)
    return {f"{cname}.h": h.encode("ascii"), f"{cname}.c": c.encode("ascii")}
