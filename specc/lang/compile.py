"""Checks and lowering: .spec files (with imports) to diagnostics, a ``DomainSpec`` and GR(1)
games (``specc.ir.Game``).

Every expression pass is iterative: ``_Checker.run`` drives generator frames on an explicit stack
(a frame yields the sub-expressions it needs), so a formula with 100,000 conjuncts or a deep
chain of operators never meets Python's recursion limit.

Definitions are macros with call-by-name parameters: an argument is evaluated where the
parameter is used, in the mode of that use (so ``next(adjacent(a, b))`` primes the arguments).
Quantifiers are expanded. Constant sub-formulas are folded.
"""

from __future__ import annotations

import difflib
import importlib
import os
from pathlib import Path

from specc.diagnostics import Diagnostic, Severity, Span, SpeccError
from specc.domain import model as M
from specc.ir import expr as X
from specc.ir.game import Clause, Game
from specc.ir.types import BoolType, EnumType, IntType, Owner, Variable
from specc.lang import ast as A
from specc.lang.parser import parse_text

WARN = Severity.WARNING


# ----------------------------------------------------------------------------- values

QUANT_LIMIT = 1_000_000  # copies of a quantifier body (nested quantifiers multiply)
STEP_LIMIT = 50_000_000  # evaluation steps of one formula


class V:
    """The value of a checked expression: its type, its IR (None for unresolved enum literals),
    its constant value (or None) and, for integers, the interval of its values."""

    __slots__ = ("t", "ir", "c", "lo", "hi", "et", "name", "bound", "sp")

    def __init__(self, t, ir=None, c=None, lo=0, hi=0, et=None, name="", bound=False, sp=None):
        self.t = t  # bool | int | enum | lit | err
        self.ir = ir
        self.c = c
        self.lo = lo
        self.hi = hi
        self.et = et
        self.name = name
        self.bound = bound  # constant that came from a quantifier (no range warnings)
        self.sp = sp


ERR = V("err")


def _const_bool(b: bool) -> V:
    return V("bool", X.TRUE if b else X.FALSE, c=bool(b))


def _const_int(i: int, bound=False) -> V:
    return V("int", X.Const(int(i)), c=int(i), lo=int(i), hi=int(i), bound=bound)


def _tname(v: V) -> str:
    if v.t == "int":
        return "an integer"
    if v.t == "bool":
        return "a Boolean"
    if v.t == "enum":
        return f"an enum value of {v.et}"
    if v.t == "lit":
        return f"the enum value `{v.name}`"
    return "an invalid value"


# ----------------------------------------------------------------------------- IR builders with folding


def mk_not(a: V) -> V:
    if a.c is not None:
        return _const_bool(not a.c)
    if isinstance(a.ir, X.Not):
        return V("bool", a.ir.arg)
    return V("bool", X.Not(a.ir))


def mk_nary(kind: str, vals: list) -> V:
    is_and = kind == "and"
    args = []
    for v in vals:
        if v.c is not None:
            if bool(v.c) != is_and:  # False in and, True in or
                return _const_bool(not is_and)
            continue
        args.append(v.ir)
    if not args:
        return _const_bool(is_and)
    if len(args) == 1:
        return V("bool", args[0])
    return V("bool", X.And(tuple(args)) if is_and else X.Or(tuple(args)))


def mk_impl(a: V, b: V) -> V:
    if a.c is not None:
        return b if a.c else _const_bool(True)
    if b.c is not None:
        return _const_bool(True) if b.c else mk_not(a)
    return V("bool", X.Implies(a.ir, b.ir))


def mk_iff(a: V, b: V, neg=False) -> V:
    if a.c is not None and b.c is not None:
        return _const_bool((bool(a.c) == bool(b.c)) != neg)
    for p, q in ((a, b), (b, a)):
        if p.c is not None:
            return q if bool(p.c) != neg else mk_not(q)
    return V("bool", X.Xor(a.ir, b.ir) if neg else X.Iff(a.ir, b.ir))


_CMP = {
    "==": lambda x, y: x == y,
    "!=": lambda x, y: x != y,
    "<": lambda x, y: x < y,
    "<=": lambda x, y: x <= y,
    ">": lambda x, y: x > y,
    ">=": lambda x, y: x >= y,
}


# ----------------------------------------------------------------------------- the checker


