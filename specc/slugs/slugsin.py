"""Reader for SLUGS' internal format ``.slugsin`` (SLUGS' ``.txt`` examples are the same format).

Format (as SLUGS' own parser, ``GR1Context::init`` / ``parseBooleanFormulaRecurse``, reads it):
sections ``[INPUT] [OUTPUT] [ENV_INIT] [SYS_INIT] [ENV_TRANS] [SYS_TRANS] [ENV_LIVENESS]
[SYS_LIVENESS]``; one variable name per line in the first two; one formula per line in the others,
in prefix notation over ``! & | ^ 1 0``, variables and their primed copies ``x'``. Lines of a
section are conjoined (a ``Clause`` each); each liveness line is one goal. ``$ N f1 .. fN`` is a
memory buffer: it stores ``f1 .. fN`` and stands for ``fN``; inside it ``? i`` recalls ``f(i+1)``
(the innermost buffer's). Recalled formulas are shared node objects, so the IR is a DAG of the
same size as the file. Lines starting with ``#`` are comments (specc also accepts a trailing
``# ...`` after a complete formula, which SLUGS rejects).

Each bit-level variable becomes a Boolean ``Variable``; names such as ``x@0.0.3`` produced by
SLUGS' structured compiler are kept as they are (bits, not integers).

Parsing is iterative (an explicit stack), so a line with 100,000 nested operators is fine.
"""

from __future__ import annotations

import re
from pathlib import Path

from specc.ir import FALSE, TRUE, And, Clause, Game, Not, Or, Var, Variable, Xor
from specc.ir.types import BoolType, Owner
from specc.slugs._common import (
    SECTION_OF_HEADER,
    UNSUPPORTED_HEADERS,
    error,
    read_text,
    span,
)
from specc.slugs.prefix_fast import Interner, parse_tokens

_TOKEN = re.compile(r"\S+")
_RESERVED = {"!", "&", "|", "^", "$", "?", "0", "1"}

# Which (owner, primed) pairs each section may mention (SLUGS' allowedTypes).
ALLOWED = {
    "env_init": {(Owner.ENV, False)},
    "sys_init": {(Owner.ENV, False), (Owner.SYS, False)},
    "env_safety": {(Owner.ENV, False), (Owner.SYS, False), (Owner.ENV, True)},
    "sys_safety": {(Owner.ENV, False), (Owner.SYS, False), (Owner.ENV, True), (Owner.SYS, True)},
    "env_liveness": {(Owner.ENV, False), (Owner.SYS, False), (Owner.ENV, True), (Owner.SYS, True)},
    "sys_liveness": {(Owner.ENV, False), (Owner.SYS, False), (Owner.ENV, True), (Owner.SYS, True)},
}
SECTION_WORDS = {
    "env_init": "ENV_INIT",
    "sys_init": "SYS_INIT",
    "env_safety": "ENV_TRANS",
    "sys_safety": "SYS_TRANS",
    "env_liveness": "ENV_LIVENESS",
    "sys_liveness": "SYS_LIVENESS",
}


def tokens_of(line: str):
    """(text, col) pairs of a line, 1-based columns, stopping at a ``#`` that starts a token."""
    out = []
    for m in _TOKEN.finditer(line):
        t = m.group(0)
        if t.startswith("#"):
            break
        out.append((t, m.start() + 1))
    return out


def scan_sections(text: str, path: str, extra_headers=()):
    """Yield ``(section, lineno, line)`` for every non-empty, non-comment line; ``section`` is an
    IR section name or "input"/"output". Raises E0104/E0105."""
    section = None
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.rstrip()
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        if stripped.startswith("["):
            head = stripped.split("#", 1)[0].strip()
            col = len(line) - len(line.lstrip()) + 1
            if head in SECTION_OF_HEADER:
                section = SECTION_OF_HEADER[head]
                continue
            sp = span(path, lineno, col, col + len(head))
            if head in UNSUPPORTED_HEADERS:
                raise error(
                    "E0104",
                    f"unsupported section {head}: {UNSUPPORTED_HEADERS[head]}",
                    sp,
                    "specc solves plain GR(1) games; remove the section or use SLUGS "
                    "with the option it needs",
                )
            raise error("E0104", f"unknown section header {head}", sp)
        if section is None:
            col = len(line) - len(line.lstrip()) + 1
            raise error(
                "E0105",
                "this line is outside of any section",
                span(path, lineno, col, len(line) + 1),
                "start the file with a section header such as [INPUT]",
            )
        yield section, lineno, line


