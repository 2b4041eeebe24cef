"""Online gait: the footstep queue, the walking phases and the references they imply.

Phases: ``stand`` (double support, ZMP between the feet) -> ``shift`` (ZMP ramps onto the first
stance foot) -> ``single`` (one per footstep, switch to switch, ended by the swing foot's
touchdown) -> ... -> ``stop`` (ZMP ramps back between the feet when the queue is empty at a
touchdown) -> ``stand``. Footsteps may be appended at any time; each change of the queue or of
the phase rebuilds the CoM reference (``reference.LIPReference``) from the current time, with
the CoM continuing from the previous reference, over every queued footstep and a stop after
the last one. With fewer footsteps queued the reference plans to stop sooner: the influence of
a footstep on the current reference decays as ``exp(-omega * time until it)`` (about 0.28 per
0.4 s step), so two or three queued footsteps give steady walking.

The footholds of the plan are the caller's, translated by the re-anchoring ``shift``: after a
landing more than ``replan_dist`` away from its planned foothold (a push), the rest of the
queue is moved with the landed foot, otherwise the foot placement would stay saturated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .plan import Footstep
from .reference import LIPReference, Segment

SIDES = ("left", "right")


def other(side: str) -> str:
    return "right" if side == "left" else "left"


def cos_blend(t, T):
    """s(t), s'(t), s''(t) of the half-period cosine blend 0 -> 1 over [0, T]."""
    if t <= 0:
        return 0.0, 0.0, 0.0
    if t >= T:
        return 1.0, 0.0, 0.0
    w = math.pi / T
    return 0.5 * (1 - math.cos(w * t)), 0.5 * w * math.sin(w * t), 0.5 * w * w * math.cos(w * t)


@dataclass
class GaitTiming:
    settle: float = 0.7  # standing time before the first weight shift
    shift: float = 0.5  # weight shift onto the first stance foot
    stop_ramp: float = 0.4  # ZMP back between the feet after the last step
    z_settle: float = 0.6  # support-height blend after the last step
    replan_dist: float = 0.05  # re-anchoring threshold (m)


