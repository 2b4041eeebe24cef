"""Value tables against the map itself: robot value k is the k-th free cell of the grid in
row-major order (read here from the spec's grid rows, not from specc), an obstacle's table is
its own cells then "not visible", next_goal's the task's goals in order."""

import re
from pathlib import Path

import pytest

from specc.emit.values import (
    NOT_VISIBLE,
    show,
    source_value,
    value_macros,
    value_table,
    value_tables,
)
from specc.frontend import load_games
from specc.ir.types import EnumType, IntType, Owner, Variable

ROOT = Path(__file__).resolve().parents[3]


def _grid_free_cells(spec: Path):
    text = spec.read_text()
    grid = re.search(r"grid\s*\{(.*?)\}", text, re.S).group(1)
    rows = re.findall(r'"([^"]*)"', grid)
    return [[r, c] for r, row in enumerate(rows) for c, ch in enumerate(row) if ch != "#"]


@pytest.mark.parametrize(
    "spec", ["nav_two_rooms.spec", "nav_occlusion.spec", "nav_pick_place.spec"]
)
def test_tables_of_a_navigation_game(spec):
    g = load_games(str(ROOT / "specs" / spec))[0]
    tables = value_tables(g)
    free = _grid_free_cells(ROOT / "specs" / spec)
    assert tables["robot"] == free
    obs = [v for v in g.variables if v.name.startswith("obs_")]
    assert obs
    for v in obs:
        t = tables[v.name]
        assert t[-1] == NOT_VISIBLE and len(t) == len(v.domain)
        assert all(c in free for c in t[:-1]) and t[:-1] == sorted(t[:-1])
        assert source_value(g, v, v.domain.stop - 1) == NOT_VISIBLE
    assert tables["action"] == ["N", "E", "S", "W", "stop"]
    robot = g.variable("robot")
    assert source_value(g, robot, 0) == show(free[0]) == f"({free[0][0]}, {free[0][1]})"
    if "next_goal" in tables:
        visits = re.search(r"visit\s+([^;]*);", (ROOT / "specs" / spec).read_text()).group(1)
        assert tables["next_goal"] == [s.strip() for s in visits.split(",")]
    for v in g.variables:  # belief bits and user Booleans: no table
        if v.name.startswith("belief_"):
            assert value_table(g, v) is None and source_value(g, v, 1) is True


def test_plain_variables_have_no_table():
    g = load_games(str(ROOT / "specs" / "patrol.spec"))[0]
    assert set(value_tables(g)) == {"move"}
    assert source_value(g, g.variable("rx"), 3) == 3


def test_macros_are_unique_names():
    v = Variable("m", EnumType(("go", "Go", "stop-now")), Owner.SYS)
    assert value_macros(v, list(v.type.values)) == [("GO_0", 0), ("GO_1", 1), ("STOP_NOW", 2)]
    w = Variable("robot", IntType(0, 2), Owner.SYS)
    assert value_macros(w, [[0, 1], [2, 10], NOT_VISIBLE]) == [
        ("R0_C1", 0),
        ("R2_C10", 1),
        ("NOT_VISIBLE", 2),
    ]
