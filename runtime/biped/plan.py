"""Footstep plans: what the middle level hands the low level, and hand-written generators.

A ``Footstep`` is one keyframe of the walk: the swing side, the planned foothold (sole centre,
world frame, z = the ground there), the heading of that step's frame and the single-support
duration T (switch to switch, the ALIP step time T_ALIP = t_SHWS,p + t_FHWS,c of the paper).
A ``Plan`` is a list of them with the time to stand before and after, for the scenarios; the
online walker (``walker.Walker``) takes footsteps one at a time.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass
class Footstep:
    side: str  # swing side that lands at the end of this step
    pos: np.ndarray  # planned foothold (sole centre) in world frame
    heading: float  # heading of this step's frame (rad)
    T: float  # single-support duration (s)


@dataclass
class Plan:
    steps: list
    t_pre: float = 1.2  # double support before the first liftoff (settle + weight shift)
    t_post: float = 1.5  # standing after the last touchdown
    apex_v: list = field(default_factory=list)  # keyframe apex velocities if given (PSP)
    source: str = "hand-written keyframes"


DTHETA = math.radians(22.5)  # the paper's heading change per turning step


def _rot(th):
    c, s = math.cos(th), math.sin(th)
    return np.array([[c, -s], [s, c]])


def straight(n_steps, length, width, T, x0=0.0, start_side="left", step_heights=None) -> Plan:
    """Walk along +x: ``n_steps`` footsteps ``length`` apart (between consecutive footholds),
    lateral spacing ``width``; the last step closes the feet."""
    steps = []
    side = start_side
    for i in range(n_steps):
        k = i + 1 if i < n_steps - 1 else n_steps - 1
        zi = step_heights[i] if step_heights is not None else 0.0
        y = width / 2 if side == "left" else -width / 2
        steps.append(Footstep(side, np.array([x0 + k * length, y, zi]), 0.0, T))
        side = "right" if side == "left" else "left"
    return Plan(steps)


def turn(n_straight, length, width, T, dtheta=DTHETA, n_turn=4, n_after=2) -> Plan:
    """Straight steps, then ``n_turn`` steps each changing the heading by ``dtheta`` (left
    turn), then ``n_after`` straight steps and a closing step. Footholds are +-width/2 from a
    CoM path of straight segments and arcs."""
    steps = []
    side = "left"
    pos = np.array([0.0, 0.0])
    th = 0.0
    for i in range(n_straight + n_turn + n_after):
        adv = length / 2 if i == 0 else length
        th_new = th + dtheta if n_straight <= i < n_straight + n_turn else th
        thm = 0.5 * (th + th_new)
        pos = pos + adv * np.array([math.cos(thm), math.sin(thm)])
        th = th_new
        off = width / 2 if side == "left" else -width / 2
        p = pos + _rot(th) @ np.array([0.0, off])
        steps.append(Footstep(side, np.array([p[0], p[1], 0.0]), th, T))
        side = "right" if side == "left" else "left"
    p = pos + _rot(th) @ np.array([0.0, width / 2 if side == "left" else -width / 2])
    steps.append(Footstep(side, np.array([p[0], p[1], 0.0]), th, T))
    return Plan(steps)
