"""Parsing .spec text into the AST (``specc.lang.ast``), with syntax errors in words.

The grammar is ``spec.lark`` (package data, LALR(1) with lark's contextual lexer), the one parser. The AST is
built while parsing (lark calls the ``_Build`` callbacks at each reduction), so no pass over a
parse tree is needed and nothing recurses: ``a && b && ...`` with 100,000 operands becomes one
flat n-ary node.

Error recovery: the file is first split into top-level items (an item ends at ``;``, at the
``}`` that closes a block, or just before a keyword that can only start a new item, such as
``guarantee``). Each item is parsed on its own, so every syntax error is reported, not only the
first, and a missing ``;`` does not swallow the next statement. An item that fails for want of
a ``;`` is parsed again with the ``;`` in place, so that its declaration still declares (no
false "undeclared name" after it). A file with more ``{`` than ``}`` is judged by indentation
(``unclosed_braces``): the unclosed ``{`` is blamed and the file parsed as if its ``}`` were
where the indentation says the block ends, so the items after it are read as items. Syntax
diagnostics come in source order.
"""

from __future__ import annotations

import re
from functools import lru_cache
from importlib import resources

# lark is imported lazily (``_lark``), so modules that only need the AST types stay cheap.
from specc.diagnostics import Diagnostic, Span
from specc.lang import ast as A

# Keywords that can only begin a top-level item: seeing one ends the item before it.
STMT_KWS = frozenset(("spec", "import", "const", "define", "env", "sys", "assume", "guarantee"))
BLOCK_KWS = frozenset(("map", "regions", "obstacle", "sensor", "task", "robot", "locomotion"))

_SCAN = re.compile(
    r"//[^\n]*|/\*.*?(?:\*/|\Z)|\"[^\"\n]*\"?|'[^'\n]'|[A-Za-z_][A-Za-z0-9_]*|[;{}]", re.S
)


@lru_cache(maxsize=1)
def _lark():
    from lark import Lark

    grammar = resources.files("specc.lang").joinpath("spec.lark").read_text(encoding="utf-8")
    kw = dict(parser="lalr", lexer="contextual", maybe_placeholders=True, transformer=_BUILD)
    try:  # lark caches the LALR tables in the temp directory (keyed by grammar and version)
        return Lark(grammar, cache=True, **kw)
    except Exception:  # noqa: BLE001 - an unwritable temp dir must not break parsing
        return Lark(grammar, **kw)


def split_items(text: str) -> list[tuple[int, int]]:
    """Split ``text`` into (start, end) offsets of top-level items (see the module docstring).
    Leading whitespace and comments belong to the next item."""
    chunks: list[tuple[int, int]] = []
    start = 0
    depth = 0
    block = False
    seen = False  # has the current item a significant token yet
    for m in _SCAN.finditer(text):
        tok = m.group()
        c = tok[0]
        if c == "/":
            continue
        if c == '"' or c == "'":
            seen = True
            continue
        if c == "{":
            depth += 1
            seen = True
            continue
        if c == "}":
            depth -= 1
            seen = True
            if depth <= 0 and (block or depth < 0):
                chunks.append((start, m.end()))
                start, depth, block, seen = m.end(), 0, False, False
            continue
        if c == ";":
            if depth <= 0:
                chunks.append((start, m.end()))
                start, depth, block, seen = m.end(), 0, False, False
            continue
        # identifier
        if not seen:
            seen = True
            block = tok in BLOCK_KWS
            continue
        if tok in STMT_KWS and (depth <= 0 or block):
            chunks.append((start, m.start()))
            start, depth, seen = m.start(), 0, True
            block = False
    if seen:
        chunks.append((start, len(text)))
    return chunks


