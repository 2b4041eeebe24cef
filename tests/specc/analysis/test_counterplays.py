"""Counterplays of every unrealizable variant: a play of the game in which the environment wins,
printed in source names.

Checked with the explicit evaluator of tests/oracles (no BDDs): the first state satisfies both
initial conditions; every step (and the lasso's step back) satisfies the environment's and the
system's safety; on the loop every environment liveness holds at some step and some system
liveness at none, so repeating it forever is a play the system loses. A play that ends instead
ends in a state where the system has no move (checked by enumeration on the plain variants).
"""

import itertools
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.evaluate import compile_conj, compile_expr  # noqa: E402

from specc.analysis.session import analyse  # noqa: E402
from specc.pipeline import load_games  # noqa: E402

VARIANTS = Path(__file__).parent / "variants"
ALL = sorted(p.name for p in VARIANTS.glob("*.spec"))
SLOW = {
    "patrol_no_home.spec",
    "warehouse_stay_left.spec",
    "nav_two_rooms_stairs_north.spec",
    "nav_occlusion_keep_west.spec",
    "nav_pick_place_upstairs_forbidden.spec",
    "nav_hardware_b_walled.spec",
}


def primed(state):
    return {k + "'": v for k, v in state.items()}


def check_play(game, play):
    st = play.states
    assert compile_conj(game.env_init)(st[0]) and compile_conj(game.sys_init)(st[0])
    env_safe, sys_safe = compile_conj(game.env_safety), compile_conj(game.sys_safety)
    edges = list(zip(st, st[1:]))
    if play.loop is not None:
        edges.append((st[-1], st[play.loop]))
    for a, b in edges:
        v = {**a, **primed(b)}
        assert env_safe(v), "an environment move breaks the assumptions"
        assert sys_safe(v), "a system answer breaks the guarantees"
    if play.loop is None:
        return "finite"
    loop = [{**a, **primed(b)} for a, b in edges[play.loop :]]
    for c in game.env_liveness:
        f = compile_expr(c.expr)
        assert any(f(v) for v in loop), f"{c.label} never holds on the loop"
    blocked = [c for c in game.sys_liveness if not any(compile_expr(c.expr)(v) for v in loop)]
    assert blocked, "every goal of the system holds on the loop"
    return "lasso"


def environment_wins_by_safety(game, state) -> bool:
    """Some environment move from ``state`` leaves the system no answer (enumeration)."""
    env_safe, sys_safe = compile_conj(game.env_safety), compile_conj(game.sys_safety)

    def values(vs):
        names = [v.name for v in vs]
        return [dict(zip(names, t)) for t in itertools.product(*[list(v.domain) for v in vs])]

    answers = values(game.outputs)
    return any(
        env_safe({**state, **primed(x)})
        and not any(sys_safe({**state, **primed({**x, **y})}) for y in answers)
        for x in values(game.inputs)
    )


@pytest.mark.parametrize(
    "name", [pytest.param(n, marks=[pytest.mark.slow] if n in SLOW else []) for n in ALL]
)
def test_counterplay_is_a_losing_play_in_source_names(name):
    path = VARIANTS / name
    game = load_games(str(path))[0]
    a = analyse(game, str(path), assumptions=False)
    assert not a.realizable and a.counterplay is not None
    play = a.counterplay
    shape = check_play(game, play)
    if shape == "finite":
        assert "no move" in play.notes.get(len(play.states) - 1, "")
        if not game.meta.get("generator"):
            assert environment_wins_by_safety(game, play.states[-1])
    text = play.text()
    values = [t for k in range(len(play.states)) for _, t in play.fields(k)]
    if game.meta.get("generator") == "specc.domain.navigation":
        assert "robot=(" in text  # cells as (row, col)
        assert any(t in ("stop", "N", "E", "S", "W") for t in values)  # enum names
        assert all(not t.isdigit() for n, t in play.fields(0) if n in ("robot", "action"))
    for v in game.variables:
        if v.type.__class__.__name__ == "BoolType":
            assert f"{v.name}=1" not in text and f"{v.name}=0" not in text
    js = play.to_json()
    assert js["kind"] == "counterplay" and len(js["steps"]) == len(play.states)
