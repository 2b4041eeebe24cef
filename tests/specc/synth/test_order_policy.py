"""The static order chosen for SLUGS' bit-level games (``resolve_auto``): the blocked word order
(``"words"``) on games written clause by clause, the fallback when that order outgrows the
formulas while the relations are built, and the same winning region under every order."""

import io
import sys
from pathlib import Path

import pytest

import specc.synth.engine as engine
from bench import navgen
from specc.slugs.slugsin import parse_slugsin, read_slugsin
from specc.synth import SynthOptions, solve
from specc.synth.options import resolve_auto

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bench import BENCH, SPECS, needs_bench  # noqa: E402


def _nav(p):
    f = io.StringIO()
    navgen.write(p, f)
    return parse_slugsin(f.getvalue(), f"{p.name}.slugsin")


@pytest.mark.parametrize(
    "p", [navgen.Params(5, 5), navgen.Params(5, 6, collide_belief=True)], ids=lambda p: p.name
)
def test_navigation_games_get_the_word_order_and_the_same_region(p):
    game = _nav(p)
    auto = resolve_auto(game, SynthOptions())
    assert (auto.order, auto.reorder) == ("words", "off") and auto.reorder_at > 0
    got = solve(game, SynthOptions(progress=False))
    for other in (
        SynthOptions(reorder="dynamic", progress=False),
        SynthOptions(order="interleave", reorder="off", progress=False),
    ):
        res = solve(game, other)
        assert res.realizable == got.realizable
        assert res.count_winning() == got.count_winning()


@needs_bench
def test_an_order_that_explodes_in_the_build_is_abandoned(monkeypatch):
    """cinderella_stepmother adds the stepmother's words to the buckets: under the blocked word
    order its adders outgrow the formulas, the engine rebuilds under the general policy, and
    the verdict is SLUGS'."""
    name = "slugs_generated/cinderella_stepmother_n5c2_6_by_4.slugsin"
    want = next(s["verdict"] for s in SPECS if s["file"] == name)
    calls = []

    def spy(game, opts, words=True):
        calls.append(words)
        return resolve_auto(game, opts, words)

    monkeypatch.setattr(engine, "resolve_auto", spy)
    res = solve(read_slugsin(BENCH / "specs" / name), SynthOptions(progress=False))
    assert calls == [True, False]
    assert ("realizable" if res.realizable else "unrealizable") == want


def test_without_cudd_the_word_order_is_not_tried():
    """The fallback reads CUDD's reordering count; another backend keeps the old rule."""
    game = _nav(navgen.Params(5, 5))
    assert resolve_auto(game, SynthOptions(backend="autoref")).order != "words"