class _Build:
    """Builds AST nodes at each LALR reduction (lark calls the method named after each rule).
    ``l0``/``c0`` is where the current item starts in its file (lark counts positions from the
    item's own start). Tokens are lark ``Token``s (a ``str`` subclass); nodes are not strings."""

    def __init__(self):
        self.l0 = 1
        self.c0 = 1

    # --- positions
    def tsp(self, t) -> tuple:
        l0, c0 = self.l0, self.c0
        line, end_line = t.line, t.end_line
        col = t.column + (c0 - 1 if line == 1 else 0)
        end_col = t.end_column + (c0 - 1 if end_line == 1 else 0)
        return (line + l0 - 1, col, end_line + l0 - 1, end_col)

    def sp(self, x) -> tuple:
        if isinstance(x, str):
            return self.tsp(x)
        return x.sp

    def join(self, a, b) -> tuple:
        sa = self.sp(a)
        sb = self.sp(b)
        return (sa[0], sa[1], sb[2], sb[3])

    # --- items
    def start(self, c):
        return list(c)

    def spec_decl(self, c):
        return A.SpecDecl(str(c[1]), self.tsp(c[1]), self.join(c[0], c[2]))

    def expect_decl(self, c):
        return A.Expect(str(c[1]), self.tsp(c[1]), self.join(c[0], c[2]))

    def import_decl(self, c):
        return A.Import(str(c[1])[1:-1], self.tsp(c[1]), self.join(c[0], c[2]))

    def const_decl(self, c):
        return A.ConstDecl(str(c[1]), self.tsp(c[1]), c[2], self.join(c[0], c[3]))

    def name_list(self, c):
        return tuple((str(t), self.tsp(t)) for t in c)

    def var_decl(self, c):
        return A.VarDecl(str(c[0]), c[1], c[2], self.join(c[0], c[3]))

    def t_bool(self, c):
        return A.TypeNode("bool", sp=self.tsp(c[0]))

    def t_range(self, c):
        first = c[0]
        if isinstance(first, str):
            c = c[1:]
        return A.TypeNode("range", lo=c[0], hi=c[1], sp=self.join(first, c[1]))

    def t_enum(self, c):
        names = tuple((str(t), self.tsp(t)) for t in c[1:-1])
        return A.TypeNode("enum", values=names, sp=self.join(c[0], c[-1]))

    def params(self, c):
        return tuple((str(t), self.tsp(t)) for t in c[1:-1] if t is not None)

    def define_decl(self, c):
        params = c[2]
        return A.Define(str(c[1]), self.tsp(c[1]), params, c[3], self.join(c[0], c[4]))

    def label(self, c):
        return c[0]

    def clause(self, c):
        kw, label, body, semi = c
        return A.ClauseDecl(
            str(kw),
            str(label) if label is not None else "",
            self.tsp(label) if label is not None else None,
            body,
            self.join(kw, semi),
            self.tsp(kw),
        )

    # --- expressions
    def temporal(self, c):
        return A.Ex("temporal", (c[1],), str(c[0]), self.join(c[0], c[1]))

    def quant(self, c):
        return A.Ex(
            "quant", (c[2], c[3]), (str(c[0]), str(c[1]), self.tsp(c[1])), self.join(c[0], c[3])
        )

    def ite(self, c):
        return A.Ex("ite", (c[1], c[2], c[3]), None, self.join(c[0], c[3]))

    def d_range(self, c):
        return A.Ex("range", (c[0], c[1]), None, self.join(c[0], c[1]))

    def d_set(self, c):
        return A.Ex("set", tuple(c[1:-1]), None, self.join(c[0], c[-1]))

    def iff(self, c):
        return A.Ex("iff", (c[0], c[1]), None, self.join(c[0], c[1]))

    def impl(self, c):
        return A.Ex("impl", (c[0], c[1]), None, self.join(c[0], c[1]))

    def or_(self, c):
        return A.Ex("or", tuple(c), None, self.join(c[0], c[-1]))

    def and_(self, c):
        return A.Ex("and", tuple(c), None, self.join(c[0], c[-1]))

    def not_(self, c):
        return A.Ex("not", (c[1],), None, self.join(c[0], c[1]))

    def cmp(self, c):
        op = str(c[1])
        if op == "=":
            op = "=="
        return A.Ex("cmp", (c[0], c[2]), op, self.join(c[0], c[2]))

    def sum(self, c):
        return A.Ex("arith", tuple(c[0::2]), tuple(str(t) for t in c[1::2]), self.join(c[0], c[-1]))

    def product(self, c):
        return A.Ex("arith", tuple(c), ("*",) * (len(c) - 1), self.join(c[0], c[-1]))

    def neg(self, c):
        return A.Ex("neg", (c[1],), None, self.join(c[0], c[1]))

    def prime(self, c):
        return A.Ex("prime", (c[0],), None, self.join(c[0], c[1]))

    def num(self, c):
        return A.Ex("num", (), int(c[0]), self.tsp(c[0]))

    def true(self, c):
        return A.Ex("bool", (), True, self.tsp(c[0]))

    def false(self, c):
        return A.Ex("bool", (), False, self.tsp(c[0]))

    def name(self, c):
        return A.Ex("name", (), str(c[0]), self.tsp(c[0]))

    def call(self, c):
        args = tuple(x for x in c[2:-1] if x is not None)
        return A.Ex("call", args, (str(c[0]), self.tsp(c[0])), self.join(c[0], c[-1]))

    def next(self, c):
        return A.Ex("next", (c[2],), None, self.join(c[0], c[3]))

    def cell_lit(self, c):
        return A.Ex("cell", (c[1], c[2]), None, self.join(c[0], c[3]))

    def paren(self, c):
        inner = c[1]
        inner.sp = self.join(c[0], c[2])
        return inner

    # --- blocks
    def blockkw(self, c):
        return c[0]

    def block(self, c):
        kw, name, _lb = c[0], c[1], c[2]
        b = A.Block(
            str(kw),
            self.tsp(kw),
            str(name) if name is not None else "",
            self.tsp(name) if name is not None else None,
            sp=self.join(kw, c[-1]),
        )
        for it in c[3:-1]:
            if isinstance(it, A.Setting):
                b.settings.append(it)
            elif isinstance(it, A.Grid):
                b.grids.append(it)
            else:
                b.legends.append(it)
        return b

    def setting(self, c):
        groups = tuple(g for g in c[1:-1] if g is not None)
        return A.Setting(str(c[0]), self.tsp(c[0]), groups, self.join(c[0], c[-1]))

    def vgroup(self, c):
        return tuple(c)

    def v_int(self, c):
        return A.Value("int", int(c[0]), self.tsp(c[0]))

    def v_negint(self, c):
        return A.Value("int", -int(c[1]), self.join(c[0], c[1]))

    def v_float(self, c):
        return A.Value("float", float(c[0]), self.tsp(c[0]))

    def v_negfloat(self, c):
        return A.Value("float", -float(c[1]), self.join(c[0], c[1]))

    def v_name(self, c):
        return A.Value("name", str(c[0]), self.tsp(c[0]))

    def v_char(self, c):
        return A.Value("char", str(c[0])[1], self.tsp(c[0]))

    def v_string(self, c):
        return A.Value("string", str(c[0])[1:-1], self.tsp(c[0]))

    def cell(self, c):
        return A.Value("cell", (c[1], c[2]), self.join(c[0], c[3]))

    def v_range(self, c):
        return A.Value("range", (c[0], c[1]), self.join(c[0], c[1]))

    def v_rect(self, c):
        return A.Value("rect", (c[0], c[1]), self.join(c[0], c[1]))

    def v_list(self, c):
        items = tuple(x for x in c[1:-1] if x is not None)
        return A.Value("list", items, self.join(c[0], c[-1]))

    def legend(self, c):
        return list(c[2:-1])

    def lentry(self, c):
        return A.LegendEntry(str(c[0])[1], self.tsp(c[0]), tuple(c[1:-1]), self.join(c[0], c[-1]))

    def lname(self, c):
        return c[0]

    def lattr(self, c):
        last = c[-1] if len(c) > 1 else c[0]
        return A.LegendAttr(str(c[0]), self.tsp(c[0]), tuple(c[1:]), self.join(c[0], last))

    def grid(self, c):
        rows = []
        for t in c[2:-1]:
            s = self.tsp(t)
            rows.append((str(t)[1:-1], (s[0], s[1] + 1, s[2], s[3] - 1)))
        return A.Grid(tuple(rows), self.join(c[0], c[-1]))


