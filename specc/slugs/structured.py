"""Reader for SLUGS' ``.structuredslugs`` format.

Declarations: ``name`` (Boolean) or ``name:lo...hi`` (integer, both bounds inclusive; negative
bounds are allowed, which SLUGS' own compiler cannot do). Formula lines are infix; a line that is
already a valid prefix (``.slugsin``) formula over the declared Booleans is read as prefix, as
SLUGS' compiler does (``isValidRecursiveSlugsProperty``).

Infix grammar and precedence, exactly as SLUGS' ``grammar.wi`` (low to high):
``<->`` (also ``<-->``), ``->`` (also ``-->``; left-associative, as in SLUGS), ``^``,
``|`` (``||``, ``\\/``), ``&`` (``&&``, ``/\\``), unary ``!`` ``~`` ``X`` ``next`` ``()``,
comparisons ``= != < <= > >=`` between number expressions, ``+ -``, ``*``; brackets ``( )`` and
``[ ]``; ``TRUE``, ``FALSE``; primes ``x'``.

Integer semantics: SLUGS' compiler encodes ``x:lo...hi`` in offset binary (``x - lo``), adds
``lo`` back before every calculation, widens every addition by a carry bit and compares
unsigned vectors of unequal length by zero-extension: that is exact integer arithmetic, which is
what the IR's ``Arith``/``Cmp`` mean, so ``x + y`` never wraps and an out-of-range constant
compares like any other number. Extensions (SLUGS' compiler rejects them): subtraction (exact,
left-associative, ``a - b - c`` = ``(a - b) - c``), unary minus, multiplication with a constant
factor, negative ranges. Not supported (SLUGS' compiler rejects them too, or they are not GR(1)):
``F G U W [] <>``, nested ``next``, ``LEASTSIGNIFICANTBITOVERWRITES``.

Bit names ``x@0.lo.hi``, ``x@1``, ... that SLUGS' compiler would generate for an integer ``x``
are accepted as Booleans (bit i of ``x - lo``), as SLUGS does.

Parsing is an iterative shunting-yard; each line is one ``Clause`` with its span.
"""

from __future__ import annotations

import re
from pathlib import Path

from specc.ir import (
    FALSE,
    TRUE,
    And,
    Arith,
    Clause,
    Cmp,
    Const,
    Game,
    Iff,
    Implies,
    Not,
    Or,
    Var,
    Variable,
    Xor,
)
from specc.ir.types import BoolType, IntType, Owner
from specc.slugs._common import error, read_text, span
from specc.slugs.slugsin import ALLOWED, SECTION_WORDS, PrefixParser, scan_sections, tokens_of

_WORD = re.compile(r"[A-Za-z_.'@][A-Za-z0-9_.'@]*")
_NUM = re.compile(r"[0-9]+")
_NAME = re.compile(r"[A-Za-z_.][A-Za-z0-9_.]*")
_DECL = re.compile(r"^\s*([^:\s]+)\s*:\s*(\S+?)\s*\.\.\.\s*(\S+)\s*$")
KEYWORDS = {"X", "F", "G", "U", "W", "FALSE", "TRUE", "next", "LEASTSIGNIFICANTBITOVERWRITES"}

# multi-character operators, longest first
_MULTI = ["<-->", "-->", "<->", "->", "<=", ">=", "!=", "&&", "||", "/\\", "\\/", "<>", "=="]
_SINGLE = set("()[]!~&|^=<>+-*")

# binary operators: token -> (precedence, canonical)
_BINARY = {
    "<->": (1, "<->"),
    "<-->": (1, "<->"),
    "->": (2, "->"),
    "-->": (2, "->"),
    "^": (3, "^"),
    "|": (4, "|"),
    "||": (4, "|"),
    "\\/": (4, "|"),
    "&": (5, "&"),
    "&&": (5, "&"),
    "/\\": (5, "&"),
    "U": (6, "U"),
    "W": (6, "W"),
    "=": (8, "=="),
    "==": (8, "=="),
    "!=": (8, "!="),
    "<": (8, "<"),
    "<=": (8, "<="),
    ">": (8, ">"),
    ">=": (8, ">="),
    "+": (9, "+"),
    "-": (9, "-"),
    "*": (10, "*"),
}
_PREFIX = {
    "!": (7, "!"),
    "~": (7, "!"),
    "X": (7, "X"),
    "next": (7, "X"),
    "()": (7, "X"),
    "F": (7, "F"),
    "<>": (7, "F"),
    "G": (7, "G"),
    "[]": (7, "G"),
    "-": (11, "neg"),
}
_CMP = {"==", "!=", "<", "<=", ">", ">="}