class Gait:
    def __init__(
        self, feet0: dict, heading0: float, h: float, c0, timing: GaitTiming | None = None
    ):
        self.timing = timing or GaitTiming()
        self.h = float(h)
        self.omega = math.sqrt(9.81 / self.h)
        self.feet = {s: np.asarray(feet0[s], float).copy() for s in SIDES}  # planned (shifted)
        self.heading = float(heading0)
        self.heading_prev = float(heading0)
        self.queue: list[Footstep] = []
        self.current: Footstep | None = None
        self.started = 0  # footsteps begun so far (index of the current one + 1)
        self.phase = "stand"
        self.phase_t0 = 0.0
        self.shift = np.zeros(2)
        self.z_sup0 = float(self._mid()[2])  # support height at the phase start
        self.z_sup1 = self.z_sup0
        self.z_T = 1.0
        self._c0 = np.asarray(c0, float)[:2].copy()
        self.ref: LIPReference | None = None
        self._rebuild(0.0)

    # ------------------------------------------------------------------ queue and phases
    def _mid(self):
        return 0.5 * (self.feet["left"] + self.feet["right"])

    def planned(self, step: Footstep) -> np.ndarray:
        p = np.asarray(step.pos, float).copy()
        p[:2] += self.shift
        return p

    def append(self, step: Footstep, t: float) -> None:
        self.queue.append(step)
        self._rebuild(t)

    @property
    def swing_side(self):
        return self.current.side if self.phase == "single" else None

    @property
    def stance_side(self):
        return other(self.current.side) if self.phase == "single" else None

    @property
    def mode(self) -> str:
        return self.stance_side or "double"

    def t_step(self, t: float) -> float:
        return t - self.phase_t0

    def next_T(self) -> float:
        return self.queue[0].T if self.queue else self.current.T

    def update(self, t: float) -> bool:
        """Time-driven transitions (stand -> shift -> single, stop -> stand); True when a
        footstep began."""
        tm = self.timing
        if self.phase in ("stand", "stop") and self.queue:
            if self.phase == "stand" and self.started == 0 and t < tm.settle:
                return False
            self._enter("shift", t)
        if self.phase == "shift" and t - self.phase_t0 >= tm.shift:
            self._begin_step(t)
            return True
        if self.phase == "stop" and t - self.phase_t0 >= tm.stop_ramp:
            self.phase = "stand"  # the reference already rests between the feet
        return False

    def touchdown(self, t: float, landed) -> dict:
        """The swing foot landed at ``landed`` (sole centre, world); returns the event record."""
        st = self.current
        planned = self.planned(st)
        dev = np.asarray(landed, float)[:2] - planned[:2]
        if float(np.linalg.norm(dev)) > self.timing.replan_dist:
            self.shift = self.shift + dev
        self.feet[st.side] = self.planned(st)
        ev = {
            "index": self.started - 1,
            "side": st.side,
            "t": t,
            "planned": planned,
            "landed": np.asarray(landed, float).copy(),
            "shift": self.shift.copy(),
        }
        if self.queue:
            self._begin_step(t)
        else:
            self._enter("stop", t)
        return ev

    def _begin_step(self, t: float) -> None:
        self.current = self.queue.pop(0)
        self.started += 1
        self.heading_prev = self.heading
        self.heading = float(self.current.heading)
        self._enter("single", t)

    def _enter(self, phase: str, t: float) -> None:
        z_now = self.z_ref(t)[0] - self.h if self.ref is not None else self.z_sup0
        self.phase, self.phase_t0 = phase, t
        self.z_sup0 = z_now
        if phase == "single":
            self.z_sup1, self.z_T = float(self.feet[self.stance_side][2]), self.current.T
        elif phase == "stop":
            self.z_sup1, self.z_T = float(self._mid()[2]), self.timing.z_settle
        else:
            self.z_sup1, self.z_T = z_now, 1.0
        self._rebuild(t)

    # ------------------------------------------------------------------ references
    def _t_eff(self, t: float) -> float:
        """Reference time: a late touchdown holds the reference at the end of the step."""
        if self.phase == "single":
            return min(t, self.phase_t0 + self.current.T - 1e-3)
        return t

    def _rebuild(self, t: float) -> None:
        tm = self.timing
        t = self._t_eff(t)
        if self.ref is not None:
            c0, _, _, z_now = self.ref.at(t)
        else:
            c0, z_now = self._c0, self._mid()[:2]
        feet = {s: self.feet[s][:2].copy() for s in SIDES}
        segs: list[Segment] = []
        tc = t

        def add(t1, z0, z1):
            nonlocal tc
            if t1 > tc:
                segs.append(Segment(tc, t1, np.asarray(z0, float), np.asarray(z1, float)))
                tc = t1

        def ramp_to(t1, z1):  # from the ZMP now to z1 at t1 (the rest of a linear ramp)
            add(t1, z_now, z1)

        def walk_queue():
            for st in self.queue:
                p = feet[other(st.side)]
                add(tc + st.T, p, p)
                feet[st.side] = self.planned(st)[:2]

        def stop(last_side):  # the ZMP moves onto the foot that landed last, then between
            add(tc + tm.stop_ramp, feet[last_side], 0.5 * (feet["left"] + feet["right"]))

        if self.phase == "single":
            p = feet[self.stance_side]
            add(self.phase_t0 + self.current.T, p, p)
            feet[self.current.side] = self.planned(self.current)[:2]
            walk_queue()
            stop((self.queue[-1] if self.queue else self.current).side)
        elif self.queue:  # stand / stop with footsteps waiting, or the weight shift
            t_shift = self.phase_t0 if self.phase == "shift" else max(t, tm.settle)
            if self.phase != "shift":
                add(t_shift, z_now, z_now)
            ramp_to(t_shift + tm.shift, feet[other(self.queue[0].side)])
            walk_queue()
            stop(self.queue[-1].side)
        elif self.phase == "stop":
            ramp_to(self.phase_t0 + tm.stop_ramp, 0.5 * (feet["left"] + feet["right"]))
        if not segs or not np.array_equal(segs[-1].z0, segs[-1].z1):
            zl = segs[-1].z1 if segs else np.asarray(z_now, float)
            segs.append(Segment(tc, tc + 1.0, zl, zl))
        self.ref = LIPReference(segs, c0, self.omega)

    def z_ref(self, t: float):
        """CoM height reference (z, z', z''): h above the support height, which is cosine
        blended from its value at the phase start to the stance foot (or the feet's mean)."""
        s, sd, sdd = cos_blend(t - self.phase_t0, self.z_T)
        dz = self.z_sup1 - self.z_sup0
        return self.z_sup0 + s * dz + self.h, sd * dz, sdd * dz

    def com_ref(self, t: float):
        """(c, v, a) 3-D references at time t."""
        c, v, a, _ = self.ref.at_floats(self._t_eff(t))
        z, vz, az = self.z_ref(t)
        return np.array((*c, z)), np.array((*v, vz)), np.array((*a, az))
