"""specs/nav_*.spec describe the same worlds as specc.domain.scenarios (the Python mirrors the
tests and benchmarks use), and each lowers to a well-formed navigation game."""

from pathlib import Path

import pytest

from specc.domain.navigation import layout, navigation_game
from specc.domain.scenarios import SCENARIOS
from specc.pipeline import load_games, parse_domain

ROOT = Path(__file__).resolve().parents[3]
SPECS = sorted((ROOT / "specs").glob("nav_*.spec"))


def _summary(dom):
    lay = layout(dom)
    regions = {
        n: frozenset(lay.cells[x] for x in cs) for n, cs in zip(lay.region_names, lay.region_cells)
    }
    obstacles = [
        (o.name, o.speed, o.neighbourhood, frozenset(lay.cells[x] for x in o.allowed), o.start)
        for o in lay.obstacles
    ]
    return dict(
        cells=lay.cells,
        moves=lay.moves,
        vis=lay.vis,
        regions=regions,
        obstacles=obstacles,
        goals=[(g, frozenset(cs)) for g, cs in lay.goals],
        belief=lay.belief,
        start=lay.robot_start,
        heights=dict(dom.map.heights),
        stairs=dict(dom.map.stairs),
    )


def test_every_scenario_has_a_spec():
    assert sorted(p.stem for p in SPECS) == sorted(SCENARIOS)


@pytest.mark.parametrize("path", SPECS, ids=[p.stem for p in SPECS])
def test_spec_matches_python_scenario(path):
    dom = parse_domain(str(path))
    a, b = _summary(dom), _summary(SCENARIOS[path.stem]())
    for k in a:
        if k == "regions" and a["belief"] == "none":
            continue
        assert a[k] == b[k], k
    game = navigation_game(dom, path.stem)
    assert game.validate() == []


def test_load_games_uses_the_navigation_stage():
    path = ROOT / "specs" / "nav_pick_place.spec"
    games = load_games(str(path))
    nav = [g for g in games if g.meta.get("generator") == "specc.domain.navigation"]
    assert len(nav) == 1 and nav[0].name == "nav_pick_place"
    ref = navigation_game(SCENARIOS["nav_pick_place"](), "nav_pick_place")
    assert sorted(v.name for v in nav[0].variables) == sorted(v.name for v in ref.variables)
    assert len(nav[0].env_safety) == len(ref.env_safety)