class _Var:
    __slots__ = ("name", "owner", "type", "sp", "file", "used", "nav")

    def __init__(self, name, owner, type_, sp, file, nav=False):
        self.name = name
        self.owner = owner
        self.type = type_
        self.sp = sp
        self.file = file
        self.used = False
        self.nav = nav


class _Checker:
    def __init__(self):
        self.diags: list[Diagnostic] = []
        self.files: list[A.SourceFile] = []
        self.consts: dict = {}  # name -> (V, sp, file)
        self.vars: dict = {}  # name -> _Var
        self.defines: dict = {}  # name -> (A.Define, file)
        self.enum_lits: dict = {}  # value name -> [EnumType, ...]
        self.declared: dict = {}  # name -> (kind, Span)
        self.later: dict = {}  # name -> Span of a declaration later in the files
        self.expanding: list = []
        self.file: A.SourceFile | None = None
        self.ctx = "expr"  # const | init | safety | liveness | expr
        self.section = ""
        self.spec_name = ""
        self.root: A.SourceFile | None = None
        self.seq: list = []
        self.root_dir = "."
        self.broken: set = set()  # names whose declaration failed (no cascades)
        self.qmult = 1  # product of the sizes of the quantifiers being expanded
        self.steps = 0  # evaluation steps of the current clause (expansion budget)

    # --- diagnostics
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
            return _const_int(n.v)
        if k == "bool":
            return _const_bool(n.v)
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
                return _const_int(-v.c, v.bound)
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
            f"{op} needs a Boolean operand, found {_tname(v)}",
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
            f"{op} needs an integer operand, found {_tname(v)}",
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

    def check_use(self, var: _Var, primed: bool, sp):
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

    def ev_cmp(self, n: A.Ex, env, primed):
        op = n.v
        a = yield (n.a[0], env, primed, None)
        b = yield (n.a[1], env, primed, a.et if a.t == "enum" else None)
        if a.t == "lit" and b.t == "enum":
            a = self.resolve_lit(a, b.et, n.a[0].sp)
        elif b.t == "lit" and a.t == "enum":
            b = self.resolve_lit(b, a.et, n.a[1].sp)
        if a.t == "err" or b.t == "err":
            return ERR
        if a.t == "lit" or b.t == "lit":
            if a.t == "lit" and b.t == "lit":
                if a.name == b.name and op in ("==", "!="):
                    return _const_bool(op == "==")
                self.lit_unresolved(a, n.a[0])
                return ERR
            other = b if a.t == "lit" else a
            lit = a if a.t == "lit" else b
            self.err(
                "E1302",
                f"cannot compare {_tname(other)} with the enum value `{lit.name}`",
                n.sp,
                help="enum values compare only with variables of their own enum type",
            )
            return ERR
        if a.t != b.t or (a.t == "enum" and a.et != b.et):
            self.err(
                "E1302",
                f"cannot compare {_tname(a)} with {_tname(b)}",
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
            return _const_bool(_CMP[op](a.c, b.c))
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
                f = _CMP[o]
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
                acc = _const_int(r, bound)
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
                    acc = _const_int(0, bound)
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
                f"the branches of `if` differ: {_tname(t)} and {_tname(e)}",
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
            values = [_const_int(i, True) for i in range(lo.c, hi.c + 1)]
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
    def peel(self, node: A.Ex, env):
        """Temporal prefix of a clause body, looking through definitions: (ops, body, env)."""
        ops = []
        seen = 0
        file = self.file
        while True:
            if node.k == "temporal":
                ops.append((node.v, node.sp))
                node = node.a[0]
                continue
            if node.k in ("name", "call") and seen < 64:
                name = node.v if node.k == "name" else node.v[0]
                if name not in env and name not in self.vars and name in self.defines:
                    d, _f = self.defines[name]
                    params = d.params or ()
                    if d.body.k in ("temporal", "name", "call") and (
                        (node.k == "name" and not params)
                        or (node.k == "call" and len(params) == len(node.a))
                    ):
                        probe = d.body
                        if probe.k == "temporal" or (probe.k in ("name", "call")):
                            # only look through if a temporal operator is found inside
                            inner_ops, _, _ = self._peek(probe)
                            if inner_ops:
                                args = node.a if node.k == "call" else ()
                                env = {
                                    p: ("arg", a, env, False, self.file)
                                    for (p, _), a in zip(params, args)
                                }
                                node = d.body
                                file = _f
                                seen += 1
                                continue
            return ops, node, env, file

    def _peek(self, node):
        depth = 0
        while depth < 64:
            if node.k == "temporal":
                return True, None, None
            if node.k in ("name", "call"):
                name = node.v if node.k == "name" else node.v[0]
                d = self.defines.get(name)
                if d is None:
                    return False, None, None
                node = d[0].body
                depth += 1
                continue
            return False, None, None
        return False, None, None

    def clause(self, cl: A.ClauseDecl):
        ops, body, env, bfile = self.peel(cl.body, {})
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
            self.err(
                "E1406",
                f"this {cl.kind} has no temporal keyword",
                cl.body.sp,
                help=f"write `{cl.kind} initially F;` (first state), `{cl.kind} always F;` "
                f"(every step) or `{cl.kind} always eventually F;` (infinitely often)",
            )
        elif kinds == ["eventually"]:
            self.err(
                "E1404",
                "`eventually F` on its own (reachability) is outside GR(1)",
                where,
                help="write `always eventually F` (F infinitely often, which implies "
                "eventually F); to reach F once, add a flag: `sys done: bool; guarantee "
                "initially !done; guarantee always done' <-> (done || F'); guarantee "
                "always eventually done;`",
            )
        elif kinds[:2] == ["eventually", "always"]:
            self.err(
                "E1408",
                "`eventually always F` (persistence) is outside GR(1)",
                where,
                help="GR(1) cannot say `from some point on, F forever`; use `always "
                "eventually F` (infinitely often) or `always F` (from the start)",
            )
        elif kinds[0] == "initially":
            self.err(
                "E1405",
                f"`initially` followed by `{kinds[1]}` is outside GR(1)",
                ops[1][1],
                help="`initially F` needs a formula F without temporal operators; make the "
                "rest a separate `always` clause",
            )
        elif kinds[:2] == ["always", "always"]:
            self.err(
                "E1405",
                "`always always` is redundant and not accepted",
                ops[1][1],
                help="write a single `always`",
            )
        elif kinds[:3] == ["always", "eventually", "eventually"]:
            self.err(
                "E1405",
                "nested `eventually` is not accepted",
                ops[2][1],
                help="write `always eventually F`: `eventually eventually F` means `eventually F`",
            )
        elif kinds[:3] == ["always", "eventually", "always"]:
            self.err(
                "E1408",
                "`always eventually always F` (persistence) is outside GR(1)",
                ops[2][1],
                help="use `always eventually F` or `always F`",
            )
        else:
            self.err(
                "E1405",
                "this combination of temporal operators is outside GR(1)",
                where,
                help="use `initially F`, `always F` or `always eventually F`",
            )
        if section is None:
            return None
        self.section = section
        self.ctx = ctx
        cfile = self.file
        self.file = bfile
        try:
            v = self.run(body, env)
        finally:
            self.ctx = "expr"
            self.section = ""
            self.file = cfile
        if v.t == "err":
            return None
        if v.t != "bool":
            if v.t == "lit":
                self.lit_unresolved(v, body)
            else:
                self.err(
                    "E1306",
                    f"a clause must be a Boolean formula, found {_tname(v)}",
                    body.sp,
                    help="compare the value with something, e.g. `pos == 3`",
                )
            return None
        label = (
            f"{cl.kind} '{cl.label}'"
            if cl.label
            else f"{cl.kind} at {self.relpath(self.file.path)}:{cl.sp[0]}"
        )
        return section, Clause(v.ir, self.span(cl.sp), label)


# ----------------------------------------------------------------------------- loading files


def _read(path: str) -> str | None:
    try:
        with open(path, encoding="utf-8-sig") as f:  # a leading BOM is not part of the text
            return f.read()
    except (OSError, UnicodeDecodeError):
        return None


def _register(path, text):
    try:
        from specc.diagnostics.emit import register_source
    except ImportError:
        return
    register_source(path, text)


def _load_files(root: str, ck: _Checker):
    """Parse ``root`` and its imports (each once); files in dependency order (imports first)."""
    order: list[A.SourceFile] = []
    done: dict[str, A.SourceFile] = {}
    text = _read(root)
    if text is None:
        ck.diags.append(
            Diagnostic(
                "E0001",
                f"cannot read {root}: "
                + (
                    "no such file" if not os.path.exists(root) else "not a readable UTF-8 text file"
                ),
                help="check the path; specc reads .spec, .structuredslugs and .slugsin files",
            )
        )
        return order

    seq: list = []  # (item, file) in inlined order: an import's items at the import

    def visit(path: str, text: str, chain: list[str]):
        _register(path, text)
        src, diags = parse_text(text, path)
        ck.diags.extend(diags)
        done[os.path.normpath(path)] = src
        for it in src.items:
            if not isinstance(it, A.Import):
                seq.append((it, src))
                continue
            target = os.path.normpath(os.path.join(os.path.dirname(path), it.path))
            if target in chain:
                cyc = " -> ".join(chain[chain.index(target) :] + [target])
                ck.err(
                    "E1208",
                    f"import cycle: {cyc}",
                    it.path_sp,
                    file=src,
                    help="a file may not import itself, directly or through other files; "
                    "move the shared items into a library both import",
                )
                continue
            if target in done:
                continue
            t2 = _read(target)
            if t2 is None:
                ck.err(
                    "E1207",
                    f'cannot import "{it.path}": {target} '
                    + ("does not exist" if not os.path.exists(target) else "is not readable"),
                    it.path_sp,
                    file=src,
                    help="import paths are relative to the importing file",
                )
                continue
            if len(chain) > 200:
                continue
            visit(target, t2, chain + [target])
        order.append(src)

    visit(root, text, [os.path.normpath(root)])
    ck.root = order[-1] if order else None
    ck.seq = seq
    return order


def _analyse(path: str, with_games: bool, domain_only: bool = False):
    """Run every check on one root file. Returns (checker, domain, game or None)."""
    ck = _Checker()
    ck.root_dir = os.path.dirname(path) or "."
    files = _load_files(path, ck)
    if not files:
        return ck, None, None
    ck.files = files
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
            _declare_vars(ck, it, f)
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
    # domain blocks
    domain = _domain(ck, blocks)
    if domain_only:
        return ck, domain, None
    # variables the domain stages add
    name = ck.spec_name or Path(path).stem
    nav_game = None
    if domain is not None and domain.map is not None and not _has_errors(ck):
        nav_game = _navigation(ck, domain, name, with_games)
    # pass 2: clauses
    sections = {
        s: []
        for s in (
            "env_init",
            "sys_init",
            "env_safety",
            "sys_safety",
            "env_liveness",
            "sys_liveness",
        )
    }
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
        r = ck.clause(cl)
        if r is not None:
            sections[r[0]].append(r[1])
    # unused variables (only in a spec without errors: a broken clause uses nothing)
    for v in ck.vars.values() if not _has_errors(ck) else ():
        if not v.used and not v.nav:
            ck.warn(
                "W1201",
                f"the variable `{v.name}` is never used",
                v.sp,
                file=v.file,
                help="remove it, or use it in an assumption or guarantee (unused variables "
                "still double the state space)",
            )
    if not with_games or _has_errors(ck):
        return ck, domain, None
    user_vars = tuple(
        Variable(v.name, v.type, v.owner, Span(v.file.path, *v.sp))
        for v in ck.vars.values()
        if not v.nav
    )
    meta = {"source": Path(path).name}
    if nav_game is not None:
        g = nav_game
        game = Game(
            g.name,
            tuple(g.variables) + user_vars,
            **{s: tuple(getattr(g, s)) + tuple(sections[s]) for s in sections},
            meta=dict(g.meta, **meta),
        )
    else:
        game = Game(name, user_vars, **{s: tuple(sections[s]) for s in sections}, meta=meta)
    return ck, domain, game


def _has_errors(ck: _Checker) -> bool:
    return any(d.severity is Severity.ERROR for d in ck.diags)


def _declare_vars(ck: _Checker, it: A.VarDecl, f: A.SourceFile):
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
            ck.vars[nm] = _Var(nm, owner, typ, sp, f)
        else:
            ck.broken.add(nm)  # its type has an error: uses are not errors of their own
    if isinstance(typ, EnumType):
        for vn in typ.values:
            lst = ck.enum_lits.setdefault(vn, [])
            if typ not in lst:
                lst.append(typ)


_NAV_VARS: dict = {}  # (repr(domain), name) -> navigation variables, for repeated checks


def _navigation(ck: _Checker, domain, name, with_games):
    """Add the navigation stage's variables to the scope; return its game when lowering."""
    try:
        nav = importlib.import_module("specc.domain.navigation")
    except ModuleNotFoundError as e:
        if e.name and e.name.startswith("specc.domain"):
            return None
        raise
    key = (repr(domain), name)
    try:
        if not with_games and key in _NAV_VARS:
            variables, game = _NAV_VARS[key], None
        elif not with_games and hasattr(nav, "navigation_variables"):
            variables = nav.navigation_variables(domain, name)
            game = None
        else:
            game = nav.navigation_game(domain, name)
            variables = game.variables
    except SpeccError as e:
        ck.diags.extend(_located(e.diagnostics, domain))
        return None
    except Exception as e:  # noqa: BLE001 - a bug in the domain stage, see below
        if with_games:
            raise  # compile/synth: an internal error (exit 2), as the CLI contract says
        # check: say so, and go on checking the rest of the spec without the map's variables
        m = domain.map.span
        ck.diags.append(
            Diagnostic(
                "W1501",
                f"the navigation stage failed on this map ({type(e).__name__}: {e}); "
                "its variables are not in scope",
                Span(m.path, m.line, m.col, m.line, m.col + 3),
                help="this is a bug in specc (specc.domain.navigation); please report it with this "
                "spec",
                severity=WARN,
            )
        )
        return None
    _NAV_VARS[key] = tuple(variables)
    while len(_NAV_VARS) > 16:
        _NAV_VARS.pop(next(iter(_NAV_VARS)))
    for v in variables:
        if v.name in ck.vars:
            uv = ck.vars[v.name]
            ck.err(
                "E1202",
                f"`{v.name}` is a variable of the navigation game (from the map); "
                "choose another name",
                uv.sp,
                file=uv.file,
                help="the map adds its own variables (robot cell, action, obstacles, "
                "belief); see specc/lang/REFERENCE.md",
            )
            continue
        ck.vars[v.name] = _Var(v.name, v.owner, v.type, None, None, nav=True)
        ck.declared.setdefault(v.name, ("navigation variable", None))
        if isinstance(v.type, EnumType):
            for vn in v.type.values:
                lst = ck.enum_lits.setdefault(vn, [])
                if v.type not in lst:
                    lst.append(v.type)
    return game


def _located(diags, domain):
    """Give a domain stage's diagnostics without a location the map's (its `map` keyword):
    every diagnostic line of `specc check` starts with path:line:col."""
    import dataclasses

    sp = domain.map.span if domain.map is not None else None
    out = []
    for d in diags:
        if d.span is None and sp is not None:
            d = dataclasses.replace(d, span=Span(sp.path, sp.line, sp.col, sp.line, sp.col + 3))
        out.append(d)
    return out


def _domain(ck: _Checker, blocks):
    from specc.lang.domain import build_domain

    if not blocks:
        return None
    return build_domain(ck, blocks)


# ----------------------------------------------------------------------------- public API


def check_files(paths) -> list:
    """All diagnostics (errors and warnings) for each file, in file order."""
    out = []
    for p in paths:
        ck, _d, _g = _analyse(str(p), with_games=False)
        out.extend(_dedupe(ck.diags))
    return out


def _dedupe(diags):
    seen = set()
    out = []
    for d in diags:
        key = (d.code, d.message, d.span)
        if key in seen:
            continue
        seen.add(key)
        out.append(d)
    return out


def load_games(path: str, warnings: list | None = None) -> list:
    """The games of ``path``; its warnings are appended to ``warnings`` when given."""
    ck, domain, game = _analyse(str(path), with_games=True)
    diags = _dedupe(ck.diags)
    errors = [d for d in diags if d.severity is Severity.ERROR]
    if warnings is not None:
        warnings.extend(d for d in diags if d.severity is not Severity.ERROR)
    if errors or game is None:
        raise SpeccError(errors or diags, exit_code=1)
    games = [game]
    if domain is not None and domain.locomotion is not None:
        try:
            loco = importlib.import_module("specc.locomotion")
        except ModuleNotFoundError as e:
            if not (e.name and e.name.startswith("specc.locomotion")):
                raise
            loco = None
        fn = getattr(loco, "action_games", None) if loco is not None else None
        if fn is None and loco is not None:
            try:
                fn = importlib.import_module("specc.locomotion.compose").action_games
            except (ModuleNotFoundError, AttributeError):
                fn = None
        if fn is not None:
            games.extend(fn(domain, game.name))
    return games


def parse_domain(path: str):
    """The domain blocks of ``path`` (and its imports) as a ``DomainSpec``."""
    ck, domain, _g = _analyse(str(path), with_games=False, domain_only=True)
    errors = [d for d in _dedupe(ck.diags) if d.severity is Severity.ERROR]
    if errors:
        raise SpeccError(errors, exit_code=1)
    return domain if domain is not None else M.DomainSpec()
