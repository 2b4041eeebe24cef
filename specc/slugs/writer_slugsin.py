"""Writer for SLUGS' internal format (``.slugsin``), with its own simple bit-level encoding.

Encoding (the one SLUGS' structured compiler uses, so SLUGS' tools read the result naturally):
a Boolean ``b`` is the bit ``b``; an integer ``x: lo..hi`` (an enum: its index ``0..n-1``) is
offset binary, ``x - lo`` in ``nb`` bits (least significant first) named ``x@0.lo.hi``,
``x@1``, ..., ``x@(nb-1)``; a one-value range has no bits. A range that is not a power of two
gets its domain constraint on the owner's side: ``x <= hi`` in ENV_INIT/ENV_TRANS (for ``x'``)
for an input, in SYS_INIT/SYS_TRANS for an output, as SLUGS' compiler does.

Integer expressions are bit-blasted exactly: every value is a two's-complement vector whose width
covers its (interval-analysed) range, so ``+``, ``-``, ``*`` by a constant and comparisons never
wrap. Gates are hash-consed and constant-folded; per line, every gate used more than once becomes
an element of one ``$ N`` buffer and is recalled with ``? i``, so the output is linear in the size
of the IR DAG. Everything is iterative.
"""

from __future__ import annotations

from specc.ir import (
    SECTIONS,
    And,
    Arith,
    Cmp,
    Const,
    Iff,
    Implies,
    Ite,
    Not,
    Or,
    Var,
    Xor,
)
from specc.ir.types import BoolType, EnumType, IntType, Owner
from specc.slugs._common import HEADER_OF_SECTION, error

_BAD_CHARS = set(" \t\r\n#[]'$?")


def _int_range(t):
    if isinstance(t, IntType):
        return t.lo, t.hi
    if isinstance(t, EnumType):
        return 0, len(t.values) - 1
    return 0, 1


def _nbits(lo, hi):
    nb = 0
    while (1 << nb) <= hi - lo:
        nb += 1
    return nb


def slugs_bit_names(var) -> list[str]:
    """The bit-level names of ``var`` in ``.slugsin`` (least significant bit first)."""
    if isinstance(var.type, BoolType):
        return [var.name]
    lo, hi = _int_range(var.type)
    return [f"{var.name}@{i}" + (f".{lo}.{hi}" if i == 0 else "") for i in range(_nbits(lo, hi))]


def encode_value(var, value: int) -> list[int]:
    """The bits (0/1, LSB first) of ``value`` of ``var`` in the encoding above."""
    if isinstance(var.type, BoolType):
        return [int(bool(value))]
    lo, hi = _int_range(var.type)
    off = value - lo
    return [(off >> i) & 1 for i in range(_nbits(lo, hi))]


def _width(lo, hi):
    w = 1
    while not (-(1 << (w - 1)) <= lo and hi <= (1 << (w - 1)) - 1):
        w += 1
    return w