_BUILD = _Build()


# ------------------------------------------------------------------------- syntax errors in words

_WORDS = {
    "NAME": "a name",
    "INT": "an integer",
    "FLOAT": "a number",
    "STRING": 'a quoted row like "..#.."',
    "CHAR": "a symbol in single quotes like '#'",
    "SEMI": "`;`",
    "$END": "the end of the file",
    "CMPOP": "a comparison (`==`, `!=`, `<`, `<=`, `>`, `>=`)",
    "PRIME": "`'`",
}
_EXPR_START = {
    "NAME",
    "INT",
    "LPAR",
    "BANG",
    "MINUS",
    "TRUE",
    "FALSE",
    "NEXT",
    "ALWAYS",
    "EVENTUALLY",
    "INITIALLY",
    "FORALL",
    "EXISTS",
    "IF",
}
_ITEM_START = {
    "SPEC",
    "IMPORT",
    "CONST",
    "DEFINE",
    "ENV",
    "SYS",
    "ASSUME",
    "GUARANTEE",
    "MAP",
    "REGIONS",
    "OBSTACLE",
    "SENSOR",
    "TASK",
    "ROBOT",
    "LOCOMOTION",
}


@lru_cache(maxsize=1)
def _terminal_text() -> dict:
    out = {}
    for t in _lark().terminals:
        if t.pattern.type == "str":
            out[t.name] = t.pattern.value
    return out


