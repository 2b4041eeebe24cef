"""Bit-blasting: lower IR expressions (``specc.ir.expr``) to BDDs (``specc.bdd``).

Each variable's bits are ``specc.bitblast.encoding``'s (offset binary, LSB first).

Integer-valued expressions are lowered to *offset vectors* ``(bits, offset)`` with value
``offset + signed(bits)``, ``bits`` in two's complement wide enough for the exact range of the
vector (tracked as an interval), so arithmetic widens and never wraps. Constants are folded into
the offset, so ``x + 3 == y`` costs one adder on bits and ``x == c`` costs one cube. Comparisons
compute ``signed(a.bits - b.bits) op (b.offset - a.offset)``; equality of two vectors with the
same offset is a bitwise XNOR conjunction (no subtraction). Multiplication is by constants only.

Domain constraints
------------------
For a range whose size is not a power of two, the unused bit patterns are excluded by
``domain(v, primed)``; the engine adds them on the owner's side (environment: assumption, system:
guarantee) for the current and the next state.

Variable order
--------------
``ORDERS`` names the static orders the engine can start from; ``"blocked"`` (the default;
``bench/NOTES.md`` compares them) keeps each variable's bits contiguous in declaration order,
each bit followed directly by its primed copy (``v#0 v#0' v#1 v#1' ...``). ``"env_first"`` is the
same with all environment variables before the system's, ``"interleave"`` interleaves the
bits of related words (``specc.bitblast.order``), ``"words"`` blocks SLUGS' bit groups as words,
the system's first (``specc.bitblast.order.system_first_words``), ``"split"`` puts all
current-state bits above all next-state bits (the naive order, kept for measurements).

Lowering is iterative (an explicit stack, children first), linear in the size of the formula DAG and
memoised by node identity, so shared sub-formulas (SLUGS ``$`` buffers) are lowered once.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from specc.bdd import Manager
from specc.bitblast.dag import dag_nodes
from specc.bitblast.encoding import bits_cube, nbits, var_range, width
from specc.bitblast.order import ORDERS, interleaved_words, system_first_words, word_groups
from specc.diagnostics import Diagnostic, SpeccError
from specc.ir.expr import (
    And,
    Arith,
    Cmp,
    Const,
    Expr,
    Iff,
    Implies,
    Ite,
    Not,
    Or,
    Var,
    Xor,
)
from specc.ir.types import BoolType, Variable


@dataclass
class IntVec:
    """An integer-valued expression: ``offset + signed(bits)``, ``bits`` LSB first, two's
    complement; ``lo..hi`` bounds ``signed(bits)`` (not including the offset)."""

    bits: list
    offset: int
    lo: int
    hi: int


class BitBlaster:
    """Declares the bits of a game's variables and lowers expressions over them."""

    def __init__(
        self,
        mgr: Manager,
        variables: Sequence[Variable],
        order: str = "blocked",
        formulas: Sequence[Expr] = (),
    ):
        if order not in ORDERS:
            raise ValueError(f"unknown variable order {order!r} (use one of {', '.join(ORDERS)})")
        self.mgr = mgr
        self.variables = tuple(variables)
        self.by_name = {v.name: v for v in self.variables}
        self.lo: dict[str, int] = {}
        self.size: dict[str, int] = {}
        self.bits: dict[str, list[str]] = {}
        self.pbits: dict[str, list[str]] = {}
        for v in self.variables:
            lo, hi = var_range(v.type)
            self.lo[v.name] = lo
            self.size[v.name] = hi - lo + 1
            k = nbits(hi - lo + 1)
            self.bits[v.name] = [f"{v.name}#{i}" for i in range(k)]
            self.pbits[v.name] = [f"{v.name}#{i}'" for i in range(k)]
        self.paired_bits = 0  # bits of words interleaved with a partner (order "interleave")
        self._declare(order, formulas)
        self._memo_vars: dict[tuple[str, bool], object] = {}
        self.prime_map = {}
        self.unprime_map = {}
        for v in self.variables:
            for a, b in zip(self.bits[v.name], self.pbits[v.name]):
                self.prime_map[a] = b
                self.unprime_map[b] = a

    def _declare(self, order: str, formulas: Sequence[Expr]) -> None:
        vs = list(self.variables)
        if order == "interleave":
            groups = word_groups(vs)

            def word_bits(w):
                return [
                    (a, b) for v in groups[w] for a, b in zip(self.bits[v.name], self.pbits[v.name])
                ]

            units, paired = interleaved_words(vs, formulas, lambda w: len(word_bits(w)))
            self.paired_bits = sum(len(word_bits(w)) for w in paired)
            for unit in units:
                cols = [list(reversed(word_bits(w))) for w in unit]  # MSB first
                for k in range(max(len(c) for c in cols)):
                    for c in cols:
                        if k < len(c):
                            self.mgr.declare(*c[k])
            return
        if order == "words":
            groups = word_groups(vs)
            for w in system_first_words(vs, formulas):
                for v in reversed(groups[w]):  # most significant bit first
                    for a, b in zip(reversed(self.bits[v.name]), reversed(self.pbits[v.name])):
                        self.mgr.declare(a, b)
            return
        if order == "env_first":
            vs = [v for v in vs if v.owner.value == "env"] + [
                v for v in vs if v.owner.value == "sys"
            ]
        if order in ("blocked", "blocked_msb", "env_first"):
            for v in vs:
                pairs = list(zip(self.bits[v.name], self.pbits[v.name]))
                if order == "blocked_msb":
                    pairs.reverse()
                for a, b in pairs:
                    self.mgr.declare(a, b)
        else:
            for v in vs:
                self.mgr.declare(*self.bits[v.name])
            for v in vs:
                self.mgr.declare(*self.pbits[v.name])

    # ---- bit names ---------------------------------------------------------------------
    def bit_names(self, vars_: Sequence[Variable], primed: bool) -> list[str]:
        src = self.pbits if primed else self.bits
        return [b for v in vars_ for b in src[v.name]]

    def all_bits(self, primed: bool) -> list[str]:
        return self.bit_names(self.variables, primed)

    # ---- encodings -----------------------------------------------------------------------
    def domain(self, v: Variable, primed: bool = False):
        """Valid-range constraint of ``v`` (TRUE when the range size is a power of two)."""
        size = self.size[v.name]
        k = len(self.bits[v.name])
        if size == (1 << k):
            return self.mgr.true
        bits = [self.mgr.var(b) for b in (self.pbits if primed else self.bits)[v.name]]
        return self._ult_const(bits, size)

    def value_cube(self, v: Variable, value: int, primed: bool = False):
        """The BDD of ``v == value`` (FALSE for a value outside the domain)."""
        u = value - self.lo[v.name]
        if not 0 <= u < self.size[v.name]:
            return self.mgr.false
        return bits_cube(self.mgr, (self.pbits if primed else self.bits)[v.name], u)

    def assignment(self, values: dict[str, int], primed: bool = False) -> dict[str, bool]:
        """Bit assignment (BDD variable name -> bool) for source-level values."""
        out = {}
        for name, val in values.items():
            u = val - self.lo[name]
            for i, b in enumerate((self.pbits if primed else self.bits)[name]):
                out[b] = bool((u >> i) & 1)
        return out

    def decode(
        self, bits: dict[str, bool], vars_: Sequence[Variable], primed: bool = False
    ) -> tuple[int, ...]:
        out = []
        for v in vars_:
            u = 0
            for i, b in enumerate((self.pbits if primed else self.bits)[v.name]):
                if bits.get(b, False):
                    u |= 1 << i
            out.append(u + self.lo[v.name])
        return tuple(out)

    def smallest(self, u, vars_: Sequence[Variable], k: int) -> list[tuple[int, ...]]:
        """The ``k`` lexicographically smallest value tuples of ``vars_`` (the first variable
        most significant, unprimed) satisfying ``u``; fewer when ``u`` has fewer. ``u`` should
        mention only the bits of ``vars_``. Deterministic (examples in reports and diffs)."""
        mgr = self.mgr
        order = [b for v in vars_ for b in reversed(self.bits[v.name])]
        out = []
        while len(out) < k:
            pick = mgr.pick_min(u, order)
            if pick is None:
                break
            vals = self.decode(pick, vars_, False)
            out.append(vals)
            u = u & ~mgr.conj(
                bits_cube(mgr, self.bits[v.name], x - self.lo[v.name]) for v, x in zip(vars_, vals)
            )
        return out

    # ---- lowering ------------------------------------------------------------------------
    def lower(self, root: Expr, what: str = "formula"):
        """The BDD of a Boolean-valued expression."""
        r = self.lower_many([root], what)[0]
        return r

    def lower_many(self, roots: Sequence[Expr], what: str = "formula") -> list:
        """Lower several roots with one shared memo (shared sub-DAGs lowered once).

        One loop over the DAG's nodes (``specc.bitblast.dag``), and the binary ``&``/``|`` and
        ``!`` of Boolean operands that make up SLUGS' formulas are lowered in place: a
        ``.slugsin`` of thousands of clauses has tens of thousands of such nodes, and a call per
        node was most of the build's time."""
        memo: dict = {}
        lower = self._node
        for n in dag_nodes(roots):
            t = type(n)
            if t is Not:
                a = memo[n.arg]
                if type(a) is not IntVec:
                    memo[n] = ~a
                    continue
            elif (t is And or t is Or) and len(n.args) == 2:
                a, b = memo[n.args[0]], memo[n.args[1]]
                if type(a) is not IntVec and type(b) is not IntVec:
                    memo[n] = a & b if t is And else a | b
                    continue
            memo[n] = lower(n, memo, what)
        out = []
        for root in roots:
            r = memo[root]
            if isinstance(r, IntVec):
                raise SpeccError(
                    Diagnostic(
                        "E0401",
                        f"{what} is integer-valued where a condition is expected",
                        help="compare the integer with == != < <= > >= to get a condition",
                    )
                )
            out.append(r)
        return out

    def _var(self, name: str, primed: bool):
        key = (name, primed)
        r = self._memo_vars.get(key)
        if r is not None:
            return r
        v = self.by_name.get(name)
        if v is None:
            raise SpeccError(
                Diagnostic(
                    "E0402",
                    f"unknown variable {name!r}",
                    help="declare the variable before using it",
                )
            )
        names = (self.pbits if primed else self.bits)[name]
        if isinstance(v.type, BoolType):
            r = self.mgr.var(names[0])
        else:
            bits = [self.mgr.var(b) for b in names] + [self.mgr.false]
            r = IntVec(bits, self.lo[name], 0, (1 << len(names)) - 1)
        self._memo_vars[key] = r
        return r

    def _bool(self, r, what):
        if isinstance(r, IntVec):
            raise SpeccError(
                Diagnostic(
                    "E0401",
                    f"{what}: integer-valued operand where a condition is expected",
                    help="compare the integer with == != < <= > >= to get a condition",
                )
            )
        return r

    def _int(self, r) -> IntVec:
        if isinstance(r, IntVec):
            return r
        # a Boolean used as an integer (0/1)
        if r == self.mgr.true:
            return IntVec([], 1, 0, 0)
        if r == self.mgr.false:
            return IntVec([], 0, 0, 0)
        return IntVec([r, self.mgr.false], 0, 0, 1)

    def _node(self, n: Expr, memo, what):
        m = self.mgr
        if isinstance(n, Var):
            return self._var(n.name, n.primed)
        if isinstance(n, Const):
            if isinstance(n.value, bool) and n.type is None:
                return m.true if n.value else m.false
            return IntVec([], int(n.value), 0, 0)
        if isinstance(n, Not):
            return ~self._bool(memo[n.arg], what)
        if isinstance(n, (And, Or)):
            args = [self._bool(memo[a], what) for a in n.args]
            if len(args) == 2:  # the common case (SLUGS' binary operators)
                return args[0] & args[1] if isinstance(n, And) else args[0] | args[1]
            return m.conj(args) if isinstance(n, And) else m.disj(args)
        if isinstance(n, Implies):
            return ~self._bool(memo[n.lhs], what) | self._bool(memo[n.rhs], what)
        if isinstance(n, (Iff, Xor)):
            a, b = memo[n.lhs], memo[n.rhs]
            if isinstance(a, IntVec) or isinstance(b, IntVec):
                r = self._cmp("==", self._int(a), self._int(b))
                return ~r if isinstance(n, Xor) else r
            r = m.xor(a, b)
            return r if isinstance(n, Xor) else ~r
        if isinstance(n, Ite):
            c = self._bool(memo[n.cond], what)
            a, b = memo[n.then], memo[n.other]
            if isinstance(a, IntVec) or isinstance(b, IntVec):
                return self._ite_int(c, self._int(a), self._int(b))
            return m.ite(c, a, b)
        if isinstance(n, Cmp):
            a, b = memo[n.lhs], memo[n.rhs]
            if not isinstance(a, IntVec) and not isinstance(b, IntVec) and n.op in ("==", "!="):
                r = m.iff(a, b)
                return r if n.op == "==" else ~r
            return self._cmp(n.op, self._int(a), self._int(b))
        if isinstance(n, Arith):
            a, b = self._int(memo[n.lhs]), self._int(memo[n.rhs])
            if n.op == "+":
                return self._add(a, b)
            if n.op == "-":
                return self._add(a, self._neg(b))
            if not b.bits:
                return self._mul_const(a, b.offset)
            if not a.bits:
                return self._mul_const(b, a.offset)
            raise SpeccError(
                Diagnostic(
                    "E0403",
                    f"{what}: multiplication of two variables is not supported",
                    help="multiply by constants only (the engine lowers linear arithmetic)",
                )
            )
        raise TypeError(f"unknown expression node {type(n).__name__}")

    # ---- vector arithmetic ---------------------------------------------------------------
    def _ext(self, bits: list, w: int) -> list:
        if not bits:
            return [self.mgr.false] * w
        if len(bits) >= w:
            return bits[:w]
        return bits + [bits[-1]] * (w - len(bits))

    def _const_bits(self, c: int, w: int) -> list:
        m = self.mgr
        return [m.true if (c >> i) & 1 else m.false for i in range(w)]

    def _add_bits(self, a: list, b: list, w: int, carry=None) -> list:
        m = self.mgr
        a, b = self._ext(a, w), self._ext(b, w)
        c = m.false if carry is None else carry
        out = []
        for i in range(w):
            x = m.xor(a[i], b[i])
            out.append(m.xor(x, c))
            if i + 1 < w:
                c = (a[i] & b[i]) | (c & x)
        return out

    def _add(self, a: IntVec, b: IntVec) -> IntVec:
        if not b.bits:
            return IntVec(a.bits, a.offset + b.offset, a.lo, a.hi)
        if not a.bits:
            return IntVec(b.bits, a.offset + b.offset, b.lo, b.hi)
        lo, hi = a.lo + b.lo, a.hi + b.hi
        w = width(lo, hi)
        return IntVec(self._add_bits(a.bits, b.bits, w), a.offset + b.offset, lo, hi)

    def _neg(self, a: IntVec) -> IntVec:
        if not a.bits:
            return IntVec([], -a.offset, 0, 0)
        lo, hi = -a.hi, -a.lo
        w = width(lo, hi)
        inv = [~x for x in self._ext(a.bits, w)]
        return IntVec(self._add_bits(inv, [], w, carry=self.mgr.true), -a.offset, lo, hi)

    def _mul_const(self, a: IntVec, c: int) -> IntVec:
        if c == 0 or not a.bits:
            return IntVec([], a.offset * c, 0, 0)
        neg = c < 0
        c = abs(c)
        acc = None
        shift = 0
        lo, hi = a.lo * c, a.hi * c
        w = width(lo, hi)
        cc = c
        while cc:
            if cc & 1:
                part = [self.mgr.false] * shift + self._ext(a.bits, w - shift) if shift < w else []
                acc = part if acc is None else self._add_bits(acc, part, w)
            cc >>= 1
            shift += 1
        r = IntVec(self._ext(acc, w), a.offset * c, lo, hi)
        return self._neg(r) if neg else r

    def _realise(self, a: IntVec, k: int, lo: int, hi: int) -> list:
        """Bits of ``signed(a.bits) + k`` at a width covering lo..hi."""
        w = width(min(lo, a.lo + k), max(hi, a.hi + k))
        if k == 0:
            return self._ext(a.bits, w)
        return self._add_bits(a.bits, self._const_bits(k, w), w)

    def _ite_int(self, c, a: IntVec, b: IntVec) -> IntVec:
        m = self.mgr
        off = a.offset if a.bits or not b.bits else b.offset
        ka, kb = a.offset - off, b.offset - off
        lo = min(a.lo + ka, b.lo + kb)
        hi = max(a.hi + ka, b.hi + kb)
        w = width(lo, hi)
        ab = self._ext(self._realise(a, ka, lo, hi), w)
        bb = self._ext(self._realise(b, kb, lo, hi), w)
        return IntVec([m.ite(c, x, y) for x, y in zip(ab, bb)], off, lo, hi)

    def _ult_const(self, bits: list, c: int):
        """unsigned(bits) < c for a constant c (0 <= c)."""
        m = self.mgr
        if c <= 0:
            return m.false
        if c >= (1 << len(bits)):
            return m.true
        lt = m.false
        for i, x in enumerate(bits):
            if (c >> i) & 1:
                lt = ~x | lt
            else:
                lt = ~x & lt
        return lt

    def _slt_const(self, bits: list, k: int, lo: int, hi: int):
        """signed(bits) < k."""
        m = self.mgr
        if k > hi:
            return m.true
        if k <= lo:
            return m.false
        w = len(bits)
        ub = bits[:-1] + [~bits[-1]]
        return self._ult_const(ub, k + (1 << (w - 1)))

    def _eq_const(self, bits: list, k: int, lo: int, hi: int):
        m = self.mgr
        if not lo <= k <= hi:
            return m.false
        r = m.true
        for i in reversed(range(len(bits))):
            r = r & (bits[i] if (k >> i) & 1 else ~bits[i])
        return r

    def _cmp(self, op: str, a: IntVec, b: IntVec):
        m = self.mgr
        k = b.offset - a.offset
        if op in ("==", "!=") and a.bits and b.bits:
            # a.bits == b.bits + k, bitwise
            lo = min(a.lo, b.lo + k)
            hi = max(a.hi, b.hi + k)
            if a.hi < b.lo + k or b.hi + k < a.lo:
                r = m.false
            else:
                w = width(lo, hi)
                x = self._ext(a.bits, w)
                y = self._ext(self._realise(b, k, lo, hi), w)
                r = m.true
                for i in reversed(range(w)):
                    r = r & m.iff(x[i], y[i])
            return r if op == "==" else ~r
        if b.bits:
            d = self._add(IntVec(a.bits, 0, a.lo, a.hi), self._neg(IntVec(b.bits, 0, b.lo, b.hi)))
            bits, lo, hi = d.bits, d.lo, d.hi
        else:
            bits, lo, hi = a.bits, a.lo, a.hi
        if not bits:
            val = 0
            res = {
                "==": val == k,
                "!=": val != k,
                "<": val < k,
                "<=": val <= k,
                ">": val > k,
                ">=": val >= k,
            }[op]
            return m.true if res else m.false
        if op == "==":
            return self._eq_const(bits, k, lo, hi)
        if op == "!=":
            return ~self._eq_const(bits, k, lo, hi)
        if op == "<":
            return self._slt_const(bits, k, lo, hi)
        if op == "<=":
            return self._slt_const(bits, k + 1, lo, hi)
        if op == ">":
            return ~self._slt_const(bits, k + 1, lo, hi)
        if op == ">=":
            return ~self._slt_const(bits, k, lo, hi)
        raise ValueError(op)