class _Circuit:
    """Hash-consed, constant-folded AND/OR/XOR/NOT gates over bit variables.
    A literal is True, False, or a gate id (int)."""

    def __init__(self):
        self.gates: list[tuple] = []
        self.table: dict[tuple, int] = {}

    def _mk(self, key):
        g = self.table.get(key)
        if g is None:
            g = self.table[key] = len(self.gates)
            self.gates.append(key)
        return g

    def var(self, name):
        return self._mk(("v", name))

    def neg(self, a):
        if a is True:
            return False
        if a is False:
            return True
        g = self.gates[a]
        if g[0] == "!":
            return g[1]
        return self._mk(("!", a))

    def and_(self, a, b):
        if a is False or b is False:
            return False
        if a is True:
            return b
        if b is True:
            return a
        if a == b:
            return a
        if a > b:
            a, b = b, a
        return self._mk(("&", a, b))

    def or_(self, a, b):
        if a is True or b is True:
            return True
        if a is False:
            return b
        if b is False:
            return a
        if a == b:
            return a
        if a > b:
            a, b = b, a
        return self._mk(("|", a, b))

    def xor(self, a, b):
        if a is False:
            return b
        if b is False:
            return a
        if a is True:
            return self.neg(b)
        if b is True:
            return self.neg(a)
        if a == b:
            return False
        if a > b:
            a, b = b, a
        return self._mk(("^", a, b))

    def mux(self, c, a, b):
        if c is True:
            return a
        if c is False:
            return b
        if type(a) is type(b) and a == b:  # (gate id 0 == False in Python: compare types)
            return a
        return self.or_(self.and_(c, a), self.and_(self.neg(c), b))

    # -- integer vectors: (bits LSB first, two's complement, lo, hi) ---------------------------
    def const_vec(self, k):
        w = _width(k, k)
        return ([bool((k >> i) & 1) for i in range(w)], k, k)

    @staticmethod
    def ext(vec, w):
        bits = vec[0]
        return bits + [bits[-1]] * (w - len(bits)) if len(bits) < w else bits[:w]

    def add(self, a, b, negate_b=False):
        if negate_b:
            lo, hi = a[1] - b[2], a[2] - b[1]
        else:
            lo, hi = a[1] + b[1], a[2] + b[2]
        w = _width(lo, hi)
        x = self.ext(a, w)
        y = self.ext(b, w)
        if negate_b:
            y = [self.neg(t) for t in y]
        carry = bool(negate_b)
        out = []
        for i in range(w):
            s1 = self.xor(x[i], y[i])
            out.append(self.xor(s1, carry))
            carry = self.or_(self.and_(x[i], y[i]), self.and_(carry, s1))
        return (out, lo, hi)

    def mul_const(self, a, k):
        if k == 0:
            return self.const_vec(0)
        m = abs(k)
        acc = None
        shift = 0
        while m:
            if m & 1:
                shifted = ([False] * shift + a[0], a[1] << shift, a[2] << shift)
                acc = shifted if acc is None else self.add(acc, shifted)
            m >>= 1
            shift += 1
        if k < 0:
            acc = self.add(self.const_vec(0), acc, negate_b=True)
        return acc

    def less(self, a, b):
        """a < b (exact)."""
        if a[2] < b[1]:
            return True
        if a[1] >= b[2]:
            return False
        d = self.add(a, b, negate_b=True)
        return d[0][-1]

    def equal(self, a, b):
        if a[2] < b[1] or b[2] < a[1]:
            return False
        w = max(len(a[0]), len(b[0]))
        x, y = self.ext(a, w), self.ext(b, w)
        r = True
        for i in range(w):
            r = self.and_(r, self.neg(self.xor(x[i], y[i])))
        return r