def _word(name: str) -> str:
    if name in _WORDS:
        return _WORDS[name]
    lit = _terminal_text().get(name)
    if lit is not None:
        return f"`{lit}`"
    return name.lower().replace("_", " ")  # never an internal __ANON name: all are str patterns


def expected_words(expected) -> list[str]:
    exp = set(expected)
    words: list[str] = []
    if exp == {"NAME", "OBSTACLE"}:
        return ["a legend attribute such as `free`, `obstacle`, `goal A` or `height 0.1`"]
    if {"NAME", "INT", "FLOAT", "LSQB"} <= exp:
        words.append(
            "a value (a number, a name, a cell `(row, col)`, a range `lo..hi` or a list `[...]`)"
        )
        exp -= {"NAME", "INT", "FLOAT", "LSQB", "LPAR", "MINUS", "CHAR", "STRING"}
    elif {"NAME", "INT", "LPAR"} <= exp:
        words.append("an expression" if "BANG" in exp else "a number or name")
        exp -= _EXPR_START
    if {"INT", "FLOAT"} <= exp:
        words.append("a number")
        exp -= {"INT", "FLOAT"}
    ops = {n for n in exp if _terminal_text().get(n) in ("&&", "||", "->", "<->", "*", "+", "-")}
    ops |= exp & {"CMPOP", "PRIME", "PLUS", "MINUS", "STAR"}
    if len(ops) >= 3:
        words.append("an operator")
        exp -= ops
    if len(exp & _ITEM_START) >= 4:
        words.append(
            "a declaration, clause or block (`env`, `sys`, `const`, `define`, `import`, "
            "`assume`, `guarantee`, `map`, ...)"
        )
        exp -= _ITEM_START
    rest = sorted(exp, key=lambda n: (n not in ("SEMI", "RBRACE", "RPAR"), _word(n)))
    words.extend(_word(n) for n in rest)
    return words


def _join_words(words: list[str]) -> str:
    if not words:
        return "nothing"
    if len(words) == 1:
        return words[0]
    if len(words) > 6:
        words = words[:6] + ["..."]
        return ", ".join(words)
    return ", ".join(words[:-1]) + " or " + words[-1]


def _describe(tok) -> str:
    if tok.type == "$END":
        return "the end of the file"
    v = str(tok)
    if tok.type == "NAME":
        return f"the name `{v}`"
    if tok.type in ("INT", "FLOAT"):
        return f"the number `{v}`"
    if tok.type == "STRING":
        return f"the string {v}"
    if tok.type == "CHAR":
        return f"the symbol {v}"
    if v.isalpha():
        return f"the keyword `{v}`"
    return f"`{v}`"


_SIG = re.compile(r"//[^\n]*|/\*.*?(?:\*/|\Z)|\"[^\"\n]*\"|'[^'\n]'|\S", re.S)


_KEYWORDS = (
    "spec",
    "import",
    "const",
    "define",
    "env",
    "sys",
    "assume",
    "guarantee",
    "always",
    "eventually",
    "initially",
    "forall",
    "exists",
    "next",
    "bool",
    "int",
    "map",
    "regions",
    "obstacle",
    "sensor",
    "task",
    "robot",
    "locomotion",
    "legend",
    "grid",
)


def _keyword_hint(chunk: str, rel: int, tok) -> str:
    """ "did you mean `guarantee`?" for a misspelled keyword: the unexpected name itself, or the
    name just before it (`guarantee alway x;` fails at `x`)."""
    import difflib

    cands = []
    if tok.type == "NAME":
        cands.append(str(tok))
    m = re.search(r"([A-Za-z_]\w*)\s*$", chunk[:rel])
    if m:
        cands.append(m.group(1))
    for w in cands:
        if w in _KEYWORDS:
            continue
        near = difflib.get_close_matches(w, _KEYWORDS, n=1, cutoff=0.75)
        if near:
            return f"did you mean `{near[0]}` (instead of `{w}`)?"
    return ""


_CHAR_HINTS = {
    "&": "`and` is written `&&`",
    "|": "`or` is written `||`",
    "~": "`not` is written `!`",
    "[]": "write `always` for `[]`",
    "<>": "write `eventually` for `<>`",
    "^": "exclusive or is written `!(a <-> b)` (or `a != b` on Booleans)",
    "/": "there is no division; multiply by constants only, or use a comment `//`",
    "%": "there is no modulo operator",
    "#": "comments start with `//` (legend symbols are quoted: '#')",
    ".": "ranges are written `lo..hi`",
    "$": "`$` is SLUGS syntax; write formulas in infix (`a && b`)",
    '"': "a string must end on the same line",
}


