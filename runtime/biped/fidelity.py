"""Deterministic generator of the Digit-fidelity MJCF (``digit_fidelity.xml``; MODEL.md says
what is approximated and how).

Digit's leg as its users' models describe it, authored from public figures: hip roll / yaw /
pitch and knee motors; a passive shin spring behind the knee; a passive tarsus driven by the
achilles rod (a ball-jointed rod from the thigh to the heel spring on the tarsus, closed by a
``connect`` constraint: a four-bar); the toe's pitch and roll driven by two motors on the tarsus
(toe A, toe B) through cranks and ball-jointed rods to the foot (two more ``connect``s); motors
behind gears with ``ctrlrange`` in motor N m; feet as sites (no touch sensors); 4-DoF arms;
Agility's joint names (``left-hip-roll``); the right leg is the polar mirror image of the left
(every hinge axis mirrored as a vector, so a symmetric pose has q_right = -q_left).

The zero configuration is a standing pose (knees bent, soles flat and level): body frames are
world-aligned at qpos0 and placed from the sagittal-plane points below. Regenerate with
``python -m runtime.biped.fidelity``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .mjcf import box_inertial, num, vec
from .model import arm_xml

MODEL_PATH = Path(__file__).with_name("digit_fidelity.xml")

HIP_Y = 0.10  # hip roll axis from the base centre, laterally
HIP_ROLL_Z, HIP_YAW_Z, HIP_PITCH_Z = -0.05, -0.06, -0.06
THIGH, SHIN, TARSUS = 0.12, 0.435, 0.41
THIGH_DEG, SHIN_DEG, TARSUS_DEG = 30.0, 35.0, 27.6  # from vertical at qpos0 (fwd, back, fwd)
ANKLE_H = 0.05  # toe-pitch axis above the sole
ACHILLES_ARM = (-0.08, 0.0, 0.02)  # knee -> rod top on the thigh; tarsus joint -> rod bottom
ACHILLES_STRETCH = 1.02  # rod 2% longer than the shin: a four-bar, not a parallelogram
SHIN_SPRING_AT = 0.05  # shin spring this far down the knee link
HEEL_SPRING_AT = (-0.02, 0.0, 0.0)  # heel-spring axis from the tarsus joint
TOE_MOTOR_AT = 0.06  # toe A/B crank axes this far down the tarsus
TOE_LATERAL = 0.025  # toe A/B rods: lateral offset from the leg plane
CRANK = 0.04  # crank arm, perpendicular to the tarsus, backward
TOE_ROD_FOOT = (-0.05, 0.0, 0.0)  # rod ends on the foot, from the ankle (plus lateral)
FOOT_HALF = (0.12, 0.045, 0.01)  # sole box half sizes
FOOT_X = 0.02  # sole centre ahead of the ankle

MASS = {
    "base": 18.9,
    "hip-roll": 0.95,
    "hip-yaw": 0.9,
    "hip-pitch": 5.3,
    "knee": 0.4,
    "shin": 0.75,
    "tarsus": 1.2,
    "heel-spring": 0.05,
    "achilles-rod": 0.18,
    "toe-A": 0.05,
    "toe-B": 0.05,
    "toe-A-rod": 0.06,
    "toe-B-rod": 0.06,
    "toe-pitch": 0.05,
    "toe-roll": 0.55,
}  # arms: model.arm_xml, the simple model's (4.0 kg each)
# motors: (gear, ctrlrange in motor N m, armature = rotor inertia x gear^2)
MOTOR = {
    "hip-roll": (80, 1.4, 0.173),
    "hip-yaw": (50, 1.4, 0.067),
    "hip-pitch": (16, 12.5, 0.120),
    "knee": (16, 12.5, 0.120),
    "toe-A": (50, 0.9, 0.036),
    "toe-B": (50, 0.9, 0.036),
    "shoulder-roll": (80, 1.4, 0.173),
    "shoulder-pitch": (50, 1.4, 0.067),
    "shoulder-yaw": (50, 1.4, 0.067),
    "elbow": (80, 1.4, 0.173),
}
SPRING = {"shin": (6000.0, 3.0), "heel-spring": (4375.0, 1.0)}  # N m/rad, N m s/rad
RANGE = {  # left leg, rad (the right one is mirrored)
    "hip-roll": (-0.3, 0.6),
    "hip-yaw": (-0.6, 0.6),
    "hip-pitch": (-1.2, 1.2),
    "knee": (-1.0, 0.9),
    "shin": (-0.35, 0.35),
    "tarsus": (-0.9, 0.9),
    "heel-spring": (-0.35, 0.35),
    "toe-A": (-1.2, 1.2),
    "toe-B": (-1.2, 1.2),
    "toe-pitch": (-0.8, 0.8),
    "toe-roll": (-0.5, 0.5),
    "shoulder-roll": (-1.3, 1.3),
    "shoulder-pitch": (-2.5, 2.5),
    "shoulder-yaw": (-1.7, 1.7),
    "elbow": (-1.4, 1.4),
}
LEG_MOTORS = ("hip-roll", "hip-yaw", "hip-pitch", "knee", "toe-A", "toe-B")
ARM_MOTORS = ("shoulder-roll", "shoulder-pitch", "shoulder-yaw", "elbow")
PARAMS = {
    "pelvis_height": 1.03,
    "step_width": 0.22,
    "sagittal_reach": 0.55,
    "lateral_min": 0.12,
    "lateral_max": 0.42,
}


def _dir(deg: float, forward: bool) -> np.ndarray:
    a = math.radians(deg)
    return np.array([math.sin(a) * (1 if forward else -1), 0.0, -math.cos(a)])


def leg_points() -> dict:
    """Left-leg points at qpos0 in the base frame (m)."""
    P = {}
    P["hip-roll"] = np.array([0.0, HIP_Y, HIP_ROLL_Z])
    P["hip-yaw"] = P["hip-roll"] + [0, 0, HIP_YAW_Z]
    P["hip-pitch"] = P["hip-yaw"] + [0, 0, HIP_PITCH_Z]
    shin_dir = _dir(SHIN_DEG, False)
    tarsus_dir = _dir(TARSUS_DEG, True)
    P["knee"] = P["hip-pitch"] + THIGH * _dir(THIGH_DEG, True)
    P["shin"] = P["knee"] + SHIN_SPRING_AT * shin_dir
    P["tarsus"] = P["knee"] + SHIN * shin_dir
    P["toe-pitch"] = P["tarsus"] + TARSUS * tarsus_dir
    arm = np.array(ACHILLES_ARM)
    P["achilles-rod"] = P["knee"] + arm  # rod top, on the thigh
    P["heel-spring"] = P["tarsus"] + np.array(HEEL_SPRING_AT)
    P["achilles-end"] = P["tarsus"] + arm  # rod bottom (closing point), on the heel spring
    back = np.array([-tarsus_dir[2], 0.0, tarsus_dir[0]])  # tarsus normal, pointing back-up
    back = -back if back[0] > 0 else back
    for k, s in (("toe-A", 1.0), ("toe-B", -1.0)):
        lat = np.array([0.0, s * TOE_LATERAL, 0.0])
        P[k] = P["tarsus"] + TOE_MOTOR_AT * tarsus_dir + lat
        P[f"{k}-rod"] = P[k] + CRANK * back
        P[f"{k}-end"] = P["toe-pitch"] + np.array(TOE_ROD_FOOT) + lat
    P["sole"] = P["toe-pitch"] + np.array([FOOT_X, 0.0, -ANKLE_H])
    return P


def _rod_inertial(mass, length):
    i = mass * length**2 / 12.0
    return f'<inertial pos="0 0 {num(-length / 2)}" mass="{num(mass)}" diaginertia="{vec(i, i, 1e-5)}"/>'


class _Leg:
    """Writes one leg; ``m`` mirrors y (positions) and hinge axes (as vectors)."""

    def __init__(self, side: str):
        self.s = side
        self.m = 1.0 if side == "left" else -1.0
        self.L: list[str] = []

    def p(self, v):
        return np.array([v[0], self.m * v[1], v[2]])

    def axis(self, a):
        return vec(a[0], self.m * a[1], a[2])

    def rng(self, k):
        lo, hi = RANGE[k]
        return (lo, hi) if self.m > 0 else (-hi, -lo)

    def joint(self, k, axis, ind, kind="hinge"):
        s = self.s
        if kind == "ball":
            return f'{ind}<joint name="{s}-{k}" type="ball" damping="0.05" armature="0.0005"/>'
        lo, hi = self.rng(k)
        extra = ""
        if k in MOTOR:
            extra = f' armature="{num(MOTOR[k][2])}" damping="1"'
        elif k in SPRING:
            extra = (
                f' stiffness="{num(SPRING[k][0])}" damping="{num(SPRING[k][1])}" armature="0.002"'
            )
        else:
            extra = ' damping="0.1" armature="0.002"'
        return f'{ind}<joint name="{s}-{k}" axis="{self.axis(axis)}" range="{num(lo)} {num(hi)}"{extra}/>'

    def build(self, ind0: str) -> list[str]:
        P = {k: self.p(v) for k, v in leg_points().items()}
        s, L = self.s, self.L
        a = L.append
        col = 'rgba="0.25 0.25 0.3 1"'
        blue = 'rgba="0.2 0.4 0.7 1"'

        def body(name, parent, ind):
            a(f'{ind}<body name="{s}-{name}" pos="{vec(*(P[name] - P[parent]))}">')

        i1 = ind0
        a(f'{i1}<body name="{s}-hip-roll" pos="{vec(*P["hip-roll"])}">')
        i2 = i1 + "  "
        a(self.joint("hip-roll", (1, 0, 0), i2))
        a(i2 + box_inertial(MASS["hip-roll"], (0, 0, -0.03), (0.05, 0.05, 0.05)))
        a(f'{i2}<geom type="cylinder" size="0.05 0.04" euler="0 90 0" {col}/>')
        body("hip-yaw", "hip-roll", i2)
        i3 = i2 + "  "
        a(self.joint("hip-yaw", (0, 0, 1), i3))
        a(i3 + box_inertial(MASS["hip-yaw"], (0, 0, -0.03), (0.05, 0.05, 0.05)))
        a(f'{i3}<geom type="cylinder" size="0.045 0.03" {col}/>')
        body("hip-pitch", "hip-yaw", i3)
        i4 = i3 + "  "
        a(self.joint("hip-pitch", (0, 1, 0), i4))
        k_rel = P["knee"] - P["hip-pitch"]
        a(
            i4
            + box_inertial(
                MASS["hip-pitch"], 0.5 * k_rel + self.p((-0.02, 0, 0.02)), (0.07, 0.07, 0.09)
            )
        )
        a(f'{i4}<geom type="capsule" fromto="0 0 0 {vec(*k_rel)}" size="0.065" {blue}/>')
        # achilles rod: ball joint on the thigh, closed on the heel spring
        rod = P["achilles-end"] - P["achilles-rod"]
        rl = float(np.linalg.norm(rod)) * ACHILLES_STRETCH
        a(
            f'{i4}<body name="{s}-achilles-rod" pos="{vec(*(P["achilles-rod"] - P["hip-pitch"]))}" zaxis="{vec(*(-rod))}">'
        )
        a(self.joint("achilles-rod", None, i4 + "  ", "ball"))
        a(i4 + "  " + _rod_inertial(MASS["achilles-rod"], rl))
        a(f'{i4}  <geom type="capsule" fromto="0 0 0 0 0 {num(-rl)}" size="0.008" {col}/>')
        a(f"{i4}</body>")
        body("knee", "hip-pitch", i4)
        i5 = i4 + "  "
        a(self.joint("knee", (0, 1, 0), i5))
        a(i5 + box_inertial(MASS["knee"], 0.5 * (P["shin"] - P["knee"]), (0.03, 0.03, 0.04)))
        a(
            f'{i5}<geom type="capsule" fromto="0 0 0 {vec(*(P["shin"] - P["knee"]))}" size="0.035" {col}/>'
        )
        body("shin", "knee", i5)
        i6 = i5 + "  "
        a(self.joint("shin", (0, 1, 0), i6))
        t_rel = P["tarsus"] - P["shin"]
        a(i6 + box_inertial(MASS["shin"], 0.5 * t_rel, (0.03, 0.03, 0.19)))
        a(f'{i6}<geom type="capsule" fromto="0 0 0 {vec(*t_rel)}" size="0.03" {col}/>')
        body("tarsus", "shin", i6)
        i7 = i6 + "  "
        a(self.joint("tarsus", (0, 1, 0), i7))
        a_rel = P["toe-pitch"] - P["tarsus"]
        a(i7 + box_inertial(MASS["tarsus"], 0.3 * a_rel, (0.03, 0.03, 0.18)))
        a(f'{i7}<geom type="capsule" fromto="0 0 0 {vec(*a_rel)}" size="0.025" {blue}/>')
        body("heel-spring", "tarsus", i7)
        a(self.joint("heel-spring", (0, 1, 0), i7 + "  "))
        e_rel = P["achilles-end"] - P["heel-spring"]
        a(i7 + "  " + box_inertial(MASS["heel-spring"], 0.5 * e_rel, (0.04, 0.01, 0.01)))
        a(f'{i7}  <geom type="capsule" fromto="0 0 0 {vec(*e_rel)}" size="0.01" {col}/>')
        a(f"{i7}</body>")
        for k in ("toe-A", "toe-B"):
            body(k, "tarsus", i7)
            i8 = i7 + "  "
            a(self.joint(k, (0, 1, 0), i8))
            c_rel = P[f"{k}-rod"] - P[k]
            a(i8 + box_inertial(MASS[k], 0.5 * c_rel, (0.02, 0.01, 0.01)))
            a(f'{i8}<geom type="capsule" fromto="0 0 0 {vec(*c_rel)}" size="0.008" {col}/>')
            rod = P[f"{k}-end"] - P[f"{k}-rod"]
            rl = float(np.linalg.norm(rod))
            a(f'{i8}<body name="{s}-{k}-rod" pos="{vec(*c_rel)}" zaxis="{vec(*(-rod))}">')
            a(self.joint(f"{k}-rod", None, i8 + "  ", "ball"))
            a(i8 + "  " + _rod_inertial(MASS[f"{k}-rod"], rl))
            a(f'{i8}  <geom type="capsule" fromto="0 0 0 0 0 {num(-rl)}" size="0.005" {col}/>')
            a(f"{i8}</body>")
            a(f"{i7}</body>")
        body("toe-pitch", "tarsus", i7)
        i8 = i7 + "  "
        a(self.joint("toe-pitch", (0, 1, 0), i8))
        a(i8 + box_inertial(MASS["toe-pitch"], (0, 0, 0), (0.02, 0.02, 0.02)))
        a(f'{i8}<body name="{s}-toe-roll" pos="0 0 0">')
        i9 = i8 + "  "
        a(self.joint("toe-roll", (1, 0, 0), i9))
        hx, hy, hz = FOOT_HALF
        zc = -ANKLE_H + hz
        a(i9 + box_inertial(MASS["toe-roll"], (FOOT_X, 0, zc), (hx, hy, 0.02)))
        a(
            f'{i9}<geom name="{s}-foot" type="box" size="{vec(*FOOT_HALF)}" pos="{vec(FOOT_X, 0, zc)}" '
            'contype="1" conaffinity="1" condim="3" friction="1 0.02 0.01" rgba="0.15 0.15 0.15 1"/>'
        )
        a(
            f'{i9}<site name="{s}-foot" type="box" size="{vec(hx, hy, 0.002)}" pos="{vec(FOOT_X, 0, -ANKLE_H)}" rgba="0 0 0 0"/>'
        )
        a(f"{i8}</body>")
        a(f"{i7}</body>")
        for ind in (i6, i5, i4, i3, i2, i1):
            a(f"{ind}</body>")
        return L

    def equalities(self) -> list[str]:
        s = self.s
        P = {k: self.p(v) for k, v in leg_points().items()}
        out = []
        rod = P["achilles-end"] - P["achilles-rod"]
        rl = float(np.linalg.norm(rod)) * ACHILLES_STRETCH
        out.append(
            f'    <connect name="{s}-achilles" body1="{s}-achilles-rod" body2="{s}-heel-spring" anchor="0 0 {num(-rl)}" solref="0.004 1"/>'
        )
        for k in ("toe-A", "toe-B"):
            rl = float(np.linalg.norm(P[f"{k}-end"] - P[f"{k}-rod"]))
            out.append(
                f'    <connect name="{s}-{k}-rod" body1="{s}-{k}-rod" body2="{s}-toe-roll" anchor="0 0 {num(-rl)}" solref="0.004 1"/>'
            )
        return out


def _arm_joint(side: str, kind: str, axis) -> str:
    k = kind.replace("_", "-")
    m = 1.0 if side == "left" else -1.0
    lo, hi = RANGE[k] if m > 0 else (-RANGE[k][1], -RANGE[k][0])
    ax = vec(axis[0], m * axis[1], axis[2])
    return (
        f'<joint name="{side}-{k}" axis="{ax}" range="{num(lo)} {num(hi)}" '
        f'armature="{num(MOTOR[k][2])}" damping="1"/>'
    )


def build_xml() -> str:
    L: list[str] = []
    a = L.append
    a('<mujoco model="digit_fidelity">')
    a('  <compiler angle="radian" autolimits="true"/>')
    a('  <option timestep="0.001" integrator="implicitfast" cone="pyramidal"/>')
    a('  <visual><global offwidth="640" offheight="480"/><quality shadowsize="1024"/></visual>')
    a("  <default>")
    a('    <default class="robot"><geom contype="0" conaffinity="0"/></default>')
    a("  </default>")
    a("  <asset>")
    a(
        '    <texture name="grid" type="2d" builtin="checker" rgb1="0.55 0.6 0.65" rgb2="0.45 0.5 0.55" width="256" height="256"/>'
    )
    a('    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>')
    a("  </asset>")
    a("  <worldbody>")
    a('    <light pos="0 -2 4" dir="0 0.4 -1" directional="true"/>')
    a(
        '    <geom name="floor" type="plane" size="0 0 0.05" material="grid" condim="3" friction="1 0.02 0.01"/>'
    )
    base_z = -leg_points()["sole"][2]  # soles on the ground at qpos0
    a(f'    <body name="base" pos="0 0 {num(base_z)}" childclass="robot">')
    a('      <freejoint name="base"/>')
    a("      " + box_inertial(MASS["base"], (0.0, 0, 0.14), (0.1, 0.15, 0.22)))
    a('      <geom type="box" size="0.09 0.15 0.2" pos="0 0 0.17" rgba="0.7 0.7 0.72 1"/>')
    a('      <geom type="box" size="0.06 0.13 0.04" pos="0 0 -0.01" rgba="0.3 0.3 0.35 1"/>')
    a('      <geom type="sphere" size="0.08" pos="0.02 0 0.45" rgba="0.3 0.3 0.35 1"/>')
    a('      <site name="imu" pos="0 0 0.1" size="0.01"/>')
    legs = {s: _Leg(s) for s in ("left", "right")}
    for s in ("left", "right"):
        L.extend(legs[s].build("      "))
    for s, sign in (("left", 1.0), ("right", -1.0)):
        L.extend(arm_xml(s, sign, "      ", lambda k, ax, s=s: _arm_joint(s, k, ax), sep="-"))
    a("    </body>")
    a("  </worldbody>")
    a('  <contact><exclude body1="left-toe-roll" body2="right-toe-roll"/></contact>')
    a("  <custom>")
    for k, v in PARAMS.items():
        a(f'    <numeric name="specc:{k}" data="{num(v)}"/>')
    a("  </custom>")
    a("  <equality>")
    for s in ("left", "right"):
        L.extend(legs[s].equalities())
    a("  </equality>")
    a("  <actuator>")
    for s in ("left", "right"):
        for k in LEG_MOTORS:
            g, c, _ = MOTOR[k]
            a(
                f'    <motor name="{s}-{k}" joint="{s}-{k}" gear="{g}" ctrlrange="{num(-c)} {num(c)}"/>'
            )
    for s in ("left", "right"):
        for k in ARM_MOTORS:
            g, c, _ = MOTOR[k]
            a(
                f'    <motor name="{s}-{k}" joint="{s}-{k}" gear="{g}" ctrlrange="{num(-c)} {num(c)}"/>'
            )
    a("  </actuator>")
    a("  <sensor>")
    a('    <framequat name="imu-orientation" objtype="site" objname="imu"/>')
    a('    <gyro name="imu-gyro" site="imu"/>')
    a('    <accelerometer name="imu-accelerometer" site="imu"/>')
    for s in ("left", "right"):
        for k in LEG_MOTORS:
            a(f'    <jointpos name="{s}-{k}-pos" joint="{s}-{k}"/>')
    a("  </sensor>")
    a("</mujoco>")
    return "\n".join(L) + "\n"


if __name__ == "__main__":  # pragma: no cover
    MODEL_PATH.write_text(build_xml())
    print(MODEL_PATH.name)
