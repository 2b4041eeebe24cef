"""Short versions of every scenario in closed loop (MuJoCo + ALIP + whole-body QP).

Oracles are the simulator state (torso height/attitude, landed sole positions read from MuJoCo)
against the plan handed to the controller; nothing here re-uses the controller's own estimates.
"""

import json

import pytest

from runtime.biped.robot import FIDELITY_MODEL
from runtime.biped.scenarios import run_scenario


def _no_fall(met):
    assert not met["fell"], met.get("fell_t")
    assert met["completed"]
    assert met["torso_height_min"] > 0.9
    assert met["torso_tilt_max_deg"] < 10.0
    assert met["qp_failures"] == 0


def test_stand_short():
    met, _ = run_scenario("stand", short=True)
    _no_fall(met)
    assert met["com_drift_m"] < 0.01


@pytest.fixture(scope="module")
def walk_short():
    return run_scenario("walk", short=True, frames=False)[0]


@pytest.mark.parametrize("name", ["walk", "turn"])
def test_walks_track_footholds_and_apex_velocity(name, walk_short):
    met = walk_short if name == "walk" else run_scenario(name, short=True, frames=False)[0]
    _no_fall(met)
    assert met["steps_taken"] == met["steps_planned"]
    pe = met["placement_error_vs_plan_m"]
    assert pe["median"] < 0.02 and pe["max"] < 0.05
    assert met["apex_velocity"]["max_abs_err"] < 0.1
    if name == "turn":
        assert abs(met["final_torso_yaw_deg"] - met["final_heading_deg"]) < 5.0


def test_stairs_up_short():
    met, _ = run_scenario("stairs", short=True)
    _no_fall(met)
    assert met["placement_height_error_max_m"] < 0.01
    assert met["final_com"][2] > 1.05  # standing on the 0.1 m platform


def test_stop_short():
    met, _ = run_scenario("stop", short=True)
    _no_fall(met)
    assert met["final_com_speed"] < 0.05
    assert met["com_ref_error_final_m"] < 0.03


@pytest.mark.parametrize("direction", ["-y", pytest.param("x", marks=pytest.mark.slow)])
def test_push_short(direction):
    met, _ = run_scenario("push", short=True, dv=0.2 if direction == "-y" else 0.4, dir=direction)
    _no_fall(met)
    assert met["push"]["measured_dv"] > 0.15  # the push really changed the CoM velocity


def test_metrics_are_deterministic(tmp_path):
    from runtime.walk import main

    assert main(["stand", "--short", "--no-frames", "--out", str(tmp_path / "a")]) == 0
    assert main(["stand", "--short", "--no-frames", "--out", str(tmp_path / "b")]) == 0
    met = json.loads((tmp_path / "a" / "metrics.json").read_text())
    assert met["completed"] and not met["fell"]
    assert "real_time_factor" in json.loads((tmp_path / "a" / "timing.json").read_text())
    assert (tmp_path / "a" / "metrics.json").read_text() == (
        tmp_path / "b" / "metrics.json"
    ).read_text()
    assert (tmp_path / "a" / "com_footholds.png").exists()
    assert (tmp_path / "a" / "velocity_tracking.png").exists()


def _check_full(name, met):
    _no_fall(met)
    assert met["steps_taken"] == met["steps_planned"]
    if name == "stand":
        assert met["sim_time"] >= 10.0 and met["com_drift_m"] < 0.01
    if name == "walk":
        assert met["distance_x"] > 9.9
    if name == "turn":
        assert abs(met["final_torso_yaw_deg"] - 90.0) < 5.0
    if name == "stairs":  # up 0.1 m and down again, every landing at the step's height
        assert met["placement_height_error_max_m"] < 0.01 and met["final_com"][2] < 1.0
    if name == "push":
        assert met["push"]["measured_dv"] > 0.25


@pytest.mark.slow
@pytest.mark.parametrize("name", ["stand", "walk", "turn", "stairs", "stop", "push"])
def test_full_scenarios(name):
    met, _ = run_scenario(name, short=False, frames=False)
    _check_full(name, met)
    if name in ("walk", "turn"):
        pe = met["placement_error_vs_plan_m"]
        assert pe["median"] < 0.02 and pe["max"] < 0.05
        assert met["apex_velocity"]["max_abs_err"] < 0.1


def _renamed(tmp_path):
    """The simple model with every joint renamed, and the map that names them."""
    from runtime.biped.robot import SIMPLE_MAP, SIMPLE_MODEL

    xml = SIMPLE_MODEL.read_text()
    mp = json.loads(SIMPLE_MAP.read_text())
    for logical in list(mp["joints"]):
        new = "X" + logical[::-1].upper()
        for attr in ("name", "joint", "joint1", "joint2"):
            xml = xml.replace(f'{attr}="{logical}"', f'{attr}="{new}"')
        mp["joints"][logical] = new
    (tmp_path / "renamed.xml").write_text(xml)
    (tmp_path / "renamed.json").write_text(json.dumps(mp))
    return tmp_path / "renamed.xml", tmp_path / "renamed.json"


def test_a_renamed_model_through_a_map_walks_identically(tmp_path, walk_short):
    model, mp = _renamed(tmp_path)
    b, _ = run_scenario("walk", model, mp, short=True, frames=False)
    _no_fall(b)
    assert walk_short == b  # the same metrics to the last digit: the map only renames


def test_digit_fidelity_stairs_short():
    """The Digit-fidelity model steps up 0.1 m and stands on the platform (default suite)."""
    met, _ = run_scenario("stairs", FIDELITY_MODEL, short=True, frames=False)
    _no_fall(met)
    assert met["steps_taken"] == met["steps_planned"]
    assert met["placement_height_error_max_m"] < 0.01
    assert met["final_com"][2] > 1.05


@pytest.mark.slow
@pytest.mark.parametrize("name", ["stand", "walk", "turn", "stairs", "push"])
def test_full_scenarios_on_the_digit_fidelity_model(name):
    met, _ = run_scenario(name, FIDELITY_MODEL, short=False, frames=False)
    _check_full(name, met)
