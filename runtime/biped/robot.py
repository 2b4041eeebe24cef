"""Loader: any MJCF (plus an optional joint-name map) -> the robot the controller drives.

What the runtime needs from a model, and where it finds it:

- the floating base: the free joint whose body carries both feet (``RT0103`` without one);
- two feet, as sites or bodies: the map's ``"feet"`` (``{"left": NAME, "right": NAME}``), else a
  site or body named ``left-foot`` / ``left_foot`` (Agility's naming), else the body of the
  ``left-toe-roll`` joint. The sole frame is the site's frame (z = sole normal, origin = sole
  centre), else the bottom face of the foot's largest collision box, else the map's
  ``"sole"`` ``{"left": {"center": [x, y, z], "half": [hx, hy]}}`` (in the foot body's frame);
- actuators: torque motors on joints (``gaintype`` fixed, no bias); the QP's torques are joint
  torques ``tau = gear * gain * ctrl`` bounded by ``gear * gain * ctrlrange`` (and
  ``forcerange``), and commands are written back in the actuator's own units ``ctrl = tau /
  (gear * gain)`` (Digit's motors: ctrlrange in motor N m behind 16:1 to 80:1 gears);
- equality constraints (closed chains) and passive springs (unactuated joints with
  stiffness), which the whole-body QP handles explicitly (``equality.py``, ``wbc.py``);
- contact: the foot's touch sensor if one sits on the foot body, else the normal contact
  forces on the foot body's geoms.

The joint map is optional. ``"joints"`` renames joints to the logical names of the docs
(``left_hip_roll`` ...; Agility's ``left-hip-roll`` is recognised as is); ``"nominal"`` gives
posture angles by logical or model name (a left-leg value is mirrored to the right leg with the
model's own sign convention); ``"params"`` sets per-robot constants (``params.py``). Every model
element the runtime does not use (sensors it does not read, tendons, keyframes, inactive
equalities, actuator dynamics) is reported in ``Robot.warnings`` (code ``RT0150``).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import mujoco
import numpy as np

from runtime.errors import RuntimeFault

from .equality import Equalities
from .params import from_sources
from .robot_data import SIDES, Foot, Robot

MAP_KEYS = {"joints", "feet", "bodies", "sole", "touch", "nominal", "params", "torso"}
HERE = Path(__file__).parent
SIMPLE_MODEL = HERE / "digit_class.xml"
SIMPLE_MAP = HERE / "digit_class_map.json"
FIDELITY_MODEL = HERE / "digit_fidelity.xml"


def norm(name: str) -> str:
    return name.lower().replace("-", "_")


# ---------------------------------------------------------------------------------- reading


def read_map(joint_map) -> dict:
    if joint_map is None:
        return {}
    if isinstance(joint_map, (str, Path)):
        p = Path(joint_map)
        try:
            jm = json.loads(p.read_text())
        except OSError as e:
            raise RuntimeFault("RT0102", f"cannot read joint map {p}: {e.strerror}") from None
        except json.JSONDecodeError as e:
            raise RuntimeFault(
                "RT0102", f"joint map {p} is not JSON: {e.msg} (line {e.lineno})"
            ) from None
    else:
        jm = dict(joint_map)
    if not isinstance(jm, dict):
        raise RuntimeFault("RT0102", "the joint map must be a JSON object")
    extra = set(jm) - MAP_KEYS
    if extra:
        raise RuntimeFault(
            "RT0102",
            f"unknown key '{sorted(extra)[0]}' in the joint map",
            "known keys: " + ", ".join(sorted(MAP_KEYS)),
        )
    return jm


def compile_model(model=None, *, xml: str | None = None, scene=None) -> mujoco.MjModel:
    """Parse an MJCF file (or text), let ``scene(spec)`` add world geometry, compile."""
    try:
        if xml is not None:
            spec = mujoco.MjSpec.from_string(xml)
            label = "the MJCF text"
        else:
            path = Path(model) if model is not None else SIMPLE_MODEL
            label = str(path)
            if not path.is_file():
                raise RuntimeFault("RT0101", f"robot model {path} does not exist")
            spec = mujoco.MjSpec.from_file(str(path))
    except RuntimeFault:
        raise
    except Exception as e:  # mujoco raises ValueError with the parser's message
        raise RuntimeFault("RT0101", f"cannot load {label}: {e}") from None
    if scene is not None:
        scene(spec)
    try:
        return spec.compile()
    except Exception as e:
        raise RuntimeFault("RT0101", f"cannot compile {label}: {e}") from None


def load(model=None, joint_map=None, *, xml: str | None = None, scene=None) -> Robot:
    """Load a robot: ``model`` is an MJCF path (None: the simple Digit-class model with its
    map), or ``xml`` its text; ``scene(spec)`` may add world geometry before compilation."""
    if model is None and xml is None and joint_map is None:
        joint_map = SIMPLE_MAP
    jm = read_map(joint_map)
    m = compile_model(model, xml=xml, scene=scene)
    return build(m, jm)


def _obj(m, kind, name):
    return mujoco.mj_name2id(m, kind, name) if name else -1


def _by_norm(m, kind, count):
    return {norm(mujoco.mj_id2name(m, kind, i) or ""): i for i in range(count)}


def _find_root(m) -> int:
    free = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    roots = [j for j in free if m.body_parentid[m.jnt_bodyid[j]] == 0]
    if not roots:
        tops = [m.body(b).name or f"#{b}" for b in range(1, m.nbody) if m.body_parentid[b] == 0]
        named = ", ".join(f"'{n}'" for n in tops) or "none"
        raise RuntimeFault(
            "RT0103",
            "the model has no floating base (no free joint on a body of the world; the "
            f"world's bodies: {named})",
            "the runtime walks a floating-base robot: give its base body a <freejoint/>",
        )
    return roots


def _subtree(m, root) -> list[int]:
    out = []
    for b in range(m.nbody):
        a = b
        while a > 0 and a != root:
            a = m.body_parentid[a]
        if a == root:
            out.append(b)
    return out


def _foot(m, side, jm, joints):
    spec = jm.get("feet", {}).get(side)
    legacy = jm.get("bodies", {}).get(f"{side}_foot")
    names = [spec] if spec else [legacy] if legacy else [f"{side}-foot", f"{side}_foot"]
    for nm in names:
        sid = _obj(m, mujoco.mjtObj.mjOBJ_SITE, nm)
        if sid >= 0:
            return "site", sid, nm
        bid = _obj(m, mujoco.mjtObj.mjOBJ_BODY, nm)
        if bid >= 0:
            return "body", bid, nm
    if spec or legacy:
        raise RuntimeFault(
            "RT0102", f"foot '{spec or legacy}' (for '{side}') is neither a site nor a body"
        )
    jid = joints.get(f"{side}_toe_roll")
    if jid is not None:
        return "body", int(m.jnt_bodyid[jid]), m.body(int(m.jnt_bodyid[jid])).name
    raise RuntimeFault(
        "RT0103",
        f"the model has no {side} foot: no site or body '{side}-foot' / '{side}_foot' and no "
        f"'{side}-toe-roll' joint",
        'name the feet in the joint map: {"feet": {"left": "<site or body>", "right": ...}}',
    )


def _geom_box_sole(m, d, body):
    """Sole from the foot's largest collision box: its face whose normal points most
    downward at qpos0; returns (p, R, half) in the body frame or None."""
    best = None
    for g in range(m.ngeom):
        if m.geom_bodyid[g] != body or m.geom_type[g] != mujoco.mjtGeom.mjGEOM_BOX:
            continue
        if not (m.geom_contype[g] or m.geom_conaffinity[g]):
            continue
        size = m.geom_size[g]
        if best is None or np.prod(size) > np.prod(m.geom_size[best]):
            best = g
    if best is None:
        return None
    Rb = d.xmat[body].reshape(3, 3)
    Rg = np.empty(9)
    mujoco.mju_quat2Mat(Rg, m.geom_quat[best])
    Rg = Rg.reshape(3, 3)
    size = m.geom_size[best]
    world = Rb @ Rg
    k = int(np.argmax(np.abs(world[2])))  # box axis closest to vertical
    s = 1.0 if world[2, k] > 0 else -1.0
    normal = Rg[:, k] * s  # upward normal in the body frame
    others = [i for i in range(3) if i != k]
    fwd_i = max(others, key=lambda i: abs(world[0, i]))
    fwd = Rg[:, fwd_i] * (1.0 if world[0, fwd_i] >= 0 else -1.0)
    left = np.cross(normal, fwd)
    side_i = [i for i in others if i != fwd_i][0]
    p = m.geom_pos[best] - normal * size[k]
    return p, np.column_stack([fwd, left, normal]), np.array([size[fwd_i], size[side_i]])


def _sole(m, d, side, kind, oid, jm):
    body = int(m.site_bodyid[oid]) if kind == "site" else oid
    given = jm.get("sole", {}).get(side)
    if given is not None:
        try:
            p = np.asarray(given["center"], float).reshape(3)
            half = np.asarray(given["half"], float).reshape(2)
        except (KeyError, TypeError, ValueError):
            raise RuntimeFault(
                "RT0102", f'sole for \'{side}\' needs "center": [x, y, z] and "half": [hx, hy]'
            ) from None
        return body, p, np.eye(3), half
    if kind == "site":
        R = np.empty(9)
        mujoco.mju_quat2Mat(R, m.site_quat[oid])
        sz = m.site_size[oid]
        half = None
        if m.site_type[oid] == mujoco.mjtGeom.mjGEOM_BOX:
            half = np.array(sz[:2], float)
        box = _geom_box_sole(m, d, body)
        if half is None:
            if box is None:
                raise RuntimeFault(
                    "RT0103",
                    f"cannot size the {side} sole: the foot site is not a box and its body has "
                    "no collision box",
                    'give the sole in the joint map: "sole": {"left": {"center": ..., "half": ...}}',
                )
            half = box[2]
        return body, np.array(m.site_pos[oid], float), R.reshape(3, 3), half
    box = _geom_box_sole(m, d, body)
    if box is None:
        raise RuntimeFault(
            "RT0103",
            f"cannot find the {side} sole: foot body '{m.body(body).name}' has no collision box",
            'give the sole in the joint map: "sole": {"left": {"center": ..., "half": ...}}',
        )
    p, R, half = box
    return body, p, R, half


def _actuators(m, warnings):
    act_dof = np.zeros(m.nu, int)
    gain = np.zeros(m.nu)
    lo = np.zeros(m.nu)
    hi = np.zeros(m.nu)
    for a in range(m.nu):
        name = m.actuator(a).name or f"#{a}"
        if int(m.actuator_trntype[a]) not in (
            mujoco.mjtTrn.mjTRN_JOINT,
            mujoco.mjtTrn.mjTRN_JOINTINPARENT,
        ):
            raise RuntimeFault(
                "RT0104",
                f"actuator '{name}' does not drive a joint (transmission "
                f"{mujoco.mjtTrn(m.actuator_trntype[a]).name})",
                "the controller commands joint torques: use <motor joint=...>",
            )
        j = int(m.actuator_trnid[a, 0])
        if int(m.jnt_type[j]) not in (mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE):
            raise RuntimeFault("RT0104", f"actuator '{name}' drives a ball or free joint")
        if (
            m.actuator_gaintype[a] != mujoco.mjtGain.mjGAIN_FIXED
            or m.actuator_biastype[a] != mujoco.mjtBias.mjBIAS_NONE
        ):
            raise RuntimeFault(
                "RT0104",
                f"actuator '{name}' is a servo (gain/bias type "
                f"{mujoco.mjtGain(m.actuator_gaintype[a]).name}/"
                f"{mujoco.mjtBias(m.actuator_biastype[a]).name}), not a torque motor",
                "the whole-body controller commands torques: use <motor> actuators",
            )
        if m.actuator_dyntype[a] != mujoco.mjtDyn.mjDYN_NONE:
            warnings.append(
                f"actuator '{name}' has activation dynamics, which the controller ignores"
            )
        g = float(m.actuator_gear[a, 0] * m.actuator_gainprm[a, 0])
        if g == 0.0:
            raise RuntimeFault("RT0104", f"actuator '{name}' has zero gear or gain")
        dof = int(m.jnt_dofadr[j])
        if dof in act_dof[:a]:
            raise RuntimeFault("RT0104", f"actuator '{name}' drives a joint another one drives")
        act_dof[a], gain[a] = dof, g
        c_lo, c_hi = -math.inf, math.inf
        if m.actuator_ctrllimited[a]:
            c_lo, c_hi = m.actuator_ctrlrange[a]
        f_lo, f_hi = -math.inf, math.inf
        if m.actuator_forcelimited[a]:  # forcerange bounds gain * ctrl (before the gear)
            f_lo, f_hi = m.actuator_forcerange[a] / m.actuator_gainprm[a, 0]
            if m.actuator_gainprm[a, 0] < 0:
                f_lo, f_hi = f_hi, f_lo
        c_lo, c_hi = max(c_lo, f_lo), min(c_hi, f_hi)
        if not (math.isfinite(c_lo) and math.isfinite(c_hi)):
            warnings.append(f"actuator '{name}' has no ctrlrange: its torque is bounded at 1e4")
            c_lo, c_hi = max(c_lo, -1e4 / abs(g)), min(c_hi, 1e4 / abs(g))
        t = sorted((g * c_lo, g * c_hi))
        lo[a], hi[a] = t
    return act_dof, gain, lo, hi


def _mirror(m, joints):
    """left dof -> (right dof, sign): sign +1 when the right joint's axis is the mirror image
    (as a rotation axis, across the sagittal plane) of the left one's at qpos0, else -1: a
    symmetric pose then has q_right = sign * q_left."""
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    out = {}
    for name, jl in joints.items():
        if not name.startswith("left_") or f"right_{name[5:]}" not in joints:
            continue
        jr = joints[f"right_{name[5:]}"]
        if (
            m.jnt_type[jl] != mujoco.mjtJoint.mjJNT_HINGE
            or m.jnt_type[jr] != mujoco.mjtJoint.mjJNT_HINGE
        ):
            continue
        al, ar = d.xaxis[jl], d.xaxis[jr]
        mirrored = np.array([-al[0], al[1], -al[2]])  # reflection of an axial vector
        out[int(m.jnt_dofadr[jl])] = (int(m.jnt_dofadr[jr]), 1.0 if ar @ mirrored > 0 else -1.0)
    return out


def build(m: mujoco.MjModel, jm: dict) -> Robot:
    warnings: list[str] = []
    roots = _find_root(m)
    # logical joint names: Agility's dashed names are the logical names with dashes
    joints = {norm(m.joint(j).name): j for j in range(m.njnt) if m.joint(j).name}
    for logical, name in jm.get("joints", {}).items():
        jid = _obj(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        if jid < 0:
            raise RuntimeFault(
                "RT0102",
                f"joint '{name}' (mapped from '{logical}') is not in the model",
                "the joint map's \"joints\" maps logical names to the model's joint names",
            )
        joints[norm(logical)] = jid
    d = mujoco.MjData(m)
    mujoco.mj_kinematics(m, d)
    feet_found = {s: _foot(m, s, jm, joints) for s in SIDES}
    feet_bodies = {}
    for s, (kind, oid, _nm) in feet_found.items():
        feet_bodies[s] = int(m.site_bodyid[oid]) if kind == "site" else oid
    root_j = None
    for j in roots:
        sub = set(_subtree(m, m.jnt_bodyid[j]))
        if feet_bodies["left"] in sub and feet_bodies["right"] in sub:
            root_j = j
    if root_j is None:
        raise RuntimeFault(
            "RT0103", "no free-floating body carries both feet: the feet are not on one robot"
        )
    root = int(m.jnt_bodyid[root_j])
    bodies = _subtree(m, root)
    dofs = np.array(
        sorted(
            dof
            for b in bodies
            for dof in range(m.body_dofadr[b], m.body_dofadr[b] + m.body_dofnum[b])
        )
    )
    vbase = int(m.jnt_dofadr[root_j])
    if dofs[0] != vbase or not np.array_equal(dofs, np.arange(vbase, vbase + len(dofs))):
        raise RuntimeFault("RT0104", "the robot's degrees of freedom are not contiguous")
    torso = root
    tname = jm.get("torso") or jm.get("bodies", {}).get("torso")
    if tname:
        torso = _obj(m, mujoco.mjtObj.mjOBJ_BODY, tname)
        if torso < 0:
            raise RuntimeFault("RT0102", f"torso body '{tname}' is not in the model")
    # feet and soles
    feet = {}
    sensors_used = set()
    for s, (kind, oid, nm) in feet_found.items():
        body, p, R, half = _sole(m, d, s, kind, oid, jm)
        geoms = frozenset(
            g
            for g in range(m.ngeom)
            if m.geom_bodyid[g] == body and (m.geom_contype[g] or m.geom_conaffinity[g])
        )
        if not geoms:
            raise RuntimeFault("RT0103", f"the {s} foot '{nm}' has no collision geometry")
        touch_adr = None
        tname = jm.get("touch", {}).get(s)
        for i in range(m.nsensor):
            if m.sensor_type[i] != mujoco.mjtSensor.mjSENS_TOUCH:
                continue
            if tname and m.sensor(i).name != tname:
                continue
            if tname or m.site_bodyid[m.sensor_objid[i]] == body:
                touch_adr = int(m.sensor_adr[i])
                sensors_used.add(i)
                break
        if tname and touch_adr is None:
            raise RuntimeFault("RT0102", f"touch sensor '{tname}' (for '{s}') is not in the model")
        feet[s] = Foot(s, body, nm, p, R, half, geoms, touch_adr)
    act_dof, gain, lo, hi = _actuators(m, warnings)
    actuated = set(act_dof.tolist())
    springs = np.array(
        [
            m.jnt_dofadr[j]
            for j in range(m.njnt)
            if m.jnt_stiffness[j] > 0
            and int(m.jnt_type[j]) in (mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE)
            and m.jnt_dofadr[j] not in actuated
            and m.jnt_bodyid[j] in bodies
        ],
        int,
    )
    eq = Equalities(m)
    for nm in eq.inactive:
        warnings.append(f"equality '{nm}' is inactive in the model and not used")
    # legs: the subtree of the highest body below the root that holds one foot
    leg_dofs = {}
    for s in SIDES:
        b = feet[s].body
        while m.body_parentid[b] != root:
            b = m.body_parentid[b]
        sub = _subtree(m, b)
        if feet[SIDES[1 - SIDES.index(s)]].body in sub:
            raise RuntimeFault("RT0104", "both feet hang from one limb: the legs are not separate")
        leg_dofs[s] = np.array(
            sorted(
                x
                for bb in sub
                for x in range(m.body_dofadr[bb], m.body_dofadr[bb] + m.body_dofnum[bb])
            ),
            int,
        )
    on_leg = set(leg_dofs["left"].tolist()) | set(leg_dofs["right"].tolist())
    upper = np.array([x for x in dofs[6:] if x not in on_leg], int)
    mirror = _mirror(m, joints)
    # nominal posture: by logical or model joint name; left-leg values mirrored to the right
    nominal = {}
    for key, val in jm.get("nominal", {}).items():
        jid = joints.get(norm(key), _obj(m, mujoco.mjtObj.mjOBJ_JOINT, key))
        if jid is None or jid < 0:
            raise RuntimeFault("RT0102", f"nominal posture names joint '{key}', not in the model")
        nominal[int(m.jnt_qposadr[jid])] = float(val)
    inv = {int(m.jnt_dofadr[j]): j for j in range(m.njnt)}
    for ldof, (rdof, sign) in mirror.items():
        ql, qr = int(m.jnt_qposadr[inv[ldof]]), int(m.jnt_qposadr[inv[rdof]])
        if ql in nominal and qr not in nominal:
            nominal[qr] = sign * nominal[ql]
    for i in range(m.nsensor):
        if i not in sensors_used:
            kind = mujoco.mjtSensor(m.sensor_type[i]).name.removeprefix("mjSENS_").lower()
            warnings.append(
                f"sensor '{m.sensor(i).name or i}' ({kind}) is not used: the controller reads "
                "the state from the simulator"
            )
    for i in range(m.ntendon):
        warnings.append(f"tendon '{m.tendon(i).name or i}' is not used")
    for i in range(m.nkey):
        warnings.append(
            f"keyframe '{m.key(i).name or i}' is not used: the standing pose comes from the IK"
        )
    params, src = from_sources(m, jm.get("params", {}))
    r = Robot(
        m=m,
        d=d,
        root=root,
        torso=torso,
        qbase=int(m.jnt_qposadr[root_j]),
        vbase=vbase,
        dofs=dofs,
        bodies=frozenset(bodies),
        feet=feet,
        act_dof=act_dof,
        gain=gain,
        tau_lo=lo,
        tau_hi=hi,
        springs=springs,
        eq=eq,
        joints=joints,
        mirror=mirror,
        leg_dofs=leg_dofs,
        upper_dofs=upper,
        nominal=nominal,
        params=params,
        param_source=src,
        mass=float(m.body_subtreemass[root]),
        warnings=warnings,
    )
    _derive_params(r)
    return r


def _derive_params(r: Robot) -> None:
    """Geometric rules for the constants neither the map nor the model gave."""
    p = r.params
    d = r.d
    mujoco.mj_kinematics(r.m, d)
    if math.isnan(p.step_width):
        p.step_width = float(abs(r.sole_point("left")[1] - r.sole_point("right")[1]))
        r.param_source["step_width"] = "geometry"
    if math.isnan(p.pelvis_height):
        from .pose import max_pelvis_height

        p.pelvis_height = 0.88 * max_pelvis_height(r)
        r.param_source["pelvis_height"] = "geometry"
    leg = float(d.xpos[r.root][2] - min(r.sole_point(s)[2] for s in SIDES))
    if math.isnan(p.sagittal_reach):
        p.sagittal_reach = 0.55 * max(leg, p.pelvis_height)
        r.param_source["sagittal_reach"] = "geometry"
    if math.isnan(p.lateral_min):
        p.lateral_min = 0.55 * p.step_width
        r.param_source["lateral_min"] = "geometry"
    if math.isnan(p.lateral_max):
        p.lateral_max = 2.0 * p.step_width
        r.param_source["lateral_max"] = "geometry"
