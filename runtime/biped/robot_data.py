"""What the loader hands to the controller: the ``Robot`` (model, data, base, feet, actuators
with their joint-space torque bounds, springs, closed chains, per-robot constants) and its
``Foot`` soles, with the few state queries every module needs (sole frames, CoM, contact
force). Its own module so that the loader (``robot.py``) and the standing-pose IK
(``pose.py``), which the loader calls, both import it without importing each other."""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from .equality import Equalities
from .params import RobotParams

SIDES = ("left", "right")


@dataclass
class Foot:
    side: str
    body: int
    name: str
    p: np.ndarray  # sole centre in the body frame
    R: np.ndarray  # sole frame in the body frame (columns: forward, left, normal)
    half: np.ndarray  # sole half sizes along the sole's x and y
    geoms: frozenset  # collision geoms of the foot body
    touch_adr: int | None = None

    @property
    def corners(self) -> np.ndarray:
        hx, hy = self.half
        return np.array(
            [self.p + self.R @ [sx * hx, sy * hy, 0.0] for sx in (1, -1) for sy in (1, -1)]
        )


@dataclass
class Robot:
    m: mujoco.MjModel
    d: mujoco.MjData
    root: int  # floating-base body
    torso: int  # body whose orientation the controller regulates
    qbase: int  # qpos address of the free joint
    vbase: int  # dof address of the free joint
    dofs: np.ndarray  # the robot's dofs (contiguous), base first
    bodies: frozenset  # the robot's bodies (the floating base's subtree)
    feet: dict
    act_dof: np.ndarray  # dof driven by each actuator
    gain: np.ndarray  # joint torque per unit ctrl (gear * gain)
    tau_lo: np.ndarray  # joint-space torque bounds per actuator
    tau_hi: np.ndarray
    springs: np.ndarray  # dofs of passive spring joints
    eq: Equalities
    joints: dict  # logical name -> joint id
    mirror: dict  # left dof -> (right dof, sign)
    leg_dofs: dict  # side -> dofs of that leg's subtree
    upper_dofs: np.ndarray  # robot dofs on no leg (arms, waist, head)
    nominal: dict  # qpos address -> value
    params: RobotParams
    param_source: dict
    mass: float
    warnings: list = field(default_factory=list)

    @property
    def nu(self) -> int:
        return self.m.nu

    @property
    def tau_max(self) -> np.ndarray:
        return np.minimum(-self.tau_lo, self.tau_hi)

    def sole(self, side: str):
        """(world position, world rotation) of a sole frame."""
        f = self.feet[side]
        d = self.d
        Rb = d.xmat[f.body].reshape(3, 3)
        return d.xpos[f.body] + Rb @ f.p, Rb @ f.R

    def sole_point(self, side: str) -> np.ndarray:
        f = self.feet[side]
        return self.d.xpos[f.body] + self.d.xmat[f.body].reshape(3, 3) @ f.p

    def com(self) -> np.ndarray:
        return self.d.subtree_com[self.root].copy()

    def com_jac(self) -> np.ndarray:
        J = np.empty((3, self.m.nv))
        mujoco.mj_jacSubtreeCom(self.m, self.d, J, self.root)
        return J

    def touch(self, side: str) -> float:
        """Normal force on a foot (N): its touch sensor, else summed contact normal forces."""
        f = self.feet[side]
        if f.touch_adr is not None:
            return float(self.d.sensordata[f.touch_adr])
        total = 0.0
        res = np.zeros(6)
        d = self.d
        for i in range(d.ncon):
            c = d.contact[i]
            if c.geom[0] in f.geoms or c.geom[1] in f.geoms:
                mujoco.mj_contactForce(self.m, d, i, res)
                total += abs(res[0])
        return total
