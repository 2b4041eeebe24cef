"""Keyframe plans (footholds, step times, headings) and their LIP CoM reference.

A ``Plan`` is what the middle level hands the low level: the initial feet, then for each step the
swing side, the planned foothold (sole centre, world frame), the heading of that step's frame
and the single-support duration T_k (switch to switch, the ALIP step time
T_ALIP = t_SHWS,p + t_FHWS,c of the paper). The CoM reference is the bounded LIP solution for the
resulting ZMP sequence (ZMP on the stance foot in single support, ramps in the initial weight
shift and the final stop), computed backward through the divergent component of motion
xi = c + cdot / omega. Everything is deterministic.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

G = 9.81


@dataclass
class Footstep:
    side: str  # swing side that lands at the end of this step
    pos: np.ndarray  # planned foothold (sole centre) in world frame
    heading: float  # heading of this step's frame (rad)
    T: float  # single-support duration (s)


@dataclass
class Plan:
    feet0: dict  # side -> initial sole centre
    heading0: float
    steps: list
    h: float  # LIP height (CoM above stance sole)
    t_pre: float = 1.2  # double support before the first liftoff
    shift: float = 0.5  # ZMP weight-shift ramp at the end of t_pre
    t_post: float = 1.5
    dt: float = 0.001
    apex_v: list = field(default_factory=list)  # keyframe apex velocities if given (PSP)
    source: str = "hand-written keyframes"

    # filled by build_reference
    t: np.ndarray = None
    com: np.ndarray = None
    vel: np.ndarray = None
    acc: np.ndarray = None
    zmp: np.ndarray = None
    t_switch: list = None  # start time of each step's single support
    stance_pos: list = None  # planned stance foot during step k
    stance_side: list = None

    @property
    def omega(self) -> float:
        return math.sqrt(G / self.h)

    @property
    def duration(self) -> float:
        return float(self.t[-1])


def _ramp(a, b, s):
    s = min(max(s, 0.0), 1.0)
    return a + (b - a) * s


def build_reference(plan: Plan) -> Plan:
    w = plan.omega
    dt = plan.dt
    feet = {k: np.asarray(v, float).copy() for k, v in plan.feet0.items()}
    t_sw, st_pos, st_side = [], [], []
    t = plan.t_pre
    segs = []  # (t0, t1, zmp0, zmp1, z_support0, z_support1)
    mid0 = 0.5 * (feet["left"] + feet["right"])
    first_stance = "right" if plan.steps and plan.steps[0].side == "left" else "left"
    if plan.steps:
        segs.append((0.0, plan.t_pre - plan.shift, mid0, mid0))
        segs.append((plan.t_pre - plan.shift, plan.t_pre, mid0, feet[first_stance]))
    else:
        segs.append((0.0, plan.t_pre, mid0, mid0))
    for st in plan.steps:
        stance = "left" if st.side == "right" else "right"
        t_sw.append(t)
        st_pos.append(feet[stance].copy())
        st_side.append(stance)
        segs.append((t, t + st.T, feet[stance], feet[stance]))
        t += st.T
        feet[st.side] = np.asarray(st.pos, float).copy()
    mid1 = 0.5 * (feet["left"] + feet["right"])
    if plan.steps:
        last = plan.steps[-1].side
        segs.append((t, t + 0.4, feet[last], mid1))
        t += 0.4
    segs.append((t, t + plan.t_post, mid1, mid1))
    t_end = t + plan.t_post
    n = int(round(t_end / dt)) + 1
    ts = np.arange(n) * dt
    zmp = np.zeros((n, 3))
    k = 0
    for i, ti in enumerate(ts):
        while k < len(segs) - 1 and ti >= segs[k][1]:
            k += 1
        t0, t1, a, b = segs[k]
        s = (ti - t0) / (t1 - t0) if t1 > t0 else 1.0
        zmp[i] = a + (b - a) * min(max(s, 0.0), 1.0)
    # support height: cosine blend from the previous stance height over each single support
    zs = np.zeros(n)
    zprev = mid0[2]
    cursor = 0
    for kk, t0 in enumerate(t_sw):
        T = plan.steps[kk].T
        znew = st_pos[kk][2]
        i0, i1 = int(round(t0 / dt)), int(round((t0 + T) / dt))
        zs[cursor:i0] = zprev
        ss = np.clip((ts[i0:i1] - t0) / T, 0, 1)
        zs[i0:i1] = zprev + (znew - zprev) * 0.5 * (1 - np.cos(np.pi * ss))
        zprev = znew
        cursor = i1
    zs[cursor:] = min(zprev, mid1[2]) if plan.steps else zprev
    if plan.steps:  # final: settle on the average support height
        i_last = cursor
        ss = np.clip((ts[i_last:] - ts[i_last]) / 0.6, 0, 1)
        zs[i_last:] = zprev + (mid1[2] - zprev) * 0.5 * (1 - np.cos(np.pi * ss))
    # DCM backward, CoM forward (horizontal)
    a = math.exp(-w * dt)
    xi = np.zeros((n, 2))
    xi[-1] = zmp[-1, :2]
    for i in range(n - 2, -1, -1):
        r = 0.5 * (zmp[i, :2] + zmp[i + 1, :2])
        xi[i] = r + a * (xi[i + 1] - r)
    com = np.zeros((n, 3))
    com[0, :2] = mid0[:2]
    for i in range(n - 1):
        x = 0.5 * (xi[i] + xi[i + 1])
        com[i + 1, :2] = x + a * (com[i, :2] - x)
    vel = np.zeros((n, 3))
    vel[:, :2] = w * (xi - com[:, :2])
    acc = np.zeros((n, 3))
    acc[:, :2] = w * w * (com[:, :2] - zmp[:, :2])
    com[:, 2] = zs + plan.h
    vel[1:-1, 2] = (com[2:, 2] - com[:-2, 2]) / (2 * dt)
    acc[1:-1, 2] = (vel[2:, 2] - vel[:-2, 2]) / (2 * dt)
    plan.t, plan.com, plan.vel, plan.acc, plan.zmp = ts, com, vel, acc, zmp
    plan.t_switch, plan.stance_pos, plan.stance_side = t_sw, st_pos, st_side
    return plan


def ref_at(plan: Plan, t: float):
    i = int(round(t / plan.dt))
    i = min(max(i, 0), len(plan.t) - 1)
    return plan.com[i], plan.vel[i], plan.acc[i]


# ---------------------------------------------------------------------------------------------
# hand-written keyframe generators


def _rot(th):
    c, s = math.cos(th), math.sin(th)
    return np.array([[c, -s], [s, c]])


def straight(
    n_steps: int,
    length: float,
    width: float,
    T: float,
    h: float,
    feet0=None,
    start_side: str = "left",
    step_heights=None,
) -> Plan:
    """Walk straight along +x: n_steps footsteps of ``length`` (distance between consecutive
    footholds along x), lateral foot spacing ``width``; the last two steps close the feet."""
    feet0 = feet0 or {
        "left": np.array([0.0, width / 2, 0.0]),
        "right": np.array([0.0, -width / 2, 0.0]),
    }
    steps = []
    side = start_side
    x0 = max(float(v[0]) for v in feet0.values())
    for i in range(n_steps):
        k = i + 1 if i < n_steps - 1 else n_steps - 1
        zi = step_heights[i] if step_heights is not None else float(feet0[side][2])
        y = width / 2 if side == "left" else -width / 2
        steps.append(Footstep(side, np.array([x0 + k * length, y, zi]), 0.0, T))
        side = "right" if side == "left" else "left"
    return Plan(feet0=feet0, heading0=0.0, steps=steps, h=h)


def turn(
    n_straight: int,
    length: float,
    width: float,
    T: float,
    h: float,
    dtheta: float = math.radians(22.5),
    n_turn: int = 4,
    n_after: int = 2,
) -> Plan:
    """Straight steps, then ``n_turn`` steps each changing the heading by ``dtheta`` (left turn),
    then ``n_after`` straight steps in the new heading and a closing step. Footholds are placed
    at +-width/2 laterally from a CoM path made of straight segments and arcs."""
    feet0 = {"left": np.array([0.0, width / 2, 0.0]), "right": np.array([0.0, -width / 2, 0.0])}
    steps = []
    side = "left"
    pos = np.array([0.0, 0.0])
    th = 0.0
    total = n_straight + n_turn + n_after
    for i in range(total):
        if i == 0:
            adv = length / 2
        else:
            adv = length
        if n_straight <= i < n_straight + n_turn:
            th_new = th + dtheta
        else:
            th_new = th
        # advance the path point along the mean heading of the step
        thm = 0.5 * (th + th_new)
        pos = pos + adv * np.array([math.cos(thm), math.sin(thm)])
        th = th_new
        off = width / 2 if side == "left" else -width / 2
        p = pos + _rot(th) @ np.array([0.0, off])
        steps.append(Footstep(side, np.array([p[0], p[1], 0.0]), th, T))
        side = "right" if side == "left" else "left"
    # closing step next to the last stance foot
    p = pos + _rot(th) @ np.array([0.0, width / 2 if side == "left" else -width / 2])
    steps.append(Footstep(side, np.array([p[0], p[1], 0.0]), th, T))
    return Plan(feet0=feet0, heading0=0.0, steps=steps, h=h)
