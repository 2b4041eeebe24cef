"""The expression checker: types, scopes and modes of ``.spec`` expressions, lowered to the IR.

Every expression pass is iterative: ``Checker.run`` drives generator frames on an explicit stack
(a frame yields the sub-expressions it needs), so a formula with 100,000 conjuncts or a deep
chain of operators never meets Python's recursion limit.

Definitions are macros with call-by-name parameters: an argument is evaluated where the
parameter is used, in the mode of that use (so ``next(adjacent(a, b))`` primes the arguments).
Quantifiers are expanded. Constant sub-formulas are folded (``specc.lang.values``).
"""

from __future__ import annotations

import difflib
import os

from specc.diagnostics import Diagnostic, Severity, Span
from specc.ir import expr as X
from specc.ir.types import BoolType, EnumType, IntType, Owner
from specc.lang import ast as A
from specc.lang.values import (
    CMP,
    ERR,
    QUANT_LIMIT,
    STEP_LIMIT,
    V,
    const_bool,
    const_int,
    mk_iff,
    mk_impl,
    mk_nary,
    mk_not,
    tname,
)

WARN = Severity.WARNING


class Var:
    """A variable in scope: declared in a file, or added by a domain stage (``nav``)."""

    __slots__ = ("name", "owner", "type", "sp", "file", "used", "nav")

    def __init__(self, name, owner, type_, sp, file, nav=False):
        self.name = name
        self.owner = owner
        self.type = type_
        self.sp = sp
        self.file = file
        self.used = False
        self.nav = nav


