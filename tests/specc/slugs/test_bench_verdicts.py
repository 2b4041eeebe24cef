"""Issue 2, must-show 2 (and 3 on the small ones): ``specc synth`` agrees with SLUGS' verdict on
every spec of the shared benchmark folder (``bench.shared``) that specc supports; explicit strategies and
counterstrategies of the small specs pass the independent checker.

Supported SLUGS flags: none (SLUGS' default semantics); ``--sysInitRoboticsSemantics`` (mapped to
``--robotics-init``); ``--twoDimensionalCost`` for the verdict only: SLUGS decides
realizability with its plain GR(1) check first (``XTwoDimensionalCost::checkRealizability``)
and uses the ``.cost`` file only to shape the strategy, which specc does not optimise.
Unsupported (skipped, with the reason): see ``UNSUPPORTED``.
Specs for which SLUGS needed 10 CPU-s or more run only with ``-m slow``.
"""

import io
import math
import sys
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bench import ABSENT, BENCH, SPECS  # noqa: E402
from oracles.checker import check  # noqa: E402

UNSUPPORTED = {
    "--IROSfastslow": "SLUGS' fast/slow-output semantics ([OUTPUT_S]/[OUTPUT_F] sections, "
    "IROS 2015) is a different game, not GR(1) with one output group",
}
VERDICT_ONLY = {"--twoDimensionalCost"}
SLOW_CPU = 10.0
CHECK_CPU = 1.0  # explicit strategies of specs this small are checked explicitly
MAX_INPUT_BITS = 10
MAX_NODES = 2500
MAX_MOVES = 80_000  # nodes x moves enumerated by the checker (default suite)
MAX_MOVES_SLOW = 5_000_000  # with -m slow

CHECKED = []


def _params():
    if not SPECS:
        return [pytest.param(None, marks=pytest.mark.skip(reason=ABSENT))]
    out = []
    for s in SPECS:
        marks = []
        if s.get("slugs_cpu_s_loaded_machine", 0) >= SLOW_CPU:
            marks.append(pytest.mark.slow)
        out.append(pytest.param(s, id=s["file"], marks=marks))
    return out


def _flags(spec):
    flags = spec.get("slugs_flags", "").split()
    for f in flags:
        if f in UNSUPPORTED:
            pytest.skip(f"unsupported: {f}: {UNSUPPORTED[f]}")
    robotics = "--sysInitRoboticsSemantics" in flags
    unknown = [f for f in flags if f not in VERDICT_ONLY and f != "--sysInitRoboticsSemantics"]
    assert not unknown, f"flags nobody classified: {unknown}"
    return robotics


def _synth(path, robotics):
    from specc.cli import main

    out, err = io.StringIO(), io.StringIO()
    argv = ["synth", str(path)] + (["--robotics-init"] if robotics else [])
    with redirect_stdout(out), redirect_stderr(err):
        rc = main(argv)
    return rc, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("spec", _params())
def test_verdict_matches_slugs(spec):
    robotics = _flags(spec)
    path = BENCH / "specs" / spec["file"]
    rc, out, err = _synth(path, robotics)
    first = out.splitlines()[0] if out else ""
    want = spec["verdict"].upper()
    assert first == want, (spec["file"], first, err[-500:])
    assert rc == (0 if want == "REALIZABLE" else 1)


def _small(spec) -> bool:
    """Small enough for the explicit checker, by SLUGS' own figures (decided before solving)."""
    small = (
        spec.get("slugs_cpu_s_loaded_machine", 99) <= CHECK_CPU
        and spec.get("input_bits", 99) <= MAX_INPUT_BITS
    )
    if spec["verdict"] == "realizable":  # SLUGS' explicit strategy size, when it printed one
        small = small and spec.get("slugs_explicit_nodes", 10**9) <= MAX_NODES
    return small


def _small_params():
    params = [p for p in _params() if p.values[0] is None or _small(p.values[0])]
    return params or [pytest.param(None, marks=pytest.mark.skip(reason="no small spec"))]


def _check_strategy(spec, max_moves):
    """Solve, then check the strategy (or counterstrategy) with the independent checker when its
    moves (nodes x the environment's moves, or x the system's answers) are at most
    ``max_moves``; returns the number of moves. The size is computed before checking, so a
    strategy beyond the bound is reported (skip, with its size), never passed unchecked."""
    from specc.ir import InitMode
    from specc.pipeline import load_games
    from specc.synth import SynthOptions, solve

    robotics = _flags(spec)
    (game,) = load_games(str(BENCH / "specs" / spec["file"]))
    mode = InitMode.ROBOTICS if robotics else InitMode.SLUGS
    res = solve(game, SynthOptions(init=mode, strategy="explicit", progress=False))
    assert res.realizable == (spec["verdict"] == "realizable")
    strat = res.strategy
    assert strat is not None
    side = game.inputs if strat.kind == "strategy" else game.outputs
    moves = len(strat.nodes) * math.prod(len(v.domain) for v in side)
    if moves > max_moves:
        return strat, moves
    problems = check(game, strat, mode, max_moves=max_moves)
    assert problems == [], problems[:3]
    CHECKED.append((spec["file"], strat.kind, len(strat.nodes)))
    return strat, moves


@pytest.mark.parametrize("spec", _small_params())
def test_small_specs_strategies_pass_the_checker(spec):
    strat, moves = _check_strategy(spec, MAX_MOVES)
    if moves > MAX_MOVES:
        pytest.skip(
            f"{strat.kind} of {len(strat.nodes)} nodes, {moves} moves > {MAX_MOVES}: "
            "checked by the slow test_larger_strategies_pass_the_checker"
        )


@pytest.mark.slow
@pytest.mark.parametrize("spec", _small_params())
def test_larger_strategies_pass_the_checker(spec):
    strat, moves = _check_strategy(spec, MAX_MOVES_SLOW)
    assert moves <= MAX_MOVES_SLOW, (spec["file"], strat.kind, len(strat.nodes), moves)


def test_every_expected_spec_is_classified():
    if not SPECS:
        pytest.skip(ABSENT)
    assert len(SPECS) >= 50
    for s in SPECS:
        assert (BENCH / "specs" / s["file"]).is_file(), s["file"]
        for f in s.get("slugs_flags", "").split():
            assert f in UNSUPPORTED or f in VERDICT_ONLY or f == "--sysInitRoboticsSemantics", f


def teardown_module(module):
    if CHECKED:
        print(
            f"\nchecker-verified {len(CHECKED)} engine strategies/counterstrategies: "
            + ", ".join(f"{f.split('/')[-1]} ({k}, {n})" for f, k, n in CHECKED)
        )


def _sibling_params():
    out = []
    for s in SPECS:
        f = BENCH / "specs" / s["file"]
        sib = f.with_suffix(".structuredslugs")
        if f.suffix == ".slugsin" and sib.is_file() and not s.get("slugs_flags"):
            marks = [pytest.mark.slow] if s.get("slugs_cpu_s_loaded_machine", 0) > 0.3 else []
            out.append(pytest.param(s, sib, id=str(sib.relative_to(BENCH / "specs")), marks=marks))
    return out or [pytest.param(None, None, marks=pytest.mark.skip(reason="no bench"))]


@pytest.mark.parametrize("spec, structured", _sibling_params())
def test_structured_source_has_the_same_verdict(spec, structured):
    """The .structuredslugs source of a benchmark (integers, read by specc's own reader and
    bit-blasted by the engine) gets SLUGS' verdict on the compiled .slugsin."""
    rc, out, err = _synth(structured, False)
    assert out.splitlines()[:1] == [spec["verdict"].upper()], (structured.name, err[-400:])
