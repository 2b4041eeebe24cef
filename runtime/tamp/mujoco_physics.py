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
costs time, not safety: the monitors and the fall check see every tick. A navigation stop first
closes the feet side by side (two steps), then stands.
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
CLOSE_T = 0.4  # single-support time of the steps that close the feet for a stop (s)
STANCE_MIN, STANCE_MAX = 0.15, 0.35  # lateral distance of closed feet (m), from the last step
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
        self.heading = heading
        self.last_swing = None  # the foot that landed last, None while the stance is square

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
        T = min(max(float(cmd.t_alip), T_MIN), T_MAX)
        self.heading = cmd.heading
        self._step_to(cmd.swing, cmd.foothold, T, on_tick)
        self.last_swing = cmd.swing
        rep = self._report()
        if not rep.fallen:
            td = self.walker.touchdowns[-1]
            feet = dict(rep.feet)
            feet[cmd.swing] = tuple(float(v) for v in td.pos)
            info = {"miss_m": math.dist(td.pos[:2], cmd.foothold[:2]), "T_s": T}
            rep = StepReport(rep.t, rep.com, rep.com_vel, feet, rep.fallen, info)
        return rep

    def _step_to(self, side: str, pos, T: float, on_tick) -> None:
        """Append one footstep and tick to its touchdown (or a fall)."""
        w = self.walker
        w.append(self.Footstep(side, np.asarray(pos, float), self.heading, T))
        index = self.n_steps
        self.n_steps += 1
        t_end = w.data.time + T + TOUCHDOWN_WAIT
        while not w.fallen and not any(td.index == index for td in self._tick(on_tick)):
            if w.data.time > t_end:
                raise StopRun(f"the biped did not touch down its {side} foot", "physics")

    def _close_feet(self, on_tick) -> None:
        """Bring the rear foot beside the front one (the foot that landed last), then step
        that one in place, so the stance is square and the sides still alternate."""
        front = self.last_swing
        rear = "left" if front == "right" else "right"
        feet = self._feet()
        c, s = math.cos(self.heading), math.sin(self.heading)
        fx, fy, fz = feet[front]
        dx, dy = feet[rear][0] - fx, feet[rear][1] - fy
        lat = -s * dx + c * dy  # the rear foot's offset to the left of the front one
        lat = math.copysign(min(max(abs(lat), STANCE_MIN), STANCE_MAX), lat)
        beside = (fx - s * lat, fy + c * lat)
        self._step_to(rear, (*beside, self.world.terrain(*beside)), CLOSE_T, on_tick)
        self._step_to(front, (fx, fy, fz), CLOSE_T, on_tick)

    def stand(self, duration: float, on_tick) -> StepReport:
        """A navigation stop: the feet closed side by side (standing in a split stance the
        walker's feet slide apart, 15 cm in 10 s after a 0.38 m step), then standing still
        for the rest of ``duration``."""
        w = self.walker
        t_end = w.data.time + duration - 0.5 * w.ctrl_dt
        if self.last_swing is not None:
            self._close_feet(on_tick)
            self.last_swing = None
        while w.data.time < t_end and not w.fallen:
            self._tick(on_tick)
        return self._report()

    def fallen(self) -> bool:
        return bool(self.walker is not None and self.walker.fallen)

    def snapshots(self):
        return self._snaps if self.walker is not None else None
