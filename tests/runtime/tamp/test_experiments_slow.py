"""The paper's experiments on the loop (slow: the Fig. 14 scene compiles in about 104 CPU s,
cached per spec version): Table II, 20 randomized episodes, the Fig. 16 belief comparison, in
ROM physics and with the MuJoCo biped (about 1.5 CPU s per step: the MuJoCo episodes take
about 4 CPU minutes each, Table II about 25)."""

import json

import pytest
from tamp_helpers import SPECS, cached

from runtime.tamp import run_episode
from runtime.tamp.experiments import main as experiments

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def fig14():
    return cached("tamp_fig14")


def test_table2_command(fig14, tmp_path):
    """Runs of 200, 260 and 500 steps. The phase-space planner (kept in the lateral kernel)
    completes every run, without a fall, visiting both goals repeatedly (its lateral waypoint
    tracking still lets a foot out of the corridor now and then: measured 3 static intrusions
    in the 500-step run, none in the others); the games' motion model runs them all, without a
    collision."""
    rc = experiments(
        [
            "table2",
            str(fig14),
            "--planner",
            "psp",
            "--backend",
            "bin",
            "--no-plots",
            "--out",
            str(tmp_path / "psp"),
        ]
    )
    psp = json.loads((tmp_path / "psp" / "table2.json").read_text())["rows"]
    for r in psp:
        assert r["completed"] and not r["stopped"], r
        assert r["falls"] == 0 and r["goals_reached"] >= 2, r
    assert rc == (0 if all(r["completed"] and r["collisions"] == 0 for r in psp) else 1)
    rc = experiments(
        [
            "table2",
            str(fig14),
            "--planner",
            "waypoints",
            "--backend",
            "c",
            "--no-plots",
            "--out",
            str(tmp_path / "wp"),
        ]
    )
    rows = json.loads((tmp_path / "wp" / "table2.json").read_text())["rows"]
    assert rc == 0
    for r in rows:
        assert r["completed"] and r["steps"] == r["paper_steps"]
        assert r["collisions"] == 0 and r["falls"] == 0 and r["belief_sound"]
    assert rows[-1]["goals_reached"] >= 4
    assert [r["turns"] for r in rows] == sorted(r["turns"] for r in rows)


@pytest.mark.parametrize("seed", range(20))
def test_randomized_episode(fig14, seed):
    policy = "random" if seed % 2 == 0 else "greedy"
    m = run_episode(
        fig14, steps=150, seed=seed, policy=policy, backend="bin", planner="waypoints"
    ).metrics
    assert m["completed"] and m["collisions"] == 0 and m["falls"] == 0
    assert m["belief_sound"] and m["belief_consistent"]
    assert m["goals_reached"] >= 1
    assert m["min_waypoint_clearance_m"] >= m["b_safety_m"] - 1e-9
    # the phase-space planner on the same episode: it never crashes; if it stops, it says why
    p = run_episode(fig14, steps=150, seed=seed, policy=policy, backend="bin").metrics
    assert p["completed"] or p["stopped"]["kind"] in ("rom", "strategy", "assumption")


def test_fig16_belief_gets_there_first(tmp_path):
    b, nb = cached("tamp_occlusion"), cached("tamp_occlusion_nobelief")
    script = SPECS / "scripts" / "tamp_occlusion_fig16.json"
    rc = experiments(
        [
            "fig16",
            str(b),
            str(nb),
            "--script",
            str(script),
            "--planner",
            "waypoints",
            "--backend",
            "bin",
            "--steps",
            "250",
            "--out",
            str(tmp_path),
        ]
    )
    rows = {r["spec"]: r for r in json.loads((tmp_path / "fig16.json").read_text())["rows"]}
    assert rc == 0
    with_b, without = rows["belief"], rows["no_belief"]
    assert with_b["collisions"] == without["collisions"] == 0
    assert with_b["goals_reached"] >= 2 and without["goals_reached"] >= 2
    assert with_b["goal_times_s"][1] < without["goal_times_s"][1] - 30  # B, a minute earlier
    assert (tmp_path / "fig16.png").is_file()


def _safe_episode(m):
    assert m["completed"] and m["collisions"] == 0 and m["falls"] == 0, m["stopped"]
    assert m["belief_sound"] and m["belief_consistent"]
    assert m["goals_reached"] >= 1
    assert m["min_waypoint_clearance_m"] >= m["b_safety_m"] - 1e-9


@pytest.mark.parametrize("seed", range(20))
def test_randomized_mujoco_episode(fig14, seed):
    """The biped walks the games' footholds (the waypoint planner: on runs this long the phase-space
    planner's CoM still drifts off the waypoint line in MuJoCo, see runtime/tamp/README.md) over
    the stairs, among random or greedy obstacles."""
    policy = "random" if seed % 2 == 0 else "greedy"
    m = run_episode(
        fig14,
        steps=150,
        seed=seed,
        policy=policy,
        backend="bin",
        planner="waypoints",
        physics="mujoco",
    ).metrics
    _safe_episode(m)
    assert m["missteps"] == 0  # every foot landed on the terrain height under it


def test_table2_in_mujoco(fig14, tmp_path):
    rc = experiments(
        ["table2", str(fig14), "--physics", "mujoco", "--planner", "waypoints"]
        + ["--backend", "bin", "--no-plots", "--out", str(tmp_path)]
    )
    rows = json.loads((tmp_path / "table2.json").read_text())["rows"]
    assert rc == 0
    for r in rows:
        assert r["completed"] and r["steps"] == r["paper_steps"]
        assert r["collisions"] == 0 and r["falls"] == 0 and r["belief_sound"]
    assert rows[-1]["goals_reached"] >= 4