def _prev_token_end(text: str, pos: int) -> int | None:
    end = None
    for m in _SIG.finditer(text, 0, pos):
        if not m.group().startswith(("//", "/*")):
            end = m.end()
    return end


def _pos_to_linecol(text: str, pos: int) -> tuple[int, int]:
    line = text.count("\n", 0, pos) + 1
    col = pos - (text.rfind("\n", 0, pos) + 1) + 1
    return line, col


def parse_text(text: str, path: str) -> tuple[A.SourceFile, list[Diagnostic]]:
    """Parse a whole file. Returns the AST (items that parsed) and the syntax diagnostics.

    A clean file is parsed by one lark call over the whole text (the common case, and the fast
    one: no per-item parser start-up). Only when that fails is the file split into items and
    each parsed on its own, so that every syntax error is reported (module docstring).
    """
    from lark.exceptions import UnexpectedInput

    src = A.SourceFile(path, text)
    lk = _lark()
    _BUILD.l0, _BUILD.c0 = 1, 1
    try:
        src.items.extend(lk.parse(text))
        return src, _run_on_settings(src.items, path)
    except (UnexpectedInput, RecursionError):
        pass
    diags: list[Diagnostic] = []
    unclosed = unclosed_braces(text)
    if unclosed:
        # blame each brace, then parse the text as if its `}` were there (the items after the
        # block are then parsed as items, not as the block's settings)
        for brace, insert in unclosed:
            diags.append(_unclosed_diagnostic(text, brace, insert, path))
        for _brace, insert in sorted(unclosed, key=lambda u: -u[1]):
            text = text[:insert] + "}" + text[insert:]
        _BUILD.l0, _BUILD.c0 = 1, 1
        try:
            src.items.extend(lk.parse(text))
            return src, diags + _run_on_settings(src.items, path)
        except (UnexpectedInput, RecursionError):
            pass
    line = 1
    last = 0
    for start, end in split_items(text):
        line += text.count("\n", last, start)
        last = start
        col = start - (text.rfind("\n", 0, start) + 1) + 1
        _BUILD.l0, _BUILD.c0 = line, col
        chunk = text[start:end]
        try:
            items = lk.parse(chunk)
        except UnexpectedInput as e:
            items, ds = _recover_item(lk, text, start, chunk, e, path)
            src.items.extend(items)
            diags.extend(ds)
            continue
        except RecursionError:
            l, c = _pos_to_linecol(text, start)
            diags.append(
                Diagnostic(
                    "E1106",
                    "this item is nested too deeply to parse",
                    Span(path, l, c, l, c + 1),
                    help="split the formula with definitions (`define part := ...;`)",
                )
            )
            continue
        src.items.extend(items)
    diags.extend(_run_on_settings(src.items, path))
    diags.sort(key=lambda d: (d.span.line, d.span.col) if d.span is not None else (0, 0))
    return src, diags


def _run_on_settings(items: list, path: str) -> list[Diagnostic]:
    """Split block settings and legend entries that run on over a missing `;` (E1105), in
    place.

    A setting is ``key value...;``, so ``b_safety 0.52`` followed on the next line by
    ``fine_cells 26;`` parses as one setting with three values; a legend entry is ``'c' attr
    value...;``, so ``'A' goal A`` followed by ``'B' goal B;`` is one entry. A name (in a
    setting) or a symbol (in a legend) that starts a new line among the values, not after a
    comma, is read as the start of the next one."""
    out: list[Diagnostic] = []

    def missing(end: tuple, what: str):
        l, c = end[2], end[3] - 1
        out.append(
            Diagnostic(
                "E1105",
                f"missing `;` at the end of the {what}",
                Span(path, l, c, l, c + 1),
                help=f"every {what} in a block ends with `;` (a new line does not end it)",
            )
        )

    for it in items:
        if not isinstance(it, A.Block):
            continue
        settings: list[A.Setting] = []
        for st in it.settings:
            heads = (st.key_sp,) + (None,) * (len(st.groups) - 1)
            while (cut := _run_on(st.groups, "name", heads)) is not None:
                g, k, before = cut
                key = st.groups[g][k]
                tail = st.groups[g][k + 1 :]
                head = st.groups[:g] + ((st.groups[g][:k],) if k else ())
                settings.append(A.Setting(st.key, st.key_sp, head, st.sp[:2] + before[2:]))
                missing(before, "setting")
                rest = ((tail,) if tail else ()) + st.groups[g + 1 :]
                st = A.Setting(key.v, key.sp, rest, key.sp[:2] + st.sp[2:])
                heads = (st.key_sp,) + (None,) * (len(st.groups) - 1)
            settings.append(st)
        it.settings[:] = settings
        for legend in it.legends:
            entries: list[A.LegendEntry] = []
            for en in legend:
                while (
                    cut := _run_on(
                        tuple(a.values for a in en.attrs),
                        "char",
                        tuple(a.name_sp for a in en.attrs),
                    )
                ) is not None:
                    g, k, before = cut
                    a = en.attrs[g]
                    sym, tail = a.values[k], a.values[k + 1 :]
                    cut_attr = A.LegendAttr(a.name, a.name_sp, a.values[:k], a.sp[:2] + before[2:])
                    entries.append(
                        A.LegendEntry(
                            en.char, en.char_sp, en.attrs[:g] + (cut_attr,), en.sp[:2] + before[2:]
                        )
                    )
                    missing(before, "legend entry")
                    attrs = en.attrs[g + 1 :]
                    if tail and tail[0].kind == "name":
                        t0 = tail[0]
                        attrs = (A.LegendAttr(t0.v, t0.sp, tail[1:], t0.sp[:2] + a.sp[2:]),) + attrs
                    en = A.LegendEntry(sym.v, sym.sp, attrs, sym.sp[:2] + en.sp[2:])
                entries.append(en)
            legend[:] = entries
    return out


