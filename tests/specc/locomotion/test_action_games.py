"""The front-end contract: a spec with a robot block yields ``<name>_action_<k>`` games."""

from __future__ import annotations

import inspect

import pytest

from specc.diagnostics import SpeccError
from specc.domain.model import Locomotion

SMALL_ROBOT = Locomotion(step_lengths=(0.21, 0.42))  # the conftest's small_model robot


def test_load_games_adds_one_action_game_per_move(tmp_path, small_model):
    from specc.pipeline import load_games

    p = tmp_path / "walker.spec"
    p.write_text("spec walker;\nrobot { step_lengths [0.21, 0.42]; }\n")
    games = load_games(str(p))
    names = [g.name for g in games]
    assert names[0] == "walker"
    # no entry state survives a U-turn with the lateral kernel's library, so the spec gets
    # the three other games
    assert names[1:] == ["walker_action_0", "walker_action_1", "walker_action_2"]
    turns = [g.meta["turn"] for g in games[1:]]
    assert turns == ["straight", "left", "right"]
    assert not any(g.meta["u_turn"] for g in games[1:])
    for g in games[1:]:
        assert g.validate() == []
        assert g.meta["exit"] == {"straight": "N", "left": "W", "right": "E"}[g.meta["turn"]]
        assert g.meta["fine_cells"] == 26 and g.meta["headings"] == 16


def test_no_room_between_the_bands_is_a_diagnostic(tmp_path):
    from specc.domain.model import DomainSpec, GridMap, Locomotion
    from specc.locomotion import action_games

    d = DomainSpec(map=GridMap("m", 2, 2, cell_size=1.0), locomotion=Locomotion())
    with pytest.raises(SpeccError) as e:
        action_games(d, "x")
    assert e.value.diagnostics[0].code == "L0105"
    assert "b_safety 0.52 m leaves no room in a 1 m cell" in e.value.diagnostics[0].message


def test_a_map_whose_cells_cannot_hold_a_u_turn_bars_reversals():
    """With a map, the navigation game is offered only the moves whose action games win: the
    U-turn game wins from no entry state here, so no U-turn game and no reversal."""
    from specc.domain.model import DomainSpec, GridMap
    from specc.domain.navigation import navigation_game
    from specc.locomotion import action_games
    from specc.locomotion.compose import ALL_TURNS, barred_moves, entry_contract
    from specc.locomotion.model import build_model
    from specc.pipeline import _barred_moves

    d = DomainSpec(map=GridMap("m", 2, 2, cell_size=2.7), locomotion=SMALL_ROBOT)
    assert [g.meta["turn"] for g in action_games(d, "x")] == ["straight", "left", "right"]
    # the oracle: the four-game contract, computed directly (on a model of its own: the
    # contract is stored on the model), is empty
    assert not entry_contract(build_model(SMALL_ROBOT, 2.7), (0.0,), turns=ALL_TURNS)[0]
    assert barred_moves(d) == _barred_moves(d) == (("back", 0.0),)
    nav = navigation_game(d, "x", barred_moves(d))
    assert nav.meta["barred_moves"] == [["back", 0.0]]
    assert sum(c.label.startswith("only moves the action games") for c in nav.sys_safety) == 4
    assert "barred_moves" not in navigation_game(d, "x").meta  # every move without a robot


MAP_WITHOUT_CELL_SIZE = """spec walk;
map m {
  legend { 'A' goal A; 'B' goal B; }
  grid {
    "A.."
    "..B"
  }
}
task { visit A, B; belief none; }
robot {}
"""


def test_the_map_and_the_robot_have_one_default_each(tmp_path):
    """A map without `cell_size` has the cell side the locomotion stage assumes without a map
    (specc.domain.model.CELL_SIZE, the paper's 2.7 m), so `robot {}` on it builds its fine
    model (it used to be 1 m, and L0105); the ROM library's constants are the robot block's."""
    from specc import rom
    from specc.domain.model import CELL_SIZE, Locomotion
    from specc.locomotion.model import build_model
    from specc.pipeline import parse_domain

    p = tmp_path / "walk.spec"
    p.write_text(MAP_WITHOUT_CELL_SIZE)
    dom = parse_domain(str(p))
    assert dom.map.cell_size == CELL_SIZE == 2.7
    assert dom.locomotion == Locomotion(span=dom.locomotion.span)
    on_map = build_model(dom.locomotion, dom.map.cell_size)
    without_map = build_model(dom.locomotion, None)
    assert on_map.cell_size == without_map.cell_size == CELL_SIZE
    assert (Locomotion().h_apex, Locomotion().g) == (rom.H_APEX, rom.G)
    dy2 = inspect.signature(rom.plan_step).parameters["dy2"].default
    assert dy2 == Locomotion().dy2_d  # plan_step's default stance width is the robot's


@pytest.mark.slow
def test_a_map_without_cell_size_and_robot_defaults_compiles(tmp_path):
    from specc.cli import main

    p = tmp_path / "walk.spec"
    p.write_text(MAP_WITHOUT_CELL_SIZE)
    assert main(["compile", str(p), "-o", str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "walk" / "walk_action_3.strategy.json").is_file()
