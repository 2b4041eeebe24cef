"""Value tables against the map itself: robot value k is the k-th free cell of the grid in
row-major order (read here from the spec's grid rows, not from specc), an obstacle's values are
its own cells then "not visible", next_goal's the task's goals in order; and how users read
them (specc.emit.value_text)."""

import re
from pathlib import Path

import pytest

from specc.emit.value_text import NOT_VISIBLE, entries, macro_suffixes, source_value
from specc.emit.values import value_table
from specc.pipeline import load_games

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
    es = entries(value_table(g))
    free = _grid_free_cells(ROOT / "specs" / spec)
    assert es["robot"]["values"] == free
    assert source_value(es["robot"], 0) == f"({free[0][0]}, {free[0][1]})"
    obs = [v for v in g.variables if v.name.startswith("obs_")]
    assert obs
    for v in obs:
        e = es[v.name]
        assert e["values"][-1] is None and len(e["values"]) == len(v.domain)
        assert all(c in free for c in e["values"][:-1])
        assert source_value(e, v.domain.stop - 1) == NOT_VISIBLE
        assert dict(macro_suffixes(e))["NOT_VISIBLE"] == v.domain.stop - 1
    assert source_value(es["action"], 4) == "stop"
    if "next_goal" in es:
        visits = re.search(r"visit\s+([^;]*);", (ROOT / "specs" / spec).read_text()).group(1)
        assert es["next_goal"]["values"] == [s.strip() for s in visits.split(",")]
    r, c = free[3]
    assert dict(macro_suffixes(es["robot"]))[f"R{r}C{c}"] == 3


def test_plain_variables_read_as_numbers():
    g = load_games(str(ROOT / "specs" / "patrol.spec"))[0]
    es = entries(value_table(g))
    assert source_value(es["rx"], 3) == 3 and source_value(es["move"], 4) == "stay"
    assert macro_suffixes(es["rx"]) == []
    assert dict(macro_suffixes(es["move"]))["NORTH"] == 0
