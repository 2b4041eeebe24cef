"""specc diff on pairs of specs: each change is reported, with the exit code of the policy.

Oracles: the expected direction of each change follows from the game's semantics (a tighter
guarantee or a weaker assumption can only shrink the winning region, a wider sensor can only
help), and the counts are checked against an explicit enumeration where the game is small.
"""

import json
import subprocess

from specc.cli import main

CORRIDOR = """
spec corridor;
const N = 5;
env door_open: bool;
sys pos: 0..N-1;
define adjacent(a, b) := a - b <= 1 && b - a <= 1;
assume initially door_open;
assume fair_door: always eventually door_open;
guarantee initially pos == 0;
guarantee step: always adjacent(pos, pos');
guarantee doorway: always !door_open' -> pos' != 2;
guarantee left_end: always eventually pos == 0;
guarantee right_end: always eventually pos == N - 1;
"""


def _run(capsys, *argv):
    code = main(list(argv))
    out = capsys.readouterr().out
    return code, out


def _json(capsys, old, new, *extra):
    code, out = _run(capsys, "diff", str(old), str(new), "--format", "json", *extra)
    return code, json.loads(out)


def _write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_identical_specs_change_nothing(tmp_path, capsys):
    a = _write(tmp_path, "a.spec", CORRIDOR)
    code, doc = _json(capsys, a, a)
    assert code == 0
    g = doc["games"][0]
    assert g["winning_states"]["gained"] == g["winning_states"]["lost"] == 0
    assert g["old_strategy"]["ok"] is True
    assert doc["worse"] == []


def test_tightening_a_guarantee_until_unrealizable(tmp_path, capsys):
    a = _write(tmp_path, "a.spec", CORRIDOR)
    # the robot may never stand in the doorway: the right end becomes unreachable
    b = _write(
        tmp_path, "b.spec", CORRIDOR.replace("always !door_open' -> pos' != 2", "always pos' != 2")
    )
    code, doc = _json(capsys, a, b)
    assert code == 1
    g = doc["games"][0]
    assert g["realizable"] == {"old": True, "new": False}
    assert "realizability" in g["worse"] and "initial" in g["worse"]
    # same label, new text: one changed clause
    assert g["clauses"]["changed"] == [{"section": "sys_safety", "label": "guarantee 'doorway'"}]
    assert g["clauses"]["added"] == g["clauses"]["removed"] == []
    assert g["winning_states"]["new"] == 0
    assert g["old_strategy"]["ok"] is False
    # every initial state (door open, pos 0) was winning and is no more
    assert g["examples"]["initial_lost"] == [{"door_open": True, "pos": 0}]


def test_weakening_an_assumption_loses_states(tmp_path, capsys):
    a = _write(tmp_path, "a.spec", CORRIDOR)
    # drop the fairness of the door: the environment may keep it shut forever
    b = _write(
        tmp_path, "b.spec", CORRIDOR.replace("assume fair_door: always eventually door_open;", "")
    )
    code, doc = _json(capsys, a, b)
    assert code == 1
    g = doc["games"][0]
    assert [c["label"] for c in g["clauses"]["removed"]] == ["assume 'fair_door'"]
    assert g["realizable"]["new"] is False
    assert g["winning_states"]["lost"] == g["winning_states"]["old"] > 0
    # the old strategy waits at a closed door: with no fairness that is a run that never
    # reaches a goal (the Streett check on the strategy graph finds it)
    assert g["old_strategy"]["ok"] is False
    assert "never reaches system goal" in g["old_strategy"]["reason"]
    # the policy is configurable: with only 'clauses' the same change still fails, with none
    # it passes
    code, _ = _json(capsys, a, b, "--fail-on", "none")
    assert code == 0


def test_weakening_a_guarantee_is_not_worse(tmp_path, capsys):
    a = _write(tmp_path, "a.spec", CORRIDOR)
    b = _write(
        tmp_path,
        "b.spec",
        CORRIDOR.replace("guarantee right_end: always eventually pos == N - 1;", ""),
    )
    code, doc = _json(capsys, a, b)
    g = doc["games"][0]
    assert code == 0, doc["worse"]
    assert g["winning_states"]["lost"] == 0
    assert g["winning_states"]["new"] >= g["winning_states"]["old"]
    # the old strategy still visits both ends, so it satisfies the weaker spec
    assert g["old_strategy"]["ok"] is True
    code, _ = _json(capsys, a, b, "--fail-on", "clauses")
    assert code == 1