def _run_on(groups: tuple, kind: str, heads: tuple) -> tuple[int, int, tuple] | None:
    """(group, index, span of what comes before it) of the first value of ``kind`` that starts
    a new line after the value before it in its group (a group's first value: after the
    group's head ``heads[g]``, a span, or None when the group follows a comma)."""
    for g, group in enumerate(groups):
        for k, v in enumerate(group):
            prev = group[k - 1].sp if k else heads[g]
            if prev is not None and v.kind == kind and v.sp[0] > prev[2]:
                return g, k, prev
    return None


def _recover_item(lk, text, base, chunk, e, path) -> tuple[list, list[Diagnostic]]:
    """Items and diagnostics of an item that failed to parse with ``e``.

    A missing `;` (E1105) is parsed again with the `;` in place, so that what the item declares
    is declared (no false "undeclared name" later) and what follows it is still read. A syntax
    error on a later line of the item than its first is tried the same way with a `;` at the end
    of the line before: if that parses, the `;` was what was missing (``cell_size 1.0`` before
    ``legend {``, where `legend` could be one more value)."""
    from lark.exceptions import UnexpectedToken

    d = _syntax_diagnostic(e, text, base, chunk, path)
    if d.code == "E1105":
        at = _linecol_to_pos(text, d.span.line, d.span.col) + 1 - base
        items, rest = _parse_with_semicolon(lk, text, base, chunk, at, path)
        return (items or []), [d, *rest]
    if d.code == "E1101" and isinstance(e, UnexpectedToken) and e.token.type != "$END":
        line = _line_start(chunk, e.token.start_pos)
        first = re.search(r"\S", chunk[line:])
        at = _prev_token_end(chunk, line + first.start()) if first else None
        if at is not None and "\n" in chunk[at : line + 1]:
            items, rest = _parse_with_semicolon(lk, text, base, chunk, at, path)
            if items is not None and not rest:
                l, c = _pos_to_linecol(text, base + at - 1)
                return items, [
                    Diagnostic(
                        "E1105",
                        "missing `;` at the end of the statement",
                        Span(path, l, c, l, c + 1),
                        help="every declaration, clause and setting ends with `;` (a new line "
                        "does not end it)",
                    )
                ]
    return [], [d]


def _parse_with_semicolon(lk, text, base, chunk, at, path) -> tuple[list | None, list]:
    """The items of ``chunk`` with a `;` inserted at offset ``at``, or None and the first
    syntax error after it (none when that error says nothing new)."""
    from lark.exceptions import UnexpectedInput

    fixed = chunk[:at] + ";" + chunk[at:]
    try:
        return lk.parse(fixed), []
    except UnexpectedInput as e:
        d2 = _syntax_diagnostic(e, text[: base + at] + ";" + text[base + at :], base, fixed, path)
        l, c = _pos_to_linecol(text, base + at)
        if d2.code == "E1105" or (d2.span.line, d2.span.col) <= (l, c + 1):
            return None, []
        return None, [d2]
    except RecursionError:
        return None, []


def _linecol_to_pos(text: str, line: int, col: int) -> int:
    pos = 0
    for _ in range(line - 1):
        pos = text.index("\n", pos) + 1
    return pos + col - 1


