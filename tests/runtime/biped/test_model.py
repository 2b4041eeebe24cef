import json

import mujoco
import numpy as np
import pytest

from runtime.biped import model as M
from runtime.biped.robot import default_map, load, load_default, standing_pose
from specc.diagnostics import SpeccError


def test_generated_file_is_current_and_deterministic():
    assert M.build_xml() == M.build_xml()
    assert M.MODEL_PATH.read_text() == M.build_xml()


def test_structure_mass_lengths_sensors():
    m = mujoco.MjModel.from_xml_path(str(M.MODEL_PATH))
    assert (m.nq, m.nv, m.nu) == (29, 28, 20)
    assert m.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    names = {m.joint(i).name for i in range(m.njnt)}
    for s in ("left", "right"):
        for j in M.LEG_JOINTS + M.ARM_JOINTS:
            assert f"{s}_{j}" in names
    assert 46.0 <= m.body_subtreemass[1] <= 48.0
    # segment lengths from body offsets
    for s in ("left", "right"):
        assert np.linalg.norm(m.body(f"{s}_knee").pos) == pytest.approx(0.12)
        assert np.linalg.norm(m.body(f"{s}_tarsus").pos) == pytest.approx(0.435)
        assert np.linalg.norm(m.body(f"{s}_toe_pitch").pos) == pytest.approx(0.41)
    kinds = sorted(int(m.sensor_type[i]) for i in range(m.nsensor))
    for t in (
        mujoco.mjtSensor.mjSENS_TOUCH,
        mujoco.mjtSensor.mjSENS_FORCE,
        mujoco.mjtSensor.mjSENS_FRAMEQUAT,
        mujoco.mjtSensor.mjSENS_GYRO,
        mujoco.mjtSensor.mjSENS_ACCELEROMETER,
    ):
        assert int(t) in kinds
    assert all(m.actuator_ctrllimited)
    # tarsus has no motor
    driven = {m.joint(m.actuator_trnid[a, 0]).name for a in range(m.nu)}
    assert "left_tarsus" not in driven and "left_knee" in driven


def test_tarsus_coupling_holds_in_simulation():
    r = load_default()
    standing_pose(r, 1.04)
    d = r.d
    d.qvel[r.dadr["left_knee"]] = 2.0
    for _ in range(200):
        mujoco.mj_step(r.m, d)
    e = d.qpos[r.qadr["left_tarsus"]] + d.qpos[r.qadr["left_knee"]]
    assert abs(e) < 0.01


def test_standing_pose_com_height_and_flat_feet():
    r = load_default()
    standing_pose(r, 1.04)
    assert 0.9 <= r.d.subtree_com[1][2] <= 1.0
    for s in ("left", "right"):
        R = r.d.xmat[r.foot[s]].reshape(3, 3)
        assert np.allclose(R, np.eye(3), atol=1e-4)


def _renamed():
    xml = M.build_xml()
    mp = default_map()
    for logical in list(mp["joints"]):
        new = "J_" + logical.upper()
        xml = (
            xml.replace(f'name="{logical}"', f'name="{new}"')
            .replace(f'joint="{logical}"', f'joint="{new}"')
            .replace(f'joint1="{logical}"', f'joint1="{new}"')
            .replace(f'joint2="{logical}"', f'joint2="{new}"')
        )
        mp["joints"][logical] = new
    return xml, mp


def test_loader_with_other_names_gives_same_interface():
    xml, mp = _renamed()
    a = load(xml, mp, xml_string=True)
    assert mujoco.mj_name2id(a.m, mujoco.mjtObj.mjOBJ_JOINT, "left_knee") == -1
    b = load_default()
    assert a.qadr == b.qadr and a.dadr == b.dadr
    assert np.array_equal(a.B, b.B) and np.array_equal(a.tau_max, b.tau_max)
    assert np.array_equal(a.eq_rows, b.eq_rows)


def test_loader_errors_are_diagnostics(tmp_path):
    mp = default_map()
    del mp["joints"]["left_knee"]
    with pytest.raises(SpeccError) as e:
        load(M.MODEL_PATH, mp)
    assert "left_knee" in str(e.value)
    mp = default_map()
    mp["joints"]["left_knee"] = "nope"
    with pytest.raises(SpeccError):
        load(M.MODEL_PATH, mp)
    with pytest.raises(SpeccError):
        load(tmp_path / "missing.xml", default_map())
    p = tmp_path / "map.json"
    p.write_text("{not json")
    with pytest.raises(SpeccError):
        load(M.MODEL_PATH, p)
    p.write_text(json.dumps(default_map()))
    assert load(M.MODEL_PATH, p).nu == 20
