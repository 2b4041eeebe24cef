"""bench/navgen.py writes navigation games clause by clause; bench/baseline.py is the plain
baseline. Their games must be the games described, and both specc and the plain solver must give
SLUGS' verdict on them (run when the SLUGS binary is present, skipped with the reason otherwise).
"""

import importlib.util
import io
import os
import subprocess
import sys
from pathlib import Path

import pytest

from specc.slugs.slugsin import parse_slugsin
from specc.synth import SynthOptions, solve

ROOT = Path(__file__).resolve().parents[2]
SLUGS = Path(os.environ.get("SLUGS_BIN", Path.home() / ".cache/specc-slugs/src/slugs"))


def _load(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "bench" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules[name] = mod
    spec.loader.exec_module(mod)
    return mod


navgen = _load("navgen")
baseline = _load("baseline")

SLOW = pytest.mark.slow
SMALL = [
    navgen.Params(5, 5),
    navgen.Params(5, 7, collide_belief=True),
    navgen.Params(6, 7, heading=False),
    pytest.param(navgen.Params(7, 8, collide_belief=True), marks=SLOW),
    pytest.param(navgen.Params(5, 7, obstacles=2), marks=SLOW),
    pytest.param(navgen.Params(6, 8, obstacles=2, collide_belief=True), marks=SLOW),
]


def text(p):
    f = io.StringIO()
    navgen.write(p, f)
    return f.getvalue()


def test_deterministic_and_described():
    p = navgen.Params(5, 7, obstacles=2)
    t = text(p)
    assert t == text(p)
    game = parse_slugsin(t)
    d = navgen.describe(p)
    assert len(game.variables) == d["state_bits"]
    assert len(game.env_safety) == d["env_clauses"]
    assert len(game.sys_safety) == d["sys_clauses"]


def test_obstacle_moves_are_one_step_and_never_onto_the_robot():
    p = navgen.Params(6, 8)
    g = navgen.grid(p)
    (ob,) = navgen.obstacles(p, g)
    for robot in navgen.free_cells(g):
        for s in range(ob.size):
            succ = navgen.successors(ob, g, s, robot, p.sense)
            assert succ, (robot, s)
            for t in succ:
                if t < len(ob.zone):
                    q = ob.zone[t]
                    assert q != robot and navgen.sees(g, robot, q, p.sense)
                    if s < len(ob.zone):
                        a = ob.zone[s]
                        assert abs(a[0] - q[0]) + abs(a[1] - q[1]) <= 1


def test_walls_block_sight():
    g = ["..#..", ".....", "....."]
    assert not navgen.sees(g, (0, 1), (0, 3), 2)
    assert navgen.sees(g, (1, 1), (1, 3), 2)
    assert not navgen.sees(g, (1, 0), (1, 3), 2)  # out of range


def _slugs_verdict(path):
    p = subprocess.run([str(SLUGS), str(path)], capture_output=True, text=True, timeout=600)
    if "Specification is realizable" in p.stderr:
        return True
    assert "Specification is unrealizable" in p.stderr, p.stderr[-500:]
    return False


@pytest.mark.skipif(not SLUGS.is_file(), reason=f"SLUGS binary not built at {SLUGS}")
@pytest.mark.parametrize("p", SMALL, ids=lambda p: getattr(p, "name", None))
def test_verdicts_agree_with_slugs(p, tmp_path, capsys):
    path = tmp_path / f"{p.name}.slugsin"
    path.write_text(text(p))
    want = _slugs_verdict(path)
    got = solve(parse_slugsin(path.read_text()), SynthOptions(strategy="none", progress=False))
    assert got.realizable == want
    baseline.main([str(path)])
    assert capsys.readouterr().out.splitlines()[0] == ("REALIZABLE" if want else "UNREALIZABLE")


def test_both_verdicts_occur():
    """The belief-collision clauses make a game the robot cannot win (its goal lies in a region
    it cannot see whole); the same map without them is realizable."""
    for p in (navgen.Params(5, 7), navgen.Params(5, 7, collide_belief=True)):
        r = solve(parse_slugsin(text(p)), SynthOptions(strategy="none", progress=False))
        assert r.realizable is (not p.collide_belief)
