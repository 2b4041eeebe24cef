"""Lowering against independent oracles.

1. Random IR games (tests/oracles/randgames.py) are printed as .spec text by a printer written
   here, loaded back through the whole front end, and compared with the original on random
   assignments by the explicit evaluator (tests/oracles/equiv.py).
2. Hand-written source formulas are compared with Python lambdas that state their meaning
   directly (macros, quantifiers, enums, if-then-else, next).
"""

import random
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # tests/ (for oracles)
from oracles.equiv import compare  # noqa: E402
from oracles.evaluate import evaluate  # noqa: E402
from oracles.randgames import random_game  # noqa: E402

from specc.diagnostics import SpeccError  # noqa: E402
from specc.ir import expr as X  # noqa: E402
from specc.ir.types import BoolType, EnumType  # noqa: E402
from specc.pipeline import load_games  # noqa: E402

KW = {
    "env_init": "assume initially",
    "sys_init": "guarantee initially",
    "env_safety": "assume always",
    "sys_safety": "guarantee always",
    "env_liveness": "assume always eventually",
    "sys_liveness": "guarantee always eventually",
}


def to_text(e) -> str:
    out = {}
    for n in X.postorder(e):
        c = [out[id(k)] for k in n.children()]
        if isinstance(n, X.Const):
            if isinstance(n.value, bool):
                s = "true" if n.value else "false"
            else:
                s = f"({n.value})" if n.value < 0 else str(n.value)
        elif isinstance(n, X.Var):
            s = n.name + ("'" if n.primed else "")
        elif isinstance(n, X.Not):
            s = f"!({c[0]})"
        elif isinstance(n, X.And):
            s = "(" + " && ".join(c) + ")"
        elif isinstance(n, X.Or):
            s = "(" + " || ".join(c) + ")"
        elif isinstance(n, X.Implies):
            s = f"({c[0]} -> {c[1]})"
        elif isinstance(n, X.Iff):
            s = f"({c[0]} <-> {c[1]})"
        elif isinstance(n, X.Xor):
            s = f"!({c[0]} <-> {c[1]})"
        elif isinstance(n, X.Ite):
            s = f"(if {c[0]} then {c[1]} else {c[2]})"
        elif isinstance(n, X.Cmp):
            # `+ 0` keeps deliberate out-of-range constants of the random games legal
            s = f"({c[0]} + 0 {n.op} {c[1]} + 0)"
        elif isinstance(n, X.Arith):
            s = f"({c[0]} {n.op} {c[1]})"
        else:
            raise TypeError(n)
        out[id(n)] = s
    return out[id(e)]


def game_to_spec(g) -> str:
    lines = [f"spec {g.name};"]
    for v in g.variables:
        t = v.type
        ty = (
            "bool"
            if isinstance(t, BoolType)
            else ("{" + ", ".join(t.values) + "}" if isinstance(t, EnumType) else f"{t.lo}..{t.hi}")
        )
        lines.append(f"{v.owner.value} {v.name}: {ty};")
    for s, clauses in g.sections():
        for c in clauses:
            lines.append(f"{KW[s]} {to_text(c.expr)};")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("seed", range(60))
def test_random_games_round_trip(seed, tmp_path):
    g = random_game(seed)
    p = tmp_path / f"{g.name}.spec"
    p.write_text(game_to_spec(g))
    try:
        (g2,) = load_games(str(p))
    except SpeccError as e:
        pytest.fail(f"{e}\n{p.read_text()}")
    assert [v.name for v in g2.variables] == [v.name for v in g.variables]
    assert [v.type for v in g2.variables] == [v.type for v in g.variables]
    problems = compare(g, g2, random.Random(seed), n=300)
    assert not problems, (problems, p.read_text())


SRC = """
const N = 3;
env e: bool;
env k: -2..2;
sys x: 0..N;
sys m: {idle, run, halt};
define near(a, b) := a - b <= 1 && b - a <= 1;
define running := m == run;
guarantee always near(x, x');
guarantee always next(running) -> x' != x;
guarantee always forall i in 0..N: x == i -> x' >= i - 1;
guarantee always exists v in {idle, halt}: m' == v || e';
guarantee always x' == (if e then x else N - x);
guarantee always 2 * x - k >= -2 && -x <= 0;
guarantee always m' = (if k > 0 then run else idle) || k == 0;
"""

