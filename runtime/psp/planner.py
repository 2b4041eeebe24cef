"""Online phase-space planner: one walking step (OWS) at a time in the global frame.

Each call to :meth:`PhaseSpacePlanner.step` takes the high-level action ``a_HL = (d, dtheta,
dz_foot)`` of the next keyframe, rotates the local frame at the current apex by ``dtheta``
(Fig. 6; the transformation happens at the apex, not at the switch, Fig. 13), chooses
``v_apex,n`` with Algorithm 1 (:mod:`runtime.psp.decision`), builds the closed-form sagittal and
lateral plan, checks waypoint tracking (Proposition V.1, :mod:`runtime.psp.tracking`) and returns
the foot placement and hyper-parameters for the low level (switching state, half-step times,
``T_ALIP = t_SHWS,p + t_FHWS,c``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from runtime.psp.decision import TABLE_III, DecisionParams, decide, params_for
from runtime.psp.tracking import TrackingResult, check_tracking
from specc.rom import plan_step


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


class InfeasibleStep(Exception):
    """No safe next apex velocity exists for this action (the action planner must not send it)."""


class PhaseSpacePlanner:
    """Stateful OWS planner for the online loop."""

    def __init__(
        self,
        state: ApexState | None = None,
        params: DecisionParams = TABLE_III,
        b_safety: float = 0.52,
        fine_cell: float = 2.7 / 26,
    ):
        self.state = state or ApexState()
        self.params = params
        self.b_safety = b_safety
        self.fine_cell = fine_cell
        self.history: list = []

    def step(self, d, dtheta_deg=0.0, dz_foot=0.0, dtheta_next_deg=0.0) -> OWSResult:
        """Plan one walking step for ``a_HL = (d, dtheta_deg, dz_foot)``. ``dtheta_next_deg``
        (if the next action is known) makes Proposition V.1 check ``dy2_n`` against the
        Definition V.2 range of that heading change. Raises :class:`InfeasibleStep`."""
        st = self.state
        p = params_for(dtheta_deg, self.params)
        dec = decide(d, st.v_apex, st.dy1, st.dy2, st.stance, dtheta_deg, p)
        if dec is None:
            raise InfeasibleStep(
                f"no safe v_apex,n for d={d} dtheta={dtheta_deg} from "
                f"v_apex={st.v_apex:.3f} ({st.stance:+d} stance)"
            )
        pl = plan_step(
            d,
            st.v_apex,
            dec.v_apex_n,
            dtheta_deg=dtheta_deg,
            dz_foot=dz_foot,
            h_apex=p.h_apex,
            g=p.g,
            dy2=st.dy2,
            stance=st.stance,
        )
        heading_n = st.heading + math.radians(dtheta_deg)
        c, s = math.cos(heading_n), math.sin(heading_n)
        fx, fy = pl.x_foot_n, pl.y_foot_n
        foot_n = (st.foot[0] + c * fx - s * fy, st.foot[1] + s * fx + c * fy, st.foot[2] + dz_foot)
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
            dtheta_next=math.radians(dtheta_next_deg),
            v_min=p.v_min,
            v_max=p.v_max,
        )
        nxt = ApexState(
            foot=foot_n,
            heading=heading_n,
            stance=-st.stance,
            v_apex=dec.v_apex_n,
            dy1=dec.dy1_n,
            dy2=dec.dy2_n,
            t=st.t + pl.t_fhws + pl.t_shws,
            t_shws_prev=pl.t_shws,
        )
        sx, sy = pl.x_switch, pl.y_switch
        com_sw = (
            st.foot[0] + c * sx - s * sy,
            st.foot[1] + s * sx + c * sy,
            st.foot[2] + pl.z_switch,
        )
        vel_sw = (c * pl.v_switch - s * pl.ydot_switch, s * pl.v_switch + c * pl.ydot_switch)
        res = OWSResult(
            dec.v_apex_n,
            pl.x_switch,
            pl.v_switch,
            pl.t_fhws,
            pl.t_shws,
            st.t_shws_prev + pl.t_fhws,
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
        )
        self.history.append(res)
        self.state = nxt
        return res

    def shift_waypoint(self, shift_m: float) -> None:
        """Apply the waypoint shift the action planner accepted (lateral, local frame, + = left):
        the waypoint moves, the CoM and foot stay, so ``dy1`` changes."""
        st = self.state
        self.state = replace(st, dy1=st.dy1 - st.stance * shift_m)
