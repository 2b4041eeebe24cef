"""Online walking API: footsteps in, one control tick at a time, touchdowns out.

Contract (stable; the task-and-motion-planning loop builds on it)::

    from runtime.biped.walker import Walker, Footstep

    w = Walker(model=None,            # MJCF path; None: the simple Digit-class model
               joint_map=None,        # JSON path or dict (robot.py); Agility naming needs none
               start=(x, y, yaw),     # standing start pose on the ground (m, m, rad)
               ground=None,           # ground(x, y) -> z of the terrain (m); default flat 0
               scene=None)            # scene(spec: mujoco.MjSpec) adds world geometry
                                      # (boxes, stair steps, mocap bodies) before compiling
    w.append(Footstep(side, (x, y, z), heading, T))    # any time, any number
    events = w.tick()                 # advance one control period (w.ctrl_dt = 2 ms)
    w.state                           # WalkerState, below
    w.touchdowns                      # every Touchdown so far

- ``Footstep.side`` is the swing foot that lands at the end of the step; ``pos`` its planned
  sole centre in the world (z = the ground height there); ``heading`` the heading of that step's
  frame (rad, world); ``T`` its single-support time from liftoff (switch) to touchdown (switch),
  the ALIP step time. Footsteps alternate sides; the first one lifts the foot named in it.
- The walker stands until footsteps are queued, shifts its weight, and walks them in order.
  When the queue runs empty at a touchdown it stops (ZMP back between the feet) and stands;
  appending more restarts it. The CoM reference uses every queued footstep: keep at least two
  queued beyond the current one for steady walking (with one it plans to stop at each step).
- ``tick()`` returns the ``Touchdown`` events of that tick: the footstep's ``index`` (0-based,
  in append order), ``side``, the realised sole centre ``pos`` and foot ``yaw``, the ``planned``
  foothold, the time ``t``, and the re-anchoring ``shift`` (xy) now applied to later footsteps
  (non-zero after a landing more than ``params.replan_dist`` off plan, e.g. after a push).
- ``WalkerState``: ``t``, ``com``, ``com_vel``, ``torso_pos``, ``torso_quat`` (w, x, y, z),
  ``torso_yaw``, ``support`` ("double" | "left" | "right"), ``walking``, ``pending`` (queued
  footsteps not yet begun), ``steps_done``, ``fallen`` (latched: torso below 0.55 of its standing
  height above the ground, or tilted beyond 35 deg).
- The MuJoCo model and data are ``w.model`` / ``w.data``: the caller may move mocap bodies
  (``data.mocap_pos``) and apply external forces (``data.xfrc_applied``) between ticks. World
  geometry added by ``scene`` collides with the feet when its collision bits match the feet's
  (MuJoCo's defaults, contype = conaffinity = 1, do for the shipped models).
- ``w.keepout = [(n_x, n_y, d), ...]`` (world half-planes ``n . p <= d``): the footholds are
  then placed by the ALIP-MPC (``alip_mpc.py``) at least ``params.b_safety`` inside every one
  of them, even when the closed-form placement would step out (e.g. after a push); ``[]``
  restores the closed form. Up to two half-planes are used.
- Works with any model ``robot.load`` accepts, e.g. the simple and the Digit-fidelity models.
- Constructing a Walker limits the process's BLAS to one thread (``threadpoolctl``): the
  controller's matrices are small and BLAS threads cost it 5x CPU on a loaded machine.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from threadpoolctl import threadpool_limits

from runtime.errors import RuntimeFault

from . import pose
from .controller import Controller, Gains
from .gait import Gait, GaitTiming
from .plan import Footstep
from .robot import SIDES, load

__all__ = ["Footstep", "Touchdown", "Walker", "WalkerState"]


@dataclass(frozen=True)
class Touchdown:
    index: int
    side: str
    pos: np.ndarray
    yaw: float
    planned: np.ndarray
    t: float
    shift: np.ndarray


@dataclass(frozen=True)
class WalkerState:
    t: float
    com: np.ndarray
    com_vel: np.ndarray
    torso_pos: np.ndarray
    torso_quat: np.ndarray
    torso_yaw: float
    support: str
    walking: bool
    pending: int
    steps_done: int
    fallen: bool


def _yaw_quat(yaw):
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


class Walker:
    def __init__(
        self,
        model=None,
        joint_map=None,
        *,
        start=(0.0, 0.0, 0.0),
        ground=None,
        scene=None,
        gains: Gains | None = None,
        timing: GaitTiming | None = None,
        ctrl_every: int = 2,
        use_alip: bool = True,
        springs: str | None = None,
    ):
        # the per-tick matrices are small (nv ~ 54): BLAS threads only spin against the
        # simulation on a busy machine (measured on the Digit-fidelity model at load 9 on 2
        # cores: 12.9 ms of CPU per tick with OpenBLAS's default threads, 2.5 ms with one)
        threadpool_limits(limits=1, user_api="blas")
        self.ground = ground or (lambda x, y: 0.0)
        self.robot = r = load(model, joint_map, scene=scene)
        if springs is not None:
            r.params.springs = springs
        self.model, self.data = r.m, r.d
        self.ctrl_every = int(ctrl_every)
        self.ctrl_dt = self.ctrl_every * r.m.opt.timestep
        x, y, yaw = (float(v) for v in start)
        pose.standing_pose(r)
        # place the standing robot at the start pose on the ground
        q = r.d.qpos
        qb = r.qbase
        c, s = math.cos(yaw), math.sin(yaw)
        px, py = q[qb], q[qb + 1]
        z0 = float(self.ground(x, y))
        q[qb : qb + 3] = [x + c * px - s * py, y + s * px + c * py, q[qb + 2] + z0]
        quat = np.empty(4)
        mujoco.mju_mulQuat(quat, _yaw_quat(yaw), q[qb + 3 : qb + 7].copy())
        q[qb + 3 : qb + 7] = quat
        r.d.qvel[:] = 0.0
        mujoco.mj_forward(r.m, r.d)
        self.height0 = float(r.d.xpos[r.torso][2] - z0)
        feet = {s_: r.sole_point(s_).copy() for s_ in SIDES}
        com = r.com()
        self.gait = Gait(
            feet,
            yaw,
            float(com[2] - 0.5 * (feet["left"][2] + feet["right"][2])),
            com,
            timing or GaitTiming(replan_dist=r.params.replan_dist),
        )
        self.ctl = Controller(r, self.gait, gains, ground=self.ground, use_alip=use_alip)
        self.touchdowns: list[Touchdown] = []
        self._fallen = False
        self._appended = 0

    # ------------------------------------------------------------------ input
    def append(self, step: Footstep) -> None:
        if step.side not in SIDES:
            raise RuntimeFault("RT0107", f"footstep side {step.side!r} is not 'left' or 'right'")
        if not (step.T > 0.05 and math.isfinite(step.T)):
            raise RuntimeFault("RT0107", f"footstep single-support time T = {step.T} s")
        pos = np.asarray(step.pos, float).reshape(3)
        if not np.all(np.isfinite(pos)) or not math.isfinite(step.heading):
            raise RuntimeFault("RT0107", "footstep position/heading must be finite")
        self.gait.append(
            Footstep(step.side, pos, float(step.heading), float(step.T)), self.data.time
        )
        self._appended += 1

    # ------------------------------------------------------------------ stepping
    def tick(self) -> list[Touchdown]:
        m, d = self.model, self.data
        n0 = len(self.ctl.events)
        mujoco.mj_step1(m, d)
        if self.ctl.push is not None:
            tp, dur, f = self.ctl.push
            d.xfrc_applied[self.robot.torso, :3] = f if tp <= d.time < tp + dur else 0.0
        self.ctl.step(d.time)
        mujoco.mj_step2(m, d)
        for _ in range(self.ctrl_every - 1):
            mujoco.mj_step(m, d)
        new = []
        for ev in self.ctl.events[n0:]:
            td = Touchdown(
                ev["index"],
                ev["side"],
                ev["landed"],
                ev["yaw"],
                ev["planned"],
                ev["t"],
                ev["shift"],
            )
            new.append(td)
        self.touchdowns.extend(new)
        if not self._fallen:
            self._fallen = self._is_fallen()
        return new

    def _is_fallen(self) -> bool:
        r = self.robot
        d = r.d
        p = d.xpos[r.torso]
        z = p[2] - float(self.ground(p[0], p[1]))
        tilt = math.degrees(math.acos(max(-1.0, min(1.0, d.xmat[r.torso][8]))))
        return bool(z < 0.55 * self.height0 or tilt > 35.0)

    # ------------------------------------------------------------------ output
    @property
    def fallen(self) -> bool:
        return self._fallen

    @property
    def keepout(self) -> list:
        return self.ctl.keepout

    @keepout.setter
    def keepout(self, planes) -> None:
        planes = [tuple(float(x) for x in h) for h in planes]
        if any(len(h) != 3 or not all(math.isfinite(x) for x in h) for h in planes):
            raise RuntimeFault(
                "RT0107", "keep-out half-planes are (n_x, n_y, d) triples of numbers"
            )
        self.ctl.keepout = planes

    @property
    def state(self) -> WalkerState:
        r, d = self.robot, self.data
        mujoco.mj_subtreeVel(r.m, d)
        R = d.xmat[r.torso].reshape(3, 3)
        gt = self.gait
        return WalkerState(
            t=float(d.time),
            com=d.subtree_com[r.root].copy(),
            com_vel=d.subtree_linvel[r.root].copy(),
            torso_pos=d.xpos[r.torso].copy(),
            torso_quat=d.xquat[r.torso].copy(),
            torso_yaw=math.atan2(R[1, 0], R[0, 0]),
            support=gt.mode,
            walking=gt.phase in ("shift", "single"),
            pending=len(gt.queue),
            steps_done=len(self.touchdowns),
            fallen=self._fallen,
        )
