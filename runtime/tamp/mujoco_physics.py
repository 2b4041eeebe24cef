"""``--physics mujoco``: the biped walks the planner's footholds and timings in MuJoCo.

The robot is ``runtime.biped``'s online walker (ALIP foot placement and the whole-body QP) in a
scene built from ``world.json`` (``runtime.tamp.scene``): floor, terrain boxes, static blocks,
one mocap body per obstacle. Each ``walk`` appends the commanded footstep (swing side, foothold,
heading, the ALIP step time) and ticks the walker until that foot touches down; the realised
sole centre is the foothold the loop's next keyframe starts from. At every control tick the loop
gets the CoM and the feet (``Tick``) and returns where the obstacle bodies are, which are then
moved there (on the terrain). A ``stand`` ticks without footsteps: the walker stops between its
feet.

The loop decides a step at the apex before it, and the walker needs a footstep before its
liftoff, so each step is walked from a stop: the walker shifts its weight onto the stance foot
(``SHIFT_S``), swings, lands and (its queue empty) starts to come back between its feet. That
costs time, not safety: the monitors and the fall check see every tick.
"""

from __future__ import annotations

import math
import time

import numpy as np

from runtime.errors import RuntimeFault
from runtime.tamp.keyframes import StopRun
from runtime.tamp.physics import Physics, StepReport, Tick
from runtime.tamp.render import SNAPSHOT_DT, Snapshots
from runtime.tamp.scene import Scene, obstacle_mocap_ids

T_MIN, T_MAX = 0.3, 0.8  # single-support times (s) the walker is given (clipped to these)
# the weight shift onto the stance foot before each step (the walker's default, 0.5 s, is for
# a walk's first step; 0.2 s measured: 20 steps of tamp_small and 75 of tamp_fig14 over its
# stairs without a fall, 39% less CPU per step than 0.5 s)
SHIFT_S = 0.2
TOUCHDOWN_WAIT = 3.0  # s after the step's nominal end before a missing touchdown stops the run


def _walker_api():
    try:
        from runtime.biped.gait import GaitTiming
        from runtime.biped.walker import Footstep, Walker
    except ImportError as e:  # MuJoCo or the biped package missing
        raise RuntimeFault(
            "RT0306",
            f"--physics mujoco needs the MuJoCo biped (runtime.biped.walker): {e}",
            "install the simulation extra (`pip install -e .[sim]`) or run with --physics rom",
        ) from None
    return Walker, Footstep, GaitTiming


class MujocoPhysics(Physics):
    """The ``Physics`` contract on ``runtime.biped.walker.Walker`` (see the module)."""

    name = "mujoco"

    def __init__(
        self, model=None, joint_map=None, obstacle_radius: float = 0.3, shift_s: float = SHIFT_S
    ):
        self.Walker, self.Footstep, self.GaitTiming = _walker_api()
        self.shift_s = shift_s
        self.model_path, self.joint_map = model, joint_map
        self.obstacle_radius = obstacle_radius
        self.walker = None
        self.n_steps = 0
        self.cpu_s = 0.0

    def start(self, world, feet, heading, com, obstacles) -> None:
        self.world = world
        mx = 0.5 * (feet["left"][0] + feet["right"][0])
        my = 0.5 * (feet["left"][1] + feet["right"][1])
        self.walker = w = self.Walker(
            self.model_path,
            self.joint_map,
            start=(mx, my, heading),
            ground=world.terrain,
            scene=Scene(world, self.obstacle_radius),
            timing=self.GaitTiming(shift=self.shift_s),
        )
        self.mocap = obstacle_mocap_ids(w.model, world)
        self._place([(x, y) for x, y, _r in obstacles])
        self._snaps = Snapshots(w.model, w.robot.torso)
        self._next_snap = 0.0

    def _place(self, xy) -> None:
        pos = self.walker.data.mocap_pos
        for i, (x, y) in zip(self.mocap, xy):
            pos[i] = (x, y, self.world.terrain(x, y))

    def _feet(self) -> dict:
        r = self.walker.robot
        return {s: tuple(r.sole_point(s).tolist()) for s in ("left", "right")}

    def _tick(self, on_tick):
        w = self.walker
        t0 = time.process_time()
        events = w.tick()
        self.cpu_s += time.process_time() - t0
        d = w.data
        com = tuple(d.subtree_com[w.robot.root].tolist())
        self._place(on_tick(Tick(float(d.time), com, self._feet(), w.gait.mode)))
        if d.time >= self._next_snap - 1e-9:
            self._snaps.frames.append((float(d.time), d.qpos.copy(), d.mocap_pos.copy()))
            self._next_snap += SNAPSHOT_DT
        return events

    def _report(self) -> StepReport:
        st = self.walker.state
        return StepReport(
            st.t,
            tuple(float(v) for v in st.com),
            (float(st.com_vel[0]), float(st.com_vel[1])),
            self._feet(),
            st.fallen,
        )

    def walk(self, cmd, on_tick) -> StepReport:
        w = self.walker
        T = min(max(float(cmd.t_alip), T_MIN), T_MAX)
        w.append(self.Footstep(cmd.swing, np.asarray(cmd.foothold, float), cmd.heading, T))
        index = self.n_steps
        self.n_steps += 1
        t_end = w.data.time + T + TOUCHDOWN_WAIT
        landed = None
        while landed is None and not w.fallen:
            for td in self._tick(on_tick):
                if td.index == index:
                    landed = td
            if w.data.time > t_end:
                raise StopRun(
                    f"the biped did not touch down with its {cmd.swing} foot within "
                    f"{T + TOUCHDOWN_WAIT:.1f} s of step {cmd.index}",
                    "physics",
                )
        rep = self._report()
        if landed is not None:
            feet = dict(rep.feet)
            feet[cmd.swing] = tuple(float(v) for v in landed.pos)
            miss = math.dist(landed.pos[:2], cmd.foothold[:2])
            info = {"miss_m": miss, "T_s": T}
            rep = StepReport(rep.t, rep.com, rep.com_vel, feet, rep.fallen, info)
        return rep

    def stand(self, duration: float, on_tick) -> StepReport:
        w = self.walker
        t_end = w.data.time + duration - 0.5 * w.ctrl_dt
        while w.data.time < t_end and not w.fallen:
            self._tick(on_tick)
        return self._report()

    def fallen(self) -> bool:
        return bool(self.walker is not None and self.walker.fallen)

    def snapshots(self):
        return self._snaps if self.walker is not None else None