def check_name(name: str, path: str, lineno: int, col: int) -> None:
    sp = span(path, lineno, col, col + len(name))
    if name in _RESERVED:
        raise error(
            "E0106", f"{name!r} is an operator of the format and cannot name a variable", sp
        )
    if "'" in name:
        raise error(
            "E0106",
            f"variable name {name!r} contains a prime (')",
            sp,
            "primes mark next-state copies, which SLUGS creates for every variable",
        )


class PrefixParser:
    """Parses one prefix-notation line into an IR expression (iteratively).

    ``lookup(name, primed, col)`` returns the IR node for a variable occurrence (raising a
    SpeccError for unknown or forbidden names)."""

    def __init__(self, path: str, lookup):
        self.path = path
        self.lookup = lookup

    def parse(self, toks, lineno: int):
        path = self.path
        # frames: ["op", kind, arity, args, col] or ["buf", n, elems, col]
        stack: list[list] = []
        result = None
        i = 0
        n = len(toks)
        while True:
            if i >= n:
                last_col = toks[-1][1] + len(toks[-1][0]) if toks else 1
                raise error(
                    "E0101",
                    "premature end of line: the formula is incomplete",
                    span(path, lineno, last_col, last_col + 1),
                    self._expect_help(stack),
                )
            t, col = toks[i]
            i += 1
            value = None
            if t in ("&", "|", "^"):
                stack.append(["op", t, 2, [], col])
            elif t == "!":
                stack.append(["op", t, 1, [], col])
            elif t == "1":
                value = TRUE
            elif t == "0":
                value = FALSE
            elif t == "$":
                if i >= n or not toks[i][0].isdigit():
                    raise error(
                        "E0107",
                        "expected the number of buffer elements after '$'",
                        span(path, lineno, col, col + 1),
                    )
                cnt = int(toks[i][0])
                if cnt < 1:
                    raise error(
                        "E0107",
                        "a buffer '$ N' needs at least one element",
                        span(path, lineno, toks[i][1], toks[i][1] + len(toks[i][0])),
                    )
                i += 1
                stack.append(["buf", cnt, [], col])
            elif t == "?":
                if i >= n or not toks[i][0].isdigit():
                    raise error(
                        "E0107",
                        "expected a buffer index after '?'",
                        span(path, lineno, col, col + 1),
                    )
                idx = int(toks[i][0])
                icol = toks[i][1]
                i += 1
                buf = None
                for fr in reversed(stack):
                    if fr[0] == "buf":
                        buf = fr
                        break
                if buf is None:
                    raise error(
                        "E0107",
                        f"'? {idx}' outside of any '$' buffer",
                        span(path, lineno, col, icol + len(toks[i - 1][0])),
                    )
                if idx >= len(buf[2]):
                    raise error(
                        "E0107",
                        f"'? {idx}' recalls a buffer element that is not stored yet "
                        f"({len(buf[2])} stored so far)",
                        span(path, lineno, col, icol + len(toks[i - 1][0])),
                    )
                value = buf[2][idx]
            else:
                primed = t.endswith("'")
                name = t[:-1] if primed else t
                value = self.lookup(name, primed, lineno, col, t)
            # reduce
            while value is not None:
                if not stack:
                    result = value
                    break
                fr = stack[-1]
                if fr[0] == "op":
                    fr[3].append(value)
                    if len(fr[3]) < fr[2]:
                        value = None
                        break
                    stack.pop()
                    kind, args = fr[1], fr[3]
                    if kind == "!":
                        value = Not(args[0])
                    elif kind == "&":
                        value = And((args[0], args[1]))
                    elif kind == "|":
                        value = Or((args[0], args[1]))
                    else:
                        value = Xor(args[0], args[1])
                else:
                    fr[2].append(value)
                    if len(fr[2]) < fr[1]:
                        value = None
                        break
                    stack.pop()
                    value = fr[2][-1]
            if result is not None:
                break
        if i < n:
            t, col = toks[i]
            raise error(
                "E0101",
                f"stray token {t!r} after a complete formula",
                span(path, lineno, col, toks[-1][1] + len(toks[-1][0])),
                "each line holds exactly one prefix formula; to conjoin two formulas "
                "write them on separate lines or as `& f g`",
            )
        return result

    @staticmethod
    def _expect_help(stack):
        if not stack:
            return "write a formula: a variable, 1, 0, or an operator followed by its operands"
        fr = stack[-1]
        if fr[0] == "op":
            need = fr[2] - len(fr[3])
            return f"the operator {fr[1]!r} needs {need} more operand{'s' if need > 1 else ''}"
        need = fr[1] - len(fr[2])
        return f"the buffer '$ {fr[1]}' needs {need} more element{'s' if need > 1 else ''}"