def _tokenize(line: str, path: str, lineno: int):
    """(kind, text, col, end) with kind in word/num/op/open/close; stops at '#'."""
    out = []
    i, n = 0, len(line)
    while i < n:
        c = line[i]
        if c.isspace():
            i += 1
            continue
        if c == "#":
            break
        m = _WORD.match(line, i)
        if m:
            out.append(("word", m.group(0), i + 1, m.end() + 1))
            i = m.end()
            continue
        m = _NUM.match(line, i)
        if m:
            out.append(("num", m.group(0), i + 1, m.end() + 1))
            i = m.end()
            continue
        if c in "([":
            # "()" is SLUGS' next operator, "[]" its globally operator
            j = i + 1
            while j < n and line[j].isspace():
                j += 1
            close = ")" if c == "(" else "]"
            if j < n and line[j] == close:
                out.append(("op", c + close, i + 1, j + 2))
                i = j + 1
                continue
            out.append(("open", c, i + 1, i + 2))
            i += 1
            continue
        if c in ")]":
            out.append(("close", c, i + 1, i + 2))
            i += 1
            continue
        for op in _MULTI:
            if line.startswith(op, i):
                out.append(("op", op, i + 1, i + 1 + len(op)))
                i += len(op)
                break
        else:
            if c in _SINGLE:
                out.append(("op", c, i + 1, i + 2))
                i += 1
            else:
                raise error(
                    "E0101",
                    f"unexpected character {c!r}",
                    span(path, lineno, i + 1),
                    "formulas use names, numbers, ( ) and the operators "
                    "! & | ^ -> <-> = != < <= > >= + - *",
                )
    return out


class _Scope:
    def __init__(self, path, variables):
        self.path = path
        self.vars = {v.name: v for v in variables}
        self.bits = {}
        for v in variables:
            if isinstance(v.type, IntType):
                nb = _nbits(v.type)
                for i in range(nb):
                    nm = f"{v.name}@{i}" + (f".{v.type.lo}.{v.type.hi}" if i == 0 else "")
                    self.bits[nm] = (v, i)
        self.cache = {}

    def var(self, name, primed):
        key = (name, primed)
        node = self.cache.get(key)
        if node is None:
            node = self.cache[key] = Var(name, primed)
        return node

    def bit(self, v, i, primed):
        """Bit i of the offset-binary encoding of integer variable v (SLUGS' x@i)."""
        x = self.var(v.name, primed)
        vals = [k for k in v.type.domain() if ((k - v.type.lo) >> i) & 1]
        if not vals:
            return FALSE
        parts = [Cmp("==", x, Const(k)) for k in vals]
        return parts[0] if len(parts) == 1 else Or(tuple(parts))


def _nbits(t: IntType) -> int:
    nb = 0
    while (1 << nb) <= t.hi - t.lo:
        nb += 1
    return nb


def _is_prefix_line(toks, scope: _Scope) -> bool:
    """SLUGS' isValidRecursiveSlugsProperty: is this line already in prefix notation?"""
    words = [t for t, _ in toks]
    if "$" in words:
        return True
    depth = 0
    for t in reversed(words):
        if t in ("&", "|", "^"):
            if depth < 2:
                return False
            depth -= 1
        elif t == "!":
            pass
        elif t in ("0", "1"):
            depth += 1
        else:
            name = t[:-1] if t.endswith("'") else t
            v = scope.vars.get(name)
            if (v is not None and isinstance(v.type, BoolType)) or name in scope.bits:
                depth += 1
            else:
                return False
    return depth == 1


