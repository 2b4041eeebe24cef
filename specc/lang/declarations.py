"""The declarations pass: `spec`, `const`, variables (`env`/`sys`), `define`, in the order the
files inline them (an import's items where the import is), with the names declared later kept
for "used before declared"; and variables a domain stage adds to the scope."""

from __future__ import annotations

from specc.diagnostics import Span
from specc.ir.types import BoolType, EnumType, IntType, Owner
from specc.lang import ast as A
from specc.lang.checker import Checker, Var
from specc.lang.values import V


def declare_items(ck: Checker) -> tuple[list, list]:
    """Run the declarations of ``ck.seq``; return its clauses and its domain blocks, each as
    ``(item, file)`` in source order."""
    clauses = []
    blocks = []
    # pass 0: names declared anywhere (for "used before declared")
    for it, f in ck.seq:
        if isinstance(it, (A.ConstDecl, A.Define)):
            ck.later.setdefault(it.name, Span(f.path, *it.name_sp))
        elif isinstance(it, A.VarDecl):
            for nm, sp in it.names:
                ck.later.setdefault(nm, Span(f.path, *sp))
    # pass 1: declarations, in order (an import's items where the import is)
    for it, f in ck.seq:
        ck.file = f
        if isinstance(it, A.SpecDecl):
            if f is ck.root:
                if ck.spec_name:
                    ck.err(
                        "E1202", "the spec name is given twice", it.sp, help="keep one `spec NAME;`"
                    )
                ck.spec_name = it.name
        elif isinstance(it, A.Expect):
            if it.value not in ("realizable", "unrealizable"):
                ck.err(
                    "E1214",
                    f"`expect {it.value};`: expected `realizable` or `unrealizable`",
                    it.value_sp,
                    help="write `expect unrealizable;` for a spec that is meant to be "
                    "unrealizable (CI then fails if it becomes realizable)",
                )
            elif f is ck.root:
                ck.expect = it.value
        elif isinstance(it, A.ConstDecl):
            v = ck.const_value(it.expr, f"the value of `{it.name}`")
            if ck.declare(it.name, "constant", it.name_sp):
                if v is not None:
                    ck.consts[it.name] = (
                        V(v.t, v.ir, c=v.c, lo=v.lo, hi=v.hi, et=v.et),
                        it.name_sp,
                        f,
                    )
                else:
                    ck.broken.add(it.name)
            ck.later.pop(it.name, None)
        elif isinstance(it, A.VarDecl):
            declare_vars(ck, it, f)
        elif isinstance(it, A.Define):
            if ck.declare(it.name, "definition", it.name_sp):
                seen = set()
                for p, psp in it.params or ():
                    if p in seen:
                        ck.err(
                            "E1202",
                            f"parameter `{p}` appears twice",
                            psp,
                            help="give each parameter its own name",
                        )
                    seen.add(p)
                ck.defines[it.name] = (it, f)
            ck.later.pop(it.name, None)
        elif isinstance(it, A.ClauseDecl):
            clauses.append((it, f))
        elif isinstance(it, A.Block):
            blocks.append((it, f))
    return clauses, blocks


def add_variables(ck: Checker, variables, stage: str = "navigation", cells=None) -> None:
    """Put a domain stage's variables in the scope of the user's clauses (so users can write
    extra assumptions and guarantees over, e.g., the robot's cell); a user variable of the same
    name is an error. ``cells``: ``{variable: {(row, col): value}}`` of the variables whose
    values are map cells, for the cell literals ``(r, c)`` of user clauses."""
    ck.cell_tables.update(cells or {})
    for v in variables:
        if v.name in ck.vars:
            uv = ck.vars[v.name]
            ck.err(
                "E1202",
                f"`{v.name}` is a variable of the {stage} game (from the map); choose another name",
                uv.sp,
                file=uv.file,
                help="the map adds its own variables (robot cell, action, obstacles, "
                "belief); see specc/lang/REFERENCE.md",
            )
            continue
        ck.vars[v.name] = Var(v.name, v.owner, v.type, None, None, nav=True)
        ck.declared.setdefault(v.name, (f"{stage} variable", None))
        if isinstance(v.type, EnumType):
            for vn in v.type.values:
                lst = ck.enum_lits.setdefault(vn, [])
                if v.type not in lst:
                    lst.append(v.type)


def declare_vars(ck: Checker, it: A.VarDecl, f: A.SourceFile):
    tn = it.type
    owner = Owner.ENV if it.owner == "env" else Owner.SYS
    typ = None
    if tn.kind == "bool":
        typ = BoolType()
    elif tn.kind == "range":
        lo = ck.const_value(tn.lo, "a range bound")
        hi = ck.const_value(tn.hi, "a range bound")
        if lo is not None and hi is not None:
            if lo.t != "int" or hi.t != "int":
                ck.err(
                    "E1211",
                    "range bounds must be integers",
                    tn.sp,
                    help="write e.g. `sys pos: 0..9;`",
                )
            elif lo.c > hi.c:
                ck.err(
                    "E1203",
                    f"empty range {lo.c}..{hi.c}",
                    tn.sp,
                    help=f"the lower bound comes first: `{hi.c}..{lo.c}`",
                )
            else:
                typ = IntType(lo.c, hi.c)
    else:
        vals = []
        for vn, vsp in tn.values:
            if vn in vals:
                ck.err(
                    "E1204",
                    f"the enum value `{vn}` appears twice",
                    vsp,
                    help="list each value once",
                )
                continue
            if vn in ck.vars or vn in ck.consts or vn in ck.defines:
                ck.err(
                    "E1202",
                    f"the enum value `{vn}` has the name of a "
                    f"{ck.declared[vn][0]} (at {ck.declared[vn][1]})",
                    vsp,
                    help="enum values and other names share one namespace; rename one",
                )
                continue
            vals.append(vn)
        if vals:
            typ = EnumType(tuple(vals))
    for nm, sp in it.names:
        ck.later.pop(nm, None)
        if nm in ck.enum_lits:
            ck.err(
                "E1202",
                f"`{nm}` is already an enum value",
                sp,
                help="enum values and variables share one namespace; rename one",
            )
            continue
        if not ck.declare(nm, "variable", sp):
            continue
        if typ is not None:
            ck.vars[nm] = Var(nm, owner, typ, sp, f)
        else:
            ck.broken.add(nm)  # its type has an error: uses are not errors of their own
    if isinstance(typ, EnumType):
        for vn in typ.values:
            lst = ck.enum_lits.setdefault(vn, [])
            if typ not in lst:
                lst.append(typ)
