"""The fast path parser builds exactly the AST of the lark grammar (the reference), on every
shipped spec and on mutants of them; where it declines, lark parses the item."""
import dataclasses
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).parent))
from gen import big_spec  # noqa: E402
from shipped import shipped_specs  # noqa: E402
from test_mutation import mutate  # noqa: E402

from specc.lang import ast as A  # noqa: E402
from specc.lang.fastparse import Fallback, parse_item  # noqa: E402
from specc.lang.parser import parse_text, split_items  # noqa: E402

SPECS = shipped_specs()
EXTRA = [
    "sys x: int -3..3; env y, z: {a, b,};",
    "define f() := true; define g(a) := a' && next(a);",
    "guarantee l: always a -> always b;",
    "guarantee always x == if c then 1 else 2 + 3 && d;",
    "guarantee always forall i in {1, 2}: exists j in 0..i: x' - j * 2 >= -i;",
    "guarantee always !!a && !(b || c) <-> d -> e -> f;",
    "guarantee always (((x)))'' == --y;",
    "const N := 2 * (3 + 4) - -1;",
    "sys map: bool; guarantee always map;",   # a reserved word as a name: lark only
    "guarantee always a <-> b <-> c;",        # a syntax error: lark words it
    "guarantee always x = 1.5;",
]


def dump(x):
    out = []
    stack = [x]
    while stack:
        y = stack.pop()
        if isinstance(y, A.Ex):
            out.append(("Ex", y.k, repr(y.v), y.sp, len(y.a)))
            stack.extend(reversed(y.a))
        elif dataclasses.is_dataclass(y):
            out.append((type(y).__name__,))
            stack.extend(getattr(y, f.name) for f in reversed(dataclasses.fields(y)))
        elif isinstance(y, (list, tuple)):
            out.append(("seq", len(y)))
            stack.extend(reversed(y))
        else:
            out.append(repr(y))
    return out


def same(text: str):
    a, da = parse_text(text, "t.spec", fast=True)
    b, db = parse_text(text, "t.spec", fast=False)
    assert dump(a.items) == dump(b.items), text
    assert [d.short() for d in da] == [d.short() for d in db], text


@pytest.mark.parametrize("text", EXTRA)
def test_corner_cases(text):
    same(text)


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.name)
def test_shipped(path):
    same(path.read_text())


def test_fast_path_is_taken_for_ordinary_items():
    text = big_spec(300)
    taken = 0
    for s, e in split_items(text):
        try:
            parse_item(text[s:e], 1, 1)
            taken += 1
        except Fallback:
            pass
    assert taken == len(split_items(text))


@pytest.mark.skipif(not SPECS, reason="no shipped specs")
@settings(max_examples=300, deadline=None, derandomize=True)
@given(which=st.integers(0, 10**6), kind=st.integers(0, 7), a=st.integers(0, 10**6),
       b=st.integers(0, 10**6), c=st.integers(0, 10**6))
def test_mutants(which, kind, a, b, c):
    text = SPECS[which % len(SPECS)].read_text()
    same(mutate(text, kind, a, b, c))


ATOMS = ["x", "y'", "3", "true", "f(x, 2)", "next(y)", "(x)", "-x", "!a", "x''", "N"]
BIN = ["&&", "||", "->", "<->", "==", "=", "!=", "<", "<=", ">", ">=", "+", "-", "*"]
PREFIX = ["always ", "eventually ", "initially ", "forall i in 0..2: ", "exists j in {a, b}: ",
          "if a then x else "]


@st.composite
def expressions(draw, depth=0):
    """Random operator soup (valid or not): both parsers must agree on it."""
    n = draw(st.integers(1, 5))
    parts = []
    for k in range(n):
        if draw(st.booleans()) and depth < 3:
            parts.append(draw(st.sampled_from(PREFIX)))
        if draw(st.integers(0, 4)) == 0 and depth < 3:
            parts.append("(" + draw(expressions(depth + 1)) + ")")
        else:
            parts.append(draw(st.sampled_from(ATOMS)))
        if k < n - 1:
            parts.append(" " + draw(st.sampled_from(BIN)) + " ")
    return "".join(parts)


@settings(max_examples=150, deadline=None, derandomize=True)
@given(e=expressions())
def test_random_expressions(e):
    same(f"guarantee g: {e};\nassume always {e};\ndefine d(p, q) := {e};\n")