def _prime(expr, path, sp, check=None):
    """Rebuild ``expr`` with every variable primed (iteratively); error if one already is.
    ``check(name)`` vets each newly primed variable against the section."""
    from specc.ir import Ite, postorder

    done = {}
    for node in postorder(expr):
        if isinstance(node, Var):
            if node.primed:
                raise error(
                    "E0110",
                    f"{node.name}' is primed inside next(...)",
                    sp,
                    "write either x' or next(x), not both",
                )
            if check is not None:
                check(node.name)
            done[id(node)] = Var(node.name, True)
        elif isinstance(node, Const):
            done[id(node)] = node
        else:
            kids = [done[id(c)] for c in node.children()]
            if isinstance(node, Not):
                done[id(node)] = Not(kids[0])
            elif isinstance(node, And):
                done[id(node)] = And(tuple(kids))
            elif isinstance(node, Or):
                done[id(node)] = Or(tuple(kids))
            elif isinstance(node, Cmp):
                done[id(node)] = Cmp(node.op, *kids)
            elif isinstance(node, Arith):
                done[id(node)] = Arith(node.op, *kids)
            elif isinstance(node, Ite):
                done[id(node)] = Ite(*kids)
            else:
                done[id(node)] = type(node)(*kids)
    return done[id(expr)]


