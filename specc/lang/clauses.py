"""The clauses pass: each `assume`/`guarantee` classified by its temporal prefix into one of the
six GR(1) sections (``specc.ir.SECTIONS``), its body checked and lowered by the expression
checker; labels unique; variables that no clause uses reported."""

from __future__ import annotations

from specc.ir.game import SECTIONS, Clause
from specc.lang import ast as A
from specc.lang.checker import Checker
from specc.lang.values import tname


def check_clauses(ck: Checker, clauses) -> dict:
    """``{section: [Clause, ...]}`` of ``clauses`` (``(ClauseDecl, file)`` in source order)."""
    sections = {s: [] for s in SECTIONS}
    labels = {}
    for cl, f in clauses:
        ck.file = f
        if cl.label:
            if cl.label in labels:
                ck.err(
                    "E1212",
                    f"the label `{cl.label}` is used twice (first at {labels[cl.label]})",
                    cl.label_sp,
                    help="labels name clauses in reports and cores; make them unique",
                )
            else:
                labels[cl.label] = ck.span(cl.label_sp)
        r = clause(ck, cl)
        if r is not None:
            sections[r[0]].append(r[1])
    # unused variables (only in a spec without errors: a broken clause uses nothing)
    for v in ck.vars.values() if not ck.has_errors() else ():
        if not v.used and not v.nav:
            ck.warn(
                "W1201",
                f"the variable `{v.name}` is never used",
                v.sp,
                file=v.file,
                help="remove it, or use it in an assumption or guarantee (unused variables "
                "still double the state space)",
            )
    return sections


def peel(ck, node: A.Ex, env):
    """Temporal prefix of a clause body, looking through definitions: (ops, body, env)."""
    ops = []
    seen = 0
    file = ck.file
    while True:
        if node.k == "temporal":
            ops.append((node.v, node.sp))
            node = node.a[0]
            continue
        if node.k in ("name", "call") and seen < 64:
            name = node.v if node.k == "name" else node.v[0]
            if name not in env and name not in ck.vars and name in ck.defines:
                d, _f = ck.defines[name]
                params = d.params or ()
                if d.body.k in ("temporal", "name", "call") and (
                    (node.k == "name" and not params)
                    or (node.k == "call" and len(params) == len(node.a))
                ):
                    probe = d.body
                    if probe.k == "temporal" or (probe.k in ("name", "call")):
                        # only look through if a temporal operator is found inside
                        inner_ops, _, _ = _peek(ck, probe)
                        if inner_ops:
                            args = node.a if node.k == "call" else ()
                            env = {
                                p: ("arg", a, env, False, ck.file)
                                for (p, _), a in zip(params, args)
                            }
                            node = d.body
                            file = _f
                            seen += 1
                            continue
        return ops, node, env, file


def _peek(ck, node):
    depth = 0
    while depth < 64:
        if node.k == "temporal":
            return True, None, None
        if node.k in ("name", "call"):
            name = node.v if node.k == "name" else node.v[0]
            d = ck.defines.get(name)
            if d is None:
                return False, None, None
            node = d[0].body
            depth += 1
            continue
        return False, None, None
    return False, None, None


def clause(ck, cl: A.ClauseDecl):
    ops, body, env, bfile = peel(ck, cl.body, {})
    kinds = [o for o, _ in ops]
    env_side = cl.kind == "assume"
    where = ops[0][1] if ops else cl.body.sp
    section = None
    if kinds == ["initially"]:
        section, ctx = ("env_init" if env_side else "sys_init"), "init"
    elif kinds == ["always"]:
        section, ctx = ("env_safety" if env_side else "sys_safety"), "safety"
    elif kinds == ["always", "eventually"]:
        section, ctx = ("env_liveness" if env_side else "sys_liveness"), "liveness"
    elif not kinds:
        ck.err(
            "E1406",
            f"this {cl.kind} has no temporal keyword",
            cl.body.sp,
            help=f"write `{cl.kind} initially F;` (first state), `{cl.kind} always F;` "
            f"(every step) or `{cl.kind} always eventually F;` (infinitely often)",
        )
    elif kinds == ["eventually"]:
        ck.err(
            "E1404",
            "`eventually F` on its own (reachability) is outside GR(1)",
            where,
            help="write `always eventually F` (F infinitely often, which implies "
            "eventually F); to reach F once, add a flag: `sys done: bool; guarantee "
            "initially !done; guarantee always done' <-> (done || F'); guarantee "
            "always eventually done;`",
        )
    elif kinds[:2] == ["eventually", "always"]:
        ck.err(
            "E1408",
            "`eventually always F` (persistence) is outside GR(1)",
            where,
            help="GR(1) cannot say `from some point on, F forever`; use `always "
            "eventually F` (infinitely often) or `always F` (from the start)",
        )
    elif kinds[0] == "initially":
        ck.err(
            "E1405",
            f"`initially` followed by `{kinds[1]}` is outside GR(1)",
            ops[1][1],
            help="`initially F` needs a formula F without temporal operators; make the "
            "rest a separate `always` clause",
        )
    elif kinds[:2] == ["always", "always"]:
        ck.err(
            "E1405",
            "`always always` is redundant and not accepted",
            ops[1][1],
            help="write a single `always`",
        )
    elif kinds[:3] == ["always", "eventually", "eventually"]:
        ck.err(
            "E1405",
            "nested `eventually` is not accepted",
            ops[2][1],
            help="write `always eventually F`: `eventually eventually F` means `eventually F`",
        )
    elif kinds[:3] == ["always", "eventually", "always"]:
        ck.err(
            "E1408",
            "`always eventually always F` (persistence) is outside GR(1)",
            ops[2][1],
            help="use `always eventually F` or `always F`",
        )
    else:
        ck.err(
            "E1405",
            "this combination of temporal operators is outside GR(1)",
            where,
            help="use `initially F`, `always F` or `always eventually F`",
        )
    if section is None:
        return None
    ck.section = section
    ck.ctx = ctx
    cfile = ck.file
    ck.file = bfile
    try:
        v = ck.run(body, env)
    finally:
        ck.ctx = "expr"
        ck.section = ""
        ck.file = cfile
    if v.t == "err":
        return None
    if v.t != "bool":
        if v.t == "lit":
            ck.lit_unresolved(v, body)
        else:
            ck.err(
                "E1306",
                f"a clause must be a Boolean formula, found {tname(v)}",
                body.sp,
                help="compare the value with something, e.g. `pos == 3`",
            )
        return None
    label = (
        f"{cl.kind} '{cl.label}'"
        if cl.label
        else f"{cl.kind} at {ck.relpath(ck.file.path)}:{cl.sp[0]}"
    )
    return section, Clause(v.ir, ck.span(cl.sp), label)
