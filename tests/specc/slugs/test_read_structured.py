"""The .structuredslugs reader: SLUGS' precedence and integer semantics, prefix lines, errors,
and agreement with the .slugsin files SLUGS' own compiler produced from the shared specs."""

import itertools
import random
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bench import bench_dir  # noqa: E402
from oracles.equiv import compare, slugs_bits  # noqa: E402
from oracles.evaluate import evaluate  # noqa: E402

from specc.diagnostics import SpeccError  # noqa: E402
from specc.ir.types import IntType  # noqa: E402
from specc.slugs import parse_structuredslugs, read_slugsin, read_structuredslugs  # noqa: E402

HEAD = "[INPUT]\na\nb\nx:0...3\n\n[OUTPUT]\nc\ny:-2...2\nz:1...1\n"


def one(line, section="SYS_TRANS"):
    g = parse_structuredslugs(HEAD + f"[{section}]\n{line}\n", "t.structuredslugs")
    return g.sys_safety[0].expr if section == "SYS_TRANS" else g


def table(line):
    e = one(line)
    out = {}
    for a, b, c in itertools.product((0, 1), repeat=3):
        for x, y in itertools.product(range(4), range(-2, 3)):
            v = {
                "a": a,
                "b": b,
                "c": c,
                "x": x,
                "y": y,
                "z": 1,
                "a'": b,
                "b'": a,
                "c'": a & b,
                "x'": (x + 1) % 4,
                "y'": -y,
                "z'": 1,
            }
            out[(a, b, c, x, y)] = evaluate(e, v)
    return out


@pytest.mark.parametrize(
    "line, py",
    [
        ("a -> b -> c", lambda a, b, c, x, y: (not ((not a) or b)) or c),  # left-assoc, as SLUGS
        ("a <-> b <-> c", lambda a, b, c, x, y: (a == b) == c),
        ("a | b & c", lambda a, b, c, x, y: a or (b and c)),
        ("a ^ b | c", lambda a, b, c, x, y: a != (b or c)),
        ("a -> b ^ c", lambda a, b, c, x, y: (not a) or (b != c)),
        ("! a & b", lambda a, b, c, x, y: (not a) and b),
        ("! x = 3", lambda a, b, c, x, y: not (x == 3)),
        ("a && b || !c", lambda a, b, c, x, y: (a and b) or not c),
        ("a /\\ b \\/ c", lambda a, b, c, x, y: (a and b) or c),
        ("a --> [b <--> c]", lambda a, b, c, x, y: (not a) or (b == c)),
        ("x + y = 1", lambda a, b, c, x, y: x + y == 1),
        ("x + 3 > 5", lambda a, b, c, x, y: x + 3 > 5),  # no wrap-around
        ("x - y >= 2", lambda a, b, c, x, y: x - y >= 2),
        ("x - 1 - 1 = 0", lambda a, b, c, x, y: x - 2 == 0),  # left-assoc subtraction
        ("2 * x < y + 4", lambda a, b, c, x, y: 2 * x < y + 4),
        ("y = -2", lambda a, b, c, x, y: y == -2),
        ("y != -(1)", lambda a, b, c, x, y: y != -1),
        ("x = 9", lambda a, b, c, x, y: False),  # out of range: just false
        ("x <= 3 & y < 3", lambda a, b, c, x, y: True),
        ("TRUE -> FALSE", lambda a, b, c, x, y: False),
        ("z = 1 & (y + z) * 1 = y + 1", lambda a, b, c, x, y: True),
    ],
)
def test_infix_semantics(line, py):
    for (a, b, c, x, y), got in table(line).items():
        assert bool(got) == bool(py(a, b, c, x, y)), (line, a, b, c, x, y)


def test_next_and_primes():
    for line in ("X c", "next(c)", "() c", "c'"):
        e = one(line)
        assert evaluate(e, {"c": 0, "c'": 1}) == 1, line
    e = one("next(x = 2 & a)")
    assert evaluate(e, {"x": 0, "a": 0, "x'": 2, "a'": 1}) == 1
    e = one("x' = x + 1")
    assert evaluate(e, {"x": 2, "x'": 3}) == 1 and evaluate(e, {"x": 3, "x'": 0}) == 0


