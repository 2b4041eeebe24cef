"""The explanation of map cores, against a breadth-first search on the map's own moves: the
region the robot is confined to, the walls, forbidden cells and stairs that close it, and the
goal left outside."""

from pathlib import Path

import pytest

from specc.analysis.core import find_core
from specc.analysis.explain import explain, parts
from specc.domain.navigation import layout
from specc.pipeline import load_games, parse_domain

VARIANTS = Path(__file__).parent / "variants"


def component(lay, cell):
    """Cells the robot can move between both ways with cell, on the map alone."""

    def reach(p):
        seen, todo = {p}, [p]
        while todo:
            for q in lay.moves[todo.pop()].values():
                if q not in seen:
                    seen.add(q)
                    todo.append(q)
        return seen

    p = lay.index[cell]
    fwd = reach(p)
    return {lay.cells[q] for q in fwd if p in reach(q)}


def explained(name):
    path = VARIANTS / name
    game = load_games(str(path))[0]
    domain = parse_domain(str(path))
    lay = layout(domain)
    core = find_core(game, assumptions=False)
    return game, domain, lay, core, explain(core, lay, domain)


@pytest.mark.parametrize(
    "name, cell",
    [
        ("two_rooms_walled.spec", (0, 0)),
        pytest.param("nav_two_rooms_stairs_north.spec", (2, 0), marks=pytest.mark.slow),
        pytest.param("nav_pick_place_upstairs_forbidden.spec", (5, 0), marks=pytest.mark.slow),
    ],
)
def test_region_and_obstructions_match_the_map(name, cell):
    game, domain, lay, core, ex = explained(name)
    g = domain.map
    assert ex.region == component(lay, cell)
    # every obstruction borders the region and is what the map says it is
    around = {
        (r + dr, c + dc) for r, c in ex.region for dr, dc in ((0, 1), (1, 0), (0, -1), (-1, 0))
    }
    assert ex.walls <= g.static & around
    assert ex.forbidden <= set(g.forbidden) & around
    assert ex.stairs <= set(dict(g.stairs))
    goals_outside = [n for n, cs in g.goals if not cs & ex.region]
    assert goals_outside and any(n in s for n in goals_outside for s in ex.sentences)


def test_stairs_and_user_clause_are_named():
    _, _, _, _, ex = explained("two_rooms_walled.spec")
    assert any("walls at (0, 3), (1, 3), (2, 3)" in s for s in ex.sentences)


@pytest.mark.slow
def test_stairs_north_names_the_stair_cell():
    _, _, _, _, ex = explained("nav_two_rooms_stairs_north.spec")
    assert ex.stairs == {(2, 4)}
    assert any("(2, 4), entered and left only moving N or S" in s for s in ex.sentences)


@pytest.mark.slow
def test_keep_west_moves_ruled_out_by_the_users_guarantee():
    _, domain, lay, core, ex = explained("nav_occlusion_keep_west.spec")
    assert {c for _, c in ex.region} == {0}  # column 0
    assert ex.ruled_out == {(r, 1) for r in range(6)} - domain.map.static
    assert any("guarantee 'keep_west' rule out" in s for s in ex.sentences)


def test_parts_are_strongly_connected_components():
    moves = {0: {1}, 1: {0, 2}, 2: {3}, 3: {2}, 4: {4}}
    assert sorted(map(sorted, parts(moves))) == [[0, 1], [2, 3], [4]]
