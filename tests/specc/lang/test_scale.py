"""Scaling: linear-size, non-recursive front end (DESIGN.md sec. 5: omega fails at ~350
conjuncts; a grid map needs O(cells) clauses)."""
import sys
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from gen import big_spec, deep_nesting, wide_conjunction  # noqa: E402

from specc.ir import expr as X  # noqa: E402
from specc.lang import check_files, load_games  # noqa: E402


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


def test_5000_line_spec_checks_quickly(tmp_path):
    """The issue's bar is 2 s on a quiet machine (see the benchmark); here a generous bound
    that still catches quadratic behaviour on a loaded CI machine."""
    p = _load(tmp_path, "big.spec", big_spec(5000))
    t = time.perf_counter()
    diags = check_files([str(p)])
    dt = time.perf_counter() - t
    assert [d for d in diags if d.code.startswith("E")] == []
    assert dt < 15, dt


@pytest.mark.slow
def test_benchmark_check_5000_lines(tmp_path):
    """`specc check` on a generated 5,000-line spec, as a user runs it (fresh process,
    interpreter start-up included). The bar (2 s) is checked on CPU time, which a loaded shared
    machine does not inflate the way it inflates wall time; both are printed."""
    import resource
    import subprocess
    p = _load(tmp_path, "big.spec", big_spec(5000))
    root = Path(__file__).resolve().parents[3]
    walls, cpus = [], []
    for _ in range(3):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t = time.perf_counter()
        r = subprocess.run([sys.executable, "-m", "specc", "check", str(p)], cwd=root,
                           capture_output=True, text=True)
        walls.append(time.perf_counter() - t)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
        assert r.returncode == 0, r.stdout + r.stderr
    print(f"specc check, 5000 lines: wall best {min(walls):.2f} s, CPU best {min(cpus):.2f} s "
          f"(load average {__import__('os').getloadavg()[0]:.1f})")
    assert min(cpus) < 2.0


@pytest.mark.slow
def test_100k_conjuncts(tmp_path):
    p = _load(tmp_path, "wide.spec", wide_conjunction(100_000))
    (g,) = load_games(str(p))
    assert len(g.sys_safety[0].expr.args) == 100_000
