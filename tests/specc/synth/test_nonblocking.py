"""``--non-blocking``: the strategy never takes from the environment the possibility to meet
its assumptions.

Oracle (on the explicit strategy, with the IR evaluator of tests/oracles, no BDDs): with one
environment liveness A, the environment can meet its assumptions against a strategy from a
node iff some path of the strategy graph from it reaches an edge on which A holds; checked for
every reachable node. The plain strategy of a spec that is not well-separated fails the check
(the robot parks where the obstacle cannot get home: the check is not vacuous); the non-blocking
one passes it, and a well-separated spec keeps its verdict and winning states.

Then through the generated C (the issue's observation): the shared 8 x 8 grid game, compiled
with ``specc compile --non-blocking`` and driven from a C program whose obstacle keeps going
home (rests there, wanders off at random for a while, then heads back along a shortest path,
waiting while the robot stands on its next cell): the robot
visits both goals again and again. The same driver shows the default strategy blocking it.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.evaluate import compile_expr  # noqa: E402

from specc.pipeline import load_games  # noqa: E402
from specc.synth import SynthOptions, solve  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
BENCH = ROOT.parent / "shared" / "bench" / "gridgame.py"


def gridgame(tmp_path, n) -> Path:
    if not BENCH.is_file():
        pytest.skip(f"the shared benchmark generator is absent ({BENCH})")
    out = tmp_path / f"gridgame{n}.structuredslugs"
    cmd = [sys.executable, str(BENCH), "--format", "slugs", "--size", str(n), "-o", str(out)]
    subprocess.run(cmd, check=True)
    return out


def blocked_nodes(game, strat) -> int:
    """Reachable nodes from which no path reaches an edge where the env liveness holds."""
    (a,) = [compile_expr(c.expr) for c in game.env_liveness]
    nodes = strat.nodes
    names = [v.name for v in strat.inputs] + [v.name for v in strat.outputs]

    def vals(n, primed=""):
        return {k + primed: x for k, x in zip(names, n.inputs + n.outputs)}

    good = set()
    for n in nodes:
        if any(a({**vals(n), **vals(nodes[s], "'")}) for s in n.successors):
            good.add(n.id)
    pred: dict = {}
    for n in nodes:
        for s in n.successors:
            pred.setdefault(s, []).append(n.id)
    can = set(good)
    todo = list(good)
    while todo:
        for p in pred.get(todo.pop(), ()):
            if p not in can:
                can.add(p)
                todo.append(p)
    reach, todo = set(strat.initial), list(strat.initial)
    while todo:
        for s in nodes[todo.pop()].successors:
            if s not in reach:
                reach.add(s)
                todo.append(s)
    return len(reach - can)


@pytest.mark.parametrize("spec", ["gridgame5", "specs/patrol.spec"])
def test_non_blocking_strategy_lets_the_environment_meet_its_assumption(tmp_path, spec):
    path = gridgame(tmp_path, 5) if spec.startswith("gridgame") else ROOT / spec
    game = load_games(str(path))[0]
    plain = solve(game, SynthOptions(progress=False))
    nb = solve(game, SynthOptions(progress=False, non_blocking=True))
    assert plain.realizable and nb.realizable
    assert blocked_nodes(game, plain.strategy) > 0  # the default strategy blocks somewhere
    assert blocked_nodes(game, nb.strategy) == 0
    assert nb.stats["non_blocking"] is True


def test_well_separated_spec_keeps_its_winning_states():
    game = load_games(str(ROOT / "specs" / "corridor.spec"))[0]
    a = solve(game, SynthOptions(progress=False, strategy="none"))
    b = solve(game, SynthOptions(progress=False, strategy="none", non_blocking=True))
    assert a.realizable == b.realizable
    assert a.stats["winning_states"] == b.stats["winning_states"]


DRIVER = r"""
#include <stdio.h>
#include <stdlib.h>
#include "gridgame8.h"

#define N 8
static const int pillar[N][N] = { PILLARS };
static uint64_t rng = 0x2545F4914F6CDD1Dull;
static uint32_t rnd(uint32_t n) { rng ^= rng << 13; rng ^= rng >> 7; rng ^= rng << 17; return (uint32_t)(rng % n); }
static const int dx[5] = {0, 1, -1, 0, 0}, dy[5] = {0, 0, 0, 1, -1};
static int dist[N][N];

/* breadth-first distance to home (0, N-1) over the cells without pillars */
static void home_distance(void) {
    int qx[N * N], qy[N * N], h = 0, t = 0, x, y, k;
    for (x = 0; x < N; x++) for (y = 0; y < N; y++) dist[x][y] = N * N;
    dist[0][N - 1] = 0; qx[t] = 0; qy[t++] = N - 1;
    while (h < t) {
        x = qx[h]; y = qy[h++];
        for (k = 1; k < 5; k++) {
            int a = x + dx[k], b = y + dy[k];
            if (a < 0 || b < 0 || a >= N || b >= N || pillar[a][b]) continue;
            if (dist[a][b] <= dist[x][y] + 1) continue;
            dist[a][b] = dist[x][y] + 1; qx[t] = a; qy[t++] = b;
        }
    }
}

