import json

import mujoco
import numpy as np
import pytest

from runtime.biped import model as M
from runtime.biped.pose import standing_pose
from runtime.biped.robot import SIMPLE_MAP, load
from runtime.errors import RuntimeFault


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
    for s in ("left", "right"):
        assert np.linalg.norm(m.body(f"{s}_knee").pos) == pytest.approx(0.12)
        assert np.linalg.norm(m.body(f"{s}_tarsus").pos) == pytest.approx(0.435)
        assert np.linalg.norm(m.body(f"{s}_toe_pitch").pos) == pytest.approx(0.41)
    assert all(m.actuator_ctrllimited)
    driven = {m.joint(m.actuator_trnid[a, 0]).name for a in range(m.nu)}
    assert "left_tarsus" not in driven and "left_knee" in driven


def test_tarsus_coupling_holds_in_simulation():
    r = load()
    standing_pose(r)
    d = r.d
    knee, tarsus = r.joints["left_knee"], r.joints["left_tarsus"]
    d.qvel[r.m.jnt_dofadr[knee]] = 2.0
    for _ in range(200):
        mujoco.mj_step(r.m, d)
    assert abs(d.qpos[r.m.jnt_qposadr[tarsus]] + d.qpos[r.m.jnt_qposadr[knee]]) < 0.01


def test_standing_pose_com_height_and_flat_feet():
    r = load()
    standing_pose(r)
    assert 0.9 <= r.com()[2] <= 1.0
    for s in ("left", "right"):
        _, R = r.sole(s)
        assert np.allclose(R, np.eye(3), atol=1e-6)
        assert abs(r.sole_point(s)[2]) < 1e-6
    assert r.sole_point("left")[1] - r.sole_point("right")[1] == pytest.approx(0.22, abs=1e-6)


def _renamed():
    xml = M.build_xml()
    mp = json.loads(SIMPLE_MAP.read_text())
    for logical in list(mp["joints"]):
        new = "J_" + logical.upper()
        for attr in ("name", "joint", "joint1", "joint2"):
            xml = xml.replace(f'{attr}="{logical}"', f'{attr}="{new}"')
        mp["joints"][logical] = new
    return xml, mp


def test_loader_with_other_names_gives_same_interface():
    xml, mp = _renamed()
    a = load(xml=xml, joint_map=mp)
    assert mujoco.mj_name2id(a.m, mujoco.mjtObj.mjOBJ_JOINT, "left_knee") == -1
    b = load()
    assert {k: v for k, v in a.joints.items() if not k.startswith("j_")} == b.joints
    for f in ("act_dof", "gain", "tau_lo", "tau_hi", "springs"):
        assert np.array_equal(getattr(a, f), getattr(b, f))
    assert a.nominal == b.nominal and a.eq.rows == b.eq.rows == 2


def test_loader_errors_name_the_element(tmp_path):
    mp = json.loads(SIMPLE_MAP.read_text())
    mp["joints"]["left_knee"] = "nope"
    with pytest.raises(RuntimeFault) as e:
        load(M.MODEL_PATH, mp)
    assert e.value.code == "RT0102" and "'nope'" in e.value.message
    with pytest.raises(RuntimeFault) as e:
        load(tmp_path / "missing.xml")
    assert e.value.code == "RT0101" and "missing.xml" in e.value.message
    p = tmp_path / "map.json"
    p.write_text("{not json")
    with pytest.raises(RuntimeFault) as e:
        load(M.MODEL_PATH, p)
    assert e.value.code == "RT0102"
    p.write_text(json.dumps(json.loads(SIMPLE_MAP.read_text())))
    assert load(M.MODEL_PATH, p).nu == 20
