"""bench/side_by_side.py measures whole processes: the CPU it reports is the children's own, the
CPU limit stops a tool at the limit and shows as "> LIMIT", the tools alternate within a
repeat, and the table flags the rows issue 16 asks to fix. Fake tools (small Python children)
stand in for SLUGS and specc, so nothing here is timed against a threshold of speed."""

import json
import sys
from argparse import Namespace
from pathlib import Path

from bench import side_by_side as sbs

PY = sys.executable


def test_cpu_time_is_the_childs_own():
    # the child prints its own process time after spinning; the parent's rusage delta covers it
    spin = "import time\nt=time.process_time()\nwhile time.process_time()-t<0.3: pass\n"
    spin += "print(time.process_time())"
    cpu, so, _ = sbs.run_one([PY, "-c", spin], None, timeout=120)
    assert float(so) >= 0.3
    assert cpu >= float(so)


def test_cpu_limit_stops_the_tool_and_counts_as_above_it():
    cpu, _, _ = sbs.run_one([PY, "-c", "while True: pass"], None, timeout=300, cpu_limit=1)
    assert cpu == float("inf")
    cpu, _, _ = sbs.run_one([PY, "-c", "pass"], None, timeout=120, cpu_limit=30)
    assert 0 < cpu < 30


def _fake(tool, log):
    """A child that logs its tool name and answers as the real tool would."""
    if tool == "slugs":
        say = "import sys; sys.stderr.write('RESULT: Specification is realizable\\n')"
    else:
        say = "print('REALIZABLE')"
    return [PY, "-c", f"open({str(log)!r}, 'a').write({tool!r} + '\\n'); {say}"]


def test_tools_alternate_and_the_row_has_medians(tmp_path, monkeypatch):
    log = tmp_path / "order"
    monkeypatch.setattr(sbs, "commands", lambda tool, mode, path, out: _fake(tool, log))
    spec = tmp_path / "g.slugsin"
    spec.write_text("")
    row = sbs.measure(spec, "real", 3, ["slugs", "specc", "plain"], 120, tmp_path)
    order = log.read_text().split()
    assert order == [
        *("slugs", "specc", "plain"),
        *("specc", "plain", "slugs"),
        *("plain", "slugs", "specc"),
    ]
    for t in ("slugs", "specc", "plain"):
        assert len(row[t + "_runs"]) == 3
        assert abs(row[t] - sorted(row[t + "_runs"])[1]) < 1e-3  # the median
    assert row["slugs_verdict"] == row["specc_verdict"] == "realizable"
    assert row["specc/slugs"] == row["specc"] / row["slugs"]
    assert len(row["load"]) == 2


def test_table_size_counts_nodes_and_moves(tmp_path):
    t = tmp_path / "s.json"
    nodes = {"0": {"rank": 0, "state": [0], "trans": [1]}, "1": {"rank": 0, "state": [1]}}
    nodes["1"]["trans"] = [0, 1]
    t.write_text(json.dumps({"version": 0, "variables": ["a"], "nodes": nodes}))
    assert sbs.table_size(t) == "2/3"
    assert sbs.table_size(tmp_path / "absent.json") is None
    assert sbs.table_size(t, max_bytes=10).startswith(">")


def _row(**kw):
    r = {"spec": "s", "mode": "real", "load": [1.0, 2.0], "commit": "abc"}
    for t in ("slugs", "specc", "plain"):
        if t in kw:
            r[t], r[t + "_runs"], r[t + "_verdict"] = kw[t], [kw[t]], kw.get(t + "_v", "realizable")
    for a, b in (("specc", "slugs"), ("specc", "plain")):
        if a in r and b in r and r[a] != float("inf"):
            r[f"{a}/{b}"] = r[a] / r[b]
    r.update({k: v for k, v in kw.items() if k == "cpu_limit"})
    return r


def test_flags_mark_the_rows_issue_16_asks_to_fix():
    assert sbs.target(_row(slugs=10.0, specc=0.5, plain=2.0)) == ""
    assert "0.1 of SLUGS" in sbs.target(_row(slugs=10.0, specc=2.0, plain=4.0))
    assert "(SLUGS < 5 s)" in sbs.target(_row(slugs=1.0, specc=0.5, plain=4.0))
    assert "slower than plain" in sbs.target(_row(slugs=100.0, specc=2.0, plain=1.0))