def _parse_infix(toks, scope: _Scope, path: str, lineno: int, section: str):
    """Shunting-yard over the tokens; returns an IR expression of Boolean type."""
    # operand entries: (expr, type 'b'/'i', has_next, col, end)
    operands: list[tuple] = []
    # operator entries: (kind 'bin'/'pre'/'paren', canon, prec, col, text)
    ops: list[tuple] = []
    expect_operand = True

    def sp(col, end=None):
        return span(path, lineno, col, end if end is not None else col + 1)

    def need(entry, typ, what):
        if entry[1] != typ:
            word = "a truth value" if typ == "b" else "a number"
            got = "a number" if entry[1] == "i" else "a truth value"
            raise error(
                "E0109", f"{what} needs {word} here, but this is {got}", sp(entry[3], entry[4])
            )

    def reduce_top():
        kind, canon, prec, col, text = ops.pop()
        if kind == "pre":
            a = operands.pop()
            s = sp(col, a[4])
            if canon == "!":
                need(a, "b", f"'{text}'")
                operands.append((Not(a[0]), "b", a[2], col, a[4]))
            elif canon == "X":
                if a[2]:
                    raise error(
                        "E0110",
                        "nested next operators",
                        s,
                        "GR(1) transition formulas look one step ahead only",
                    )

                def vet(name, s=s):
                    v = scope.vars.get(name)
                    if v is not None:
                        _check_allowed(v.owner, True, section, f"next({name})", s)

                operands.append((_prime(a[0], path, s, vet), a[1], True, col, a[4]))
            elif canon == "neg":
                need(a, "i", "unary '-'")
                e = a[0]
                if isinstance(e, Const) and not isinstance(e.value, bool):
                    operands.append((Const(-e.value), "i", a[2], col, a[4]))
                else:
                    operands.append((Arith("-", Const(0), e), "i", a[2], col, a[4]))
            else:
                raise error(
                    "E0110",
                    f"the temporal operator '{text}' cannot appear in a GR(1) section",
                    sp(col, col + len(text)),
                )
            return
        b = operands.pop()
        a = operands.pop()
        s = sp(a[3], b[4])
        hn = a[2] or b[2]
        if canon in ("U", "W"):
            raise error(
                "E0110",
                f"the temporal operator '{text}' cannot appear in a GR(1) section",
                sp(col, col + len(text)),
            )
        if canon in _CMP:
            need(a, "i", f"the comparison '{text}'")
            need(b, "i", f"the comparison '{text}'")
            operands.append((Cmp(canon, a[0], b[0]), "b", hn, a[3], b[4]))
        elif canon in ("+", "-", "*"):
            need(a, "i", f"'{text}'")
            need(b, "i", f"'{text}'")
            if canon == "*" and not (isinstance(a[0], Const) or isinstance(b[0], Const)):
                raise error(
                    "E0109",
                    "multiplication needs a constant factor",
                    s,
                    "write e.g. 2 * x; the product of two variables is not linear",
                )
            operands.append((Arith(canon, a[0], b[0]), "i", hn, a[3], b[4]))
        else:
            need(a, "b", f"'{text}'")
            need(b, "b", f"'{text}'")
            x, y = a[0], b[0]
            if canon == "&":
                e = And((x, y))
            elif canon == "|":
                e = Or((x, y))
            elif canon == "^":
                e = Xor(x, y)
            elif canon == "->":
                e = Implies(x, y)
            else:
                e = Iff(x, y)
            operands.append((e, "b", hn, a[3], b[4]))

    for kind, text, col, end in toks:
        if expect_operand:
            if kind == "word":
                if text in ("TRUE", "FALSE"):
                    operands.append((TRUE if text == "TRUE" else FALSE, "b", False, col, end))
                    expect_operand = False
                elif text in _PREFIX:
                    p, canon = _PREFIX[text]
                    ops.append(("pre", canon, p, col, text))
                elif text in KEYWORDS:
                    raise error("E0101", f"unexpected '{text}'", sp(col, end))
                else:
                    primed = text.endswith("'")
                    name = text[:-1] if primed else text
                    if "'" in name:
                        raise error(
                            "E0101",
                            f"malformed name {text!r}: a prime may only end a name",
                            sp(col, end),
                        )
                    v = scope.vars.get(name)
                    if v is not None:
                        _check_allowed(v.owner, primed, section, text, sp(col, end))
                        typ = "b" if isinstance(v.type, BoolType) else "i"
                        operands.append((scope.var(name, primed), typ, False, col, end))
                    elif name in scope.bits:
                        iv, bit = scope.bits[name]
                        _check_allowed(iv.owner, primed, section, text, sp(col, end))
                        operands.append((scope.bit(iv, bit, primed), "b", False, col, end))
                    else:
                        raise error(
                            "E0102",
                            f"unknown variable {name!r}",
                            sp(col, end),
                            "declare it under [INPUT] or [OUTPUT]",
                        )
                    expect_operand = False
            elif kind == "num":
                operands.append((Const(int(text)), "i", False, col, end))
                expect_operand = False
            elif kind == "open":
                ops.append(("paren", text, 0, col, text))
            elif kind == "op" and text in _PREFIX:
                p, canon = _PREFIX[text]
                ops.append(("pre", canon, p, col, text))
            else:
                raise error(
                    "E0101",
                    f"expected a value (a name, a number, TRUE, FALSE or '(') but found {text!r}",
                    sp(col, end),
                )
        else:
            if kind == "close":
                while ops and ops[-1][0] != "paren":
                    reduce_top()
                if not ops:
                    raise error("E0101", f"unmatched '{text}'", sp(col, end))
                opening = ops.pop()
                if (opening[1], text) not in (("(", ")"), ("[", "]")):
                    raise error(
                        "E0101",
                        f"'{opening[1]}' at column {opening[3]} is closed by '{text}'",
                        sp(col, end),
                    )
                # the bracketed value keeps its own span start
                e = operands[-1]
                operands[-1] = (e[0], e[1], e[2], opening[3], end)
            elif (kind == "op" or kind == "word") and text in _BINARY:
                p, canon = _BINARY[text]
                if p == 8 and ops and ops[-1][0] == "bin" and ops[-1][2] == 8:
                    raise error(
                        "E0101",
                        "comparisons cannot be chained",
                        sp(col, end),
                        "write a < b & b < c",
                    )
                while ops and ops[-1][0] != "paren" and ops[-1][2] >= p:
                    reduce_top()
                ops.append(("bin", canon, p, col, text))
                expect_operand = True
            else:
                raise error(
                    "E0101",
                    f"expected an operator or the end of the line but found {text!r}",
                    sp(col, end),
                )
    if expect_operand:
        if toks:
            last = toks[-1]
            raise error(
                "E0101", "premature end of line: an operand is missing", sp(last[3], last[3] + 1)
            )
        raise error("E0101", "empty formula", sp(1))
    while ops:
        if ops[-1][0] == "paren":
            o = ops[-1]
            raise error("E0101", f"'{o[1]}' is never closed", sp(o[3], o[3] + 1))
        reduce_top()
    (res,) = operands
    if res[1] != "b":
        raise error(
            "E0109",
            "a formula line must be a truth value, not a number",
            sp(res[3], res[4]),
            "compare it, e.g. x = 3",
        )
    return res[0]


