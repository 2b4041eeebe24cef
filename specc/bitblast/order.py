"""A support-based static variable order: interleave the bits of words that are compared.

Why: on SLUGS' bit-level grid benchmarks (``moving_obstacle_*``) CUDD's sifting ends, after
spending half the CPU time in reordering, at an order that interleaves the bits of the robot's
and the obstacle's x coordinates (and of the y coordinates), most significant bit first. Derived
from the formulas up front, the same order with reordering off solves moving_obstacle_24x24_7
in about half the CPU time of dynamic sifting.

Words are integer/enum variables, or SLUGS' bit groups ``name@0.lo.hi``, ``name@1``, ...
(bit-level ``.slugsin``). Two words are *related* by every formula node whose support (primes
ignored) is exactly those two words: ``robx < obsx`` relates robx and obsx; ``obsx' <= obsx + 1``
relates nothing. Related words of 2+ bits and (nearly) equal widths are paired greedily (most
related first; ``robx + movx`` with a 2-bit movx does not pair, ``robx < obsx`` does); a pair's
bits are interleaved MSB first, followed by the unpaired words most related to the pair; words
related to no pair come first. Each bit is directly followed by its primed copy.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Iterable, Sequence

from specc.bitblast.encoding import var_bits
from specc.ir.expr import Cmp, Expr, Var
from specc.ir.types import BoolType, Variable

__all__ = ["ORDERS", "word_groups", "relations", "interleaved_words"]

# the static orders the engine can start from (specc.bitblast.blaster documents each)
ORDERS = ("blocked", "blocked_msb", "interleave", "env_first", "split")

_MANY = frozenset((" 1", " 2", " 3"))  # stands for any support of 3+ words
_ORDER_OPS = frozenset(("<", "<=", ">", ">="))
_SLUGS_BIT = re.compile(r"^(.*)@(\d+)(?:\.-?\d+\.-?\d+)?$")


def word_groups(variables: Sequence[Variable]) -> dict[str, list[Variable]]:
    """Word name -> its variables, least significant first (SLUGS bit groups merged)."""
    groups: dict[str, list[tuple[int, Variable]]] = {}
    for v in variables:
        m = _SLUGS_BIT.match(v.name) if isinstance(v.type, BoolType) else None
        if m:
            groups.setdefault(m.group(1) + "@", []).append((int(m.group(2)), v))
        else:
            groups.setdefault(v.name, []).append((0, v))
    return {w: [v for _, v in sorted(bits, key=lambda t: t[0])] for w, bits in groups.items()}


def relations(formulas: Iterable[Expr], word_of: dict[str, str]) -> dict[tuple[str, str], int]:
    """(word, word) -> number of distinct formula nodes whose support is exactly those two."""
    support: dict[int, frozenset] = {}
    weight: dict[tuple[str, str], int] = defaultdict(int)
    for root in formulas:
        stack = [(root, False)]
        while stack:  # iterative postorder, shared nodes once
            node, done = stack.pop()
            if id(node) in support:
                continue
            if not done:
                stack.append((node, True))
                stack.extend((c, False) for c in node.children() if id(c) not in support)
                continue
            if isinstance(node, Var):
                w = word_of.get(node.name)
                s = frozenset((w,)) if w is not None else frozenset()
            else:
                s = frozenset().union(*(support[id(c)] for c in node.children()))
                if len(s) > 2:  # only 1- and 2-word supports matter: keep the sets small
                    s = _MANY
                elif len(s) == 2 and _relates(node, s):
                    a, b = sorted(s)
                    weight[(a, b)] += 1
            support[id(node)] = s
    return dict(weight)


def _relates(node: Expr, words: frozenset) -> bool:
    """Whether a node over exactly two words relates them. Between SLUGS bit groups any node
    does (their comparisons arrive compiled to Boolean formulas); between word-level variables
    only an order comparison does (``robx < obsx + 2``): the regions such constraints carve
    (distances) are linear in an interleaved order and exponential in a blocked one, while a
    Boolean combination of separate constraints (``ox' = ox | oy' = oy``) or an equality
    between words (a collision, ``ox' = rx``) is not: interleaving such words measured
    slower than the blocked order on word-level collision games (``bench/NOTES.md``)."""
    if any(w.endswith("@") for w in words):
        return True
    return isinstance(node, Cmp) and node.op in _ORDER_OPS


def interleaved_words(
    variables: Sequence[Variable], formulas: Iterable[Expr], width
) -> tuple[list[list[str]], list[str]]:
    """Units of words in order (a unit is one word, or two words to interleave) and the paired
    words. ``width(word)`` is the word's number of bits."""
    groups = word_groups(variables)
    word_of = {v.name: w for w, vs in groups.items() for v in vs}
    if max((width(w) for w in groups), default=0) < 2:
        return [[w] for w in groups], []
    weight = relations(formulas, word_of)
    rank = {w: k for k, w in enumerate(groups)}
    partner: dict[str, str] = {}
    for (a, b), _ in sorted(
        weight.items(), key=lambda kv: (-kv[1], rank[kv[0][0]], rank[kv[0][1]])
    ):
        if (
            a in partner
            or b in partner
            or min(width(a), width(b)) < 2
            or abs(width(a) - width(b)) > 1
        ):
            continue
        partner[a], partner[b] = b, a
    # an unpaired word goes right after the pair it is most related to (movx after the
    # robx/obsx pair), so that the words a constraint relates stay close; words related to no
    # pair ("free": flags, counters) go first, above every pair (bench/NOTES.md)
    best: dict[str, tuple[int, str]] = {}
    for (a, b), n in weight.items():
        for x, y in ((a, b), (b, a)):
            if x not in partner and y in partner:
                if x not in best or (n, -rank[y]) > (best[x][0], -rank[best[x][1]]):
                    best[x] = (n, y)
    free = [[w] for w in groups if w not in partner and w not in best]
    out = free
    for w in groups:
        if w in partner and rank[w] < rank[partner[w]]:
            out.append([w, partner[w]])
            for x in groups:
                if x in best and best[x][1] in (w, partner[w]):
                    out.append([x])
    return out, sorted(partner, key=rank.__getitem__)


def paired_share(variables: Sequence[Variable], formulas: Sequence[Expr]) -> float:
    """Share of the state bits that ``interleaved_words`` pairs with a partner."""

    groups = word_groups(variables)

    def width(w):
        return sum(var_bits(v) for v in groups[w])

    total = sum(width(w) for w in groups)
    _, paired = interleaved_words(variables, formulas, width)
    return sum(width(w) for w in paired) / total if total else 0.0