def _line_start(text: str, pos: int) -> int:
    return text.rfind("\n", 0, pos) + 1


def _indent(text: str, pos: int) -> str:
    """The leading white space of the line holding ``pos``."""
    s = _line_start(text, pos)
    m = re.match(r"[ \t]*", text[s:])
    return m.group() if m else ""


def unclosed_braces(text: str) -> list[tuple[int, int]]:
    """``[(offset of an unclosed `{`, offset where its `}` belongs)]``, judged by indentation
    (the offside rule, as rustc and Swift guess), and only when the file has more `{` than `}`.

    A `{` that ends its line and whose next line is indented deeper opens an indented block; the
    block ends at the first later line indented no deeper than the `{`'s own line. If that line
    holds the `}` the braces pair up with, at the `{`'s indentation (or the pair closes sooner),
    the block is closed; otherwise the `{` is unclosed and its `}` belongs after the last token
    before that line. Blocks written on one line, or without indentation, get no guess. The
    innermost guess is taken first and the rest judged again with its `}` in place (the `}`
    it took from an outer block is then that block's again)."""
    out: list[tuple[int, int]] = []
    while True:
        found = _unclosed_once(text)
        if not found:
            return sorted(out)
        p, at = max(found, key=lambda f: (len(_indent(text, f[0])), f[0]))
        text = text[:at] + "}" + text[at:]
        shift = sum(1 for _, a in out if a < p)  # earlier insertions, to offsets in the input
        out.append((p - shift, at - shift))


def _unclosed_once(text: str) -> list[tuple[int, int]]:
    braces = [m.start() for m in _SCAN.finditer(text) if m.group() in ("{", "}")]
    opens = [p for p in braces if text[p] == "{"]
    if 2 * len(opens) <= len(braces):
        return []
    match: dict[int, int] = {}  # `{` -> the `}` a plain stack pairs it with
    stack: list[int] = []
    for p in braces:
        if text[p] == "{":
            stack.append(p)
        elif stack:
            match[stack.pop()] = p
    out = []
    for p in opens:
        end = _offside_line(text, p)
        if end is None:
            continue
        closer = match.get(p)
        if closer is not None and (
            closer < end
            or (_line_start(text, closer) == end and _indent(text, closer) == _indent(text, p))
        ):
            continue
        out.append((p, _prev_token_end(text, end) or p + 1))
    return out


def _offside_line(text: str, brace: int) -> int | None:
    """The start of the first line after the `{` at ``brace`` indented no deeper than the
    `{`'s own line; None when the `{` does not end its line, the next line is not indented
    deeper, or the block runs to the end of the file."""
    eol = text.find("\n", brace)
    eol = len(text) if eol == -1 else eol
    if _prev_token_end(text, eol) != brace + 1:
        return None  # something follows the `{` on its line
    width = len(_indent(text, brace))
    first = True
    for m in re.finditer(r"^([ \t]*)(\S)", text[eol:], re.M):
        if text.startswith("//", eol + m.start(2)):
            continue
        w = len(m.group(1))
        if first and w <= width:
            return None
        first = False
        if w <= width:
            return eol + m.start()
    return None


def _unclosed_diagnostic(text: str, brace: int, insert: int, path: str) -> Diagnostic:
    m = re.search(r"([A-Za-z_]\w*)\s*(?:[A-Za-z_]\w*\s*)?$", text[_line_start(text, brace) : brace])
    what = f"the `{m.group(1)}` block" if m else "this block"
    l, c = _pos_to_linecol(text, brace)
    last = text.count("\n", 0, insert) + 1
    return Diagnostic(
        "E1103",
        f"unclosed `{{`: {what} is not closed",
        Span(path, l, c, l, c + 1),
        help=f"add `}}` after line {last}, where the block ends by its indentation; every "
        "`{` needs a `}`",
    )


def _abs_span(text: str, base: int, rel: int, width: int, path: str) -> Span:
    pos = base + rel
    l, c = _pos_to_linecol(text, pos)
    return Span(path, l, c, l, c + max(1, width))


