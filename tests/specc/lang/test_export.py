"""`specc export`: for every shipped spec, exporting to .slugsin (and, where expressible, to
.structuredslugs) and solving that gives the same verdict as solving the .spec directly; the
json dump rebuilds an equivalent game (checked by the explicit evaluator oracle)."""

import contextlib
import io
import json
import random
import re
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
sys.path.insert(0, str(Path(__file__).resolve().parents[2]))  # tests/ (for oracles)
from oracles.equiv import compare  # noqa: E402
from shipped import ROOT, shipped_specs  # noqa: E402

from specc.cli import main  # noqa: E402
from specc.ir import Clause, Game, Variable  # noqa: E402
from specc.ir import expr as X  # noqa: E402
from specc.ir.types import BoolType, EnumType, IntType, Owner  # noqa: E402
from specc.pipeline import load_games  # noqa: E402


def _param(p):
    """Specs with domain blocks build navigation/action games (seconds to minutes): slow."""
    text = p.read_text()
    heavy = re.search(r"^\s*(map|robot|locomotion)\b", text, re.M)
    return pytest.param(p, id=p.name, marks=[pytest.mark.slow] if heavy else [])


SPECS = [_param(p) for p in shipped_specs() if "lib" not in p.parts]


def export(fmt, path, out):
    o, e = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(o), contextlib.redirect_stderr(e):
        rc = main(["export", "--format", fmt, str(path), "-o", str(out)])
    assert rc == 0, e.getvalue()
    return Path(out).read_text()


def verdict(game):
    from specc.synth import SynthOptions, solve

    return solve(game, SynthOptions(strategy="none")).realizable


@pytest.mark.parametrize("path", SPECS)
def test_slugsin_export_same_verdict(path, tmp_path):
    from specc.slugs import read_slugsin, read_structuredslugs

    (game, *_rest) = load_games(str(path))
    want = verdict(game)
    out = tmp_path / f"{game.name}.slugsin"
    export("slugsin", path, out)
    assert verdict(read_slugsin(str(out))) == want
    # every shipped spec is expressible in .structuredslugs (the writer's refusals, E0120, are
    # tested on games made for them in tests/specc/slugs/test_writers.py): a failure is a failure
    out2 = tmp_path / f"{game.name}.structuredslugs"
    export("structuredslugs", path, out2)
    assert verdict(read_structuredslugs(str(out2))) == want


def test_an_unrealizable_spec_stays_unrealizable(tmp_path):
    p = tmp_path / "u.spec"
    p.write_text(
        "env e: bool;\nsys x: bool;\nguarantee always x' <-> !e';\n"
        "guarantee always eventually x;\nguarantee always eventually e;\n"
    )
    (g,) = load_games(str(p))
    assert verdict(g) is False
    from specc.slugs import read_slugsin

    out = tmp_path / "u.slugsin"
    export("slugsin", p, out)
    assert verdict(read_slugsin(str(out))) is False


def from_json(data) -> Game:
    owners = {"env": Owner.ENV, "sys": Owner.SYS}
    variables = []
    for v in data["variables"]:
        t = (
            BoolType()
            if v["type"] == "bool"
            else IntType(v["lo"], v["hi"])
            if v["type"] == "int"
            else EnumType(tuple(v["values"]))
        )
        variables.append(Variable(v["name"], t, owners[v["owner"]]))
    built = []
    kinds = {"not": X.Not, "implies": X.Implies, "iff": X.Iff, "xor": X.Xor, "ite": X.Ite}
    for n in data["nodes"]:
        k = n["k"]
        if k == "const":
            e = X.Const(n["value"])
        elif k == "var":
            e = X.Var(n["name"], n["primed"])
        else:
            args = [built[i] for i in n["args"]]
            if k in ("and", "or"):
                e = (X.And if k == "and" else X.Or)(tuple(args))
            elif k in ("cmp", "arith"):
                e = (X.Cmp if k == "cmp" else X.Arith)(n["op"], *args)
            else:
                e = kinds[k](*args)
        built.append(e)
    secs = {
        s: tuple(Clause(built[c["expr"]], label=c["label"]) for c in cl)
        for s, cl in data["sections"].items()
    }
    return Game(data["name"], tuple(variables), **secs)


@pytest.mark.parametrize("path", SPECS)
def test_json_export_rebuilds_an_equivalent_game(path, tmp_path):
    (game, *_rest) = load_games(str(path))
    text = export("json", path, tmp_path / "g.json")
    data = json.loads(text)
    assert data["format"] == "specc-game" and data["name"] == game.name
    g2 = from_json(data)
    assert [v.to_json() for v in g2.variables] == [v.to_json() for v in game.variables]
    assert compare(game, g2, random.Random(0), n=200) == []
    # deterministic, no absolute paths
    assert export("json", path, tmp_path / "h.json") == text
    assert str(ROOT) not in text


def test_export_of_a_bad_spec_is_exit_2(tmp_path):
    p = tmp_path / "bad.spec"
    p.write_text("sys x: bool;\nguarantee always y;\n")
    o, e = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(o), contextlib.redirect_stderr(e):
        rc = main(["export", "--format", "json", str(p)])
    assert rc == 2 and "E1201" in e.getvalue()
