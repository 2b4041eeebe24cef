"""Minimal unrealizable cores of unrealizable variants of the shipped specs, each checked on
its own: the core's guarantees (with the definitions kept as background and every assumption)
form an unrealizable game, and the game without any one of them is realizable.

The oracle is a separate solve of each derived game, built here from the original game's
clauses: the brute-force explicit solver (tests/oracles) for the plain GR(1) variants, the
engine's ``solve`` on a freshly built game for the map variants (too large to enumerate; the
engine is checked against the brute force and SLUGS elsewhere). Nothing of the core search's
own bookkeeping (its sub-games, cache or reductions) is reused.
"""

import dataclasses
import sys
from pathlib import Path

import pytest

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bruteforce import BruteForce  # noqa: E402

from specc.analysis.core import find_core  # noqa: E402
from specc.ir import InitMode  # noqa: E402
from specc.pipeline import load_games  # noqa: E402
from specc.synth import SynthOptions, solve  # noqa: E402

VARIANTS = Path(__file__).parent / "variants"
PLAIN = [
    "corridor_door_shut.spec",
    "corridor_avoid_door.spec",
    "patrol_no_home.spec",
    "request_grant_clash.spec",
    "elevator_door_shut.spec",
    "warehouse_stay_left.spec",
]
MAPS = [
    "two_rooms_walled.spec",
    "nav_two_rooms_stairs_north.spec",
    "nav_occlusion_keep_west.spec",
    "nav_pick_place_upstairs_forbidden.spec",
    "nav_hardware_b_walled.spec",
]
SLOW_MAPS = {
    "nav_two_rooms_stairs_north.spec",
    "nav_occlusion_keep_west.spec",
    "nav_pick_place_upstairs_forbidden.spec",
    "nav_hardware_b_walled.spec",
}
GUARANTEES = ("sys_init", "sys_safety", "sys_liveness")


def derived(game, keep):
    """``game`` with every assumption and only the guarantees ``keep`` (ClauseIds)."""
    sel = {
        s: tuple(c for i, c in enumerate(getattr(game, s)) if (s, i) in keep) for s in GUARANTEES
    }
    return dataclasses.replace(game, name=game.name + "_sub", **sel)


def realizable(game, brute: bool) -> bool:
    if brute:
        return BruteForce(game, InitMode.SLUGS).realizable()
    return solve(game, SynthOptions(strategy="none", progress=False)).realizable


def check_core(path: Path, brute: bool, cells: bool = False):
    game = load_games(str(path))[0]
    assert not realizable(game, brute), "the variant must be unrealizable"
    core = find_core(game, assumptions=False, cells=cells)
    assert core is not None and core.clauses
    kept = set(core.background)
    assert not kept & set(core.clauses)
    assert all(c[0] in GUARANTEES for c in core.clauses)
    # the core alone (with the background definitions) is unrealizable ...
    assert not realizable(derived(game, kept | set(core.clauses)), brute)
    # ... and dropping any one of its guarantees makes it realizable
    for c in core.clauses:
        rest = kept | (set(core.clauses) - {c})
        assert realizable(derived(game, rest), brute), f"{c} is not needed"
    return game, core


SLOW_PLAIN = {"patrol_no_home.spec", "warehouse_stay_left.spec"}  # 600-700 states to enumerate


@pytest.mark.parametrize(
    "name", [pytest.param(n, marks=[pytest.mark.slow] if n in SLOW_PLAIN else []) for n in PLAIN]
)
def test_plain_variant_cores_by_brute_force(name):
    game, core = check_core(VARIANTS / name, brute=True)
    assert core.background == []  # a plain spec has no definitions the domain added


@pytest.mark.parametrize(
    "name", [pytest.param(n, marks=[pytest.mark.slow] if n in SLOW_MAPS else []) for n in MAPS]
)
def test_map_variant_cores_by_separate_solves(name):
    game, core = check_core(VARIANTS / name, brute=False)
    kinds = {core.origins[c].kind for c in core.clauses}
    assert "visit" in kinds  # a goal of the task is always part of the conflict
    assert {core.origins[c].role for c in core.clauses} == {"requirement"}
    roles = {core.origins[c].role for c in core.background}
    assert roles == {"world", "definition"}


@pytest.mark.slow
def test_cell_level_core_of_a_walled_map():
    """With the world's clauses minimised too, the core names the robot's moves from exactly the
    cells of the room it cannot leave (a breadth-first search on the map's moves), and is again
    minimal by separate solves."""
    from specc.domain.navigation import layout
    from specc.pipeline import parse_domain

    path = VARIANTS / "two_rooms_walled.spec"
    game, core = check_core(path, brute=False, cells=True)
    lay = layout(parse_domain(str(path)))
    cells = {core.origins[c].cell for c in core.clauses if core.origins[c].kind == "robot_moves"}
    todo = [lay.index[(0, 0)]]
    seen = set(todo)
    while todo:
        for q in lay.moves[todo.pop()].values():
            if q not in seen:
                seen.add(q)
                todo.append(q)
    room = {lay.cells[i] for i in seen}
    assert cells == room


@pytest.mark.slow
def test_assumptions_the_core_needs_keep_it_minimal():
    """The assumptions reported keep every smaller set of the core's guarantees realizable
    (brute force), and with no assumption at all some smaller set is unrealizable (else the
    list would be empty)."""
    game = load_games(str(VARIANTS / "patrol_no_home.spec"))[0]
    core = find_core(game)
    need = set(core.assumptions)
    assert need and all(c[0].startswith("env_") for c in need)
    env_sel = {
        s: tuple(c for i, c in enumerate(getattr(game, s)) if (s, i) in need)
        for s in ("env_init", "env_safety", "env_liveness")
    }
    with_need = dataclasses.replace(game, **env_sel)
    for c in core.clauses:
        g = derived(with_need, set(core.clauses) - {c})
        assert realizable(g, brute=True)
    bare = dataclasses.replace(game, env_init=(), env_safety=(), env_liveness=())
    assert any(
        not realizable(derived(bare, set(core.clauses) - {c}), brute=True) for c in core.clauses
    )


def test_no_core_for_a_realizable_spec():
    game = load_games(str(Path(__file__).resolve().parents[3] / "specs" / "corridor.spec"))[0]
    assert find_core(game) is None
