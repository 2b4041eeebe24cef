"""The fast path of the .slugsin reader (``specc.slugs.prefix_fast``) builds the same formula as
the full prefix parser, token for token, with equal sub-formulas shared; on anything it does not
accept (comments, unknown or forbidden names, malformed lines) it declines (None), so that the
full parser reports the error."""

import random
import sys
from pathlib import Path

import pytest

from specc.ir import FALSE, TRUE, Var
from specc.slugs.prefix_fast import Interner, parse_tokens
from specc.slugs.slugsin import PrefixParser

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bench import BENCH, needs_bench  # noqa: E402

NAMES = ["a", "b", "c", "d"]


def _leaves():
    lv = {"1": TRUE, "0": FALSE}
    for n in NAMES:
        lv[n] = Var(n, False)
        lv[n + "'"] = Var(n, True)
    return lv


def _reference(line, leaves):
    def lookup(name, primed, lineno, col, text):
        return leaves[text]

    toks = [(t, k + 1) for k, t in enumerate(line.split())]
    return PrefixParser("<t>", lookup).parse(toks, 1)


def same(u, v) -> bool:
    """Structural equality of two IR DAGs (iterative)."""
    stack, seen = [(u, v)], set()
    while stack:
        a, b = stack.pop()
        if (id(a), id(b)) in seen:
            continue
        seen.add((id(a), id(b)))
        if type(a) is not type(b):
            return False
        if isinstance(a, Var):
            if (a.name, a.primed) != (b.name, b.primed):
                return False
            continue
        if a.children() == () and b.children() == ():
            if getattr(a, "value", None) != getattr(b, "value", None):
                return False
            continue
        ca, cb = a.children(), b.children()
        if len(ca) != len(cb):
            return False
        stack.extend(zip(ca, cb))
    return True


def random_formula(rng, depth, bufs=0):
    """A random prefix formula as tokens; with ``bufs``, ``$``/``?`` buffers inside."""
    if depth == 0 or rng.random() < 0.2:
        return [rng.choice(NAMES + [n + "'" for n in NAMES] + ["1", "0"])]
    if bufs and rng.random() < 0.3:
        n = rng.randint(1, 3)
        out = ["$", str(n)]
        for k in range(n):
            if k and rng.random() < 0.5:
                out += ["?", str(rng.randrange(k))]
            else:
                out += random_formula(rng, depth - 1, bufs - 1)
        return out
    op = rng.choice("&|^!")
    if op == "!":
        return ["!"] + random_formula(rng, depth - 1, bufs)
    return [op] + random_formula(rng, depth - 1, bufs) + random_formula(rng, depth - 1, bufs)


@pytest.mark.parametrize("bufs", [0, 2])
def test_random_formulas_match_the_full_parser(bufs):
    rng = random.Random(7 + bufs)
    leaves, intern = _leaves(), Interner()
    for _ in range(400):
        line = " ".join(random_formula(rng, 6, bufs))
        got = parse_tokens(line.split(), leaves, intern)
        assert got is not None, line
        assert same(got, _reference(line, leaves)), line


def test_equal_subformulas_are_one_node():
    leaves, intern = _leaves(), Interner()
    u = parse_tokens("| & a ! b & a ! b".split(), leaves, intern)
    assert u.args[0] is u.args[1]
    w = parse_tokens("& a ! b".split(), leaves, intern)
    assert w is u.args[0]


@pytest.mark.parametrize(
    "line",
    [
        "& a",  # incomplete
        "& a b c",  # stray token
        "& a e",  # unknown name
        "$ 2 a ? 5",  # recall of an element not stored
        "? 0",  # recall outside a buffer
        "$ 0 a",  # empty buffer
        "$ x a",  # count missing
        "",
    ],
)
def test_declines_what_the_full_parser_must_report(line):
    assert parse_tokens(line.split(), _leaves(), Interner()) is None


@needs_bench
def test_shared_slugsin_files_parse_alike():
    """Every shared .slugsin reads to the same formulas with and without the fast path."""
    from specc.diagnostics import SpeccError
    from specc.slugs.slugsin import parse_slugsin

    files = sorted((BENCH / "specs").rglob("*.slugsin"))
    assert files
    read = 0
    for f in files:
        text = f.read_text()
        try:
            want = parse_slugsin(text, str(f), fast=False)
        except SpeccError:  # sections specc does not support (--IROSfastslow)
            continue
        got = parse_slugsin(text, str(f))
        read += 1
        assert got.variables == want.variables
        for section, clauses in want.sections():
            mine = dict(got.sections())[section]
            assert len(mine) == len(clauses), (f.name, section)
            for a, b in zip(mine, clauses, strict=True):
                assert a.span == b.span and a.label == b.label, (f.name, section)
                assert same(a.expr, b.expr), (f.name, section, b.label)
    assert read