def parse_slugsin(
    text: str, path: str = "<string>", name: str | None = None, fast: bool = True
) -> Game:
    """Parse the text of a ``.slugsin`` file into a Game (SpeccError on malformed input).
    ``fast=False`` parses every line with the full parser (the fast path's test oracle)."""
    decls: list[tuple[str, Owner, int, int]] = []
    formula_lines: list[tuple[str, int, str]] = []
    for section, lineno, line in scan_sections(text, path):
        if section in ("input", "output"):
            toks = tokens_of(line)
            if not toks:
                continue
            if len(toks) > 1:
                t, col = toks[1]
                raise error(
                    "E0106",
                    "a variable name cannot contain spaces",
                    span(path, lineno, toks[0][1], col + len(t)),
                    "declare one variable per line",
                )
            vname, col = toks[0]
            check_name(vname, path, lineno, col)
            decls.append((vname, Owner.ENV if section == "input" else Owner.SYS, lineno, col))
        else:
            formula_lines.append((section, lineno, line))

    variables = []
    owners: dict[str, Owner] = {}
    for vname, owner, lineno, col in decls:
        sp = span(path, lineno, col, col + len(vname))
        if vname in owners:
            raise error("E0106", f"variable {vname!r} is declared twice", sp)
        owners[vname] = owner
        variables.append(Variable(vname, BoolType(), owner, sp))

    var_nodes: dict[tuple[str, bool], Var] = {}
    current = {"section": None}

    def node_of(vname, primed):
        key = (vname, primed)
        node = var_nodes.get(key)
        if node is None:
            node = var_nodes[key] = Var(vname, primed)
        return node

    def lookup(vname, primed, lineno, col, text_):
        owner = owners.get(vname)
        if owner is None:
            raise error(
                "E0102",
                f"unknown variable {vname!r}",
                span(path, lineno, col, col + len(text_)),
                "declare it under [INPUT] or [OUTPUT] (prefix formulas use only "
                "! & | ^ $ ? 1 0 and variable names)",
            )
        sec = current["section"]
        if (owner, primed) not in ALLOWED[sec]:
            kind = ("next " if primed else "current ") + (
                "input" if owner is Owner.ENV else "output"
            )
            raise error(
                "E0103",
                f"{SECTION_WORDS[sec]} may not mention the {kind} {text_!r}",
                span(path, lineno, col, col + len(text_)),
            )
        return node_of(vname, primed)

    # the fast path (specc.slugs.prefix_fast) gets, per section, the tokens it may mention;
    # a line it declines goes to the full parser, which reports what is wrong with it
    leaves_of = {}
    for sec, allowed in ALLOWED.items():
        lv = {"1": TRUE, "0": FALSE}
        for vname, owner in owners.items():
            for primed in (False, True):
                if (owner, primed) in allowed:
                    lv[vname + "'" if primed else vname] = node_of(vname, primed)
        leaves_of[sec] = lv
    intern = Interner()
    parser = PrefixParser(path, lookup)
    clauses: dict[str, list[Clause]] = {k: [] for k in ALLOWED}
    for section, lineno, line in formula_lines:
        expr = None
        if fast and "#" not in line:
            toks = line.split()
            if not toks:
                continue
            expr = parse_tokens(toks, leaves_of[section], intern)
            start, end = len(line) - len(line.lstrip()) + 1, len(line) + 1
        if expr is None:
            toks = tokens_of(line)
            if not toks:
                continue
            current["section"] = section
            expr = parser.parse(toks, lineno)
            start, end = toks[0][1], toks[-1][1] + len(toks[-1][0])
        clauses[section].append(
            Clause(expr, span(path, lineno, start, end), f"{SECTION_WORDS[section]} line {lineno}")
        )
    return Game(
        name=name or Path(path).stem,
        variables=tuple(variables),
        meta={"source": path, "format": "slugsin"},
        **{k: tuple(v) for k, v in clauses.items()},
    )


def read_slugsin(path) -> Game:
    """Read a ``.slugsin`` (or SLUGS ``.txt``) file; SpeccError with file:line:col on bad input."""
    path = str(path)
    return parse_slugsin(read_text(path), path)
