"""``specc synth`` verdicts agree with SLUGS' on the shared benchmark folder (skipped when absent).

Specs needing a SLUGS option specc does not offer are listed in UNSUPPORTED with the reason.
Small specs also get their explicit strategy or counterstrategy checked by the independent
checker (tests/oracles/checker.py). The others run under ``-m slow`` (SLUGS >= 0.1 s).
"""

import subprocess
import sys
from pathlib import Path

import pytest

from specc.ir import InitMode
from specc.pipeline import load_games
from specc.synth import SynthOptions, solve

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from oracles.bench import BENCH, SPECS, needs_bench  # noqa: E402
from oracles.checker import check  # noqa: E402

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
    results = [solve(g, SynthOptions(init=mode, strategy=strategy, progress=False)) for g in games]
    verdict = "realizable" if all(r.realizable for r in results) else "unrealizable"
    assert verdict == e["verdict"]
    return games, results, mode


@needs_bench
@pytest.mark.parametrize("entry", _params(fast=True))
def test_small_specs_verdict_and_strategy(entry):
    small = entry["input_bits"] + entry["output_bits"] <= 12
    games, results, mode = _run(entry, "explicit" if small else "none")
    if small:
        for g, r in zip(games, results):
            assert check(g, r.strategy, mode) == []


@needs_bench
@pytest.mark.parametrize("entry", _params(fast=False))
def test_large_specs_verdict(entry):
    _run(entry, "none")


@needs_bench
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


@needs_bench
def test_auto_policy_orders_word_level_games_by_their_comparisons(tmp_path):
    """The automatic static order (specc.synth.options.resolve_auto): moving_obstacle's word-level
    source compares robot and obstacle coordinates by order (robx < obsx + 2) and gets them
    interleaved (> 120 s blocked at 24x24, 0.4 s interleaved; its verdict is checked against
    SLUGS' in tests/specc/slugs); gridgame only compares positions for equality and keeps the
    blocked order; both with reordering off."""
    from specc.synth.options import resolve_auto

    (mo,) = load_games(
        str(BENCH / "specs" / "slugs_generated" / "moving_obstacle_24x24_7glitches.structuredslugs")
    )
    f = tmp_path / "grid.structuredslugs"
    f.write_text(
        subprocess.run(
            [sys.executable, str(BENCH / "gridgame.py"), "--size", "8"],
            check=True,
            capture_output=True,
            text=True,
        ).stdout
    )
    (gg,) = load_games(str(f))
    a, b = resolve_auto(mo, SynthOptions()), resolve_auto(gg, SynthOptions())
    assert (a.order, a.reorder) == ("interleave", "off")
    assert (b.order, b.reorder) == ("blocked_msb", "off")
