"""Scaling: a linear-size, non-recursive front end (a recursive one fails on a few hundred
conjuncts in one formula, and a grid map needs O(cells) clauses)."""

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from gen import big_spec, deep_nesting, wide_conjunction  # noqa: E402

from specc.ir import expr as X  # noqa: E402
from specc.pipeline import check_files, load_games  # noqa: E402


def _load(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_wide_conjunction_is_one_flat_node(tmp_path):
    p = _load(tmp_path, "wide.spec", wide_conjunction(20_000))
    (g,) = load_games(str(p))
    e = g.sys_safety[0].expr
    assert isinstance(e, X.And) and len(e.args) == 20_000


def test_deep_nesting_does_not_recurse(tmp_path):
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(400)  # far below the nesting depth: any recursion would fail
    try:
        p = _load(tmp_path, "deep.spec", deep_nesting(3_000))
        (g,) = load_games(str(p))
    finally:
        sys.setrecursionlimit(old)
    n = sum(1 for _ in X.postorder(g.sys_safety[0].expr))
    assert n == 2 * 3_000 - 1  # 3,000 variable nodes, 2,999 implications


def test_5000_line_spec_checks_clean(tmp_path):
    """Timing lives in bench/check_bench.py (benchmarks are never timed tests)."""
    p = _load(tmp_path, "big.spec", big_spec(5000))
    diags = check_files([str(p)])
    assert [d for d in diags if d.code.startswith("E")] == []


@pytest.mark.slow
def test_100k_conjuncts(tmp_path):
    p = _load(tmp_path, "wide.spec", wide_conjunction(100_000))
    (g,) = load_games(str(p))
    assert len(g.sys_safety[0].expr.args) == 100_000