def test_prefix_lines_and_bit_names():
    # a valid prefix line is read as prefix (SLUGS' isValidRecursiveSlugsProperty)
    e = one("& a | b ! c")
    assert evaluate(e, {"a": 1, "b": 0, "c": 0}) == 1
    # SLUGS' bit names of integers: x@0.0.3 is bit 0 of x - 0, y@1 bit 1 of y + 2
    e = one("& x@0.0.3 y@1")
    for x in range(4):
        for y in range(-2, 3):
            assert evaluate(e, {"x": x, "y": y}) == int(bool(x & 1) and bool((y + 2) & 2))


def test_declarations():
    g = parse_structuredslugs("[INPUT]\nt : -3 ... 4\n[OUTPUT]\nu:5...5\n")
    assert g.variables[0].type == IntType(-3, 4) and g.variables[1].type == IntType(5, 5)


@pytest.mark.parametrize(
    "line, code, col",
    [
        ("a &", "E0101", 4),
        ("a b", "E0101", 3),
        ("(a | b", "E0101", 1),
        ("a | b)", "E0101", 6),
        ("a | zz", "E0102", 5),
        ("x & a", "E0109", 1),
        ("x", "E0109", 1),
        ("a + 1 = 2", "E0109", 1),
        ("x * x = 1", "E0109", 1),
        ("G a", "E0110", 1),
        ("a U b", "E0110", 3),
        ("next(a')", "E0110", 1),
        ("X X a", "E0110", 1),
        ("1 < x < 3", "E0101", 7),
        ("a $ b", "E0101", 3),
    ],
)
def test_infix_diagnostics(line, code, col):
    with pytest.raises(SpeccError) as ei:
        one(line)
    d = ei.value.diagnostics[0]
    assert d.code == code, d
    assert (d.span.line, d.span.col) == (11, col), d


@pytest.mark.parametrize(
    "decl, code",
    [
        ("[INPUT]\nx:3...1\n", "E0106"),
        ("[INPUT]\nx:0..3\n", "E0106"),
        ("[INPUT]\nx:a...3\n", "E0106"),
        ("[INPUT]\nX\n", "E0106"),
        ("[INPUT]\na@b\n", "E0106"),
        ("[INPUT]\na\n[OUTPUT]\na\n", "E0106"),
        ("[INPUT]\na\n[ENV_TRANS]\nc' & a\n[OUTPUT]\nc\n", "E0103"),
        ("[INPUT]\na\n[ENV_INIT]\nc\n[OUTPUT]\nc\n", "E0103"),
        ("[INPUT]\na\n[ENV_TRANS]\nX (c & a)\n[OUTPUT]\nc\n", "E0103"),
        ("[INPUT]\na\n[SYS_INIT]\nnext(a)\n[OUTPUT]\nc\n", "E0103"),
    ],
)
def test_declaration_diagnostics(decl, code):
    with pytest.raises(SpeccError) as ei:
        parse_structuredslugs(decl)
    assert ei.value.diagnostics[0].code == code


def test_long_lines_are_iterative():
    n = 50_000
    g = parse_structuredslugs(
        HEAD
        + "[SYS_TRANS]\n"
        + " & ".join(["a"] * n)
        + "\n"
        + "(" * 5000
        + "a"
        + ")" * 5000
        + "\n"
        + "!" * 20000
        + "a\n"
    )
    assert len(g.sys_safety) == 3


def _pairs(bench):
    specs = bench / "specs"
    for f in sorted(specs.rglob("*.structure*slugs")):
        base = f.name.rsplit(".", 1)[0] + ".slugsin"
        for c in (f.with_name(base), f.parent.parent / base):
            if c.is_file():
                yield f, c
                break


def _check_pairs(max_size):
    bench = bench_dir()
    rng = random.Random(3)
    n = 0
    for f, c in _pairs(bench):
        if f.stat().st_size > max_size:
            continue
        g1 = read_structuredslugs(f)
        g2 = read_slugsin(c)
        assert compare(g1, g2, rng, 60, slugs_bits(g1)) == [], f.name
        n += 1
    return n


def test_agrees_with_slugs_compiler_output():
    """Each shared .structuredslugs file (up to 8 kB; all of them in the slow variant) against
    the .slugsin that SLUGS' compiler made from it: every section's conjunction and every goal
    agree on random in-range assignments (SLUGS' own integer semantics, checked)."""
    assert _check_pairs(8_000) >= 40


@pytest.mark.slow
def test_agrees_with_slugs_compiler_output_all():
    assert _check_pairs(10**9) >= 60