static int legal(int a, int b, int rx, int ry) {
    return a >= 0 && b >= 0 && a < N && b < N && !pillar[a][b] && !(a == rx && b == ry);
}

int main(int argc, char **argv) {
    long steps = argc > 1 ? atol(argv[1]) : 20000, s;
    specc_gridgame8_state st = {{0, 0}};
    int32_t in[2] = {0, N - 1}, out[2];
    int mode = 0, timer = 3; /* 0 rest at home, 1 wander, 2 go home */
    long home = 0, a_visits = 0, b_visits = 0, rounds = 0;
    int last = -1;
    home_distance();
    if (specc_gridgame8_init(&st, in, out) != SPECC_OK) { puts("init failed"); return 2; }
    for (s = 0; s < steps; s++) {
        int ox = in[0], oy = in[1], rx = out[0], ry = out[1], best = 0, k;
        if (mode == 2 && ox == 0 && oy == N - 1) { mode = 0; timer = 3; }
        if (mode == 0 && --timer <= 0) { mode = 1; timer = 4 + (int)rnd(12); }
        else if (mode == 1 && --timer <= 0) mode = 2;
        if (mode == 1) {
            int c[5], n = 0;
            for (k = 0; k < 5; k++) if (legal(ox + dx[k], oy + dy[k], rx, ry)) c[n++] = k;
            best = n ? c[rnd((uint32_t)n)] : 0;
        } else if (mode == 2) {
            for (k = 1; k < 5; k++) {
                int a = ox + dx[k], b = oy + dy[k];
                if (legal(a, b, rx, ry) && dist[a][b] < dist[ox + dx[best]][oy + dy[best]]) best = k;
            }
        }
        in[0] = ox + dx[best]; in[1] = oy + dy[best];
        if (in[0] == 0 && in[1] == N - 1 && !(ox == 0 && oy == N - 1)) home++;
        if (specc_gridgame8_step(&st, in, out) != SPECC_OK) { printf("step %ld refused\n", s); return 2; }
        if (out[0] == 0 && out[1] == 0 && last != 0) { a_visits++; last = 0; }
        if (out[0] == N - 1 && out[1] == N - 1 && last != 1) { b_visits++; last = 1; rounds++; }
    }
    printf("home %ld A %ld B %ld rounds %ld\n", home, a_visits, b_visits, rounds);
    return 0;
}
"""


def run_driver(tmp_path, spec: Path, flags, steps=20000) -> dict:
    out = tmp_path / ("nb" if flags else "plain")
    env = dict(os.environ, PYTHONPATH=str(ROOT), SPECC_NO_PROGRESS="1")
    r = subprocess.run(
        [sys.executable, "-m", "specc", "compile", *flags, str(spec), "-o", str(out)],
        env=env,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    d = out / spec.stem
    game = load_games(str(spec))[0]
    pillars = pillar_cells(game, 8)
    rows = ", ".join(
        "{" + ", ".join("1" if (x, y) in pillars else "0" for y in range(8)) + "}" for x in range(8)
    )
    (d / "drive.c").write_text(DRIVER.replace("PILLARS", rows))
    exe = d / "drive"
    from specc.emit.cdriver import STRICT, build

    b = build([d / "drive.c", d / "gridgame8.c"], exe, STRICT, include=[d])
    assert b.returncode == 0, b.stderr
    r = subprocess.run([str(exe), str(steps)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    words = r.stdout.split()
    return {words[k]: int(words[k + 1]) for k in range(0, len(words), 2)}


def pillar_cells(game, n) -> set:
    """Cells the obstacle may never enter, read from the game's assumptions (evaluator)."""
    from oracles.evaluate import compile_conj

    safe = compile_conj(game.env_safety)
    out = set()
    for x in range(n):
        for y in range(n):
            frm = [(x + a, y + b) for a, b in ((1, 0), (-1, 0), (0, 1), (0, -1))]
            frm = [(a, b) for a, b in frm if 0 <= a < n and 0 <= b < n]
            robot = (0, 0) if (x, y) != (0, 0) else (n - 1, n - 1)
            if not any(
                safe({"ox": a, "oy": b, "rx": robot[0], "ry": robot[1], "ox'": x, "oy'": y})
                for a, b in frm
            ):
                out.add((x, y))
    return out


@pytest.mark.skipif(shutil.which(os.environ.get("CC", "cc")) is None, reason="no C compiler")
def test_generated_c_visits_both_goals_against_an_obstacle_going_home(tmp_path):
    spec = gridgame(tmp_path, 8)
    nb = run_driver(tmp_path, spec, ["--non-blocking"])
    plain = run_driver(tmp_path, spec, [])
    # the obstacle gets home again and again, and the robot keeps visiting A and B
    assert nb["home"] >= 300, nb
    assert nb["A"] >= 100 and nb["B"] >= 100, nb
    # the same obstacle against the default strategy: kept from home, so B need not be visited
    assert plain["home"] < nb["home"] / 10, (plain, nb)
    assert plain["B"] < nb["B"] / 10, (plain, nb)
