"""Loader: any MJCF plus a joint-name map -> the interface the controller uses.

The joint-name map (dict or JSON file) names, in the user's MJCF, the joints and bodies the
controller needs::

    {"joints": {"left_hip_roll": "...", ..., "right_toe_roll": "...",
                "left_shoulder_roll": "...", ... (arms optional)},
     "bodies": {"torso": "...", "left_foot": "...", "right_foot": "..."},
     "sole":   {"left": {"center": [x, y, z], "half": [hx, hy]}, "right": {...}},
     "touch":  {"left": "<touch sensor>", "right": "<touch sensor>"},     (optional)
     "nominal": {"<logical joint>": radians, ...}}                         (optional)

Logical leg joints: hip_roll, hip_yaw, hip_pitch, knee, tarsus, toe_pitch, toe_roll (prefix
``left_``/``right_``); arm joints: shoulder_roll, shoulder_pitch, shoulder_yaw, elbow. Joints
without an actuator (e.g. the tarsus) are treated as passive; joint equality constraints of the
model (``<equality><joint .../>``) are carried into the whole-body QP as constraint rows.
Torque limits come from each actuator's ctrlrange times its gear.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from specc.diagnostics import Diagnostic, SpeccError

LEG = ("hip_roll", "hip_yaw", "hip_pitch", "knee", "tarsus", "toe_pitch", "toe_roll")
ARM = ("shoulder_roll", "shoulder_pitch", "shoulder_yaw", "elbow")
SIDES = ("left", "right")


def _err(code: str, msg: str, help_: str = "") -> SpeccError:
    return SpeccError(Diagnostic(code=code, message=msg, span=None, help=help_))


@dataclass
class Robot:
    m: mujoco.MjModel
    d: mujoco.MjData
    joint_map: dict
    qadr: dict = field(default_factory=dict)  # logical joint -> qpos index
    dadr: dict = field(default_factory=dict)  # logical joint -> dof index
    torso: int = 0
    foot: dict = field(default_factory=dict)  # side -> body id
    sole_center: dict = field(default_factory=dict)
    sole_corners: dict = field(default_factory=dict)  # side -> (4,3) in foot frame
    touch_adr: dict = field(default_factory=dict)
    B: np.ndarray = None  # nv x nu actuation map
    tau_max: np.ndarray = None  # nu
    eq_rows: np.ndarray = None  # neq x nv (linear joint couplings: J qdot = 0)
    eq_pairs: list = field(default_factory=list)  # (dof1, dof2, c0, c1): q1 = c0 + c1 q2
    nominal: dict = field(default_factory=dict)
    mass: float = 0.0
    root: int = 1

    @property
    def nv(self) -> int:
        return self.m.nv

    @property
    def nu(self) -> int:
        return self.m.nu


def _read_map(joint_map) -> dict:
    if isinstance(joint_map, (str, Path)):
        p = Path(joint_map)
        try:
            return json.loads(p.read_text())
        except (OSError, json.JSONDecodeError) as e:
            raise _err("E0902", f"cannot read joint map {p.name}: {e}") from None
    return dict(joint_map)


def load(mjcf, joint_map, *, xml_string: bool = False) -> Robot:
    """Load an MJCF (path or XML text) with a joint-name map."""
    try:
        if xml_string:
            m = mujoco.MjModel.from_xml_string(mjcf)
        else:
            m = mujoco.MjModel.from_xml_path(str(mjcf))
    except Exception as e:  # mujoco raises ValueError with the parser message
        raise _err("E0901", f"cannot load MJCF: {e}") from None
    jm = _read_map(joint_map)
    d = mujoco.MjData(m)
    r = Robot(m=m, d=d, joint_map=jm)
    joints = jm.get("joints", {})
    need = [f"{s}_{j}" for s in SIDES for j in LEG if j != "tarsus"]
    for logical in need:
        if logical not in joints:
            raise _err(
                "E0902",
                f"joint map lacks leg joint '{logical}'",
                "map every actuated leg joint: hip_roll..toe_roll for left and right",
            )
    for logical, name in joints.items():
        jid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid < 0:
            raise _err("E0902", f"joint '{name}' (for '{logical}') is not in the model")
        r.qadr[logical] = int(m.jnt_qposadr[jid])
        r.dadr[logical] = int(m.jnt_dofadr[jid])
    bodies = jm.get("bodies", {})
    for key in ("torso", "left_foot", "right_foot"):
        name = bodies.get(key)
        bid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name) if name else -1
        if bid < 0:
            raise _err("E0902", f"body for '{key}' ('{name}') is not in the model")
        if key == "torso":
            r.torso = bid
        else:
            r.foot[key.split("_")[0]] = bid
    if m.jnt_type[0] != mujoco.mjtJoint.mjJNT_FREE:
        raise _err("E0901", "the model's first joint must be the floating base (freejoint)")
    r.root = int(m.jnt_bodyid[0])
    for s in SIDES:
        sole = jm.get("sole", {}).get(s)
        if sole is None:
            raise _err("E0902", f"joint map lacks sole geometry for '{s}'")
        c = np.asarray(sole["center"], float)
        hx, hy = sole["half"]
        r.sole_center[s] = c
        r.sole_corners[s] = np.array(
            [c + [sx * hx, sy * hy, 0.0] for sx in (1, -1) for sy in (1, -1)]
        )
        tname = jm.get("touch", {}).get(s)
        if tname:
            sid = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SENSOR, tname)
            if sid < 0:
                raise _err("E0902", f"touch sensor '{tname}' is not in the model")
            r.touch_adr[s] = int(m.sensor_adr[sid])
    # actuation map and limits
    r.B = np.zeros((m.nv, m.nu))
    r.tau_max = np.zeros(m.nu)
    for a in range(m.nu):
        if m.actuator_trntype[a] != mujoco.mjtTrn.mjTRN_JOINT:
            raise _err("E0901", f"actuator {a} does not drive a joint directly")
        j = m.actuator_trnid[a, 0]
        g = m.actuator_gear[a, 0]
        r.B[m.jnt_dofadr[j], a] = g
        lim = m.actuator_ctrlrange[a]
        if not m.actuator_ctrllimited[a]:
            lim = np.array([-1e3, 1e3])
        r.tau_max[a] = abs(g) * min(abs(lim[0]), abs(lim[1]))
    rows = []
    for e in range(m.neq):
        if m.eq_type[e] != mujoco.mjtEq.mjEQ_JOINT or not m.eq_active0[e]:
            continue
        j1, j2 = m.eq_obj1id[e], m.eq_obj2id[e]
        coef = m.eq_data[e, :5]
        row = np.zeros(m.nv)
        row[m.jnt_dofadr[j1]] = 1.0
        if j2 >= 0:
            row[m.jnt_dofadr[j2]] -= coef[1]
        rows.append(row)
        r.eq_pairs.append(
            (
                int(m.jnt_qposadr[j1]),
                int(m.jnt_qposadr[j2]) if j2 >= 0 else -1,
                float(coef[0]),
                float(coef[1]),
            )
        )
    r.eq_rows = np.array(rows).reshape(len(rows), m.nv)
    r.mass = float(m.body_subtreemass[r.root])
    r.nominal = {k: float(v) for k, v in jm.get("nominal", {}).items()}
    return r


def touch(r: Robot, side: str) -> float:
    adr = r.touch_adr.get(side)
    if adr is None:  # fall back to summed contact normal force on the foot body
        f = 0.0
        res = np.zeros(6)
        for i in range(r.d.ncon):
            c = r.d.contact[i]
            b1 = r.m.geom_bodyid[c.geom[0]]
            b2 = r.m.geom_bodyid[c.geom[1]]
            if r.foot[side] in (b1, b2):
                mujoco.mj_contactForce(r.m, r.d, i, res)
                f += abs(res[0])
        return f
    return float(r.d.sensordata[adr])


def default_map() -> dict:
    from .model import JOINT_MAP_PATH

    return json.loads(JOINT_MAP_PATH.read_text())


def load_default(terrain=()) -> Robot:
    from .model import build_xml

    return load(build_xml(terrain), default_map(), xml_string=True)


def _leg_dofs(r: Robot, side: str) -> list[int]:
    return [r.dadr[f"{side}_{j}"] for j in LEG if f"{side}_{j}" in r.dadr]


def apply_couplings(r: Robot, qpos: np.ndarray) -> None:
    for q1, q2, c0, c1 in r.eq_pairs:
        qpos[q1] = c0 + (c1 * qpos[q2] if q2 >= 0 else 0.0)


def standing_pose(
    r: Robot, pelvis_z: float, foot_y: float | None = None, iters: int = 200
) -> np.ndarray:
    """Numerical IK: torso upright at ``pelvis_z``, soles flat on z=0 under the hips, then the
    base is shifted so the CoM is above the middle of the feet. Returns qpos (deterministic)."""
    m, d = r.m, r.d
    q = m.qpos0.copy()
    q[0:3] = [0.0, 0.0, pelvis_z]
    q[3:7] = [1.0, 0.0, 0.0, 0.0]
    for k, v in r.nominal.items():
        if k in r.qadr:
            q[r.qadr[k]] = v
    # small knee bend seed so the IK picks the bent branch
    for s in SIDES:
        if f"{s}_knee" in r.qadr:
            q[r.qadr[f"{s}_knee"]] += 0.6
            q[r.qadr[f"{s}_hip_pitch"]] -= 0.3
    apply_couplings(r, q)
    d.qpos[:] = q
    mujoco.mj_kinematics(m, d)
    hip_y = {}
    for s in SIDES:
        hb = m.jnt_bodyid[
            mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, r.joint_map["joints"][f"{s}_hip_roll"])
        ]
        hip_y[s] = float(d.xpos[hb][1]) if foot_y is None else (foot_y if s == "left" else -foot_y)
    jacp = np.zeros((3, m.nv))
    jacr = np.zeros((3, m.nv))
    # coupling: effective column for the independent joint
    cmap = {}
    for q1, q2, _c0, c1 in r.eq_pairs:
        cmap[q1] = (q2, c1)
    qadr_to_dof = {r.qadr[k]: r.dadr[k] for k in r.qadr}
    for _ in range(iters):
        d.qpos[:] = q
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        done = True
        for s in SIDES:
            b = r.foot[s]
            R = d.xmat[b].reshape(3, 3)
            p = d.xpos[b] + R @ r.sole_center[s]
            target = np.array([p[0], hip_y[s], 0.0])
            target[0] = d.xpos[r.torso][0]
            ep = target - p
            # orientation error: want R = I
            er = 0.5 * (
                np.cross(R[:, 0], [1, 0, 0])
                + np.cross(R[:, 1], [0, 1, 0])
                + np.cross(R[:, 2], [0, 0, 1])
            )
            e = np.concatenate([ep, er])
            if np.linalg.norm(e) > 1e-7:
                done = False
            mujoco.mj_jac(m, d, jacp, jacr, p, b)
            J = np.vstack([jacp, jacr])
            dofs = [
                r.dadr[f"{s}_{j}"]
                for j in LEG
                if f"{s}_{j}" in r.dadr and r.qadr[f"{s}_{j}"] not in cmap
            ]
            Jd = J[:, dofs].copy()
            for i, dof in enumerate(dofs):
                for q1, (q2, c1) in cmap.items():
                    if q2 >= 0 and qadr_to_dof.get(q2) == dof:
                        Jd[:, i] += c1 * J[:, qadr_to_dof[q1]]
            dq = Jd.T @ np.linalg.solve(Jd @ Jd.T + 1e-6 * np.eye(6), e)
            for i, dof in enumerate(dofs):
                jname = [k for k, v in r.dadr.items() if v == dof][0]
                q[r.qadr[jname]] += dq[i]
        apply_couplings(r, q)
        if done:
            break
    d.qpos[:] = q
    mujoco.mj_kinematics(m, d)
    mujoco.mj_comPos(m, d)
    com = d.subtree_com[r.root].copy()
    mid = 0.5 * sum(
        d.xpos[r.foot[s]] + d.xmat[r.foot[s]].reshape(3, 3) @ r.sole_center[s] for s in SIDES
    )
    q[0] -= com[0] - mid[0]
    q[1] -= com[1] - mid[1]
    d.qpos[:] = q
    d.qvel[:] = 0
    mujoco.mj_forward(m, d)
    return q
