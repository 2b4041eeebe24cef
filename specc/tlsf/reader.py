"""Reader of the GR(1) fragment of TLSF (basic TLSF: Boolean signals, no parameters, buses or
functions; GLOBAL definitions of formulas are allowed).

Sections are read as a GR(1) game under the ``Mealy,Strict`` semantics (``specc.tlsf.writer``):
INITIALLY -> environment initial condition, PRESET -> system initial condition, REQUIRE /
ASSERT -> environment / system safety (``X a`` is the next value ``a'``), and in ASSUMPTIONS /
GUARANTEES each conjunct ``G F f`` is a liveness, ``G f`` a safety and a formula without
temporal operators an initial condition. A file with plain ``Mealy`` semantics is read the same
way (the strict reading, as GR(1) tools do); Moore and finite-trace semantics are refused.

The ``// specc-variable: {json}`` comments that ``write_tlsf`` writes give back the typed
variables (integers, enums): each bit ``x@i`` then reads as "bit i of x - lo is set", so the
game has the original variables and domains. Without them (or when they do not match the
signals) every signal is a Boolean variable. The parser is iterative (shunting-yard), so deep
formulas do not meet Python's recursion limit.

Codes: E0150 syntax error, E0151 unknown name, E0152 a TLSF construct outside the fragment
(buses, functions, parameters, Moore or finite semantics), E0153 a formula outside GR(1).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from specc.diagnostics import Diagnostic, Span, SpeccError
from specc.ir import FALSE, TRUE, And, Clause, Cmp, Const, Game, Iff, Implies, Not, Or, Var
from specc.ir.types import BoolType, EnumType, IntType, Owner, Variable
from specc.tlsf.writer import VARIABLE_TAG

_TOKEN = re.compile(
    r"""(?P<ws>\s+)|(?P<line>//[^\n]*)|(?P<open>/\*)|(?P<str>"[^"]*")
    |(?P<id>[A-Za-z_@][A-Za-z0-9_@']*)|(?P<num>[0-9]+)
    |(?P<op><->|->|&&|\|\||==|!=|[!(){};:,\[\]=])""",
    re.X,
)

# binary operators: precedence (higher binds tighter), right-associative
_BINARY = {
    "&&": (5, False),
    "AND": (5, False),
    "||": (4, False),
    "OR": (4, False),
    "->": (3, True),
    "IMPLIES": (3, True),
    "<->": (3, True),
    "EQUIV": (3, True),
    "W": (2, True),
    "U": (1, True),
    "R": (0, False),
}
_CANON = {"AND": "&&", "OR": "||", "IMPLIES": "->", "EQUIV": "<->", "NOT": "!"}
_PREFIX = frozenset(("!", "NOT", "X", "G", "F"))
_SECTIONS = {
    "INITIALLY": "initially",
    "PRESET": "preset",
    "REQUIRE": "require",
    "REQUIREMENTS": "require",
    "ASSERT": "assert",
    "INVARIANTS": "assert",
    "ASSUME": "assumptions",
    "ASSUMPTIONS": "assumptions",
    "GUARANTEE": "guarantees",
    "GUARANTEES": "guarantees",
}


class _Tok:
    __slots__ = ("kind", "text", "line", "col")

    def __init__(self, kind, text, line, col):
        self.kind, self.text, self.line, self.col = kind, text, line, col

    def __repr__(self):
        return f"{self.text!r}@{self.line}:{self.col}"


class _Node:
    """A formula node: ``op`` in id, const, ! X G F && || -> <-> U W R; ``args``; position."""

    __slots__ = ("op", "args", "value", "line", "col")

    def __init__(self, op, args=(), value=None, line=0, col=0):
        self.op, self.args, self.value, self.line, self.col = op, args, value, line, col


def read_tlsf(path: str) -> Game:
    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise SpeccError(
            Diagnostic(
                "E0001",
                f"cannot read {path}: {getattr(e, 'strerror', None) or 'not UTF-8 text'}",
                help="check the path",
            )
        ) from None
    return parse_tlsf(text, path)


def parse_tlsf(text: str, path: str = "<tlsf>") -> Game:
    return _Reader(text, path).game()


class _Reader:
    def __init__(self, text: str, path: str):
        self.path = path
        self.toks = self._lex(text)
        self.i = 0
        self.variables_json = [
            json.loads(m.group(1))
            for m in re.finditer("^" + re.escape(VARIABLE_TAG) + r"(.*)$", text, re.M)
        ]

    # ---------------------------------------------------------------- tokens
    def _err(self, code, msg, tok=None, help=""):
        tok = tok or (self.toks[self.i] if self.i < len(self.toks) else None)
        span = (
            Span(self.path, tok.line, tok.col, tok.line, tok.col + max(1, len(tok.text)))
            if tok
            else None
        )
        return SpeccError(Diagnostic(code, msg, span, help), exit_code=1)

    def _lex(self, text):
        toks = []
        pos, line, line_start = 0, 1, 0
        n = len(text)
        while pos < n:
            m = _TOKEN.match(text, pos)
            if m is None:
                t = _Tok("bad", text[pos], line, pos - line_start + 1)
                self.toks = [t]
                raise self._err("E0150", f"unexpected character {text[pos]!r}", t)
            kind = m.lastgroup
            if kind == "open":  # block comment, nested as in syfco
                depth, j = 1, m.end()
                while depth and j < n:
                    if text.startswith("/*", j):
                        depth, j = depth + 1, j + 2
                    elif text.startswith("*/", j):
                        depth, j = depth - 1, j + 2
                    else:
                        j += 1
                end = j
            else:
                end = m.end()
            if kind not in ("ws", "line", "open"):
                toks.append(_Tok(kind, m.group(), line, pos - line_start + 1))
            nl = text.count("\n", pos, end)
            if nl:
                line += nl
                line_start = text.rfind("\n", pos, end) + 1
            pos = end
        toks.append(_Tok("end", "", line, pos - line_start + 1))
        return toks

    def peek(self):
        return self.toks[self.i]

    def next(self):
        t = self.toks[self.i]
        if t.kind != "end":
            self.i += 1
        return t

    def expect(self, text):
        t = self.next()
        if t.text != text:
            raise self._err(
                "E0150",
                f"syntax error: expected `{text}`, found {t.text or 'the end of the file'!r}",
                t,
            )
        return t

    # ---------------------------------------------------------------- structure
    def game(self) -> Game:
        info, defs, main = {}, {}, None
        while self.peek().kind != "end":
            t = self.next()
            if t.text == "INFO":
                info = self._info()
            elif t.text == "GLOBAL":
                defs = self._global()
            elif t.text == "MAIN":
                main = self._main()
            else:
                raise self._err("E0150", f"expected INFO, GLOBAL or MAIN, found {t.text!r}", t)
        if main is None:
            raise self._err("E0150", "no MAIN section", self.peek())
        sem = info.get("SEMANTICS", ["Mealy"])
        if [s.lower() for s in sem] not in (["mealy"], ["mealy", "strict"], ["strict", "mealy"]):
            raise self._err(
                "E0152",
                f"semantics {','.join(sem)} is not GR(1)'s",
                help="specc reads Mealy (and Mealy,Strict) specifications",
            )
        return self._build(info, defs, main)

    def _info(self) -> dict:
        self.expect("{")
        info: dict = {}
        while self.peek().text != "}":
            key = self.next()
            self.expect(":")
            if key.text in ("TITLE", "DESCRIPTION"):
                s = self.next()
                if s.kind != "str":
                    raise self._err("E0150", f"{key.text} needs a string in quotes", s)
                info[key.text] = s.text[1:-1]
            else:
                words = [self.next().text]
                while self.peek().text == ",":
                    self.next()
                    words.append(self.next().text)
                info[key.text] = words
        self.expect("}")
        return info

    def _global(self) -> dict:
        self.expect("{")
        defs: dict = {}
        while self.peek().text != "}":
            t = self.next()
            self.expect("{")
            if t.text == "PARAMETERS" and self.peek().text == "}":
                self.next()
                continue
            if t.text != "DEFINITIONS":
                raise self._err(
                    "E0152",
                    f"{t.text} is TLSF's high-level part",
                    t,
                    "convert the file to basic TLSF first (syfco -f basic)",
                )
            while self.peek().text != "}":
                name = self.next()
                if name.kind != "id":
                    raise self._err(
                        "E0150", f"expected a definition name, found {name.text!r}", name
                    )
                if self.peek().text != "=":
                    raise self._err(
                        "E0152",
                        f"definition {name.text!r} has parameters or a type",
                        name,
                        "convert the file to basic TLSF first (syfco -f basic)",
                    )
                self.next()
                defs[name.text] = self._expr()
                self.expect(";")
            self.expect("}")
        self.expect("}")
        return defs

    def _main(self) -> dict:
        self.expect("{")
        main: dict = {"INPUTS": [], "OUTPUTS": []}
        while self.peek().text != "}":
            t = self.next()
            self.expect("{")
            if t.text in ("INPUTS", "OUTPUTS"):
                while self.peek().text != "}":
                    s = self.next()
                    if s.kind != "id":
                        raise self._err("E0150", f"expected a signal name, found {s.text!r}", s)
                    if self.peek().text != ";" and self.peek().text != "}":
                        raise self._err(
                            "E0152",
                            f"signal {s.text!r} is a bus or typed signal",
                            s,
                            "convert the file to basic TLSF first (syfco -f basic)",
                        )
                    main[t.text].append(s)
                    if self.peek().text == ";":
                        self.next()
            elif t.text in _SECTIONS:
                key = _SECTIONS[t.text]
                while self.peek().text != "}":
                    if self.peek().text == ";":
                        self.next()
                        continue
                    main.setdefault(key, []).append(self._expr())
                    if self.peek().text == ";":
                        self.next()
            else:
                raise self._err("E0150", f"unknown MAIN section {t.text!r}", t)
            self.expect("}")
        self.expect("}")
        return main

    # ---------------------------------------------------------------- formulas
    def _expr(self) -> _Node:
        """One formula, by shunting-yard (prefix operators bind tightest, as in TLSF)."""
        out: list[_Node] = []
        ops: list[tuple] = []  # (operator, token); "(" for parentheses

        def reduce():
            op, tok = ops.pop()
            if op in _PREFIX:
                a = out.pop()
                out.append(_Node(_CANON.get(op, op), (a,), line=tok.line, col=tok.col))
            else:
                b, a = out.pop(), out.pop()
                out.append(_Node(_CANON.get(op, op), (a, b), line=a.line, col=a.col))

        want_operand = True
        while True:
            t = self.peek()
            if want_operand:
                if t.text in _PREFIX:
                    ops.append((t.text, self.next()))
                elif t.text == "(":
                    ops.append(("(", self.next()))
                elif t.kind == "id" and t.text not in _BINARY:
                    self.next()
                    if self.peek().text in ("(", "["):
                        raise self._err(
                            "E0152",
                            f"{t.text!r} is a function or bus",
                            t,
                            "convert the file to basic TLSF first (syfco -f basic)",
                        )
                    if t.text in ("true", "false"):
                        out.append(_Node("const", value=t.text == "true", line=t.line, col=t.col))
                    else:
                        out.append(_Node("id", value=t.text, line=t.line, col=t.col))
                    want_operand = False
                else:
                    raise self._err(
                        "E0150",
                        f"syntax error: expected a formula, found {t.text or 'the end'!r}",
                        t,
                    )
                continue
            if t.text in _BINARY:
                prec, right = _BINARY[t.text]
                while ops and ops[-1][0] != "(":
                    top = ops[-1][0]
                    if top in _PREFIX:
                        reduce()
                        continue
                    p2, _ = _BINARY[top]
                    if p2 > prec or (p2 == prec and not right):
                        reduce()
                    else:
                        break
                ops.append((t.text, self.next()))
                want_operand = True
            elif t.text == ")" and any(o == "(" for o, _ in ops):
                self.next()
                while ops[-1][0] != "(":
                    reduce()
                ops.pop()
            else:
                break
        while ops:
            if ops[-1][0] == "(":
                raise self._err("E0150", "unclosed `(`", ops[-1][1])
            reduce()
        return out[0]

    # ---------------------------------------------------------------- the game
    def _build(self, info: dict, defs: dict, main: dict) -> Game:
        owner_of = {}
        for s in main["INPUTS"]:
            owner_of[s.text] = Owner.ENV
        for s in main["OUTPUTS"]:
            if s.text in owner_of:
                raise self._err("E0150", f"signal {s.text!r} is declared twice", s)
            owner_of[s.text] = Owner.SYS
        variables, atom = self._variables(owner_of)
        conv = _Converter(self, defs, atom)
        sections = {
            k: []
            for k in (
                "env_init",
                "sys_init",
                "env_safety",
                "sys_safety",
                "env_liveness",
                "sys_liveness",
            )
        }
        plain = {
            "initially": "env_init",
            "preset": "sys_init",
            "require": "env_safety",
            "assert": "sys_safety",
        }
        for key, target in plain.items():
            for f in main.get(key, []):
                primed_ok = target.endswith("safety")
                sections[target].append(self._clause(conv.formula(f, primed_ok), f, key))
        for key, side in (("assumptions", "env"), ("guarantees", "sys")):
            for f in main.get(key, []):
                for part in _conjuncts(f, conv.defs):
                    kind, body = _shape(part, conv.defs)
                    if kind is None:
                        raise self._err(
                            "E0153",
                            "this formula is not GR(1): expected `G F f`, `G f` or a formula "
                            "without temporal operators",
                            self.toks[0] if not part.line else _Tok("", " ", part.line, part.col),
                        )
                    sec = f"{side}_{kind}"
                    expr = conv.formula(body, kind != "init")
                    sections[sec].append(self._clause(expr, part, key))
        name = info.get("TITLE") or Path(self.path).stem
        return Game(
            name,
            tuple(variables),
            **{k: tuple(v) for k, v in sections.items()},
            meta={"source": Path(self.path).name, "format": "tlsf"},
        )

    def _clause(self, expr, node: _Node, section: str) -> Clause:
        span = Span(self.path, node.line, node.col, node.line, node.col + 1)
        return Clause(expr, span, f"{section.upper()} at {Path(self.path).name}:{node.line}")

    def _variables(self, owner_of: dict):
        """(variables, atom(signal, primed) -> IR) in the typed reading when the
        specc-variable comments match the signals, else one Boolean per signal."""
        typed = _typed(self.variables_json, owner_of)
        if typed is None:
            variables = [Variable(s, BoolType(), o) for s, o in owner_of.items()]
            return variables, lambda s, p: Var(s, p) if s in owner_of else None
        variables, bit_of = typed
        cache: dict = {}

        def atom(s, p):
            if s not in bit_of:
                return None
            key = (s, p)
            if key not in cache:
                v, i = bit_of[s]
                if isinstance(v.type, BoolType):
                    cache[key] = Var(v.name, p)
                else:
                    lo = v.domain.start
                    et = v.type if isinstance(v.type, EnumType) else None
                    vals = [k for k in v.domain if ((k - lo) >> i) & 1]
                    cache[key] = (
                        Or(
                            tuple(
                                Cmp("==", Var(v.name, p), Const(k, et) if et else Const(k))
                                for k in vals
                            )
                        )
                        if len(vals) > 1
                        else Cmp("==", Var(v.name, p), Const(vals[0], et) if et else Const(vals[0]))
                    )
            return cache[key]

        return variables, atom


def _typed(records: list, owner_of: dict):
    """(variables, signal -> (variable, bit index)) from the specc-variable comments, or None
    when they do not describe exactly the declared signals."""
    if not records:
        return None
    variables, bit_of = [], {}
    try:
        for r in records:
            owner = Owner(r["owner"])
            if r["type"] == "bool":
                t = BoolType()
            elif r["type"] == "int":
                t = IntType(int(r["lo"]), int(r["hi"]))
            else:
                t = EnumType(tuple(r["values"]))
            v = Variable(r["name"], t, owner)
            for i, b in enumerate(r["bits"]):
                if owner_of.get(b) is not owner or b in bit_of:
                    return None
                bit_of[b] = (v, i)
            variables.append(v)
    except (KeyError, ValueError, TypeError):
        return None
    if set(bit_of) != set(owner_of):
        return None
    return variables, bit_of


def _resolve(node: _Node, defs: dict) -> _Node:
    seen = 0
    while node.op == "id" and node.value in defs and seen < 10_000:
        node, seen = defs[node.value], seen + 1
    return node


def _conjuncts(f: _Node, defs: dict) -> list[_Node]:
    out, stack = [], [f]
    while stack:
        n = _resolve(stack.pop(), defs)
        if n.op == "&&":
            stack.extend(reversed(n.args))
        else:
            out.append(n)
    return out


def _shape(f: _Node, defs: dict):
    """("liveness" | "safety" | "init", body) of one conjunct, or (None, None)."""
    f = _resolve(f, defs)
    if f.op == "G":
        body = _resolve(f.args[0], defs)
        if body.op == "F":
            return "liveness", body.args[0]
        return "safety", body
    return "init", f


class _Converter:
    """Formula nodes to IR, iteratively, with ``X`` pushed to the atoms (``X a`` is ``a'``)."""

    def __init__(self, reader: _Reader, defs: dict, atom):
        self.r, self.defs, self.atom = reader, defs, atom
        self.memo: dict = {}

    def formula(self, root: _Node, next_ok: bool):
        memo = self.memo
        stack = [(root, False, False)]
        while stack:
            node, primed, done = stack.pop()
            key = (id(node), primed)
            if key in memo:
                continue
            op = node.op
            if op == "id" and node.value in self.defs:
                d = self.defs[node.value]
                dk = (id(d), primed)
                if dk in memo:
                    memo[key] = memo[dk]
                elif done:
                    raise self.r._err(
                        "E0153",
                        f"definition {node.value!r} refers to itself",
                        _Tok("", node.value, node.line, node.col),
                    )
                else:
                    stack += [(node, primed, True), (d, primed, False)]
                continue
            if op == "id":
                a = self.atom(node.value, primed)
                if a is None:
                    raise self.r._err(
                        "E0151",
                        f"unknown signal {node.value!r}",
                        _Tok("", node.value, node.line, node.col),
                        "declare it in INPUTS or OUTPUTS",
                    )
                memo[key] = a
                continue
            if op == "const":
                memo[key] = TRUE if node.value else FALSE
                continue
            if op == "X":
                if primed or not next_ok:
                    raise self.r._err(
                        "E0153",
                        "`X` here is outside GR(1)" if primed else "`X` in an initial condition",
                        _Tok("", "X", node.line, node.col),
                        "GR(1) relates a state to the next one only: `X` of atoms in REQUIRE, ASSERT and `G`/`G F` formulas",
                    )
                child = (id(node.args[0]), True)
                if child in memo:
                    memo[key] = memo[child]
                else:
                    stack += [(node, primed, True), (node.args[0], True, False)]
                continue
            if op in ("G", "F", "U", "W", "R"):
                raise self.r._err(
                    "E0153",
                    f"`{op}` inside a formula is outside GR(1)",
                    _Tok("", op, node.line, node.col),
                    "GR(1) allows `G F f` and `G f` at the top of ASSUMPTIONS and GUARANTEES, with no temporal operator inside f",
                )
            kids = [(id(a), primed) for a in node.args]
            if not done:
                stack.append((node, primed, True))
                stack += [(a, primed, False) for a in node.args if (id(a), primed) not in memo]
                continue
            vals = [memo[k] for k in kids]
            if op == "!":
                memo[key] = Not(vals[0])
            elif op == "&&":
                memo[key] = And(tuple(vals))
            elif op == "||":
                memo[key] = Or(tuple(vals))
            elif op == "->":
                memo[key] = Implies(vals[0], vals[1])
            else:
                memo[key] = Iff(vals[0], vals[1])
        return memo[(id(root), False)]
