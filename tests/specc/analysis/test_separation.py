"""Well-separation: the shared gridgame N=8 and a map whose robot can block a closet's doorway
are not well-separated; the corridor and the shipped two-room map are.

Oracles: an explicit computation for the small plain games (every state enumerated: the states
from which the environment meets its liveness whatever the system does, by the textbook nested
fixpoint over sets, and the states reachable by legal moves); for map games, a second game
solved by the engine: the system may use only its safety guarantees and has the goal FALSE, so
it wins exactly when it can keep the environment from meeting its assumptions (GR(1): the
system wins if all assumptions holding infinitely often implies FALSE infinitely often, i.e. if
they do not). From the example's blocking state that game must be winning.
"""

import dataclasses
import itertools
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.evaluate import compile_conj, compile_expr  # noqa: E402

from specc.analysis.separation import check  # noqa: E402
from specc.ir import FALSE, Clause, Cmp, Const, InitMode, conj  # noqa: E402
from specc.ir import Var as IVar  # noqa: E402
from specc.pipeline import load_games  # noqa: E402
from specc.synth import SynthOptions, solve  # noqa: E402

ROOT = Path(__file__).resolve().parents[3]
BENCH = ROOT.parent / "shared" / "bench" / "gridgame.py"
HERE = Path(__file__).parent


def gridgame(tmp_path, n=8) -> Path:
    if not BENCH.is_file():
        pytest.skip(f"the shared benchmark generator is absent ({BENCH})")
    out = tmp_path / f"gridgame{n}.structuredslugs"
    subprocess.run(
        [sys.executable, str(BENCH), "--format", "slugs", "--size", str(n), "-o", str(out)],
        check=True,
    )
    return out


def explicit_blocking(game) -> int:
    """Reachable states from which the system can keep the environment from its assumptions."""
    ins, outs = [v.name for v in game.inputs], [v.name for v in game.outputs]
    X = list(itertools.product(*[list(v.domain) for v in game.inputs]))
    Y = list(itertools.product(*[list(v.domain) for v in game.outputs]))
    env_init, sys_init = compile_conj(game.env_init), compile_conj(game.sys_init)
    env_safe, sys_safe = compile_conj(game.env_safety), compile_conj(game.sys_safety)
    live = [compile_expr(c.expr) for c in game.env_liveness] or [lambda v: 1]
    states = [(x, y) for x in X for y in Y]
    moves = {}
    for x, y in states:
        v = dict(zip(ins, x)) | dict(zip(outs, y))
        mv = []
        for x2 in X:
            v.update({n + "'": a for n, a in zip(ins, x2)})
            if not env_safe(v):
                continue
            ans = []
            for y2 in Y:
                v.update({n + "'": a for n, a in zip(outs, y2)})
                if sys_safe(v):
                    ans.append(((x2, y2), [bool(f(v)) for f in live]))
            mv.append(ans)
        moves[(x, y)] = mv

    def epre(ok):  # some env move all of whose answers satisfy ok
        return {s for s in states if any(all(ok(t, m) for t, m in ans) for ans in moves[s])}

    Z = set(states)
    while True:
        Zn = set(Z)
        for i in range(len(live)):
            Yi: set = set()
            while True:
                Yn = epre(lambda t, m, i=i, Yi=Yi, Z=Z: (m[i] and t in Z) or t in Yi)
                if Yn == Yi:
                    break
                Yi = Yn
            Zn &= Yi
        if Zn == Z:
            break
        Z = Zn
    init = [
        (x, y)
        for x, y in states
        if env_init(dict(zip(ins, x))) and sys_init(dict(zip(ins, x)) | dict(zip(outs, y)))
    ]
    seen, todo = set(init), list(init)
    while todo:
        s = todo.pop()
        for ans in moves[s]:
            for t, _ in ans:
                if t not in seen:
                    seen.add(t)
                    todo.append(t)
    return len(seen - Z)


def blocking_from(game, state) -> bool:
    """The engine: can the system, keeping only its safety, defeat the assumptions from
    ``state``?"""

    def at(vs):
        return conj([Cmp("==", IVar(v.name), Const(state[v.name])) for v in vs])

    g = dataclasses.replace(
        game,
        name=game.name + "_block",
        env_init=(Clause(at(game.inputs)),),
        sys_init=(Clause(at(game.outputs)),),
        sys_liveness=(Clause(FALSE),),
    )
    opts = SynthOptions(strategy="none", progress=False, init=InitMode.ROBOTICS)
    return solve(g, opts).realizable


def test_gridgame_8_is_not_well_separated(tmp_path):
    game = load_games(str(gridgame(tmp_path)))[0]
    sep = check(game)
    assert not sep.separated
    assert sep.example is not None and sep.example.loop is not None
    k = min(sep.example.notes)  # the step from which the system blocks
    assert blocking_from(game, sep.example.states[k])
    # on the loop the robot keeps the obstacle from its home (0, N - 1)
    assert all((s["ox"], s["oy"]) != (0, 7) for s in sep.example.states[sep.example.loop :])


@pytest.mark.parametrize(
    "n",
    [pytest.param(5), pytest.param(8, marks=pytest.mark.slow)],  # 625 / 4,096 states
)
def test_gridgame_blocking_states_agree_with_explicit_oracle(tmp_path, n):
    game = load_games(str(gridgame(tmp_path, n)))[0]
    sep = check(game)
    assert sep.blocking_states == explicit_blocking(game)
    assert sep.separated == (sep.blocking_states == 0)


def test_closet_doorway_map_is_not_well_separated():
    game = load_games(str(HERE / "specs" / "closet_doorway.spec"))[0]
    sep = check(game)
    assert not sep.separated
    k = min(sep.example.notes)
    state = sep.example.states[k]
    assert blocking_from(game, state)
    # on the loop the robot stands in the doorway and the mop is shut in the closet
    cells = game.meta["cells"]
    mop = game.meta["obstacles"][0]
    loop = sep.example.states[sep.example.loop :]
    assert {tuple(cells[s["robot"]]) for s in loop} == {(2, 3)}
    for s in loop:
        seen = s["obs_mop"] != mop["not_visible"]
        assert not seen or tuple(mop["cells"][s["obs_mop"]]) in {(3, 3), (4, 3)}


@pytest.mark.parametrize(
    "spec", ["specs/corridor.spec", "specs/patrol.spec", "specs/warehouse.spec"]
)
def test_plain_specs_agree_with_explicit_oracle(spec):
    game = load_games(str(ROOT / spec))[0]
    sep = check(game)
    n = explicit_blocking(game)
    assert sep.separated == (n == 0)
    assert sep.blocking_states == n


def test_corridor_and_two_rooms_are_well_separated():
    assert check(load_games(str(ROOT / "specs" / "corridor.spec"))[0]).separated
    game = load_games(str(ROOT / "examples" / "04_two_rooms.spec"))[0]
    sep = check(game)
    assert sep.separated and sep.example is None
    # cross-check one state with the engine: from the start the system cannot block
    res = solve(game, SynthOptions(strategy="explicit", progress=False))
    n0 = res.strategy.nodes[res.strategy.initial[0]]
    start = dict(zip([v.name for v in game.inputs], n0.inputs)) | dict(
        zip([v.name for v in game.outputs], n0.outputs)
    )
    assert not blocking_from(game, start)