MEANING = [
    lambda s: abs(s["x"] - s["x'"]) <= 1,
    lambda s: (not s["m'"] == 1) or s["x'"] != s["x"],
    lambda s: all((not s["x"] == i) or s["x'"] >= i - 1 for i in range(4)),
    lambda s: s["m'"] in (0, 2) or bool(s["e'"]),
    lambda s: s["x'"] == (s["x"] if s["e"] else 3 - s["x"]),
    lambda s: 2 * s["x"] - s["k"] >= -2 and -s["x"] <= 0,
    lambda s: s["m'"] == (1 if s["k"] > 0 else 0) or s["k"] == 0,
]


def test_source_formulas_mean_what_they_say(tmp_path):
    p = tmp_path / "m.spec"
    p.write_text(SRC)
    (g,) = load_games(str(p))
    assert len(g.sys_safety) == len(MEANING)
    rng = random.Random(1)
    doms = {"e": range(2), "k": range(-2, 3), "x": range(4), "m": range(3)}
    for _ in range(3000):
        s = {}
        for n, d in doms.items():
            s[n] = rng.choice(d)
            s[n + "'"] = rng.choice(d)
        for c, f in zip(g.sys_safety, MEANING):
            assert bool(evaluate(c.expr, s)) == f(s), (c.label, s)


def test_sections_labels_spans_and_names(tmp_path):
    p = tmp_path / "corr.spec"
    p.write_text(
        "env d: bool;\nsys x: 0..2;\nassume initially d;\nassume fair: always "
        "eventually d;\nguarantee initially x == 0;\nguarantee step: always x' >= x "
        "|| d;\nguarantee always eventually x == 2;\n"
    )
    (g,) = load_games(str(p))
    assert g.name == "corr"
    assert [len(getattr(g, s)) for s, _ in g.sections()] == [1, 1, 0, 1, 1, 1]
    assert g.env_liveness[0].label == "assume 'fair'"
    assert g.sys_safety[0].label == "guarantee 'step'"
    assert g.sys_liveness[0].label.startswith("guarantee at ")
    sp = g.sys_safety[0].span
    assert (sp.line, sp.col) == (6, 1) and sp.path == str(p)
    assert g.validate() == []


def test_spec_name_and_enum_types(tmp_path):
    p = tmp_path / "x.spec"
    p.write_text(
        "spec robot;\nsys h: {N, E, S, W};\nenv w: {N, E, S, W};\nguarantee always h' == w';\n"
    )
    (g,) = load_games(str(p))
    assert g.name == "robot"
    assert g.variable("h").type == EnumType(("N", "E", "S", "W"))
    c = g.sys_safety[0].expr
    assert isinstance(c, X.Cmp) and c.lhs.primed and c.rhs.primed


def test_imports_are_read_once_and_inlined(tmp_path):
    (tmp_path / "lib").mkdir()
    (tmp_path / "lib" / "a.spec").write_text("define f(z) := z + 1;\n")
    (tmp_path / "lib" / "b.spec").write_text('import "a.spec";\nconst K = 2;\n')
    (tmp_path / "main.spec").write_text(
        'import "lib/a.spec";\nimport "lib/b.spec";\nsys x: 0..K;\nguarantee always x\' == f(0);\n'
    )
    (g,) = load_games(str(tmp_path / "main.spec"))
    assert [v.name for v in g.variables] == ["x"]
    assert evaluate(g.sys_safety[0].expr, {"x": 0, "x'": 1})


def test_errors_are_collected(tmp_path):
    p = tmp_path / "bad.spec"
    p.write_text(
        "sys x: 0..3;\nguarantee always y;\nguarantee always x == 9;\n"
        "guarantee always x x;\nguarantee eventually x == 1;\n"
    )
    with pytest.raises(SpeccError) as ei:
        load_games(str(p))
    assert ei.value.exit_code == 1
    codes = [d.code for d in ei.value.diagnostics]
    assert codes == ["E1101", "E1201", "E1304", "E1404"], codes
