"""The .slugsin reader: constructs, DAG sharing, spans and diagnostics."""

import random
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.evaluate import evaluate  # noqa: E402

from specc.diagnostics import SpeccError  # noqa: E402
from specc.ir import And, Not, Xor  # noqa: E402
from specc.ir.types import Owner  # noqa: E402
from specc.slugs import parse_slugsin  # noqa: E402

HEAD = "[INPUT]\na\nb\n\n[OUTPUT]\nc\n"


def test_sections_clauses_and_spans():
    g = parse_slugsin(
        HEAD + "[ENV_INIT]\n! a\n# comment\n[SYS_TRANS]\n^ c' a'\n| a c\n"
        "[SYS_LIVENESS]\nc\n[ENV_LIVENESS]\n& a b\n",
        "f.slugsin",
    )
    assert [v.name for v in g.inputs] == ["a", "b"] and [v.name for v in g.outputs] == ["c"]
    assert g.variables[0].owner is Owner.ENV
    assert len(g.env_init) == 1 and len(g.sys_safety) == 2
    assert len(g.sys_liveness) == 1 and len(g.env_liveness) == 1
    c = g.sys_safety[1]
    assert (c.span.path, c.span.line, c.span.col) == ("f.slugsin", 12, 1)
    assert isinstance(g.sys_safety[0].expr, Xor)
    assert g.name == "f"


def test_buffers_share_nodes_and_mean_the_last_element():
    g = parse_slugsin(HEAD + "[SYS_TRANS]\n$ 3 ^ a b & ? 0 c | ? 1 ? 0\n")
    e = g.sys_safety[0].expr  # (a^b) | ((a^b) & c)
    first = e.args[0].args[0]
    assert isinstance(first, Xor)
    assert e.args[1] is first  # `? 0` is the same object, not a copy
    for a in (0, 1):
        for b in (0, 1):
            for c in (0, 1):
                assert evaluate(e, {"a": a, "b": b, "c": c}) == int(((a ^ b) & c) | (a ^ b))


def test_nested_buffers_have_their_own_scope():
    g = parse_slugsin(HEAD + "[SYS_TRANS]\n$ 2 a $ 2 b & ? 0 ? 0\n")
    e = g.sys_safety[0].expr  # inner buffer: [b, b & b]
    assert isinstance(e, And) and e.args[0].name == "b" and e.args[1].name == "b"


def test_deep_line_is_iterative():
    n = 100_000
    line = "& a " * n + "b"
    g = parse_slugsin(HEAD + "[SYS_TRANS]\n" + line + "\n" + "! " * n + "a\n")
    e = g.sys_safety[1].expr
    depth = 0
    while isinstance(e, Not):
        e, depth = e.arg, depth + 1
    assert depth == n


@pytest.mark.parametrize(
    "text, code, line, col",
    [
        ("[SYS_TRANS]\n& a\n", "E0101", 8, 4),
        ("[SYS_TRANS]\na b\n", "E0101", 8, 3),
        ("[SYS_TRANS]\n& a zz\n", "E0102", 8, 5),
        ("[ENV_TRANS]\n| a c'\n", "E0103", 8, 5),
        ("[ENV_INIT]\nc\n", "E0103", 8, 1),
        ("[SYS_INIT]\na'\n", "E0103", 8, 1),
        ("[FOO]\n", "E0104", 7, 1),
        ("[OUTPUT_S]\nq\n", "E0104", 7, 1),
        ("[INPUT]\na\n", "E0106", 8, 1),
        ("[INPUT]\nx'\n", "E0106", 8, 1),
        ("[SYS_TRANS]\n$ 2 a ? 1\n", "E0107", 8, 7),
        ("[SYS_TRANS]\n? 0\n", "E0107", 8, 1),
        ("[SYS_TRANS]\n$ 0\n", "E0107", 8, 3),
        ("[SYS_TRANS]\n$ x a\n", "E0107", 8, 1),
    ],
)
def test_diagnostics(text, code, line, col):
    with pytest.raises(SpeccError) as ei:
        parse_slugsin(HEAD + text, "bad.slugsin")
    d = ei.value.diagnostics[0]
    assert d.code == code, d
    assert (d.span.path, d.span.line, d.span.col) == ("bad.slugsin", line, col), d
    assert d.message and d.help


def test_line_outside_sections():
    with pytest.raises(SpeccError) as ei:
        parse_slugsin("a\n[INPUT]\na\n")
    assert ei.value.diagnostics[0].code == "E0105"


def test_missing_file_and_binary_file(tmp_path):
    from specc.slugs import read_slugsin

    with pytest.raises(SpeccError) as ei:
        read_slugsin(tmp_path / "nope.slugsin")
    assert ei.value.diagnostics[0].code == "E0108"
    p = tmp_path / "bin.slugsin"
    p.write_bytes(b"[INPUT]\n\xff\xfe\n")
    with pytest.raises(SpeccError) as ei:
        read_slugsin(p)
    assert ei.value.diagnostics[0].span.line == 2


def test_random_prefix_formulas_evaluate_like_python():
    rng = random.Random(7)
    for _ in range(200):
        toks, py = _rand(rng, 4)
        g = parse_slugsin(HEAD + "[SYS_TRANS]\n" + " ".join(toks) + "\n")
        for a in (0, 1):
            for b in (0, 1):
                v = {"a": a, "b": b, "c": 1, "a'": 1 - a, "c'": b}
                assert evaluate(g.sys_safety[0].expr, v) == int(
                    eval(py, {}, dict(v, ap=1 - a, cp=b))
                )


def _rand(rng, d):
    if d == 0 or rng.random() < 0.3:
        t = rng.choice(["a", "b", "c", "1", "0", "a'", "c'"])
        return [t], {"1": "True", "0": "False", "a'": "ap", "c'": "cp"}.get(t, t)
    op = rng.choice("!&|^")
    if op == "!":
        t, p = _rand(rng, d - 1)
        return ["!"] + t, f"(not {p})"
    t1, p1 = _rand(rng, d - 1)
    t2, p2 = _rand(rng, d - 1)
    py = {"&": "and", "|": "or", "^": "!="}[op]
    return [op] + t1 + t2, f"(bool({p1}) {py} bool({p2}))"
