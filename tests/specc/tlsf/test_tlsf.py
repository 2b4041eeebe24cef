"""TLSF: write -> read gives the same game.

- every shipped spec's plain GR(1) game (no map): the same verdict and the same number of
  winning states, solved by specc, from the typed read (integers given back), and the same
  verdict from the Boolean read (one variable per bit, out-of-range patterns included);
- random small games: every section equal on random assignments (explicit evaluator), and the
  same verdict from the brute-force solver (tests/oracles, no BDDs) for the Boolean read;
- hand-written TLSF in SYNTCOMP's style, and the diagnostics of what the reader refuses.
"""

import random
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.equiv import compare  # noqa: E402
from oracles.randgames import random_game  # noqa: E402

from specc.diagnostics import SpeccError  # noqa: E402
from specc.ir import InitMode  # noqa: E402
from specc.ir.types import BoolType, EnumType  # noqa: E402
from specc.pipeline import load_games  # noqa: E402
from specc.synth import SynthOptions, solve  # noqa: E402
from specc.tlsf import parse_tlsf, write_tlsf  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]


def _boolean(text: str) -> str:
    """The same TLSF without specc's variable comments: every signal a Boolean."""
    return text.replace("// specc-variable:", "// (dropped):")


def _bits(game):
    """Assignments of ``game`` (integers) to its TLSF signals: offset binary, LSB first,
    ``x@i`` (written out here, not taken from specc.tlsf)."""

    def to2(v):
        out = {}
        for var in game.variables:
            t = var.type
            for p in ("", "'"):
                val = v[var.name + p]
                if isinstance(t, BoolType):
                    out[var.name + p] = int(bool(val))
                    continue
                lo, hi = (0, len(t.values) - 1) if isinstance(t, EnumType) else (t.lo, t.hi)
                for i in range((hi - lo).bit_length()):
                    out[f"{var.name}@{i}{p}"] = ((val - lo) >> i) & 1
        return out

    return to2


def _plain_games():
    files = sorted((ROOT / "specs").glob("*.spec")) + sorted((ROOT / "examples").glob("*.spec"))
    files += sorted((ROOT / "specs").glob("*.structuredslugs"))
    out = []
    for f in files:
        text = f.read_text(encoding="utf-8")
        if any(kw in text for kw in ("\nmap ", "\nrobot ", "\nlocomotion ")):
            continue  # navigation / action games: the slow test below
        out += [(f.name, g) for g in load_games(str(f))]
    return out


PLAIN = _plain_games()


def test_the_plain_shipped_games_are_there():
    assert {n for n, _ in PLAIN} >= {"corridor.spec", "patrol.spec", "warehouse.spec"}
    assert len(PLAIN) >= 6


def _same_game(g):
    text = write_tlsf(g)
    typed = parse_tlsf(text, f"{g.name}.tlsf")
    assert [(v.name, v.type, v.owner) for v in typed.variables] == [
        (v.name, v.type, v.owner) for v in g.variables
    ]
    r0 = solve(g, SynthOptions())
    r1 = solve(typed, SynthOptions())
    assert (r1.realizable, r1.stats["winning_states"]) == (
        r0.realizable,
        r0.stats["winning_states"],
    ), g.name
    boolean = parse_tlsf(_boolean(text), f"{g.name}.tlsf")
    assert all(isinstance(v.type, BoolType) for v in boolean.variables)
    assert solve(boolean, SynthOptions()).realizable == r0.realizable
    return text


@pytest.mark.parametrize("name,game", PLAIN, ids=[f"{n}:{g.name}" for n, g in PLAIN])
def test_shipped_plain_spec_round_trip(name, game):
    text = _same_game(game)
    assert "SEMANTICS:   Mealy,Strict" in text
    again = (
        [g for g in load_games(str(ROOT / "specs" / name)) if g.name == game.name]
        if (ROOT / "specs" / name).exists()
        else [game]
    )
    assert write_tlsf(again[0]) == text  # deterministic: a function of the game


@pytest.mark.slow
@pytest.mark.parametrize("spec", ["nav_two_rooms.spec", "nav_pick_place.spec", "action_paper.spec"])
def test_shipped_domain_spec_round_trip(spec):
    for g in load_games(str(ROOT / "specs" / spec)):
        _same_game(g)


@pytest.mark.parametrize("seed", range(40))
def test_random_games_are_equal_section_by_section(seed):
    g = random_game(seed, max_side=16, depth=4)
    text = write_tlsf(g)
    rng = random.Random(seed)
    assert compare(g, parse_tlsf(text), rng, 150) == []
    assert compare(g, parse_tlsf(_boolean(text)), rng, 150, _bits(g)) == []


@pytest.mark.parametrize("seed", range(25))
def test_random_games_keep_the_verdict_at_bit_level(seed):
    g = random_game(seed + 700, max_side=6, depth=3)
    gb = parse_tlsf(_boolean(write_tlsf(g)))
    assert BruteForce(g, InitMode.SLUGS).realizable() == BruteForce(gb, InitMode.SLUGS).realizable()


ARBITER = """
// a two-client arbiter in SYNTCOMP's style
INFO {
  TITLE:       "arbiter"
  DESCRIPTION: "mutual exclusion, every request granted"
  SEMANTICS:   Mealy
  TARGET:      Mealy
}
MAIN {
  INPUTS { r0; r1; }
  OUTPUTS { g0; g1; }
  ASSUMPTIONS {
    G F !r0;
  }
  GUARANTEES {
    !g0 && !g1;
    G !(g0 && g1);
    G F (r0 -> g0) && G F (r1 -> g1);
  }
}
"""


def test_syntcomp_style_file():
    g = parse_tlsf(ARBITER)
    assert [v.name for v in g.inputs] == ["r0", "r1"]
    assert (len(g.sys_init), len(g.sys_safety), len(g.sys_liveness)) == (2, 1, 2)  # conjuncts split
    assert len(g.env_liveness) == 1
    assert BruteForce(g).realizable() is True
    assert solve(g, SynthOptions()).realizable is True


@pytest.mark.parametrize(
    "change,code",
    [
        (("G !(g0 && g1);", "G (r0 -> F g0);"), "E0153"),  # response: not GR(1)
        (("G !(g0 && g1);", "G (g0 U g1);"), "E0153"),
        (("G !(g0 && g1);", "X X g0;"), "E0153"),
        (("G !(g0 && g1);", "G !(g0 && g2);"), "E0151"),
        (("SEMANTICS:   Mealy", "SEMANTICS:   Moore"), "E0152"),
        (("INPUTS { r0; r1; }", "INPUTS { r[2]; }"), "E0152"),
        (("G !(g0 && g1);", "G !(g0 && g1;"), "E0150"),
        (("G !(g0 && g1);", "G !(g0 $ g1);"), "E0150"),
    ],
)
def test_what_the_reader_refuses(change, code):
    text = ARBITER
    with pytest.raises(SpeccError) as e:
        parse_tlsf(text.replace(*change), "arb.tlsf")
    d = e.value.diagnostics[0]
    assert d.code == code, d
    assert d.span is not None and d.span.path == "arb.tlsf"


def test_deep_formulas_do_not_recurse():
    n = 20_000
    body = "(" * n + "r0" + " && r1)" * n
    g = parse_tlsf(
        'INFO { TITLE: "d" DESCRIPTION: "" SEMANTICS: Mealy TARGET: Mealy }\n'
        f"MAIN {{ INPUTS {{ r0; r1; }} OUTPUTS {{ g; }} GUARANTEES {{ G ({body} -> X g); }} }}"
    )
    assert len(g.sys_safety) == 1