def test_a_limit_on_one_side_gives_a_bound_not_a_ratio():
    inf = float("inf")
    r = _row(slugs=inf, specc=6.0, slugs_v="stopped", cpu_limit=60.0)
    c = dict(zip(sbs.HEAD, sbs.cells(r)))
    assert c["SLUGS s"] == "> 60"
    assert c["specc/SLUGS"] == "< 0.100"
    assert c["verdict"] == "realizable"  # a stopped run is no disagreement
    r = _row(slugs=inf, specc=inf, slugs_v="stopped", specc_v="stopped", cpu_limit=60.0)
    c = dict(zip(sbs.HEAD, sbs.cells(r)))
    assert (c["SLUGS s"], c["specc s"], c["specc/SLUGS"], c["verdict"]) == (
        "> 60",
        "> 60",
        "-",
        "stopped",
    )
    r = _row(slugs=2.0, specc=1.0, specc_v="unrealizable")
    assert dict(zip(sbs.HEAD, sbs.cells(r)))["verdict"].startswith("DISAGREE")


def test_markdown_table_is_written_whole(tmp_path):
    out = tmp_path / "t.md"
    a = Namespace(argv=["--suite", "nav"], repeat=3, cpu_limit=None)
    sbs.write_markdown(out, [_row(slugs=10.0, specc=0.5, plain=2.0)], a)
    lines = out.read_text().splitlines()
    rows = [ln for ln in lines if ln.startswith("|")]
    assert len(rows) == 3 and rows[2].startswith("| s | real | 10.00 | 0.50 | 2.00 | 0.050 |")
    assert all(ln.count("|") == len(sbs.HEAD) + 1 for ln in rows)
    assert not list(Path(tmp_path).glob("*.tmp"))


def test_table_size_reads_slugs_counterstrategy_text(tmp_path):
    t = tmp_path / "c.txt"
    t.write_text(
        "State 0 with rank (0,0) -> <a:0>\n\tWith successors : 1, 2\n"
        "State 1 with rank (0,0) -> <a:1>\n\tWith successors : 1\n"
        "State 2 with rank (0,1) -> <a:1>\n\tWith successors : \n"
    )
    assert sbs.table_size(t) == "3/3"


def test_strategy_rows_on_unrealizable_specs_are_marked_not_flagged(tmp_path, monkeypatch):
    # SLUGS' --symbolicStrategy stops at the verdict; specc builds a counterstrategy
    def fake(tool, mode, path, out):
        if tool == "slugs":
            return [
                PY,
                "-c",
                "import sys; sys.stderr.write('RESULT: Specification is unrealizable')",
            ]
        return [PY, "-c", "print('UNREALIZABLE')"]

    monkeypatch.setattr(sbs, "commands", fake)
    spec = tmp_path / "u.slugsin"
    spec.write_text("")
    row = sbs.measure(spec, "symbolic", 1, ["slugs", "specc"], 120, tmp_path)
    assert row["unlike"] and sbs.target(row) == ""
    assert "counterstrategy" in dict(zip(sbs.HEAD, sbs.cells(row)))["verdict"]
    row = sbs.measure(spec, "real", 1, ["slugs", "specc"], 120, tmp_path)
    assert "unlike" not in row


def test_a_tool_error_is_shown_and_gives_no_ratio(tmp_path, monkeypatch):
    def fake(tool, mode, path, out):
        if tool == "slugs":
            return [PY, "-c", "import sys; sys.stderr.write('RESULT: Specification is realizable')"]
        return [PY, "-c", "import sys; sys.stderr.write('error[E0904]: table too large'); exit(2)"]

    monkeypatch.setattr(sbs, "commands", fake)
    spec = tmp_path / "e.slugsin"
    spec.write_text("")
    row = sbs.measure(spec, "explicit", 1, ["slugs", "specc"], 120, tmp_path)
    c = dict(zip(sbs.HEAD, sbs.cells(row)))
    assert c["verdict"] == "realizable; specc error: error[E0904]: table too large"
    assert c["specc/SLUGS"] == "-" and sbs.target(row) == ""
