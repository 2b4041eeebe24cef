"""The loop end to end on the small scene: the same run on every strategy backend, the ROM
replay on its plan, the game's inputs from the realised steps, the monitors against the trace."""

import math
import shutil

import pytest

from runtime.tamp import run_episode
from runtime.tamp.cli import dumps
from runtime.tamp.trace import trace_document
from runtime.tamp.world import load_world

BACKENDS = ["table", "bin"] + (["c"] if shutil.which("cc") else [])


@pytest.fixture(scope="module")
def waypoint_runs(small_dir, build_dir):
    return {
        b: run_episode(
            small_dir,
            steps=120,
            seed=4,
            policy="greedy",
            backend=b,
            planner="waypoints",
            build_dir=build_dir,
        )
        for b in BACKENDS
    }


@pytest.fixture(scope="module")
def psp_runs(small_dir, build_dir):
    return {
        b: run_episode(small_dir, steps=60, seed=1, backend=b, build_dir=build_dir)
        for b in BACKENDS
    }


@pytest.mark.parametrize("runs", ["waypoint_runs", "psp_runs"])
def test_every_backend_gives_the_identical_run(runs, request):
    res = request.getfixturevalue(runs)
    docs = {b: (dumps(r.metrics), dumps(trace_document(r))) for b, r in res.items()}
    first = docs[BACKENDS[0]]
    for b in BACKENDS[1:]:
        assert docs[b] == first, b
    assert {r.timing["backend"] for r in res.values()} == set(BACKENDS)


def test_waypoint_run_is_safe_and_reaches_goals(waypoint_runs, small_dir):
    r = waypoint_runs["bin"]
    m = r.metrics
    assert m["completed"] and m["steps"] == 120
    assert m["collisions"] == 0 and m["falls"] == 0 and m["neighbour_intrusions"] == 0
    assert m["belief_sound"] and m["belief_consistent"] and m["belief_checks"] == len(r.trace.turns)
    assert m["goals_reached"] >= 1
    assert m["clearance_violations"] == 0 and m["entry_contract_violations"] == 0
    w = load_world(small_dir / "world.json")
    assert m["min_waypoint_clearance_m"] >= w.fine.b_safety - 1e-9
    # the monitor's obstacle clearance is the minimum over the trace
    rr = m["robot_radius_m"] + m["obstacle_radius_m"]
    worst = min(math.hypot(x - ox, y - oy) for _t, x, y, obs in r.trace.ticks for ox, oy in obs)
    assert m["min_obstacle_centre_distance_m"] == pytest.approx(worst, abs=1e-6)
    assert m["min_obstacle_distance_m"] <= worst - rr + 1e-6


def test_obstacles_are_in_their_cells_at_every_turn(waypoint_runs, small_dir):
    """Continuous motion ends where the navigation game reasons: at each turn boundary the
    obstacle body is at its cell's centre, and its cell is the one the strategy observed."""
    r = waypoint_runs["bin"]
    w = load_world(small_dir / "world.json")
    times = {round(t["t"], 6): t for t in r.trace.turns}
    for tk in r.trace.ticks:
        t = times.get(round(tk[0], 6))
        if t is not None:
            for (ox, oy), cell in zip(tk[3], t["obstacles"]):
                assert (ox, oy) == pytest.approx(w.centre(tuple(cell)))


def test_psp_run_replays_its_plan(psp_runs):
    """With ROM physics every foot lands where the phase-space planner put it, and the trace's
    keyframes carry the strategy's actions in the world's units."""
    r = psp_runs["bin"]
    m = r.metrics
    kfs = r.trace.keyframes
    assert kfs, "the loop made no keyframe"
    assert [k.foothold for k in kfs] == [tuple(f[1:]) for f in r.trace.footholds[2:]]
    w = r.world
    for k in kfs:
        assert k.d in w.fine.step_lengths and k.dz in w.fine.heights
        assert (
            k.dtheta_deg / w.fine.g_deg in w.fine.turn_units
            or -k.dtheta_deg / w.fine.g_deg in w.fine.turn_units
        )
        assert k.lat in ("none", "left", "right") and k.tnd in ("nominal", "forward", "backward")
    assert m["steps"] == m["keyframes"] + m["stops"]
    assert m["completed"] and m["steps"] == 60, m["stopped"]


def test_psp_run_stays_in_the_lateral_kernel(psp_runs):
    """Checker of the produced run: every planned next apex state (v_apex,n, dy2_n) lies in the
    artifact's lateral kernel for the keyframe's label and the next stance foot, and every
    commanded keyframe is in the kernel's library for the label of the one before."""
    from specc.rom import FAST, band_target

    r = psp_runs["bin"]
    kern = r.world.fine.kernel
    assert kern is not None
    label = FAST  # every run starts after a straight step
    for k, f in zip(r.trace.keyframes, r.trace.footholds[2:]):
        stance = 1 if f[0] == "right" else -1  # the swing foot is the other one
        assert (k.d, k.dtheta_deg, stance, label) in kern.library, (k.index, label)
        label = band_target(k.dtheta_deg, stance)
        assert kern.contains(label, -stance, k.v_apex_n, k.dy2), k.index


def test_timing_is_reported(waypoint_runs):
    t = waypoint_runs["bin"].timing
    assert t["keyframe_decision"]["n"] == waypoint_runs["bin"].metrics["keyframes"]
    assert t["real_time_factor"] > 1.0  # the loop is faster than the time it simulates
