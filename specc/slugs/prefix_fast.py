"""The fast path of the ``.slugsin`` reader: a prefix line to a hash-consed IR expression.

Scripts that write SLUGS input by hand repeat the same sub-formulas thousands of times (the
cube ``robot == 17`` in every clause of that cell, the same successor lists for every robot cell
that does not see the obstacle). Building every occurrence as its own node made the IR as big as
the file (700,000 nodes for 1.75 MB) and every later pass (well-formedness, support analysis,
lowering to BDDs) linear in it. Here each distinct (operator, operand nodes) combination is
built once per file (``Interner``), so the IR has as many nodes as the file has distinct
sub-formulas (21,000 for the same file) and the passes after parsing cost that much.

The fast path handles only well-formed lines: every token is an operator, a constant, or a
variable the section may mention. Anything else (a comment after the formula, an unknown or
forbidden name, a malformed line) makes it return None, and the caller parses the line with the
reader's full parser, which finds the error and reports it with its column.

Lines without ``$`` buffers are evaluated right to left with a stack (an operator's operands are
the two values on top); lines with buffers need left-to-right evaluation, since ``? i`` recalls
an element stored earlier in the line.
"""

from __future__ import annotations

from specc.ir import And, Not, Or, Xor

_AND, _OR, _XOR, _NOT = 1, 2, 3, 4
OPS = {"&": _AND, "|": _OR, "^": _XOR, "!": _NOT}
_MAKE = {_AND: lambda a, b: And((a, b)), _OR: lambda a, b: Or((a, b)), _XOR: Xor}


class Interner:
    """One node per distinct (operator, operands); nodes hash by identity, so the operand
    nodes themselves are the key."""

    def __init__(self):
        self.nodes: dict = {}

    def binary(self, k: int, a, b):
        key = (k, a, b)
        n = self.nodes.get(key)
        if n is None:
            n = self.nodes[key] = _MAKE[k](a, b)
        return n

    def negate(self, a):
        key = (_NOT, a)
        n = self.nodes.get(key)
        if n is None:
            n = self.nodes[key] = Not(a)
        return n


def parse_tokens(toks: list[str], leaves: dict, intern: Interner):
    """The expression of one line's tokens, or None when the fast path cannot parse it.
    ``leaves`` maps the tokens the section may mention (``x``, ``x'``, ``1``, ``0``) to nodes."""
    if "$" in leaves or "?" in leaves:  # pragma: no cover - names are checked at declaration
        return None
    if "$" in toks:
        return _forward(toks, leaves, intern)
    stack: list = []
    push, pop = stack.append, stack.pop
    ops = OPS
    nodes = intern.nodes
    try:
        for t in reversed(toks):
            k = ops.get(t)
            if k is None:
                push(leaves[t])
            elif k == _NOT:
                a = pop()
                key = (_NOT, a)
                n = nodes.get(key)
                if n is None:
                    n = nodes[key] = Not(a)
                push(n)
            else:
                a = pop()
                b = pop()
                key = (k, a, b)
                n = nodes.get(key)
                if n is None:
                    n = nodes[key] = _MAKE[k](a, b)
                push(n)
    except (KeyError, IndexError):
        return None
    return stack[0] if len(stack) == 1 else None


_BUF = 0


def _forward(toks: list[str], leaves: dict, intern: Interner):
    """Left-to-right evaluation (lines with ``$ N`` buffers and ``? i`` recalls)."""
    # frames: [kind, args...] for operators, [_BUF, count, elements...] for buffers
    stack: list[list] = []
    n = len(toks)
    i = 0
    while i < n:
        t = toks[i]
        i += 1
        k = OPS.get(t)
        if k is not None:
            stack.append([k])
            continue
        if t == "$" or t == "?":
            if i >= n or not toks[i].isdigit():
                return None
            num = int(toks[i])
            i += 1
            if t == "$":
                if num < 1:
                    return None
                stack.append([_BUF, num])
                continue
            buf = next((fr for fr in reversed(stack) if fr[0] == _BUF), None)
            if buf is None or num >= len(buf) - 2:
                return None
            value = buf[2 + num]
        else:
            value = leaves.get(t)
            if value is None:
                return None
        while True:  # reduce
            if not stack:
                return value if i == n else None
            fr = stack[-1]
            fr.append(value)
            if fr[0] == _BUF:
                if len(fr) - 2 < fr[1]:
                    break
                stack.pop()
                value = fr[-1]
            elif fr[0] == _NOT:
                stack.pop()
                value = intern.negate(fr[1])
            else:
                if len(fr) < 3:
                    break
                stack.pop()
                value = intern.binary(fr[0], fr[1], fr[2])
    return None
