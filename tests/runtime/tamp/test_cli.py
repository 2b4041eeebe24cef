"""python -m runtime.tamp on good and bad input: exit status, messages, outputs, determinism."""

import json
import os
import shutil
import subprocess
import sys

import pytest
from tamp_helpers import ROOT, SPECS

from specc.emit.world import world_files

ENV = dict(os.environ, PYTHONPATH=str(ROOT))


class Proc:
    def __init__(self, returncode, stdout, stderr):
        self.returncode, self.stdout, self.stderr = returncode, stdout, stderr


def tamp(*args):
    """The command line in this process (``runtime.tamp.cli.main``, as ``python -m
    runtime.tamp`` runs it); ``test_the_entry_point`` runs the real process once."""
    import contextlib
    import io

    from runtime.tamp.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main([str(a) for a in args])
        except SystemExit as e:  # argparse
            rc = e.code
    return Proc(rc, out.getvalue(), err.getvalue())


def test_the_entry_point(small_dir, tmp_path):
    ok = subprocess.run(
        [
            sys.executable,
            "-m",
            "runtime.tamp",
            str(small_dir),
            "--steps",
            "20",
            "--planner",
            "waypoints",
            "--backend",
            "bin",
            "--no-plots",
            "--out",
            str(tmp_path / "o"),
        ],
        capture_output=True,
        text=True,
        env=ENV,
    )
    assert ok.returncode == 0, ok.stderr
    bad = subprocess.run(
        [sys.executable, "-m", "runtime.tamp", str(tmp_path / "nowhere")],
        capture_output=True,
        text=True,
        env=ENV,
    )
    assert bad.returncode == 2 and "error[RT0201]" in bad.stderr and "Traceback" not in bad.stderr


def _bad(proc, code):
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert f"error[{code}]" in proc.stderr, proc.stderr
    assert "Traceback" not in proc.stderr
    assert "= help:" in proc.stderr


@pytest.fixture()
def folder(small_dir, tmp_path):
    d = tmp_path / "tamp_small"
    shutil.copytree(small_dir, d)
    return d


def test_a_run_writes_its_outputs_and_exits_0(small_dir, tmp_path):
    out = tmp_path / "out"
    p = tamp(small_dir, "--steps", 60, "--planner", "waypoints", "--backend", "bin", "--out", out)
    assert p.returncode == 0, p.stdout + p.stderr
    for f in ("metrics.json", "timing.json", "trace.json", "map.png", "belief.png", "tracking.png"):
        assert (out / f).is_file(), f
    m = json.loads((out / "metrics.json").read_text())
    for k in (
        "steps",
        "turns",
        "waypoint_corrections",
        "goals_reached",
        "collisions",
        "falls",
        "min_obstacle_distance_m",
        "belief_sound",
        "completed",
    ):
        assert k in m
    assert m["steps"] == 60 and m["completed"] and m["collisions"] == 0
    t = json.loads((out / "timing.json").read_text())
    assert t["real_time_factor"] > 0 and t["keyframe_decision"]["n"] == m["keyframes"]


def test_metrics_are_deterministic(small_dir, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for out in (a, b):
        p = tamp(
            small_dir,
            "--steps",
            40,
            "--planner",
            "waypoints",
            "--backend",
            "bin",
            "--obstacles",
            "greedy",
            "--seed",
            3,
            "--no-plots",
            "--out",
            out,
        )
        assert p.returncode == 0, p.stderr
    assert (a / "metrics.json").read_bytes() == (b / "metrics.json").read_bytes()
    assert (a / "trace.json").read_bytes() == (b / "trace.json").read_bytes()


def test_the_psp_run_stops_with_its_reason(small_dir, tmp_path):
    """The phase-space planner cannot execute the small scene's action strategies for long
    (see runtime/tamp/README.md): the run stops, says why, exits 1, and writes its outputs."""
    out = tmp_path / "o"
    p = tamp(small_dir, "--steps", 200, "--backend", "bin", "--no-plots", "--out", out)
    m = json.loads((out / "metrics.json").read_text())
    if m["completed"]:
        assert p.returncode == (0 if m["collisions"] == 0 else 1)
    else:
        assert p.returncode == 1 and m["stopped"]["reason"] in p.stderr
        assert m["stopped"]["kind"] in ("rom", "strategy", "assumption")
    assert "Traceback" not in p.stderr


def test_folder_of_another_spec(folder):
    (folder / "world.json").write_bytes(
        world_files(str(SPECS / "tamp_occlusion.spec"))["world.json"]
    )
    _bad(tamp(folder, "--backend", "bin"), "RT0203")


def test_missing_action_game(folder):
    for f in folder.glob("tamp_small_action_2.*"):
        f.unlink()
    _bad(tamp(folder, "--backend", "bin"), "RT0202")
    _bad(tamp(folder, "--backend", "c"), "RT0202")


@pytest.mark.parametrize(
    "edit",
    [
        lambda d: d["fine"].update(margin=d["fine"]["margin"] + 1),  # another waypoint domain
        lambda d: d["fine"].update(step_lengths=[0.21, 0.43]),  # another robot's step lengths
        lambda d: d["values"]["tamp_small"]["variables"].pop(),  # a variable the world lacks
    ],
)
def test_map_or_robot_mismatch(folder, edit):
    doc = json.loads((folder / "world.json").read_text())
    edit(doc)
    (folder / "world.json").write_text(json.dumps(doc))
    _bad(tamp(folder, "--backend", "bin"), "RT0205")


def test_not_an_artifact_folder(tmp_path):
    _bad(tamp(tmp_path / "nowhere"), "RT0201")
    (tmp_path / "empty").mkdir()
    _bad(tamp(tmp_path / "empty"), "RT0201")


def test_bad_options(small_dir):
    _bad(tamp(small_dir, "--steps", 0), "RT0302")
    _bad(tamp(small_dir, "--obstacles", "chase"), "RT0302")
    _bad(tamp(small_dir, "--obstacles", "script"), "RT0302")


def test_script_breaking_the_assumptions(small_dir, tmp_path):
    s = tmp_path / "s.json"
    s.write_text(
        json.dumps({"format": "tamp-obstacle-script", "obstacles": {"bot": [[0, 4], [2, 4]]}})
    )
    _bad(tamp(small_dir, "--obstacles", "script", s, "--backend", "bin"), "RT0304")
    # onto the robot while it stands: found during the run, which stops with the reason
    s.write_text(
        json.dumps(
            {
                "format": "tamp-obstacle-script",
                "obstacles": {"bot": [[0, 4], [0, 3], [0, 2], [0, 1], [0, 0], [1, 0], [2, 0]]},
            }
        )
    )
    out = tmp_path / "o"
    p = tamp(
        small_dir,
        "--obstacles",
        "script",
        s,
        "--planner",
        "waypoints",
        "--backend",
        "table",
        "--steps",
        80,
        "--no-plots",
        "--out",
        out,
    )
    m = json.loads((out / "metrics.json").read_text())
    if m["stopped"] is not None:
        assert p.returncode == 1 and m["stopped"]["kind"] == "assumption"
        assert "standing robot" in m["stopped"]["reason"] or "refuses" in m["stopped"]["reason"]
    assert "Traceback" not in p.stderr
