"""A fast path for the common items (declarations and clauses): a regex tokenizer and a
precedence-climbing parser that build exactly the AST that the lark grammar (``spec.lark``,
the reference) builds, about 5x faster.

Anything unusual raises ``Fallback`` and the item is parsed by lark instead: blocks, syntax
errors (so every error message comes from one place), reserved words used as names (lark's
contextual lexer allows some), numbers with a decimal point, and nesting deeper than
``MAX_DEPTH`` (lark's LALR parser is not recursive). ``tests/specc/lang/test_fastparse.py``
checks that both parsers give identical ASTs on every shipped spec and on mutants of them.
"""
from __future__ import annotations

import re

from specc.lang import ast as A

MAX_DEPTH = 150


class Fallback(Exception):
    pass


_TOK = re.compile(r"""
 (?P<ws>[ \t\f\r\n]+)
|(?P<com>//[^\n]*|/\*(?:.|\n)*?\*/)
|(?P<name>[A-Za-z_][A-Za-z0-9_]*)
|(?P<float>[0-9]+\.[0-9]+(?:[eE][-+]?[0-9]+)?|[0-9]+[eE][-+]?[0-9]+)
|(?P<int>[0-9]+)
|(?P<str>"[^"\n]*")
|(?P<op><->|->|&&|\|\||==|!=|<=|>=|:=|\.\.|[<>=!+\-*'(),:;{}])
""", re.X)

RESERVED = frozenset("""spec import const define env sys bool int assume guarantee always
eventually initially forall exists if then else in next true false legend grid map regions
obstacle sensor task robot locomotion""".split())
CMPOPS = frozenset(("==", "=", "!=", "<", "<=", ">", ">="))
EXPR_KW = frozenset(("always", "eventually", "initially", "forall", "exists", "if", "next",
                     "true", "false"))


def tokenize(chunk: str, l0: int, c0: int) -> list:
    """Tokens ``(kind, text, (line, col, end_line, end_col))`` with file positions."""
    out = []
    line = l0
    line_start = -(c0 - 1)  # chunk offset of the current line's column 1
    pos = 0
    n = len(chunk)
    match = _TOK.match
    while pos < n:
        m = match(chunk, pos)
        if m is None:
            raise Fallback
        kind = m.lastgroup
        text = m.group()
        end = m.end()
        if kind == "ws" or kind == "com":
            k = text.count("\n")
            if k:
                line += k
                line_start = pos + text.rindex("\n") + 1
            pos = end
            continue
        if kind == "float":
            raise Fallback
        col = pos - line_start + 1
        out.append((kind, text, (line, col, line, col + (end - pos))))
        pos = end
    return out


def _join(a, b):
    return (a[0], a[1], b[2], b[3])