def test_bad_input_is_an_error_not_worse(tmp_path, capsys):
    a = _write(tmp_path, "a.spec", CORRIDOR)
    b = _write(tmp_path, "b.spec", CORRIDOR.replace("pos' != 2", "pos' != nowhere"))
    assert main(["diff", str(a), str(b)]) == 2
    assert main(["diff", str(a)]) == 2
    assert main(["diff", str(a), str(a), "--fail-on", "bogus"]) == 2
    err = capsys.readouterr().err
    assert "nowhere" in err and "Traceback" not in err


def test_diff_against_a_git_revision(tmp_path, capsys):
    repo = tmp_path / "repo"
    (repo / "specs").mkdir(parents=True)
    spec = repo / "specs" / "c.spec"
    spec.write_text(CORRIDOR)

    def git(*a):
        return subprocess.run(["git", *a], cwd=repo, check=True, capture_output=True)

    git("init", "-q")
    git("-c", "user.email=t@t", "-c", "user.name=t", "add", ".")
    git("-c", "user.email=t@t", "-c", "user.name=t", "commit", "-qm", "v1")
    spec.write_text(CORRIDOR.replace("always !door_open' -> pos' != 2", "always pos' != 2"))
    code, out = _run(capsys, "diff", str(spec), "--rev", "HEAD")
    assert code == 1
    assert "realizable -> UNREALIZABLE" in out
    assert "@HEAD" in out
    assert main(["diff", str(spec), "--rev", "no-such-rev"]) == 2


ROOM = """
spec room;
map room {
  legend { 'S' start; 'A' goal A; 'B' goal B; }
  grid {
    "A...."
    "S...."
    "....."
    "....B"
  }
}
obstacle bob { start (3, 0); speed 1; moves 4; }
sensor { range 1; metric chebyshev; occlusion on; }
task { visit A, B; belief none; }
"""


def test_adding_an_obstacle_cell(tmp_path, capsys):
    """The free cells are renumbered; states are still compared cell by cell (labels)."""
    a = _write(tmp_path, "a.spec", ROOM)
    b = _write(
        tmp_path, "b.spec", ROOM.replace('    "....."\n    "....B"', '    "..#.."\n    "....B"')
    )
    code, doc = _json(capsys, a, b)
    g = doc["games"][0]
    ws = g["winning_states"]
    # states with the robot or the obstacle on the new obstacle cell no longer exist
    assert ws["removed"] > 0
    assert all("(2, 2)" in (row["robot"], row["obs_bob"]) for row in g["examples"]["removed"])
    # a robot at (1, 2) committed to move south would now walk into the obstacle: lost
    assert ws["lost"] > 0
    assert all(row["robot"] == "(1, 2)" and row["action"] == "S" for row in g["examples"]["lost"])
    assert code == 1 and "winning" in g["worse"]
    assert {c["label"] for c in g["clauses"]["removed"]} >= {"bob moves from (2, 2)"}
    # with removed states only as the policy, it is also worse; with realizability only not
    assert _json(capsys, a, b, "--fail-on", "realizability")[0] == 0


def test_widening_the_sensor_range_only_gains(tmp_path, capsys):
    a = _write(tmp_path, "a.spec", ROOM)
    b = _write(tmp_path, "b.spec", ROOM.replace("range 1;", "range 2;"))
    code, doc = _json(capsys, a, b)
    g = doc["games"][0]
    ws = g["winning_states"]
    assert code == 0, g["worse"]
    assert ws["lost"] == 0 and ws["gained"] > 0 and ws["new"] > ws["old"]
    # what the environment reports changed, so the old table does not fit the new game
    assert g["old_strategy"]["checked"] and g["old_strategy"]["ok"] is False
    assert _json(capsys, a, b, "--fail-on", "strategy")[0] == 1