def _syntax_diagnostic(e, text: str, base: int, chunk: str, path: str) -> Diagnostic:
    from lark.exceptions import UnexpectedCharacters, UnexpectedToken

    first_word = re.match(r"\s*(?://[^\n]*\s*|/\*.*?\*/\s*)*([A-Za-z_]\w*)?", chunk, re.S)
    head = first_word.group(1) if first_word else None
    if isinstance(e, UnexpectedCharacters):
        rel = e.pos_in_stream
        ch = chunk[rel] if rel < len(chunk) else ""
        if ch == '"':
            return Diagnostic(
                "E1104",
                "unterminated string: a quoted row must end on the same line",
                _abs_span(text, base, rel, len(chunk[rel:].split("\n")[0]), path),
                help='close the string with `"` before the end of the line',
            )
        if chunk.startswith("/*", rel):
            return Diagnostic(
                "E1104",
                "unterminated comment: `/*` without a closing `*/`",
                _abs_span(text, base, rel, 2, path),
                help="close the comment with `*/`, or use `//` for a line comment",
            )
        if ch == "'":
            return Diagnostic(
                "E1102",
                "a legend symbol is exactly one character in single quotes, like '#'",
                _abs_span(text, base, rel, 1, path),
                help="write the symbol as 'X' (one character); outside legends `'` marks the next "
                "value of a variable, as in `pos'`",
            )
        shown = f"'{ch}'" if ch == "`" else f"`{ch}`"
        two = chunk[rel : rel + 2]
        hint = _CHAR_HINTS.get(two) or _CHAR_HINTS.get(ch)
        return Diagnostic(
            "E1102",
            f"unexpected character {shown}",
            _abs_span(text, base, rel, 1, path),
            help=hint
            or "this character is not part of the .spec language here; see "
            "`specc explain E1102` for the operators and symbols it has",
        )
    assert isinstance(e, UnexpectedToken)
    tok = e.token
    expected = set(e.expected or ())
    ip = getattr(e, "interactive_parser", None)
    if ip is not None:
        try:
            expected = set(ip.accepts()) or expected
        except Exception:  # noqa: BLE001 - best effort: fall back to lark's expected set
            pass
    words = expected_words(expected)
    if tok.type == "$END":
        rel = len(chunk.rstrip())
        if "SEMI" in expected:
            pend = _prev_token_end(chunk, len(chunk))
            if pend is not None:
                return Diagnostic(
                    "E1105",
                    "missing `;` at the end of the statement",
                    _abs_span(text, base, pend - 1, 1, path),
                    help="every declaration and clause ends with `;` (a new line "
                    "does not end a statement)",
                )
        if "RBRACE" in expected and head in BLOCK_KWS:
            m = re.search(r"\b" + head + r"\b", chunk)
            hs = m.start() if m else 0
            return Diagnostic(
                "E1103",
                f"the `{head}` block is not closed: expected `}}`",
                _abs_span(text, base, hs, len(head), path),
                help="add `}` at the end of the block; every `{` needs a `}`",
            )
        return Diagnostic(
            "E1103",
            f"unexpected end of file: expected {_join_words(words)}",
            _abs_span(text, base, max(rel - 1, 0), 1, path),
            help="the last item is incomplete; every declaration and clause ends with `;`",
        )
    rel = tok.start_pos
    if "SEMI" in expected:
        pend = _prev_token_end(chunk, rel)
        if pend is not None and "\n" in chunk[pend:rel]:
            return Diagnostic(
                "E1105",
                "missing `;` at the end of the statement",
                _abs_span(text, base, pend - 1, 1, path),
                help="every declaration and clause ends with `;` (a new line does "
                "not end a statement)",
            )
    found = _describe(tok)
    help_ = "see the syntax reference (specc/lang/REFERENCE.md) for the form of each item"
    if tok.type in ("NAME",) and str(tok) in ("and", "or", "not", "implies"):
        help_ = "write `&&` for and, `||` for or, `!` for not and `->` for implies"
    elif tok.type == "NAME" and str(tok) in ("G", "F", "X", "U", "W", "GF", "FG"):
        help_ = (
            "LTL operators are words here: `always` (G), `always eventually` (G F), "
            "`next(...)` or `x'` (X); `U` and `W` are outside GR(1)"
        )
    elif str(tok) in ("[", "<") and chunk[rel : rel + 2] in ("[]", "<>"):
        help_ = "write `always` for `[]` and `eventually` for `<>`"
    elif chunk[rel : rel + 2] == "=>" or (str(tok).startswith(">") and chunk[rel - 1 : rel] == "="):
        help_ = "implication is `->` (and equivalence `<->`)"
    elif tok.type == "CMPOP" and str(tok) == "=" and "EQUAL" not in expected:
        help_ = "`=` compares values here; check the operators around it"
    elif words == ["an expression"]:
        help_ = "an operand is missing here"
    hint = _keyword_hint(chunk, rel, tok)
    if hint:
        help_ = hint
    return Diagnostic(
        "E1101",
        f"syntax error: expected {_join_words(words)}, found {found}",
        _abs_span(text, base, rel, max(1, len(str(tok))), path),
        help=help_,
    )
