"""Domain blocks to specc.domain.model (parse_domain), with the conventions of model.py:
cells (row, col), row 0 the top line."""

import pytest

from specc.diagnostics import SpeccError
from specc.domain import model as M
from specc.domain import navigation
from specc.pipeline import check_files, parse_domain

SPEC = """
const R = 2;
map hall {
  cell_size 2.7;
  legend { 'A' goal A; 'B' goal B, height 0.1; '^' stairs N; 'x' forbidden; 'R' start;
           '~' height -0.2; }
  grid {
    "R...#..."
    "..A.#.^."
    "~...x..B"
  }
}
regions {
  legend { 'a' left; 'b' right; }
  grid {
    "aaaa#bbb"
    "aaaa#bbb"
    "aaaabbb."
  }
  cells right (2, 7);
}
obstacle bob { start (0, 7); speed 1; moves 8; forbidden (2, 0), 'x'; }
obstacle eve { }
sensor { range R; metric manhattan; occlusion off; }
task { visit B, A; belief joint; }
locomotion { h_apex 1.0; v_apex 0.25..0.6; dy2_d 0.12; step_lengths 0.2, 0.3;
             heading_changes [-18, 0, 18]; fine_cells 20; }
"""


@pytest.fixture
def domain(tmp_path):
    p = tmp_path / "d.spec"
    p.write_text(SPEC)
    return parse_domain(str(p))


def test_map(domain):
    g = domain.map
    assert (g.name, g.rows, g.cols, g.cell_size) == ("hall", 3, 8, 2.7)
    assert g.static == frozenset({(0, 4), (1, 4)})
    assert dict(g.goals) == {"A": frozenset({(1, 2)}), "B": frozenset({(2, 7)})}
    assert dict(g.heights) == {(2, 7): 0.1, (2, 0): -0.2}
    assert g.stairs == (((1, 6), "N"),)
    assert g.forbidden == frozenset({(2, 4)})
    assert g.start == (0, 0)
    assert g.span.line == 3


def test_regions_partition_the_free_cells(domain):
    r = domain.regions
    assert r.names == ("left", "right")
    left, right = r.cells
    assert not (left & right)
    assert left | right == frozenset(domain.map.free_cells())
    assert (2, 7) in right and (2, 3) in left


def test_obstacles_sensor_task_robot(domain):
    bob, eve = domain.obstacles
    assert bob == M.Obstacle("bob", (0, 7), 1, 8, frozenset({(2, 0), (2, 4)}), bob.span)
    assert (eve.name, eve.start, eve.speed, eve.neighbourhood) == ("eve", None, 1, 4)
    assert domain.sensor == M.Sensor(2, "manhattan", False, domain.sensor.span)
    assert (domain.task.goals, domain.task.belief) == (("B", "A"), "joint")
    lo = domain.locomotion
    assert (lo.h_apex, lo.v_apex_min, lo.v_apex_max, lo.dy2_d) == (1.0, 0.25, 0.6, 0.12)
    assert lo.step_lengths == (0.2, 0.3) and lo.heading_changes == (-18.0, 0.0, 18.0)
    assert lo.fine_cells == 20 and lo.b_safety == M.Locomotion().b_safety


def test_no_domain_blocks_gives_an_empty_domain(tmp_path):
    p = tmp_path / "c.spec"
    p.write_text("sys x: bool;\nguarantee always eventually x;\n")
    assert parse_domain(str(p)) == M.DomainSpec()


def test_parse_domain_raises_on_domain_errors(tmp_path):
    p = tmp_path / "e.spec"
    p.write_text('map m { grid { "..." ".." } }\n')
    with pytest.raises(SpeccError) as ei:
        parse_domain(str(p))
    assert [d.code for d in ei.value.diagnostics] == ["E1501"]


def test_domain_errors_are_collected(tmp_path):
    p = tmp_path / "e.spec"
    p.write_text(
        'map m { legend { \'A\' gaol A; } grid { "A.Z." "...." } }\n'
        "obstacle o { start (9, 9); spead 2; }\nsensor { range -1; }\n"
        "task { visit C; belief some; }\n"
    )
    got = [(d.code, d.span.line) for d in check_files([str(p)])]
    # the map is broken, so the cells of the obstacle and the task's goals are not checked
    assert got == [("E1504", 1), ("E1502", 1), ("E1505", 2), ("E1506", 3), ("E1506", 4)]


SMALL = """
map m {
  legend { 'A' goal A; 'B' goal B; }
  grid {
    "A..."
    "...B"
  }
}
task { visit A, B; belief none; }
"""


def test_user_clauses_see_the_navigation_variables(tmp_path):
    from specc.pipeline import load_games

    p = tmp_path / "n.spec"
    p.write_text(SMALL)
    (base,) = load_games(str(p))
    p.write_text(SMALL + "sys lamp: bool;\nguarantee lamp_on: always lamp' <-> robot' == 0;\n")
    (g,) = load_games(str(p))
    names = [v.name for v in g.variables]
    assert "robot" in names and names[-1] == "lamp"
    assert names[:-1] == [v.name for v in base.variables]
    assert len(g.sys_safety) == len(base.sys_safety) + 1
    assert g.sys_safety[-1].label == "guarantee 'lamp_on'"


def test_a_user_variable_may_not_shadow_a_navigation_variable(tmp_path):
    p = tmp_path / "n.spec"
    p.write_text(SMALL + "sys robot: bool;\nguarantee always robot;\n")
    codes = [d.code for d in check_files([str(p)])]
    assert codes == ["E1202"], codes


def test_domain_stage_errors_get_a_location(tmp_path):
    p = tmp_path / "n.spec"
    p.write_text(SMALL + "obstacle bob { start (0, 3); }\n")  # obstacles need a sensor
    diags = check_files([str(p)])
    assert diags and all(d.span is not None for d in diags), diags


def test_a_crashing_navigation_stage_is_a_warning_in_check(tmp_path, monkeypatch):
    def boom(*args, **kwargs):  # whatever the stage's signature
        raise ZeroDivisionError("division by zero")

    monkeypatch.setattr(navigation, "navigation_game", boom)
    monkeypatch.setattr(navigation, "navigation_variables", boom)
    p = tmp_path / "crash.spec"
    p.write_text(SMALL.replace('"A..."', '"A.#."'))
    diags = check_files([str(p)])
    assert [d.code for d in diags] == ["W1501"]
    assert "ZeroDivisionError" in diags[0].message and diags[0].span.line == 2
    from specc.pipeline import load_games

    with pytest.raises(ZeroDivisionError):
        load_games(str(p))


def test_region_letter_on_a_static_cell_points_at_the_cell(tmp_path):
    """The overlay puts region `a` where the map has '#': the checker names that character
    (not just the regions block), and says what to do."""
    p = tmp_path / "d.spec"
    p.write_text(SPEC.replace('    "aaaa#bbb"\n    "aaaa#bbb"', '    "aaaaabbb"\n    "aaaa#bbb"'))
    ds = [d for d in check_files([str(p)]) if d.code == "E1513"]
    assert len(ds) == 1
    d = ds[0]
    assert "(0, 4)" in d.message and "`left`" in d.message and "'#'" in d.help
    line = p.read_text().splitlines()[d.span.line - 1]
    assert line[d.span.col - 1] == "a" and line.index('"') + 1 + 4 == d.span.col - 1