class Checker:
    """The state of one root file's checks: scopes, diagnostics, the expression evaluator."""

    def __init__(self):
        self.diags: list[Diagnostic] = []
        self.files: list[A.SourceFile] = []
        self.consts: dict = {}  # name -> (V, sp, file)
        self.vars: dict = {}  # name -> Var
        self.defines: dict = {}  # name -> (A.Define, file)
        self.enum_lits: dict = {}  # value name -> [EnumType, ...]
        self.cell_tables: dict = {}  # map variable -> {(row, col): value} (cell literals)
        self.declared: dict = {}  # name -> (kind, Span)
        self.later: dict = {}  # name -> Span of a declaration later in the files
        self.expanding: list = []
        self.file: A.SourceFile | None = None
        self.ctx = "expr"  # const | init | safety | liveness | expr
        self.section = ""
        self.spec_name = ""
        self.expect = "realizable"  # `expect unrealizable;` in the root file
        self.root: A.SourceFile | None = None
        self.seq: list = []
        self.root_dir = "."
        self.broken: set = set()  # names whose declaration failed (no cascades)
        self.qmult = 1  # product of the sizes of the quantifiers being expanded
        self.steps = 0  # evaluation steps of the current clause (expansion budget)

    # --- diagnostics
    def has_errors(self) -> bool:
        return any(d.severity is Severity.ERROR for d in self.diags)

    def span(self, sp, file=None) -> Span | None:
        f = file or self.file
        if sp is None or f is None:
            return None
        return Span(f.path, sp[0], sp[1], sp[2], sp[3])

    def err(self, code, msg, sp, help="", file=None, severity=Severity.ERROR):
        self.diags.append(Diagnostic(code, msg, self.span(sp, file), help, severity))

    def warn(self, code, msg, sp, help="", file=None):
        self.err(code, msg, sp, help, file, WARN)

    def suggest(self, name: str, extra=()) -> str:
        pool = set(self.vars) | set(self.consts) | set(self.defines) | set(self.enum_lits)
        pool |= set(extra)
        m = difflib.get_close_matches(name, sorted(pool), n=1, cutoff=0.6)
        return m[0] if m else ""

    def relpath(self, path: str) -> str:
        """``path`` relative to the checked file's folder (labels must not depend on the
        current directory or record absolute paths)."""
        try:
            rel = os.path.relpath(path, self.root_dir)
        except ValueError:
            rel = os.path.basename(path)
        return rel.replace(os.sep, "/")

    # --- the iterative driver
    def run(self, node, env, primed=False, hint=None) -> V:
        stack = [self.ev(node, env, primed, hint)]
        result = None
        steps = 0
        while stack:
            steps += 1
            if steps > STEP_LIMIT:
                for g in reversed(stack):
                    g.close()
                self.err(
                    "E1213",
                    f"this formula expands to more than {STEP_LIMIT:,} operations",
                    node.sp,
                    help="definitions and quantifiers are expanded in place; a definition "
                    "that uses a parameter several times, nested many times, grows "
                    "exponentially; split the formula",
                )
                return ERR
            try:
                req = stack[-1].send(result)
            except StopIteration as s:
                stack.pop()
                result = s.value
                continue
            stack.append(self.ev(*req))
            result = None
        return result

    # --- declarations
    def declare(self, name, kind, sp) -> bool:
        prev = self.declared.get(name)
        if prev is not None:
            pk, psp = prev
            self.err(
                "E1202",
                f"`{name}` is already declared (as a {pk} at {psp})",
                sp,
                help="every variable, constant, definition and enum value needs its own "
                "name; rename one of them",
            )
            return False
        self.declared[name] = (kind, self.span(sp))
        return True

    def const_value(self, ex: A.Ex, what: str) -> V | None:
        saved = self.ctx
        self.ctx = "const"
        try:
            v = self.run(ex, {})
        finally:
            self.ctx = saved
        if v.t == "err":
            return None
        if v.c is None:
            self.err(
                "E1211",
                f"{what} must be a constant",
                ex.sp,
                help="use numbers, `const` names and + - * on them here; variables are not allowed",
            )
            return None
        return v

    # ------------------------------------------------------------------ expression evaluation
    def ev(self, n: A.Ex, env: dict, primed: bool, hint):
        k = n.k
        if k == "num":
            return const_int(n.v)
        if k == "bool":
            return const_bool(n.v)
        if k == "name":
            return (yield from self.ev_name(n, env, primed, hint))
        if k == "and" or k == "or":
            vals = []
            for a in n.a:
                v = yield (a, env, primed, None)
                vals.append(v)
            bad = False
            for a, v in zip(n.a, vals):
                if not self.want_bool(v, a, "`&&`" if k == "and" else "`||`"):
                    bad = True
            return ERR if bad else mk_nary(k, vals)
        if k == "not":
            v = yield (n.a[0], env, primed, None)
            if not self.want_bool(v, n.a[0], "`!`"):
                return ERR
            return mk_not(v)
        if k == "impl" or k == "iff":
            a = yield (n.a[0], env, primed, None)
            b = yield (n.a[1], env, primed, None)
            op = "`->`" if k == "impl" else "`<->`"
            ok = self.want_bool(a, n.a[0], op) & self.want_bool(b, n.a[1], op)
            if not ok:
                return ERR
            return mk_impl(a, b) if k == "impl" else mk_iff(a, b)
        if k == "cmp":
            return (yield from self.ev_cmp(n, env, primed))
        if k == "arith":
            return (yield from self.ev_arith(n, env, primed))
        if k == "neg":
            v = yield (n.a[0], env, primed, None)
            if not self.want_int(v, n.a[0], "`-`"):
                return ERR
            if v.c is not None:
                return const_int(-v.c, v.bound)
            return V("int", X.Arith("-", X.Const(0), v.ir), lo=-v.hi, hi=-v.lo)
        if k == "prime" or k == "next":
            if self.ctx == "const":
                self.err(
                    "E1211",
                    "`next` cannot be used in a constant",
                    n.sp,
                    help="constants are fixed numbers; remove the `'` or `next`",
                )
                return ERR
            if self.ctx == "init":
                self.err(
                    "E1401",
                    "next-state value in an initial condition",
                    n.sp,
                    help="`initially F` talks about the first state only; remove `'`/`next`,"
                    " or move the formula to an `always` clause",
                )
                return (yield (n.a[0], env, primed, hint))
            if primed:
                self.err(
                    "E1403",
                    "`next` of a next-state value (a value two steps ahead)",
                    n.sp,
                    help="GR(1) transitions relate one state to the next only; remove the "
                    "inner `'`/`next`, or add a variable that remembers the value",
                )
                return ERR
            return (yield (n.a[0], env, True, hint))
        if k == "ite":
            c = yield (n.a[0], env, primed, None)
            t = yield (n.a[1], env, primed, hint)
            e = yield (
                n.a[2],
                env,
                primed,
                hint if hint is not None else (t.et if t.t == "enum" else None),
            )
            if t.t == "lit" and e.t == "enum":
                t = self.resolve_lit(t, e.et, n.a[1].sp)
            if not self.want_bool(c, n.a[0], "`if`"):
                return ERR
            return self.mk_ite(c, t, e, n)
        if k == "call":
            return (yield from self.ev_call(n, env, primed, hint))
        if k == "quant":
            return (yield from self.ev_quant(n, env, primed))
        if k == "temporal":
            self.temporal_misplaced(n)
            return ERR
        if k == "cell":
            return (yield from self.ev_cell(n, env))
        if k in ("range", "set"):  # not reachable from the grammar
            self.err("E1101", "a range or set is only allowed after `in`", n.sp)
            return ERR
        raise AssertionError(f"unknown node kind {k}")

    def temporal_misplaced(self, n: A.Ex):
        op = n.v
        if op == "eventually" and self.ctx == "safety":
            self.err(
                "E1405",
                "`eventually` inside an `always` formula is outside GR(1)",
                n.sp,
                help="GR(1) allows `eventually` only as `always eventually F` at the start "
                "of a clause. A response `always (a -> eventually b)` becomes: "
                "`sys wait: bool; guarantee initially !wait; guarantee always wait' <-> "
                "((a || wait) && !b'); guarantee always eventually !wait;` "
                "(see `specc explain E1405`)",
            )
        elif op == "always" and self.ctx == "liveness":
            self.err(
                "E1408",
                "`always` inside `always eventually`: persistence is outside GR(1)",
                n.sp,
                help="`always eventually always F` (F from some point on forever) "
                "cannot be written in GR(1); use `always eventually F` "
                "(F infinitely often), or make F an invariant with `always F`",
            )
        elif op == "initially":
            self.err(
                "E1405",
                "`initially` must start a clause",
                n.sp,
                help="write `assume initially F;` or `guarantee initially F;` as a clause "
                "of its own",
            )
        else:
            self.err(
                "E1405",
                f"`{op}` in the middle of a formula is outside GR(1)",
                n.sp,
                help="temporal operators may only start a clause: `initially F`, `always F` "
                "or `always eventually F`, with no temporal operator inside F; split "
                "the formula into several clauses",
            )

    def want_bool(self, v: V, n: A.Ex, op: str) -> bool:
        if v.t == "bool":
            return True
        if v.t == "err":
            return False
        if v.t == "lit":
            self.lit_unresolved(v, n)
            return False
        self.err(
            "E1301",
            f"{op} needs a Boolean operand, found {tname(v)}",
            n.sp,
            help="compare integers and enums to get a Boolean, e.g. `pos == 3` or `mode != stop`",
        )
        return False

    def want_int(self, v: V, n: A.Ex, op: str) -> bool:
        if v.t == "int":
            return True
        if v.t == "err":
            return False
        if v.t == "lit":
            self.lit_unresolved(v, n)
            return False
        self.err(
            "E1301",
            f"{op} needs an integer operand, found {tname(v)}",
            n.sp,
            help="arithmetic works on integer variables (`sys pos: 0..9;`) and constants",
        )
        return False

    def lit_unresolved(self, v: V, n: A.Ex):
        owners = self.enum_lits.get(v.name, [])
        self.err(
            "E1210",
            f"the enum value `{v.name}` is used where its type is unknown",
            n.sp,
            help="compare it with a variable of its type, e.g. `mode == "
            f"{v.name}`"
            + (f" (it belongs to {', '.join(str(t) for t in owners)})" if owners else ""),
        )

    def resolve_lit(self, v: V, et: EnumType, sp=None) -> V:
        if v.name in et.values:
            return V("enum", X.Const(et.index(v.name), et), c=et.index(v.name), et=et)
        m = difflib.get_close_matches(v.name, et.values, n=1, cutoff=0.5)
        self.err(
            "E1303",
            f"`{v.name}` is not a value of {et}",
            sp or v.sp,
            help=(f"did you mean `{m[0]}`? " if m else "") + f"the values are {et}",
        )
        return ERR

    def ev_name(self, n: A.Ex, env, primed, hint):
        name = n.v
        b = env.get(name)
        if b is not None:
            if b[0] == "val":
                v = b[1]
                if v.t == "lit" and hint is not None:
                    return self.resolve_lit(v, hint, n.sp)
                return v
            _, node, cenv, cprimed, afile = b
            if primed and cprimed:
                self.err(
                    "E1403",
                    f"`next` of a next-state value (argument `{name}` is already primed)",
                    n.sp,
                    help="the definition primes a parameter whose argument is already a "
                    "next-state value; pass the current value instead",
                )
                return ERR
            saved = self.file
            self.file = afile
            try:
                v = yield (node, cenv, primed or cprimed, hint)
            finally:
                self.file = saved
            return v
        var = self.vars.get(name)
        if var is not None:
            if self.ctx == "const":
                self.err(
                    "E1211",
                    f"`{name}` is a variable; a constant is required here",
                    n.sp,
                    help="ranges, constants and quantifier bounds must be fixed numbers",
                )
                return ERR
            var.used = True
            self.check_use(var, primed, n.sp)
            t = var.type
            ir = X.Var(name, primed)
            if isinstance(t, BoolType):
                return V("bool", ir)
            if isinstance(t, IntType):
                return V("int", ir, lo=t.lo, hi=t.hi)
            return V("enum", ir, et=t)
        c = self.consts.get(name)
        if c is not None:
            return c[0]
        if name in self.broken:
            return ERR
        d = self.defines.get(name)
        if d is not None:
            define, dfile = d
            if define.params:
                self.err(
                    "E1209",
                    f"`{name}` takes {len(define.params)} argument(s)",
                    n.sp,
                    help=f"call it as `{name}(" + ", ".join(p for p, _ in define.params) + ")`",
                )
                return ERR
            return (yield from self.expand(define, dfile, {}, n, primed, hint))
        if name in self.enum_lits:
            if hint is not None and name in hint.values:
                return V("enum", X.Const(hint.index(name), hint), c=hint.index(name), et=hint)
            return V("lit", name=name, sp=n.sp)
        if name in self.later:
            self.err(
                "E1201",
                f"`{name}` is used before it is declared (at {self.later[name]})",
                n.sp,
                help="move the declaration above its first use",
            )
            return ERR
        s = self.suggest(name, [k for k in env])
        self.err(
            "E1201",
            f"undeclared name `{name}`",
            n.sp,
            help=(
                f"did you mean `{s}`?"
                if s
                else "declare it first, e.g. `sys " + name + ": bool;` or `const " + name + " = 1;`"
            ),
        )
        return ERR

    def check_use(self, var: Var, primed: bool, sp):
        sec = self.section
        if sec == "env_init" and var.owner is Owner.SYS:
            self.err(
                "E1407",
                f"the initial assumption mentions the system variable `{var.name}`",
                sp,
                help="`assume initially` may only constrain environment variables; "
                "constrain system variables with `guarantee initially`",
            )
        elif sec == "env_safety" and primed and var.owner is Owner.SYS:
            self.err(
                "E1402",
                f"an assumption mentions the system's next value `{var.name}'`",
                sp,
                help="the environment moves first and cannot see the system's next move; "
                f"use the current value `{var.name}` instead",
            )

    def expand(self, define: A.Define, dfile, benv, n, primed, hint):
        if define.name in self.expanding:
            chain = " -> ".join(self.expanding[self.expanding.index(define.name) :] + [define.name])
            self.err(
                "E1206",
                f"recursive definition: {chain}",
                n.sp,
                help="definitions are expanded in place and may not refer to themselves, "
                "directly or through other definitions",
            )
            return ERR
        self.expanding.append(define.name)
        saved = self.file
        self.file = dfile
        try:
            v = yield (define.body, benv, primed, hint)
        finally:
            self.file = saved
            self.expanding.pop()
        return v

    def ev_call(self, n: A.Ex, env, primed, hint):
        name, nsp = n.v
        d = self.defines.get(name)
        if d is None:
            if name in self.vars or name in self.consts or name in env:
                self.err(
                    "E1209",
                    f"`{name}` is not a definition and cannot be called",
                    nsp,
                    help="only `define NAME(params) := ...;` can be called with arguments",
                )
            else:
                s = difflib.get_close_matches(name, sorted(self.defines), n=1, cutoff=0.6)
                self.err(
                    "E1201",
                    f"undeclared definition `{name}`",
                    nsp,
                    help=f"did you mean `{s[0]}`?"
                    if s
                    else f"define it first: `define {name}(x) := ...;`",
                )
            return ERR
        define, dfile = d
        params = define.params or ()
        if len(params) != len(n.a):
            self.err(
                "E1205",
                f"`{name}` takes {len(params)} argument(s), {len(n.a)} given",
                n.sp,
                help=f"`{name}` is declared as `{name}(" + ", ".join(p for p, _ in params) + ")`",
            )
            return ERR
        benv = {p: ("arg", a, env, primed, self.file) for (p, _), a in zip(params, n.a)}
        return (yield from self.expand(define, dfile, benv, n, False, hint))

    def ev_cell(self, n: A.Ex, env):
        """A cell literal ``(r, c)``: constant row and column, compared with a map variable."""
        saved = self.ctx
        self.ctx = "const"
        try:
            r = yield (n.a[0], env, False, None)
            c = yield (n.a[1], env, False, None)
        finally:
            self.ctx = saved
        for v, part in ((r, n.a[0]), (c, n.a[1])):
            if v.t == "err":
                return ERR
            if v.t != "int" or v.c is None:
                self.err(
                    "E1211",
                    "a cell's row and column must be constant integers",
                    part.sp,
                    help="write the cell as `(row, col)` with numbers or `const` names",
                )
                return ERR
        return V("cell", c=(r.c, c.c), sp=n.sp)

    def cell_value(self, cell: V, other: V, n: A.Ex) -> V:
        """The value of a cell literal for the map variable it is compared with."""
        name = other.ir.name if isinstance(other.ir, X.Var) else None
        table = self.cell_tables.get(name) if name is not None else None
        if table is None:
            self.err(
                "E1302",
                f"cannot compare {tname(other)} with the map cell {cell.c}",
                n.sp,
                help="cells compare with the map's cell variables: `robot`, `obs_<name>` "
                "(e.g. `robot' != (2, 3)`)",
            )
            return ERR
        if cell.c not in table:
            self.err(
                "E1307",
                f"{cell.c} is not a cell `{name}` can be in",
                cell.sp,
                help="the cell is outside the map, a static obstacle, or forbidden to it; "
                f"`{name}`'s cells are the map's free cells"
                + (" it may enter" if name != "robot" else ""),
            )
            return ERR
        return const_int(table[cell.c])

    def ev_cmp(self, n: A.Ex, env, primed):
        op = n.v
        a = yield (n.a[0], env, primed, None)
        b = yield (n.a[1], env, primed, a.et if a.t == "enum" else None)
        if a.t == "cell" or b.t == "cell":
            if a.t == "err" or b.t == "err":
                return ERR
            if a.t == "cell" and b.t == "cell":
                if op in ("==", "!="):
                    return const_bool((a.c == b.c) == (op == "=="))
            elif op not in ("==", "!="):
                self.err(
                    "E1302",
                    f"`{op}` does not order map cells",
                    n.sp,
                    help="cells compare with `==` and `!=` only",
                )
                return ERR
            if a.t == "cell":
                a = self.cell_value(a, b, n)
            else:
                b = self.cell_value(b, a, n)
            if a.t == "err" or b.t == "err":
                return ERR
        if a.t == "lit" and b.t == "enum":
            a = self.resolve_lit(a, b.et, n.a[0].sp)
        elif b.t == "lit" and a.t == "enum":
            b = self.resolve_lit(b, a.et, n.a[1].sp)
        if a.t == "err" or b.t == "err":
            return ERR
        if a.t == "lit" or b.t == "lit":
            if a.t == "lit" and b.t == "lit":
                if a.name == b.name and op in ("==", "!="):
                    return const_bool(op == "==")
                self.lit_unresolved(a, n.a[0])
                return ERR
            other = b if a.t == "lit" else a
            lit = a if a.t == "lit" else b
            self.err(
                "E1302",
                f"cannot compare {tname(other)} with the enum value `{lit.name}`",
                n.sp,
                help="enum values compare only with variables of their own enum type",
            )
            return ERR
        if a.t != b.t or (a.t == "enum" and a.et != b.et):
            self.err(
                "E1302",
                f"cannot compare {tname(a)} with {tname(b)}",
                n.sp,
                help="both sides of a comparison need the same type (Booleans with "
                "Booleans, integers with integers, values of one enum)",
            )
            return ERR
        if a.t == "bool":
            if op not in ("==", "!="):
                self.err(
                    "E1302",
                    f"`{op}` does not order Booleans",
                    n.sp,
                    help="use `==`/`!=` (or `<->`) on Booleans",
                )
                return ERR
            return mk_iff(a, b, neg=(op == "!="))
        if a.t == "enum" and op not in ("==", "!="):
            self.err(
                "E1302",
                f"`{op}` does not order enum values",
                n.sp,
                help="enums compare with `==` and `!=` only; use an integer variable for "
                "ordered values",
            )
            return ERR
        if a.c is not None and b.c is not None:
            return const_bool(CMP[op](a.c, b.c))
        if a.t == "int":
            self.range_check(op, a, b, n)
        return V("bool", X.Cmp(op, a.ir, b.ir))

    def range_check(self, op, a: V, b: V, n: A.Ex):
        for v, c, flip in ((a, b, False), (b, a, True)):
            if c.c is None or c.bound or not isinstance(v.ir, X.Var):
                continue
            k = c.c
            name = v.ir.name + ("'" if v.ir.primed else "")
            if op in ("==", "!=") and not (v.lo <= k <= v.hi):
                self.err(
                    "E1304",
                    f"{k} is outside the range {v.lo}..{v.hi} of `{name}`",
                    n.sp,
                    help=f"so `{name} {op} {k}` is always "
                    f"{'false' if op == '==' else 'true'}; widen the declared range "
                    "or fix the constant",
                )
                return
            if op not in ("==", "!="):
                o = op
                if flip:
                    o = {"<": ">", "<=": ">=", ">": "<", ">=": "<="}[op]
                f = CMP[o]
                vals = (f(v.lo, k), f(v.hi, k))
                if vals[0] == vals[1] and not (v.lo < k < v.hi):
                    self.warn(
                        "W1301",
                        f"`{name} {o} {k}` is always {str(vals[0]).lower()} "
                        f"(`{name}` is {v.lo}..{v.hi})",
                        n.sp,
                        help="the comparison does not constrain anything; check the "
                        "constant or the declared range",
                    )
                    return

    def ev_arith(self, n: A.Ex, env, primed):
        vals = []
        for a in n.a:
            v = yield (a, env, primed, None)
            vals.append(v)
        ops = n.v
        bad = False
        for a, v in zip(n.a, vals):
            if not self.want_int(v, a, f"`{ops[0]}`"):
                bad = True
        if bad:
            return ERR
        acc = vals[0]
        for op, v, _node in zip(ops, vals[1:], n.a[1:]):
            bound = acc.bound or v.bound
            if acc.c is not None and v.c is not None:
                r = acc.c + v.c if op == "+" else acc.c - v.c if op == "-" else acc.c * v.c
                acc = const_int(r, bound)
                continue
            if op == "+":
                acc = V("int", X.Arith("+", acc.ir, v.ir), lo=acc.lo + v.lo, hi=acc.hi + v.hi)
            elif op == "-":
                acc = V("int", X.Arith("-", acc.ir, v.ir), lo=acc.lo - v.hi, hi=acc.hi - v.lo)
            else:
                if acc.c is None and v.c is None:
                    self.err(
                        "E1305",
                        "multiplication of two variables",
                        n.sp,
                        help="`*` needs a constant on one side (GR(1) games are bit-blasted "
                        "to BDDs, where products of variables explode)",
                    )
                    return ERR
                k, e = (acc.c, v) if acc.c is not None else (v.c, acc)
                if k == 0:
                    acc = const_int(0, bound)
                    continue
                lo, hi = sorted((e.lo * k, e.hi * k))
                acc = V("int", X.Arith("*", e.ir, X.Const(k)), lo=lo, hi=hi)
        return acc

    def mk_ite(self, c: V, t: V, e: V, n: A.Ex) -> V:
        if t.t == "err" or e.t == "err":
            return ERR
        if t.t == "lit" or e.t == "lit":
            self.lit_unresolved(t if t.t == "lit" else e, n)
            return ERR
        if t.t != e.t or (t.t == "enum" and t.et != e.et):
            self.err(
                "E1302",
                f"the branches of `if` differ: {tname(t)} and {tname(e)}",
                n.sp,
                help="`then` and `else` must have the same type",
            )
            return ERR
        if c.c is not None:
            return t if c.c else e
        if t.t == "bool":
            return V("bool", X.Ite(c.ir, t.ir, e.ir))
        if t.t == "enum":
            return V("enum", X.Ite(c.ir, t.ir, e.ir), et=t.et)
        return V("int", X.Ite(c.ir, t.ir, e.ir), lo=min(t.lo, e.lo), hi=max(t.hi, e.hi))

    def ev_quant(self, n: A.Ex, env, primed):
        q, var, vsp = n.v
        dom, body = n.a
        values: list[V] = []
        saved = self.ctx
        if dom.k == "range":
            self.ctx = "const"
            lo = yield (dom.a[0], env, False, None)
            hi = yield (dom.a[1], env, False, None)
            self.ctx = saved
            for v, nd in ((lo, dom.a[0]), (hi, dom.a[1])):
                if v.t == "err":
                    return ERR
                if v.t != "int" or v.c is None:
                    self.err(
                        "E1211",
                        "a quantifier bound must be a constant integer",
                        nd.sp,
                        help="write `forall i in 0..N: ...` with numbers or `const` names",
                    )
                    return ERR
            if hi.c - lo.c > 100000:
                self.err(
                    "E1211",
                    f"the range {lo.c}..{hi.c} is too large to expand",
                    dom.sp,
                    help="quantifiers are expanded; keep ranges below 100,000 values",
                )
                return ERR
            values = [const_int(i, True) for i in range(lo.c, hi.c + 1)]
        else:
            for item in dom.a:
                self.ctx = "const" if item.k != "name" else saved
                v = yield (item, env, False, None)
                self.ctx = saved
                if v.t == "err":
                    return ERR
                if v.t == "lit":
                    values.append(v)
                elif v.c is not None:
                    values.append(V(v.t, v.ir, c=v.c, lo=v.lo, hi=v.hi, et=v.et, bound=True))
                else:
                    self.err(
                        "E1211",
                        "the values of a quantifier set must be constants or enum values",
                        item.sp,
                        help="write e.g. `exists m in {walk, stop}: ...` or "
                        "`forall i in {1, 3, 5}: ...`",
                    )
                    return ERR
        if self.qmult * max(len(values), 1) > QUANT_LIMIT:
            self.err(
                "E1213",
                f"expanding this quantifier gives more than {QUANT_LIMIT:,} copies of its body",
                n.sp,
                help="quantifiers are expanded in place (nested ones multiply); use smaller "
                "ranges, or split the formula",
            )
            return ERR
        if var in self.vars:
            self.warn(
                "W1202",
                f"the quantifier variable `{var}` hides the variable `{var}`",
                vsp,
                help="inside the quantifier, the name means the bound value; rename one",
            )
        parts = []
        self.qmult *= max(len(values), 1)
        try:
            for val in values:
                e2 = dict(env)
                e2[var] = ("val", val)
                v = yield (body, e2, primed, None)
                if v.t == "err":
                    return ERR
                if not self.want_bool(v, body, f"`{q}`"):
                    return ERR
                parts.append(v)
        finally:
            self.qmult //= max(len(values), 1)
        return mk_nary("and" if q == "forall" else "or", parts)

    # ------------------------------------------------------------------ clauses
