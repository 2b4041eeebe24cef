"""Online phase-space planner: one walking step (OWS) at a time in the global frame.

Each call to :meth:`PhaseSpacePlanner.step` takes the high-level action ``a_HL = (d, dtheta,
dz_foot)`` of the next keyframe, rotates the local frame at the current apex by ``dtheta``
(Fig. 6; the transformation happens at the apex, not at the switch, Fig. 13), chooses
``v_apex,n`` with Algorithm 1 (:mod:`runtime.psp.decision`), builds the closed-form sagittal and
lateral plan, checks waypoint tracking (Proposition V.1, :mod:`runtime.psp.tracking`) and returns
the foot placement and hyper-parameters for the low level (switching state, half-step times,
``T_ALIP = t_SHWS,p + t_FHWS,c``).

The plan of the chosen sample is the one Algorithm 1 has already computed in closed form
(:class:`runtime.psp.decision.Decision`), so a step costs one decision; ``specc.rom.plan_step``
builds the same plan independently (the tests compare them). :class:`StepGeometry` replays the
plan's CoM trajectory at any time of the step (the ROM playback of the TAMP loop).

The waypoint geometry (``b_safety`` of Definition V.1, the fine cell that quantises the waypoint
shift of Fig. 15) belongs to the world the robot walks in; the planner has none unless it is
given one (the TAMP loop passes the artifact's).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from runtime.psp.decision import (
    TABLE_III,
    DecisionParams,
    initial_state,
    params_for,
    positional,
    prepare,
    ranked,
)
from runtime.psp.tracking import TrackingResult, check_tracking
from specc.rom import band_target


@dataclass(frozen=True)
class ApexState:
    """The robot at a CoM apex, in the global frame."""

    foot: tuple = (0.0, 0.0, 0.0)  # stance foot position (x, y, z)
    heading: float = 0.0  # radians, sagittal direction of the local frame
    stance: int = 1  # +1 left, -1 right
    v_apex: float = 0.45
    dy1: float = 0.10  # lateral CoM-to-waypoint offset magnitude (towards the stance foot)
    dy2: float = 0.14  # lateral CoM-to-foot distance magnitude
    t: float = 0.0  # time at this apex
    t_shws_prev: float = 0.0

    def com(self, h_apex=0.985):
        c, s = math.cos(self.heading), math.sin(self.heading)
        r = -self.stance * self.dy2  # y_com - y_foot in the local frame
        return (self.foot[0] - s * r, self.foot[1] + c * r, self.foot[2] + h_apex)

    def waypoint(self):
        c, s = math.cos(self.heading), math.sin(self.heading)
        r = -self.stance * (self.dy1 + self.dy2)
        return (self.foot[0] - s * r, self.foot[1] + c * r)


@dataclass(frozen=True)
class StepGeometry:
    """The closed-form plan of one step in its step frame (origin: the current stance foot,
    x along the new heading), enough to replay the CoM at any time (ROM playback)."""

    origin: tuple  # current stance foot (x, y, z), global
    heading: float  # heading of the step frame (the new heading), radians
    omega: float
    x0: float
    xdot0: float
    y0: float
    ydot0: float
    x_switch: float
    v_switch: float
    y_switch: float
    ydot_switch: float
    x_foot_n: float  # = the next apex, sagittally
    y_foot_n: float
    t_fhws: float
    t_shws: float
    slope: float  # CoM line z = h_apex + slope x above the current foot
    h_apex: float

    @property
    def duration(self) -> float:
        return self.t_fhws + self.t_shws

    def local(self, t: float):
        """CoM ``(x, y, z, xdot, ydot)`` in the step frame at time ``t`` from the apex."""
        w = self.omega
        if t <= self.t_fhws:
            c, s = math.cosh(w * t), math.sinh(w * t)
            x = self.x0 * c + self.xdot0 / w * s
            xd = self.x0 * w * s + self.xdot0 * c
            y = self.y0 * c + self.ydot0 / w * s
            yd = self.y0 * w * s + self.ydot0 * c
        else:
            u = min(t, self.duration) - self.t_fhws
            c, s = math.cosh(w * u), math.sinh(w * u)
            ux, uy = self.x_switch - self.x_foot_n, self.y_switch - self.y_foot_n
            x = self.x_foot_n + ux * c + self.v_switch / w * s
            xd = ux * w * s + self.v_switch * c
            y = self.y_foot_n + uy * c + self.ydot_switch / w * s
            yd = uy * w * s + self.ydot_switch * c
        return x, y, self.h_apex + self.slope * x, xd, yd

    def com(self, t: float):
        """CoM ``(x, y, z)`` and velocity ``(vx, vy)`` in the global frame at time ``t``."""
        x, y, z, xd, yd = self.local(t)
        c, s = math.cos(self.heading), math.sin(self.heading)
        o = self.origin
        return (
            (o[0] + c * x - s * y, o[1] + s * x + c * y, o[2] + z),
            (c * xd - s * yd, s * xd + c * yd),
        )


@dataclass(frozen=True)
class OWSResult:
    """The plan of one walking step (global frame unless noted)."""

    v_apex_n: float
    x_switch: float  # step frame: from the current foot
    v_switch: float
    t_fhws: float
    t_shws: float
    t_alip: float  # t_SHWS of the previous step + t_FHWS of this one (Sec. VIII-A)
    foot_n: tuple  # next foot, global (x, y, z)
    foot_n_local: tuple  # next foot, step frame (x, y)
    dy1_n: float
    dy2_n: float
    step_width: float
    tracking: TrackingResult
    next_state: ApexState
    cost: float
    n_viable: int
    com_switch: tuple = ()  # CoM at the switch, global (x, y, z)
    vel_switch: tuple = ()  # CoM velocity at the switch, global (vx, vy): the ALIP target
    #                         expressed in the world frame, so no frame bookkeeping is needed
    #                         between the turning step's frame and the current one (Fig. 13)
    geometry: StepGeometry | None = None
    leg_crossing: bool = False  # planned without the lateral leg-crossing condition


_apex_state = positional(ApexState)
_step_geometry = positional(StepGeometry)
_ows_result = positional(OWSResult)


class InfeasibleStep(Exception):
    """No safe next apex velocity exists for this action (the action planner must not send it)."""


class PhaseSpacePlanner:
    """Stateful OWS planner for the online loop.

    ``params`` (straight walking) and ``steering`` (steps with a heading change; default: Table
    III's switch of :func:`runtime.psp.decision.params_for`) are Algorithm 1's parameters;
    ``b_safety`` and ``fine_cell`` the waypoint geometry of the world (None: Definition V.1 is
    not checked and waypoint shifts are not quantised). ``kernel`` (``specc.rom.Kernel``, the
    artifact's ``fine.lateral_kernel``): only samples whose next apex state is in the kernel
    are candidates, so every keyframe of the action games' library stays executable (None:
    every safe sample)."""

    def __init__(
        self,
        state: ApexState | None = None,
        params: DecisionParams = TABLE_III,
        b_safety: float | None = None,
        fine_cell: float | None = None,
        steering: DecisionParams | None = None,
        kernel=None,
    ):
        self.state = state or ApexState()
        self.params = params
        self.steering = steering
        self.b_safety = b_safety
        self.fine_cell = fine_cell
        self.kernel = kernel
        self.history: list = []
        prepare(params, self._params(1.0))  # the generated sweeps, before the first decision

    def _params(self, dtheta_deg) -> DecisionParams:
        if dtheta_deg != 0 and self.steering is not None:
            return self.steering
        return params_for(dtheta_deg, self.params)

    def step(self, d, dtheta_deg=0.0, dz_foot=0.0, dtheta_next_deg=0.0) -> OWSResult:
        """Plan one walking step for ``a_HL = (d, dtheta_deg, dz_foot)`` and take it.
        ``dtheta_next_deg`` (if the next action is known) makes Proposition V.1 check ``dy2_n``
        against the Definition V.2 range of that heading change. Raises
        :class:`InfeasibleStep`."""
        for res in self.candidates(d, dtheta_deg, dz_foot, dtheta_next_deg):
            return self.commit(res)
        raise self._infeasible(d, dtheta_deg)

    def _infeasible(self, d, dtheta_deg) -> InfeasibleStep:
        st = self.state
        return InfeasibleStep(
            f"no safe v_apex,n for d={d} dtheta={dtheta_deg} from v_apex={st.v_apex:.3f} "
            f"({st.stance:+d} stance)"
        )

    def candidates(self, d, dtheta_deg=0.0, dz_foot=0.0, dtheta_next_deg=0.0, cross=False):
        """The plans of every safe sample of Algorithm 1, cheapest first, lazily, none taken
        yet (:meth:`commit` takes one). Empty when the action is infeasible. ``cross``: also
        samples that only break the lateral leg-crossing condition (flagged
        ``leg_crossing``)."""
        st = self.state
        p = self._params(dtheta_deg)
        dth = math.radians(dtheta_deg) if dtheta_deg else 0.0
        x0, xd0, y0, yd0, _ = initial_state(st.v_apex, st.dy1, st.dy2, dth, st.stance)
        X = x0 + d
        slope = dz_foot / X
        heading_n = st.heading + dth
        c, s = math.cos(heading_n), math.sin(heading_n)
        dth_next = math.radians(dtheta_next_deg)
        ox, oy, oz = st.foot
        kern = self.kernel
        label = band_target(dtheta_deg, st.stance) if kern is not None else None
        for dec in ranked(d, st.v_apex, st.dy1, st.dy2, st.stance, dtheta_deg, p, cross):
            if kern is not None and not kern.contains(label, -st.stance, dec.v_apex_n, dec.dy2_n):
                continue  # the next keyframe of the library might have no safe sample
            fx, fy = X, dec.y_foot_n
            foot_n = (ox + c * fx - s * fy, oy + s * fx + c * fy, oz + dz_foot)
            trk = check_tracking(
                dec.dy1_n,
                dec.dy2_n,
                st.dy1,
                st.dy2,
                self.b_safety,
                p.dy1_d,
                stance_n=-st.stance,
                fine_cell=self.fine_cell,
                omega=p.omega,
                dtheta_next=dth_next,
                v_min=p.v_min,
                v_max=p.v_max,
            )
            nxt = _apex_state(
                foot_n,
                heading_n,
                -st.stance,
                dec.v_apex_n,
                dec.dy1_n,
                dec.dy2_n,
                st.t + dec.t_fhws + dec.t_shws,
                dec.t_shws,
            )
            sx, sy = dec.x_switch, dec.y_switch
            com_sw = (ox + c * sx - s * sy, oy + s * sx + c * sy, oz + p.h_apex + slope * sx)
            vel_sw = (
                c * dec.v_switch - s * dec.ydot_switch,
                s * dec.v_switch + c * dec.ydot_switch,
            )
            geo = _step_geometry(
                st.foot,
                heading_n,
                p.omega,
                x0,
                xd0,
                y0,
                yd0,
                dec.x_switch,
                dec.v_switch,
                dec.y_switch,
                dec.ydot_switch,
                X,
                dec.y_foot_n,
                dec.t_fhws,
                dec.t_shws,
                slope,
                p.h_apex,
            )
            yield _ows_result(
                dec.v_apex_n,
                dec.x_switch,
                dec.v_switch,
                dec.t_fhws,
                dec.t_shws,
                st.t_shws_prev + dec.t_fhws,
                foot_n,
                (fx, fy),
                dec.dy1_n,
                dec.dy2_n,
                dec.step_width,
                trk,
                nxt,
                dec.cost,
                dec.n_viable,
                com_sw,
                vel_sw,
                geo,
                cross,
            )

    def commit(self, res: OWSResult) -> OWSResult:
        """Take the step planned in ``res`` (one of :meth:`candidates` of the current state)."""
        self.history.append(res)
        self.state = res.next_state
        return res

    def shift_waypoint(self, shift_m: float) -> None:
        """Apply the waypoint shift the action planner accepted (lateral, local frame, + = left):
        the waypoint moves, the CoM and foot stay, so ``dy1`` changes."""
        st = self.state
        self.state = replace(st, dy1=st.dy1 - st.stance * shift_m)

    def set_waypoint(self, point) -> float:
        """Re-anchor the waypoint line at ``point`` (global x, y; the high-level waypoint of
        this keyframe): ``dy1`` becomes the lateral offset of the CoM from the line through it
        along the heading. Returns the point's sagittal offset from the apex (m, + ahead),
        which the planner does not track."""
        st = self.state
        c, s = math.cos(st.heading), math.sin(st.heading)
        ex, ey = point[0] - st.foot[0], point[1] - st.foot[1]
        lat = -s * ex + c * ey  # left of the heading, from the foot
        self.state = replace(st, dy1=-st.stance * lat - st.dy2)
        return c * ex + s * ey
