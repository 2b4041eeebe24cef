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
from itertools import combinations

from specc.bitblast.dag import dag_nodes
from specc.bitblast.encoding import var_bits
from specc.ir.expr import Cmp, Expr, Var
from specc.ir.types import BoolType, Variable

__all__ = ["ORDERS", "word_groups", "relations", "interleaved_words", "system_first_words"]

# the static orders the engine can start from (specc.bitblast.blaster documents each)
ORDERS = ("blocked", "blocked_msb", "interleave", "words", "env_first", "split")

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
    # a node's support as a bit mask over the words, -1 for three or more words (only 1- and
    # 2-word supports matter; -1 absorbs every later union)
    index = {w: k for k, w in enumerate(dict.fromkeys(word_of.values()))}
    names = list(index)
    bit_of = {name: 1 << index[w] for name, w in word_of.items()}
    groups = sum(1 << k for w, k in index.items() if w.endswith("@"))
    support: dict = {}
    pairs: dict[int, tuple[str, str]] = {}
    weight: dict[tuple[str, str], int] = defaultdict(int)
    for node in dag_nodes(formulas):
        if type(node) is Var:
            support[node] = bit_of.get(node.name, 0)
            continue
        m = 0
        for c in node.children():
            m |= support[c]
        if m > 0:
            n_words = m.bit_count()
            if n_words > 2:
                m = -1
            elif n_words == 2 and (m & groups or _compares(node)):
                key = pairs.get(m)
                if key is None:
                    a, b = (k for k in range(m.bit_length()) if m >> k & 1)
                    key = pairs[m] = tuple(sorted((names[a], names[b])))
                weight[key] += 1
        support[node] = m
    return dict(weight)


def _compares(node: Expr) -> bool:
    """Whether a node over exactly two word-level variables relates them: only an order
    comparison does (``robx < obsx + 2``); between SLUGS bit groups any node does (their
    comparisons arrive compiled to Boolean formulas). Why: the regions such constraints carve
    (distances) are linear in an interleaved order and exponential in a blocked one, while a
    Boolean combination of separate constraints (``ox' = ox | oy' = oy``) or an equality
    between words (a collision, ``ox' = rx``) is not: interleaving such words measured
    slower than the blocked order on word-level collision games (``bench/NOTES.md``)."""
    return isinstance(node, Cmp) and node.op in _ORDER_OPS


def interleaved_words(
    variables: Sequence[Variable], formulas: Iterable[Expr], width, same_owner: bool = False
) -> tuple[list[list[str]], list[str]]:
    """Units of words in order (a unit is one word, or two words to interleave) and the paired
    words. ``width(word)`` is the word's number of bits; ``same_owner`` pairs only words of one
    player."""
    groups = word_groups(variables)
    word_of = {v.name: w for w, vs in groups.items() for v in vs}
    owner = {w: vs[0].owner for w, vs in groups.items()}
    wide = [w for w in groups if width(w) >= 2]

    def can_pair(a, b):
        return abs(width(a) - width(b)) <= 1 and (owner[a] is owner[b] or not same_owner)

    if not any(can_pair(a, b) for a, b in combinations(wide, 2)):
        # no two words could pair: nothing to learn from the formulas
        return [[w] for w in groups], []
    weight = relations(formulas, word_of)
    rank = {w: k for k, w in enumerate(groups)}
    partner: dict[str, str] = {}
    for (a, b), _ in sorted(
        weight.items(), key=lambda kv: (-kv[1], rank[kv[0][0]], rank[kv[0][1]])
    ):
        if a in partner or b in partner or min(width(a), width(b)) < 2 or not can_pair(a, b):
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


def paired_share(
    variables: Sequence[Variable], formulas: Sequence[Expr], same_owner: bool = False
) -> float:
    """Share of the state bits that ``interleaved_words`` pairs with a partner."""

    groups = word_groups(variables)

    def width(w):
        return sum(var_bits(v) for v in groups[w])

    total = sum(width(w) for w in groups)
    _, paired = interleaved_words(variables, formulas, width, same_owner)
    return sum(width(w) for w in paired) / total if total else 0.0


def system_first_words(variables: Sequence[Variable], formulas: Sequence[Expr]) -> list[str]:
    """A blocked word order for SLUGS' bit-level games: the system's words of 2+ bits, then the
    environment's (each in declaration order), and every one-bit word right after the word it
    is constrained with most often (clauses mentioning both; twice when both are primed there,
    e.g. a belief flag updated from the obstacle's next position), so that a flag sits beside
    the word it describes.

    Why (CPU s of the fixpoint, reordering off, same run): a ``.slugsin`` must list its inputs
    first, and its declaration order put the obstacles above the robot: nav_two_rooms 1.5 vs 0.5
    s, nav_two_rooms_2obs 106 vs 1.4 s; system words first alone (flags among them) gave 6.6
    s on the latter (numbers in specc.synth.solver's note)."""
    groups = word_groups(variables)
    word_of = {v.name: w for w, vs in groups.items() for v in vs}
    width = {w: len(vs) for w, vs in groups.items()}
    owner = {w: vs[0].owner.value for w, vs in groups.items()}
    main = [w for w in groups if width[w] > 1 and owner[w] == "sys"]
    main += [w for w in groups if width[w] > 1 and owner[w] != "sys"]
    flags = [w for w in groups if width[w] == 1]
    if not main or not flags:
        return main + flags
    score: dict[tuple[str, str], int] = defaultdict(int)
    for cur, nxt in _word_supports(formulas, word_of):
        for a in cur:
            if width[a] == 1:
                for b in cur:
                    if width[b] > 1:
                        score[(a, b)] += 1 + (a in nxt and b in nxt)
    after: dict[str, list[str]] = defaultdict(list)
    for a in flags:
        best = max(main, key=lambda b: (score[(a, b)], -main.index(b)))
        after[best].append(a)
    return [x for w in main for x in [w] + after[w]]


def _word_supports(formulas: Sequence[Expr], word_of: dict[str, str]):
    """Per formula: (words it mentions, words it mentions primed); shared nodes computed once."""
    memo: dict = {}
    empty = frozenset()
    for node in dag_nodes(formulas):
        if type(node) is Var:
            w = word_of.get(node.name)
            cur = frozenset((w,)) if w is not None else empty
            memo[node] = (cur, cur if node.primed else empty)
        else:
            kids = [memo[c] for c in node.children()]
            memo[node] = (
                frozenset().union(*(k[0] for k in kids)),
                frozenset().union(*(k[1] for k in kids)),
            )
    return [memo[root] for root in formulas]