class _Blaster:
    def __init__(self, game):
        self.c = _Circuit()
        self.types = {v.name: v.type for v in game.variables}
        self.names = {}
        for v in game.variables:
            self.names[v.name] = slugs_bit_names(v)

    def var_value(self, node):
        t = self.types.get(node.name)
        if t is None:
            raise error("E0120", f"unknown variable {node.name!r} in the game")
        p = "'" if node.primed else ""
        bits = [self.c.var(n + p) for n in self.names[node.name]]
        if isinstance(t, BoolType):
            return bits[0]
        lo, hi = _int_range(t)
        if not bits:
            return self.c.const_vec(lo)
        raw = (bits + [False], 0, (1 << len(bits)) - 1)
        if lo == 0:
            return raw
        return self.c.add(raw, self.c.const_vec(lo))

    def as_vec(self, v):
        if isinstance(v, tuple):
            return v
        return ([v, False], 0, 1)  # a truth value used as a number: 0/1

    def as_bit(self, v):
        if isinstance(v, tuple):  # a number used as a truth value: non-zero
            r = False
            for b in v[0]:
                r = self.c.or_(r, b)
            return r
        return v

    def blast(self, expr):
        c = self.c
        val = {}
        stack = [(expr, False)]
        while stack:
            node, done = stack.pop()
            if id(node) in val:
                continue
            if not done:
                stack.append((node, True))
                for ch in node.children():
                    if id(ch) not in val:
                        stack.append((ch, False))
                continue
            a = [val[id(ch)] for ch in node.children()]
            if isinstance(node, Const):
                if isinstance(node.value, bool):
                    r = node.value
                else:
                    r = c.const_vec(int(node.value))
            elif isinstance(node, Var):
                r = self.var_value(node)
            elif isinstance(node, Not):
                r = c.neg(self.as_bit(a[0]))
            elif isinstance(node, And):
                r = True
                for x in a:
                    r = c.and_(r, self.as_bit(x))
            elif isinstance(node, Or):
                r = False
                for x in a:
                    r = c.or_(r, self.as_bit(x))
            elif isinstance(node, Implies):
                r = c.or_(c.neg(self.as_bit(a[0])), self.as_bit(a[1]))
            elif isinstance(node, Iff):
                r = c.neg(c.xor(self.as_bit(a[0]), self.as_bit(a[1])))
            elif isinstance(node, Xor):
                r = c.xor(self.as_bit(a[0]), self.as_bit(a[1]))
            elif isinstance(node, Ite):
                cond = self.as_bit(a[0])
                if isinstance(a[1], tuple) or isinstance(a[2], tuple):
                    x, y = self.as_vec(a[1]), self.as_vec(a[2])
                    lo, hi = min(x[1], y[1]), max(x[2], y[2])
                    w = _width(lo, hi)
                    xb, yb = c.ext(x, w), c.ext(y, w)
                    r = ([c.mux(cond, p, q) for p, q in zip(xb, yb)], lo, hi)
                else:
                    r = c.mux(cond, a[1], a[2])
            elif isinstance(node, Cmp) and self._var_const(node) is not None:
                r = self._cmp_var_const(*self._var_const(node))
            elif isinstance(node, Cmp):
                x, y = self.as_vec(a[0]), self.as_vec(a[1])
                op = node.op
                if op == "==":
                    r = c.equal(x, y)
                elif op == "!=":
                    r = c.neg(c.equal(x, y))
                elif op == "<":
                    r = c.less(x, y)
                elif op == ">":
                    r = c.less(y, x)
                elif op == "<=":
                    r = c.neg(c.less(y, x))
                else:
                    r = c.neg(c.less(x, y))
            elif isinstance(node, Arith):
                x, y = self.as_vec(a[0]), self.as_vec(a[1])
                if node.op == "+":
                    r = c.add(x, y)
                elif node.op == "-":
                    r = c.add(x, y, negate_b=True)
                else:
                    if x[1] == x[2]:
                        r = c.mul_const(y, x[1])
                    elif y[1] == y[2]:
                        r = c.mul_const(x, y[1])
                    else:
                        raise error(
                            "E0120",
                            "multiplication of two non-constant integers "
                            "cannot be bit-blasted linearly",
                        )
            else:
                raise error("E0120", f"unknown IR node {type(node).__name__}")
            val[id(node)] = r
        return self.as_bit(val[id(expr)])

    _FLIP = {"==": "==", "!=": "!=", "<": ">", ">": "<", "<=": ">=", ">=": "<="}

    def _var_const(self, node):
        """(var node, op, constant) for an integer variable compared with a constant."""
        lhs, rhs, op = node.lhs, node.rhs, node.op
        if isinstance(rhs, Var) and isinstance(lhs, Const):
            lhs, rhs, op = rhs, lhs, self._FLIP[op]
        if isinstance(lhs, Var) and isinstance(rhs, Const) and not isinstance(rhs.value, bool):
            t = self.types.get(lhs.name)
            if t is not None and not isinstance(t, BoolType):
                return lhs, op, int(rhs.value)
        return None

    def _cmp_var_const(self, var, op, k):
        """Offset-binary bits compared with a constant directly (SLUGS' own limit encoding)."""
        c = self.c
        lo, hi = _int_range(self.types[var.name])
        p = "'" if var.primed else ""
        bits = [c.var(n + p) for n in self.names[var.name]]
        off = k - lo

        def below(m):  # unsigned bits < m
            if m <= 0:
                return False
            if m >= 1 << len(bits):
                return True
            r = False
            for i, b in enumerate(bits):
                r = c.or_(c.neg(b), r) if (m >> i) & 1 else c.and_(c.neg(b), r)
            return r

        if op in ("==", "!="):
            if 0 <= off < 1 << len(bits):
                r = True
                for i, b in enumerate(bits):
                    r = c.and_(r, b if (off >> i) & 1 else c.neg(b))
            else:
                r = False
            return r if op == "==" else c.neg(r)
        if op == "<":
            return below(off)
        if op == "<=":
            return below(off + 1)
        if op == ">":
            return c.neg(below(off + 1))
        return c.neg(below(off))

    def emit(self, root) -> str:
        """The prefix text of one line for literal ``root``, with a ``$`` buffer for shared
        gates."""
        if root is True:
            return "1"
        if root is False:
            return "0"
        gates = self.c.gates
        # reachable gates and reference counts (iterative)
        refs: dict[int, int] = {}
        stack = [root]
        seen = {root}
        while stack:
            g = stack.pop()
            if gates[g][0] == "v":
                continue
            for ch in gates[g][1:]:
                if isinstance(ch, bool):
                    continue
                refs[ch] = refs.get(ch, 0) + 1
                if ch not in seen:
                    seen.add(ch)
                    stack.append(ch)
        shared = sorted(
            g
            for g, n in refs.items()
            if n > 1
            and gates[g][0] != "v"
            and not (gates[g][0] == "!" and gates[gates[g][1]][0] == "v")
        )
        slot = {g: k for k, g in enumerate(shared)}

        def text(g0, out):
            st = [g0]
            top = True
            while st:
                g = st.pop()
                if g is True or g is False:
                    out.append("1" if g else "0")
                    continue
                if not top and g in slot:
                    out.append(f"? {slot[g]}")
                    continue
                top = False
                gt = gates[g]
                if gt[0] == "v":
                    out.append(gt[1])
                else:
                    out.append(gt[0])
                    for ch in reversed(gt[1:]):
                        st.append(ch)

        if not shared:
            out: list[str] = []
            text(root, out)
            return " ".join(out)
        out = [f"$ {len(shared) + 1}"]
        for g in shared:
            text(g, out)
        text(root, out)
        return " ".join(out)


