"""Vacuity warnings, each on a small spec written for it, with its code, at the clause it is
about; the explicit evaluator (tests/oracles) confirms the facts each warning states."""

import itertools
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.evaluate import compile_conj, compile_expr  # noqa: E402

from specc.analysis.vacuity import check, diagnostics  # noqa: E402
from specc.diagnostics.registry import lookup  # noqa: E402
from specc.pipeline import load_games  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]

SPECS = {
    "no_guarantees": """spec nog;
env a: bool;
assume always eventually a;
""",
    "env_init_false": """spec einit;
env a: 0..3;
sys b: bool;
assume initially a > 1 && a < 2;
guarantee always eventually b;
""",
    "no_env_move": """spec deadenv;
env a: bool;
sys b: bool;
assume initially a;
assume stay: always a -> a';
assume flip: always a -> !a';
guarantee always eventually b;
""",
    "unmeetable": """spec unmeet;
env a: 0..3;
sys b: bool;
assume initially a == 0;
assume up: always a' >= a;
assume fair: always eventually a == 0;
assume fair2: always eventually a == 3;
guarantee always eventually b;
""",
    "redundant": """spec redundant;
env a: bool;
sys b: bool;
assume always eventually a;
guarantee g1: always b' == a';
guarantee g2: always a' -> b';
guarantee taut: always b' || !b';
guarantee l1: always eventually b && a;
guarantee l2: always eventually b;
""",
}


def findings(tmp_path, key):
    p = tmp_path / f"{key}.spec"
    p.write_text(SPECS[key])
    game = load_games(str(p))[0]
    return game, check(game)


def by_code(fs):
    out = {}
    for f in fs:
        out.setdefault(f.code, []).append(f)
    return out


def test_no_guarantees(tmp_path):
    game, fs = findings(tmp_path, "no_guarantees")
    assert [f.code for f in fs] == ["W1602"]


def test_unsatisfiable_initial_assumption(tmp_path):
    game, fs = findings(tmp_path, "env_init_false")
    assert "W1630" in by_code(fs)
    f = compile_conj(game.env_init)
    assert not any(f({"a": a}) for a in range(4))


def test_no_environment_move_from_the_initial_state(tmp_path):
    game, fs = findings(tmp_path, "no_env_move")
    (w,) = by_code(fs)["W1631"]
    # both assumptions together leave no move from a = true; each alone does not
    labels = {game.env_safety[w.clause[1]].label} | {game.env_safety[k[1]].label for k in w.others}
    assert labels == {"assume 'stay'", "assume 'flip'"}
    safe = compile_conj(game.env_safety)
    assert not any(safe({"a": 1, "b": b, "a'": a2}) for b in (0, 1) for a2 in (0, 1))


def test_assumptions_unmeetable_even_cooperatively(tmp_path):
    game, fs = findings(tmp_path, "unmeetable")
    assert "W1632" in by_code(fs)
    # brute force: from a = 0, a never decreases, so a == 0 and a == 3 cannot both recur
    up = compile_expr(game.env_safety[0].expr)
    assert all(not up({"a": a, "a'": b}) for a in range(4) for b in range(a))


def test_guarantees_never_constraining_or_implied(tmp_path):
    game, fs = findings(tmp_path, "redundant")
    codes = by_code(fs)
    never = {game.sys_safety[f.clause[1]].label for f in codes["W1634"]}
    assert never == {"guarantee 'taut'"}
    implied = {getattr(game, f.clause[0])[f.clause[1]].label: f for f in codes["W1633"]}
    assert set(implied) == {"guarantee 'g2'", "guarantee 'l2'"}
    # the oracle: g1 -> g2 on every valuation, and not the other way round
    g1, g2 = (compile_expr(game.sys_safety[i].expr) for i in (0, 1))
    vals = [dict(zip(("a'", "b'"), t)) for t in itertools.product((0, 1), repeat=2)]
    assert all(g2(v) for v in vals if g1(v)) and not all(g1(v) for v in vals if g2(v))


@pytest.mark.parametrize("spec", ["specs/corridor.spec", "specs/nav_two_rooms.spec"])
def test_shipped_specs_have_no_vacuity(spec):
    game = load_games(str(ROOT / spec))[0]
    assert check(game) == []


def test_every_vacuity_code_is_explained(tmp_path):
    for key in SPECS:
        game, fs = findings(tmp_path, key)
        for d in diagnostics(game, fs):
            assert lookup(d.code) is not None
            assert d.severity.value == "warning"
