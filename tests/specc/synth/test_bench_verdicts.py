"""``specc synth`` verdicts agree with SLUGS' on ../shared/bench (skipped when absent).

Specs needing a SLUGS option specc does not offer are listed in UNSUPPORTED with the reason.
Small specs also get their explicit strategy or counterstrategy checked by the independent
checker (tests/oracles/checker.py). The others run under ``-m slow`` (SLUGS >= 0.1 s).
"""
import json
import subprocess
import sys
from pathlib import Path

import pytest

from specc.frontend import load_games
from specc.ir import InitMode
from specc.synth import SynthOptions, solve

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from oracles.checker import check  # noqa: E402


def _bench():
    for parent in Path(__file__).resolve().parents:
        if (parent / "pyproject.toml").is_file():
            return parent.parent / "shared" / "bench"
    return None


BENCH = _bench()
HAVE = BENCH is not None and (BENCH / "expected.json").is_file()
SPECS = json.loads((BENCH / "expected.json").read_text())["specs"] if HAVE else []

UNSUPPORTED = {
    "--IROSfastslow": "SLUGS' fast/slow output semantics ([OUTPUT_S]) is not part of specc's "
                      "GR(1) semantics",
}
# --twoDimensionalCost only changes which strategy SLUGS extracts (cost-optimal), not the
# verdict; --sysInitRoboticsSemantics is InitMode.ROBOTICS.


def _params(fast: bool):
    out = []
    for e in SPECS:
        big = (e.get("slugs_cpu_s_loaded_machine") or 0) >= 0.1
        if big == fast:
            continue
        marks = [] if fast else [pytest.mark.slow]
        out.append(pytest.param(e, id=e["file"], marks=marks))
    return out


def _run(e, strategy):
    flags = e.get("slugs_flags", "")
    for flag, why in UNSUPPORTED.items():
        if flag in flags:
            pytest.skip(why)
    mode = InitMode.ROBOTICS if "--sysInitRoboticsSemantics" in flags else InitMode.SLUGS
    path = BENCH / "specs" / e["file"]
    if path.suffix == ".structureslugs":
        pytest.skip("file extension .structureslugs (sic) is not a SLUGS format name")
    games = load_games(str(path))
    results = [solve(g, SynthOptions(init=mode, strategy=strategy, progress=False))
               for g in games]
    verdict = "realizable" if all(r.realizable for r in results) else "unrealizable"
    assert verdict == e["verdict"]
    return games, results, mode


@pytest.mark.skipif(not HAVE, reason="../shared/bench is not present")
@pytest.mark.parametrize("entry", _params(fast=True))
def test_small_specs_verdict_and_strategy(entry):
    small = entry["input_bits"] + entry["output_bits"] <= 12
    games, results, mode = _run(entry, "explicit" if small else "none")
    if small:
        for g, r in zip(games, results):
            assert check(g, r.strategy, mode) == []


@pytest.mark.skipif(not HAVE, reason="../shared/bench is not present")
@pytest.mark.parametrize("entry", _params(fast=False))
def test_large_specs_verdict(entry):
    _run(entry, "none")


@pytest.mark.skipif(not HAVE, reason="../shared/bench is not present")
@pytest.mark.parametrize("home", [True, False])
def test_gridgame_strategy_and_counterstrategy(tmp_path, home):
    args = [sys.executable, str(BENCH / "gridgame.py"), "--format", "slugs", "--size", "5"]
    if not home:
        args.append("--no-home")
    f = tmp_path / "grid.structuredslugs"
    f.write_text(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    (g,) = load_games(str(f))
    for bias in (False, True):
        r = solve(g, SynthOptions(bias_for_action=bias, progress=False))
        assert r.realizable == home
        assert r.strategy.kind == ("strategy" if home else "counterstrategy")
        assert check(g, r.strategy) == []


def _twins():
    """The .structuredslugs sources of the moving_obstacle .slugsin files up to 24x24 (word-level
    integers where the .slugsin has SLUGS' bit groups): same game, so SLUGS' verdict."""
    out = []
    for e in SPECS:
        f = e["file"]
        if "moving_obstacle_" in f and f.endswith(".slugsin") \
                and any(f"_{n}x{n}_" in f for n in (8, 16, 24)):
            out.append(pytest.param(e, id=f.replace(".slugsin", ".structuredslugs")))
    return out


@pytest.mark.skipif(not HAVE, reason="../shared/bench is not present")
@pytest.mark.parametrize("entry", _twins())
def test_word_level_twins_agree(entry):
    """Word-level moving_obstacle games get the interleaved order automatically (they took
    > 120 s blocked at 24x24, 0.4 s interleaved)."""
    path = BENCH / "specs" / entry["file"].replace(".slugsin", ".structuredslugs")
    if not path.is_file():
        pytest.skip(f"{path.name} is not in ../shared/bench")
    (g,) = load_games(str(path))
    r = solve(g, SynthOptions(strategy="none", progress=False))
    assert ("realizable" if r.realizable else "unrealizable") == entry["verdict"]