def write_slugsin(game) -> str:
    """The game in SLUGS' ``.slugsin`` format (SpeccError E0120 if it cannot be written)."""
    problems = game.validate()
    if problems:
        raise error("E0120", "the game is not well formed: " + "; ".join(problems[:3]))
    used: dict[str, str] = {}
    for v in game.variables:
        for n in slugs_bit_names(v):
            if not n or any(ch in _BAD_CHARS for ch in n) or n in ("0", "1", "!", "&", "|", "^"):
                raise error(
                    "E0120",
                    f"the name {n!r} cannot be written in .slugsin",
                    v.span,
                    "rename the variable: .slugsin names are single tokens "
                    "without spaces, '#', brackets, '$', '?' or primes",
                )
            if n in used:
                raise error(
                    "E0120",
                    f"the bit name {n!r} of {v.name!r} collides with {used[n]!r}",
                    v.span,
                    "rename one of the variables",
                )
            used[n] = v.name
    bl = _Blaster(game)
    lines = [
        f"# {game.name}: written by specc (specc.slugs.write_slugsin)",
        "# integers are offset binary, least significant bit first: x@0.lo.hi x@1 ...",
        "",
    ]
    for header, owner in (("[INPUT]", Owner.ENV), ("[OUTPUT]", Owner.SYS)):
        lines.append(header)
        for v in game.variables:
            if v.owner is owner:
                if isinstance(v.type, EnumType):
                    lines.append(
                        f"# {v.name}: enum "
                        + ", ".join(f"{i}={s}" for i, s in enumerate(v.type.values))
                    )
                lines.extend(slugs_bit_names(v))
        lines.append("")
    # domain constraints
    limits = {"env_init": [], "env_safety": [], "sys_init": [], "sys_safety": []}
    for v in game.variables:
        if isinstance(v.type, BoolType):
            continue
        lo, hi = _int_range(v.type)
        nb = _nbits(lo, hi)
        if (1 << nb) == hi - lo + 1:
            continue
        side = "env" if v.owner is Owner.ENV else "sys"
        for sec, primed in ((f"{side}_init", False), (f"{side}_safety", True)):
            note = f"## Variable limits: {lo}<={v.name}{chr(39) if primed else ''}<={hi}"
            lit = bl.blast(Cmp("<=", Var(v.name, primed), Const(hi)))
            limits[sec].append((note, bl.emit(lit)))
    for sec in SECTIONS:
        clauses = getattr(game, sec)
        extra = limits.get(sec, [])
        if not clauses and not extra:
            continue
        lines.append(HEADER_OF_SECTION[sec])
        for c in clauses:
            if c.label:
                lines.append("# " + c.label.replace("\n", " "))
            lines.append(bl.emit(bl.blast(c.expr)))
        for note, text in extra:
            lines.append(note)
            lines.append(text)
        lines.append("")
    return "\n".join(lines)