def _check_allowed(owner, primed, section, text, sp):
    if (owner, primed) not in ALLOWED[section]:
        kind = ("next " if primed else "current ") + ("input" if owner is Owner.ENV else "output")
        raise error("E0103", f"{SECTION_WORDS[section]} may not mention the {kind} {text!r}", sp)


def parse_structuredslugs(text: str, path: str = "<string>", name: str | None = None) -> Game:
    decls = []
    formula_lines = []
    for section, lineno, line in scan_sections(text, path):
        if section in ("input", "output"):
            body = line.split("#", 1)[0].rstrip()
            if not body.strip():
                continue
            col = len(body) - len(body.lstrip()) + 1
            decls.append((section, lineno, col, body.strip()))
        else:
            formula_lines.append((section, lineno, line))

    variables = []
    seen = set()
    for section, lineno, col, body in decls:
        owner = Owner.ENV if section == "input" else Owner.SYS
        sp = span(path, lineno, col, col + len(body))
        if ":" in body:
            m = _DECL.match(body)
            if not m:
                raise error(
                    "E0106",
                    f"malformed integer declaration {body!r}",
                    sp,
                    "write name:lo...hi, e.g. pos:0...3 or t:-2...2",
                )
            vname, lo_s, hi_s = m.groups()
            try:
                lo, hi = int(lo_s), int(hi_s)
            except ValueError:
                raise error(
                    "E0106",
                    f"the bounds of {vname!r} are not integers",
                    sp,
                    "write name:lo...hi, e.g. pos:0...3 or t:-2...2",
                ) from None
            if lo > hi:
                raise error(
                    "E0106",
                    f"empty range {lo}...{hi} for {vname!r}",
                    sp,
                    "the lower bound must not exceed the upper bound",
                )
            typ = IntType(lo, hi)
        else:
            vname, typ = body, BoolType()
        if not _NAME.fullmatch(vname) or vname in KEYWORDS:
            raise error(
                "E0106",
                f"invalid variable name {vname!r}",
                sp,
                "names are letters, digits, '_' and '.', not starting with a digit, "
                "and not one of X F G U W TRUE FALSE next",
            )
        if vname in seen:
            raise error("E0106", f"variable {vname!r} is declared twice", sp)
        seen.add(vname)
        variables.append(Variable(vname, typ, owner, sp))

    scope = _Scope(path, variables)
    clauses = {k: [] for k in ALLOWED}
    current = {"section": None}

    def lookup(vname, primed, lineno, col, text_):
        sp = span(path, lineno, col, col + len(text_))
        v = scope.vars.get(vname)
        sec = current["section"]
        if v is not None and isinstance(v.type, BoolType):
            _check_allowed(v.owner, primed, sec, text_, sp)
            return scope.var(vname, primed)
        if vname in scope.bits:
            iv, bit = scope.bits[vname]
            _check_allowed(iv.owner, primed, sec, text_, sp)
            return scope.bit(iv, bit, primed)
        if v is not None:
            raise error("E0109", f"the integer {vname!r} cannot be a prefix operand", sp)
        raise error("E0102", f"unknown variable {vname!r}", sp)

    prefix = PrefixParser(path, lookup)
    for section, lineno, line in formula_lines:
        ptoks = tokens_of(line)
        if not ptoks:
            continue
        current["section"] = section
        if _is_prefix_line(ptoks, scope):
            expr = prefix.parse(ptoks, lineno)
        else:
            expr = _parse_infix(_tokenize(line, path, lineno), scope, path, lineno, section)
        end = ptoks[-1][1] + len(ptoks[-1][0])
        clauses[section].append(
            Clause(
                expr,
                span(path, lineno, ptoks[0][1], end),
                f"{SECTION_WORDS[section]} line {lineno}",
            )
        )
    return Game(
        name=name or Path(path).stem,
        variables=tuple(variables),
        meta={"source": path, "format": "structuredslugs"},
        **{k: tuple(v) for k, v in clauses.items()},
    )


def read_structuredslugs(path) -> Game:
    path = str(path)
    return parse_structuredslugs(read_text(path), path)
