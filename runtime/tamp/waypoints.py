"""A middle level without the phase-space planner: the action games' own motion model.

``--planner waypoints`` replaces the PSP by the model the action games are built from: each
step moves the waypoint to the fine cell the game's motion table predicts (the nominal
outcome), the CoM walks straight there at a constant speed, and the feet land ``dy2`` to
either side. It has no dynamics and no tracking to fail, so it runs every strategy the games
produce; it exercises the navigation, obstacles, belief and monitors on long runs when the
phase-space planner cannot execute the action strategies (see ``runtime/tamp/README.md``).
Same interface as ``runtime.psp.PhaseSpacePlanner`` as far as the loop uses it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from runtime.psp import ApexState
from runtime.psp.decision import positional
from runtime.psp.tracking import TRACKED, TrackingResult


@dataclass(frozen=True)
class LinePath:
    """The CoM on a straight line from ``a`` to ``b`` (x, y, z) in ``duration`` seconds."""

    a: tuple
    b: tuple
    duration: float

    @property
    def t_fhws(self) -> float:
        return 0.5 * self.duration

    def com(self, t: float):
        s = min(max(t / self.duration, 0.0), 1.0) if self.duration > 0 else 1.0
        p = tuple(x + s * (y - x) for x, y in zip(self.a, self.b))
        v = tuple((y - x) / self.duration for x, y in zip(self.a[:2], self.b[:2]))
        return p, v


@dataclass(frozen=True)
class WaypointPlan:
    """What the loop reads of a PSP result (``runtime.psp.OWSResult``)."""

    foot_n: tuple
    next_state: ApexState
    geometry: LinePath
    t_fhws: float
    t_shws: float
    t_alip: float
    v_apex_n: float
    com_switch: tuple
    vel_switch: tuple
    dy1_n: float
    dy2_n: float
    tracking: TrackingResult = TRACKED
    leg_crossing: bool = False


_apex_state = positional(ApexState)
_line_path = positional(LinePath)
_waypoint_plan = positional(WaypointPlan)


class WaypointPlanner:
    """Steps along the discrete waypoints at ``speed`` m/s. ``resolve(d, dtheta, dz)``, set by
    the loop for each step, gives the world (x, y) of the fine cell the step leads to."""

    def __init__(self, state: ApexState, h_apex: float, speed: float):
        self.state = state
        self.h_apex = h_apex
        self.speed = speed
        self.target = None  # world (x, y) of the next waypoint (set before each step)

    def _params(self, dtheta_deg):  # the loop's lookahead is off with this planner
        return None

    def _infeasible(self, d, dtheta_deg):
        return RuntimeError(f"no waypoint for d={d} dtheta={dtheta_deg}")

    def candidates(self, d, dtheta_deg=0.0, dz_foot=0.0, dtheta_next_deg=0.0, cross=False):
        st = self.state
        heading = st.heading + math.radians(dtheta_deg)
        wx, wy = self.target
        stance_n = -st.stance
        nx, ny = -math.sin(heading), math.cos(heading)
        off = stance_n * st.dy2
        foot = (wx + off * nx, wy + off * ny, st.foot[2] + dz_foot)
        w0 = st.waypoint()
        com0 = (w0[0], w0[1], st.foot[2] + self.h_apex)
        com1 = (wx, wy, foot[2] + self.h_apex)
        T = max(math.dist(com0[:2], com1[:2]) / self.speed, 0.2)
        # ApexState's fields in order: foot, heading, stance, v_apex, dy1 (0: the waypoint is
        # where the CoM is), dy2, t, t_shws_prev
        nxt = _apex_state(foot, heading, stance_n, self.speed, 0.0, st.dy2, st.t + T, 0.5 * T)
        mid = (0.5 * (com0[0] + com1[0]), 0.5 * (com0[1] + com1[1]), 0.5 * (com0[2] + com1[2]))
        vel = ((com1[0] - com0[0]) / T, (com1[1] - com0[1]) / T)
        yield _waypoint_plan(
            foot,
            nxt,
            _line_path(com0, com1, T),
            0.5 * T,
            0.5 * T,
            st.t_shws_prev + 0.5 * T,
            self.speed,
            mid,
            vel,
            0.0,
            st.dy2,
            TRACKED,
            False,
        )

    def commit(self, res):
        self.state = res.next_state
        return res