class _P:
    __slots__ = ("t", "i", "depth")

    def __init__(self, toks):
        self.t = toks
        self.i = 0
        self.depth = 0

    # --- token helpers
    def peek(self):
        return self.t[self.i] if self.i < len(self.t) else ("eof", "", None)

    def take(self):
        if self.i >= len(self.t):
            raise Fallback
        tok = self.t[self.i]
        self.i += 1
        return tok

    def op(self, text):
        tok = self.take()
        if tok[0] != "op" or tok[1] != text:
            raise Fallback
        return tok

    def kw(self, text):
        tok = self.take()
        if tok[0] != "name" or tok[1] != text:
            raise Fallback
        return tok

    def name(self):
        tok = self.take()
        if tok[0] != "name" or tok[1] in RESERVED:
            raise Fallback
        return tok

    def is_op(self, text):
        tok = self.peek()
        return tok[0] == "op" and tok[1] == text

    # --- items
    def item(self):
        tok = self.peek()
        if tok[0] != "name":
            raise Fallback
        w = tok[1]
        if w == "spec":
            kw = self.take()
            nm = self.name()
            semi = self.op(";")
            return A.SpecDecl(nm[1], nm[2], _join(kw[2], semi[2]))
        if w == "import":
            kw = self.take()
            s = self.take()
            if s[0] != "str":
                raise Fallback
            semi = self.op(";")
            return A.Import(s[1][1:-1], s[2], _join(kw[2], semi[2]))
        if w == "const":
            kw = self.take()
            nm = self.name()
            eq = self.take()
            if eq[0] != "op" or eq[1] not in ("=", ":="):
                raise Fallback
            e = self.expr()
            semi = self.op(";")
            return A.ConstDecl(nm[1], nm[2], e, _join(kw[2], semi[2]))
        if w == "env" or w == "sys":
            kw = self.take()
            names = [self.name()]
            while self.is_op(","):
                self.take()
                names.append(self.name())
            self.op(":")
            ty = self.type_()
            semi = self.op(";")
            return A.VarDecl(w, tuple((t[1], t[2]) for t in names), ty, _join(kw[2], semi[2]))
        if w == "define":
            kw = self.take()
            nm = self.name()
            params = None
            if self.is_op("("):
                self.take()
                ps = []
                if not self.is_op(")"):
                    ps.append(self.name())
                    while self.is_op(","):
                        self.take()
                        ps.append(self.name())
                self.op(")")
                params = tuple((t[1], t[2]) for t in ps)
            self.op(":=")
            body = self.expr()
            semi = self.op(";")
            return A.Define(nm[1], nm[2], params, body, _join(kw[2], semi[2]))
        if w == "assume" or w == "guarantee":
            kw = self.take()
            label = None
            nxt = self.t[self.i + 1] if self.i + 1 < len(self.t) else None
            tok2 = self.peek()
            if (tok2[0] == "name" and nxt is not None and nxt[0] == "op" and nxt[1] == ":"):
                label = self.name()
                self.take()
            body = self.expr()
            semi = self.op(";")
            return A.ClauseDecl(w, label[1] if label else "", label[2] if label else None, body,
                                _join(kw[2], semi[2]), kw[2])
        raise Fallback

    def type_(self):
        tok = self.peek()
        if tok[0] == "name" and tok[1] == "bool":
            self.take()
            return A.TypeNode("bool", sp=tok[2])
        if tok[0] == "op" and tok[1] == "{":
            lb = self.take()
            vals = [self.name()]
            while self.is_op(","):
                self.take()
                if self.is_op("}"):
                    break
                vals.append(self.name())
            rb = self.op("}")
            return A.TypeNode("enum", values=tuple((t[1], t[2]) for t in vals),
                              sp=_join(lb[2], rb[2]))
        first = None
        if tok[0] == "name" and tok[1] == "int":
            first = self.take()[2]
        lo = self.sum_()
        self.op("..")
        hi = self.sum_()
        return A.TypeNode("range", lo=lo, hi=hi, sp=_join(first or lo.sp, hi.sp))

    # --- expressions (the grammar's levels, see spec.lark)
    def enter(self):
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise Fallback

    def expr(self):
        self.enter()
        tok = self.peek()
        if tok[0] == "name" and tok[1] in ("always", "eventually", "initially", "forall",
                                           "exists", "if"):
            e = self.prefix()
        else:
            e = self.iff()
        self.depth -= 1
        return e

    def prefix(self):
        tok = self.take()
        w = tok[1]
        if w in ("always", "eventually", "initially"):
            body = self.expr()
            return A.Ex("temporal", (body,), w, _join(tok[2], body.sp))
        if w in ("forall", "exists"):
            var = self.name()
            self.kw("in")
            dom = self.domain()
            self.op(":")
            body = self.expr()
            return A.Ex("quant", (dom, body), (w, var[1], var[2]), _join(tok[2], body.sp))
        # if
        c = self.expr()
        self.kw("then")
        t = self.expr()
        self.kw("else")
        e = self.expr()
        return A.Ex("ite", (c, t, e), None, _join(tok[2], e.sp))

    def rhs_or_prefix(self, level):
        tok = self.peek()
        if tok[0] == "name" and tok[1] in ("always", "eventually", "initially", "forall",
                                           "exists", "if"):
            self.enter()
            e = self.prefix()
            self.depth -= 1
            return e
        return level()

    def domain(self):
        if self.is_op("{"):
            lb = self.take()
            items = [self.sum_()]
            while self.is_op(","):
                self.take()
                items.append(self.sum_())
            rb = self.op("}")
            return A.Ex("set", tuple(items), None, _join(lb[2], rb[2]))
        lo = self.sum_()
        self.op("..")
        hi = self.sum_()
        return A.Ex("range", (lo, hi), None, _join(lo.sp, hi.sp))

    def iff(self):
        a = self.impl()
        if self.is_op("<->"):
            self.take()
            b = self.rhs_or_prefix(self.impl)
            if self.is_op("<->"):
                raise Fallback  # not associative: a syntax error, worded by lark
            return A.Ex("iff", (a, b), None, _join(a.sp, b.sp))
        return a

    def impl(self):
        # right associative: collect the chain, build from the right (no recursion)
        parts = [self.or_()]
        while self.is_op("->"):
            self.take()
            tok = self.peek()
            if tok[0] == "name" and tok[1] in ("always", "eventually", "initially", "forall",
                                               "exists", "if"):
                self.enter()
                parts.append(self.prefix())
                self.depth -= 1
                break
            parts.append(self.or_())
        e = parts[-1]
        for a in reversed(parts[:-1]):
            e = A.Ex("impl", (a, e), None, _join(a.sp, e.sp))
        return e

    def or_(self):
        first = self.and_()
        if not self.is_op("||"):
            return first
        args = [first]
        while self.is_op("||"):
            self.take()
            args.append(self.and_())
        return A.Ex("or", tuple(args), None, _join(first.sp, args[-1].sp))

    def and_(self):
        first = self.not_()
        if not self.is_op("&&"):
            return first
        args = [first]
        while self.is_op("&&"):
            self.take()
            args.append(self.not_())
        return A.Ex("and", tuple(args), None, _join(first.sp, args[-1].sp))

    def not_(self):
        bangs = []
        while self.is_op("!"):
            bangs.append(self.take())
        e = self.cmp()
        for b in reversed(bangs):
            e = A.Ex("not", (e,), None, _join(b[2], e.sp))
        return e

    def cmp(self):
        a = self.sum_()
        tok = self.peek()
        if tok[0] == "op" and tok[1] in CMPOPS:
            self.take()
            b = self.rhs_or_prefix(self.sum_)
            nt = self.peek()
            if nt[0] == "op" and nt[1] in CMPOPS:
                raise Fallback
            op = "==" if tok[1] == "=" else tok[1]
            return A.Ex("cmp", (a, b), op, _join(a.sp, b.sp))
        return a

    def sum_(self):
        first = self.product()
        tok = self.peek()
        if not (tok[0] == "op" and tok[1] in ("+", "-")):
            return first
        args = [first]
        ops = []
        while True:
            tok = self.peek()
            if not (tok[0] == "op" and tok[1] in ("+", "-")):
                break
            self.take()
            ops.append(tok[1])
            args.append(self.product())
        return A.Ex("arith", tuple(args), tuple(ops), _join(first.sp, args[-1].sp))

    def product(self):
        first = self.unary()
        if not self.is_op("*"):
            return first
        args = [first]
        while self.is_op("*"):
            self.take()
            args.append(self.unary())
        return A.Ex("arith", tuple(args), ("*",) * (len(args) - 1), _join(first.sp, args[-1].sp))

    def unary(self):
        minus = []
        while self.is_op("-"):
            minus.append(self.take())
        e = self.postfix()
        for m in reversed(minus):
            e = A.Ex("neg", (e,), None, _join(m[2], e.sp))
        return e

    def postfix(self):
        e = self.atom()
        while self.is_op("'"):
            p = self.take()
            e = A.Ex("prime", (e,), None, _join(e.sp, p[2]))
        return e

    def atom(self):
        tok = self.take()
        kind, text, sp = tok
        if kind == "int":
            return A.Ex("num", (), int(text), sp)
        if kind == "name":
            if text == "true":
                return A.Ex("bool", (), True, sp)
            if text == "false":
                return A.Ex("bool", (), False, sp)
            if text == "next":
                self.op("(")
                self.enter()
                e = self.expr()
                self.depth -= 1
                rp = self.op(")")
                return A.Ex("next", (e,), None, _join(sp, rp[2]))
            if text in RESERVED:
                raise Fallback
            if self.is_op("("):
                self.take()
                args = []
                if not self.is_op(")"):
                    self.enter()
                    args.append(self.expr())
                    while self.is_op(","):
                        self.take()
                        args.append(self.expr())
                    self.depth -= 1
                rp = self.op(")")
                return A.Ex("call", tuple(args), (text, sp), _join(sp, rp[2]))
            return A.Ex("name", (), text, sp)
        if kind == "op" and text == "(":
            self.enter()
            e = self.expr()
            self.depth -= 1
            rp = self.op(")")
            e.sp = _join(sp, rp[2])
            return e
        raise Fallback


def parse_item(chunk: str, l0: int, c0: int) -> list:
    """The items of one chunk (an empty list for a chunk of comments), or ``Fallback``."""
    toks = tokenize(chunk, l0, c0)
    if not toks:
        return []
    p = _P(toks)
    items = []
    while p.i < len(toks):
        items.append(p.item())
    return items
