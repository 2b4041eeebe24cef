"""Cell literals (row, col) in user clauses: typed against the map (the value is the cell's
index among the free cells, row-major: computed here from the grid rows), out-of-map, static
and not-allowed cells are diagnostics, cells compare with map variables only."""

import re
from pathlib import Path

import pytest

from specc.diagnostics import SpeccError
from specc.ir import expr as X
from specc.pipeline import check_files, load_games

ROOT = Path(__file__).resolve().parents[3]
SPEC = ROOT / "specs" / "nav_two_rooms.spec"


def _free():
    rows = re.findall(r'"([^"]*)"', re.search(r"grid\s*\{(.*?)\}", SPEC.read_text(), re.S).group(1))
    return [(r, c) for r, row in enumerate(rows) for c, ch in enumerate(row) if ch != "#"]


def _with(tmp_path, extra: str) -> Path:
    p = tmp_path / "cells.spec"
    p.write_text(SPEC.read_text() + "\n" + extra + "\n")
    return p


def test_the_shipped_clause_is_the_cells_index():
    g = load_games(str(SPEC))[0]
    clause = next(c for c in g.sys_safety if "corner_closed" in c.label)
    e = clause.expr
    assert isinstance(e, X.Cmp) and e.op == "!=" and (e.lhs.name, e.lhs.primed) == ("robot", True)
    assert e.rhs.value == _free().index((3, 9))


@pytest.mark.parametrize(
    "clause,code",
    [
        ("guarantee always robot' != (1, 1);", "E1307"),  # a static obstacle '#'
        ("guarantee always robot' != (7, 0);", "E1307"),  # outside the map
        ("assume always obs_cart' != (0, 0);", "E1307"),  # forbidden to the cart
        ("guarantee always action != (0, 0);", "E1302"),  # not a cell variable
        ("guarantee always robot' <= (0, 0);", "E1302"),
        ("guarantee always robot' != (0, action);", "E1211"),
    ],
)
def test_bad_cells_are_diagnostics(tmp_path, clause, code):
    diags = [d for d in check_files([str(_with(tmp_path, clause))]) if d.code.startswith("E")]
    assert [d.code for d in diags] == [code], diags
    assert diags[0].span.line == SPEC.read_text().count("\n") + 2


def test_an_obstacles_cell_is_its_own_code(tmp_path):
    g = load_games(str(_with(tmp_path, "assume always obs_cart' != (4, 9);")))[0]
    e = g.env_safety[-1].expr
    cells = g.meta["obstacles"][0]["cells"]
    assert e.rhs.value == cells.index([4, 9])
    with pytest.raises(SpeccError):
        load_games(str(_with(tmp_path, "assume always obs_cart' != (0, 0);")))
