"""Walking controller: ALIP foot placement + cosine-blend trajectories + whole-body QP.

Per control tick (500 Hz by default, the simulation runs at 1 kHz):
  1. state: CoM, CoM velocity, angular momentum about the stance contact (MuJoCo subtree
     momenta), feet, contact sensors;
  2. stance switching from the swing foot's touch sensor;
  3. ALIP foot placement (``alip_foothold``) for the swing foot, updated until 80% of the swing
     and then frozen (the commanded foothold);
  4. task references: swing foot (half-period cosine blend in xy, cosine rise/fall in z), torso
     (roll/pitch 0, yaw cosine-blended to the step's heading), CoM (height; horizontal
     acceleration g/h (c - p_stance) + PD to the plan, i.e. the paper's ankle-actuated CoM
     regulation), joint posture;
  5. whole-body QP (``wbc.WBC``) -> joint torques.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import mujoco
import numpy as np

from . import plan as P
from .robot import SIDES, Robot, touch
from .wbc import WBC


def g_replan(g):
    return g.replan_dist


def g_reach(g):
    return g.sagittal_reach


def rotz(th):
    c, s = math.cos(th), math.sin(th)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot_err(R, Rd):
    """Rotation vector (world frame, small-angle) that takes R toward Rd."""
    # 0.5 * sum_i R[:, i] x Rd[:, i]  (written out: numpy.cross is slow for 3-vectors)
    M = Rd @ R.T
    return 0.5 * np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]])


def cos_blend(t, T):
    """s(t), s'(t), s''(t) of the half-period cosine blend 0 -> 1 over [0, T]."""
    if t <= 0:
        return 0.0, 0.0, 0.0
    if t >= T:
        return 1.0, 0.0, 0.0
    w = math.pi / T
    return 0.5 * (1 - math.cos(w * t)), 0.5 * w * math.sin(w * t), 0.5 * w * w * math.cos(w * t)


def alip_predict(r, L, mh, lam, tau):
    """ALIP closed form: r = c - p (2D), L = (L_y, -L_x) about the contact (2D, L = m h v)."""
    c, s = math.cosh(lam * tau), math.sinh(lam * tau)
    return r * c + L * s / (mh * lam), mh * lam * r * s + L * c


def alip_foothold(
    c_now,
    p_st,
    L_now,
    c_ref,
    p_st_ref,
    L_ref,
    tau,
    Tn,
    mh,
    lam,
    foot_plan,
    heading,
    side,
    reach,
    absolute=True,
    kpos=0.0,
):
    """Nonperiodic ALIP foot placement on deviations from the plan.

    The full law picks the next foothold so that the angular momentum about the next contact
    reaches L_des at the end of the next step (duration Tn):
      r_n0 = (L_des - L_e cosh(lam Tn)) / (m h lam sinh(lam Tn)),  foothold = c_e - r_n0,
    with (c_e, L_e) the ALIP prediction at the end of the current step. Applying it to both the
    measured state and the plan's state and differencing cancels L_des, so the plan's foothold
    is kept when the robot is on plan and corrected by
      delta = (c_e - c_e_ref) + (L_e - L_e_ref) coth(lam Tn) / (m h lam).
    The computation is done in the next step's heading frame (Fig. 13 transform); the result is
    clipped to the leg's reach in that frame.
    """
    Rh = np.array([[math.cos(heading), math.sin(heading)], [-math.sin(heading), math.cos(heading)]])
    r_e, L_e = alip_predict(Rh @ (c_now - p_st), Rh @ L_now, mh, lam, tau)
    r_er, L_er = alip_predict(Rh @ (c_ref - p_st_ref), Rh @ L_ref, mh, lam, tau)
    beta = float(absolute)  # weight of the stance-foot offset (1: the full ALIP law)
    ce = beta * (Rh @ p_st) + r_e
    cer = beta * (Rh @ p_st_ref) + r_er
    delta = (1.0 + kpos) * (ce - cer) + (L_e - L_er) / (math.tanh(lam * Tn) * mh * lam)
    delta = np.clip(delta, -reach["max_correction"], reach["max_correction"])
    f = Rh @ foot_plan + delta
    rel = f - Rh @ p_st
    rel[0] = np.clip(rel[0], -reach["sagittal"], reach["sagittal"])
    lo, hi = reach["lateral"]
    if side == "left":
        rel[1] = np.clip(rel[1], lo, hi)
    else:
        rel[1] = np.clip(rel[1], -hi, -lo)
    return Rh.T @ (Rh @ p_st + rel), Rh.T @ delta


@dataclass
class Gains:
    com_kp: float = 40.0
    com_kd: float = 12.0
    ss_com_kp: float = 40.0
    ss_com_kd: float = 12.0
    z_kp: float = 100.0
    z_kd: float = 20.0
    torso_kp: float = 200.0
    torso_kd: float = 28.0
    swing_kp: float = 900.0
    swing_kd: float = 60.0
    land_depth: float = 0.0
    rel_com: bool = False
    alip_abs: float = 1.0
    alip_kpos: float = 0.0
    centroidal_L: bool = False
    ankle_absorb: float = 0.03
    max_correction: float = 0.3
    sagittal_reach: float = 0.6
    replan_dist: float = 0.05
    post_kp: float = 40.0
    post_kd: float = 12.0
    w_com_xy_ds: float = 10.0
    w_com_xy_ss: float = 10.0
    w_com_z: float = 20.0
    w_torso: float = 5.0
    w_swing: float = 20.0
    w_leg_post: float = 0.02
    w_arm_post: float = 1.0
    clearance: float = 0.08
    freeze: float = 0.8
    touch_frac: float = 0.03


@dataclass
class Log:
    t: list = field(default_factory=list)
    com: list = field(default_factory=list)
    vel: list = field(default_factory=list)
    com_ref: list = field(default_factory=list)
    vel_ref: list = field(default_factory=list)
    torso_z: list = field(default_factory=list)
    torso_rp: list = field(default_factory=list)
    mode: list = field(default_factory=list)
    step: list = field(default_factory=list)
    p_st: list = field(default_factory=list)
    heading: list = field(default_factory=list)
    touchdowns: list = field(default_factory=list)  # dicts
    stance_events: list = field(default_factory=list)


class Controller:
    def __init__(
        self,
        robot: Robot,
        plan: P.Plan,
        gains: Gains | None = None,
        ctrl_dt: float = 0.002,
        reach=None,
        use_alip: bool = True,
    ):
        self.r = robot
        self.plan = plan
        self.g = gains or Gains()
        self.dt = ctrl_dt
        self.wbc = WBC(robot, ctrl_dt=ctrl_dt)
        self.reach = reach or {
            "sagittal": g_reach(self.g),
            "lateral": (0.12, 0.45),
            "max_correction": self.g.max_correction,
        }
        self.use_alip = use_alip
        self.lam = plan.omega
        self.mh = robot.mass * plan.h
        self.k = -1  # current step index (-1: initial double support)
        self.mode = "double"
        self.t = 0.0
        self.t_step0 = 0.0  # sim time when the current single support began
        self.log = Log()
        self.q_nom = robot.d.qpos.copy()
        self.leg_dofs = []
        self.arm_dofs = []
        for name, dof in sorted(robot.dadr.items()):
            if "tarsus" in name:
                continue
            (self.arm_dofs if ("shoulder" in name or "elbow" in name) else self.leg_dofs).append(
                dof
            )
        self.post_dofs = np.array(self.leg_dofs + self.arm_dofs)
        self.post_w = np.array(
            [self.g.w_leg_post] * len(self.leg_dofs) + [self.g.w_arm_post] * len(self.arm_dofs)
        )
        self.dof_to_q = {robot.dadr[k]: robot.qadr[k] for k in robot.dadr}
        self.post_q = np.array([self.dof_to_q[d_] for d_ in self.post_dofs])
        self.heading = plan.heading0
        self.heading_prev = plan.heading0
        self.swing_side = None
        self.swing_p0 = None
        self.swing_target = None
        self.swing_cmd = None
        self.feet_actual = {s: self.wbc.sole_point(s).copy() for s in SIDES}
        self.done = False
        self.push = None  # (t0, duration, force xyz)
        self.tick_times = []
        # re-anchoring: after a landing more than g.replan_dist off the (shifted) plan, the
        # rest of the plan (footholds and CoM reference) is translated to the landed foot
        self.shift = np.zeros(2)

    # ---------------------------------------------------------------- state estimates
    def com_state(self):
        r = self.r
        mujoco.mj_subtreeVel(r.m, r.d)
        c = r.d.subtree_com[r.root].copy()
        v = r.d.subtree_linvel[r.root].copy()
        Lc = r.d.subtree_angmom[r.root].copy()
        return c, v, Lc

    def L_about(self, c, v, Lc, p):
        a = c - p
        L = self.r.mass * np.array(
            [a[1] * v[2] - a[2] * v[1], a[2] * v[0] - a[0] * v[2], a[0] * v[1] - a[1] * v[0]]
        )
        if self.g.centroidal_L:
            L = L + Lc
        return np.array([L[1], -L[0]])  # (L_y, -L_x) = m h (vx, vy) for the LIP

    def t_ref(self):
        if self.k < 0:
            return self.t
        if self.k >= len(self.plan.steps):
            return self.t_post_ref + (self.t - self.t_post0)
        ts = self.plan.t_switch[self.k]
        return ts + min(self.t - self.t_step0, self.plan.steps[self.k].T - 1e-3)

    # ---------------------------------------------------------------- plan with re-anchoring
    def _foot_plan(self, k):
        p = np.asarray(self.plan.steps[k].pos, float).copy()
        p[:2] += self.shift
        return p

    def _stance_plan(self, k):
        p = np.asarray(self.plan.stance_pos[k], float).copy()
        p[:2] += self.shift
        return p

    # ---------------------------------------------------------------- phase machine
    def _start_step(self, k):
        self.k = k
        st = self.plan.steps[k]
        self.swing_side = st.side
        self.mode = "left" if st.side == "right" else "right"
        self.t_step0 = self.t
        self.swing_p0 = self.wbc.sole_point(st.side).copy()
        self.swing_target = self._foot_plan(k)
        self.swing_cmd = self.swing_target.copy()
        self.heading_prev = self.heading
        self.heading = st.heading
        b = self.r.foot[st.side]
        R = self.r.d.xmat[b].reshape(3, 3)
        self.swing_yaw0 = math.atan2(R[1, 0], R[0, 0])
        self.log.stance_events.append({"t": round(self.t, 4), "step": k, "stance": self.mode})

    def _touchdown(self):
        st = self.plan.steps[self.k]
        p = self.wbc.sole_point(st.side).copy()
        self.feet_actual[st.side] = p
        self.log.touchdowns.append(
            {
                "step": self.k,
                "side": st.side,
                "t": round(self.t, 4),
                "t_plan": round(self.plan.t_switch[self.k] + st.T, 4),
                "planned": [float(x) for x in st.pos],
                "commanded": [float(x) for x in self.swing_cmd],
                "landed": [float(x) for x in p],
                "alip_delta": [float(x) for x in getattr(self, "alip_delta", (0.0, 0.0))],
            }
        )
        dev = p[:2] - self._foot_plan(self.k)[:2]
        if np.linalg.norm(dev) > g_replan(self.g):
            self.shift = self.shift + dev
            self.log.stance_events.append(
                {"t": round(self.t, 4), "replan_shift": [round(float(x), 4) for x in self.shift]}
            )
        if self.k + 1 < len(self.plan.steps):
            self._start_step(self.k + 1)
        else:
            self.k = len(self.plan.steps)
            self.mode = "double"
            self.swing_side = None
            self.t_post0 = self.t
            self.t_post_ref = self.plan.t_switch[-1] + self.plan.steps[-1].T

    # ---------------------------------------------------------------- one tick
    def step(self):
        t0 = time.perf_counter()
        self._step()
        self.tick_times.append(time.perf_counter() - t0)

    def _step(self):
        r, d, g = self.r, self.r.d, self.g
        c, v, Lc = self.com_state()
        # phase transitions
        if self.k < 0 and self.plan.steps and self.t >= self.plan.t_pre:
            self._start_step(0)
        elif self.swing_side is not None:
            st = self.plan.steps[self.k]
            ts = self.t - self.t_step0
            if ts > 0.5 * st.T and touch(r, self.swing_side) > g.touch_frac * r.mass * 9.81:
                self._touchdown()
        tr = self.t_ref()
        c_ref, v_ref, a_ref = P.ref_at(self.plan, tr)
        if self.shift.any():
            c_ref = c_ref.copy()
            c_ref[:2] += self.shift
        tasks = []
        Jcom = self.wbc.com_jac()
        zero3 = np.zeros(3)
        if self.swing_side is None:
            a_xy = a_ref[:2] + g.com_kp * (c_ref[:2] - c[:2]) + g.com_kd * (v_ref[:2] - v[:2])
            w_xy = g.w_com_xy_ds
        else:
            stance = "left" if self.swing_side == "right" else "right"
            p_st = self.wbc.sole_point(stance)
            p_ref = self._stance_plan(self.k)
            e_c = (c_ref[:2] - p_ref[:2]) - (c[:2] - p_st[:2]) if g.rel_com else c_ref[:2] - c[:2]
            a_xy = (
                (9.81 / self.plan.h) * (c[:2] - p_st[:2])
                + g.ss_com_kp * e_c
                + g.ss_com_kd * (v_ref[:2] - v[:2])
            )
            w_xy = g.w_com_xy_ss
        a_z = a_ref[2] + g.z_kp * (c_ref[2] - c[2]) + g.z_kd * (v_ref[2] - v[2])
        tasks.append(
            (Jcom, zero3, np.array([a_xy[0], a_xy[1], a_z]), np.array([w_xy, w_xy, g.w_com_z]))
        )
        # torso orientation
        yaw_d = self.heading
        if self.swing_side is not None:
            s, _, _ = cos_blend(self.t - self.t_step0, self.plan.steps[self.k].T)
            yaw_d = self.heading_prev + s * (self.heading - self.heading_prev)
        Rt = d.xmat[r.torso].reshape(3, 3)
        J, jd = self.wbc.body_jac(r.torso, d.xpos[r.torso])
        w_t = J[3:] @ d.qvel
        a_t = g.torso_kp * rot_err(Rt, rotz(yaw_d)) - g.torso_kd * w_t
        tasks.append((J[3:], jd[3:], a_t, g.w_torso))
        # swing foot
        if self.swing_side is not None:
            st = self.plan.steps[self.k]
            T = st.T
            ts = self.t - self.t_step0
            stance = "left" if self.swing_side == "right" else "right"
            p_st = self.wbc.sole_point(stance)
            if ts < g.freeze * T:
                # pivot of the ALIP prediction: the planned stance foothold, moved with the
                # actual foot only beyond what the ankle can absorb (g.ankle_absorb)
                p_plan_st = self._stance_plan(self.k)[:2]
                off = p_st[:2] - p_plan_st
                piv = p_plan_st + off - np.clip(off, -g.ankle_absorb, g.ankle_absorb)
                L_now = self.L_about(c, v, Lc, np.array([piv[0], piv[1], p_st[2]]))
                L_ref = self.mh * v_ref[:2]
                Tn = self.plan.steps[self.k + 1].T if self.k + 1 < len(self.plan.steps) else T
                tau = max(T - ts, 0.0)
                f, _ = alip_foothold(
                    c[:2],
                    piv,
                    L_now,
                    c_ref[:2],
                    p_plan_st,
                    L_ref,
                    tau,
                    Tn,
                    self.mh,
                    self.lam,
                    self._foot_plan(self.k)[:2],
                    st.heading,
                    self.swing_side,
                    self.reach,
                    absolute=g.alip_abs,
                    kpos=g.alip_kpos,
                )
                self.alip_delta = f - self._foot_plan(self.k)[:2]
                if self.use_alip:
                    self.swing_cmd = np.array([f[0], f[1], st.pos[2]])
            tgt = self.swing_cmd.copy()
            tgt[2] -= g.land_depth
            dz = tgt[2] - self.swing_p0[2]
            if dz > 0.02:  # step up: lift first, then move over the edge
                t_a, t_b = 0.3 * T, T
            elif dz < -0.02:  # step down: clear the edge first, then descend
                t_a, t_b = 0.0, 0.7 * T
            else:
                t_a, t_b = 0.0, T
            s, sd, sdd = cos_blend(ts - t_a, t_b - t_a)
            pd = self.swing_p0 + s * (tgt - self.swing_p0)
            vd = sd * (tgt - self.swing_p0)
            ad = sdd * (tgt - self.swing_p0)
            zt = max(self.swing_p0[2], tgt[2]) + g.clearance
            if ts < 0.5 * T:
                s2, sd2, sdd2 = cos_blend(ts, 0.5 * T)
                pd[2] = self.swing_p0[2] + s2 * (zt - self.swing_p0[2])
                vd[2] = sd2 * (zt - self.swing_p0[2])
                ad[2] = sdd2 * (zt - self.swing_p0[2])
            else:
                s2, sd2, sdd2 = cos_blend(ts - 0.5 * T, 0.5 * T)
                pd[2] = zt + s2 * (tgt[2] - zt)
                vd[2] = sd2 * (tgt[2] - zt)
                ad[2] = sdd2 * (tgt[2] - zt)
                if ts > T:  # late: keep descending slowly until contact
                    pd[2] = tgt[2] - 0.2 * (ts - T)
                    vd[2] = -0.2
            b = r.foot[self.swing_side]
            p = self.wbc.sole_point(self.swing_side)
            J, jd = self.wbc.body_jac(b, p)
            vel = J @ d.qvel
            a_p = ad + g.swing_kp * (pd - p) + g.swing_kd * (vd - vel[:3])
            Rf = d.xmat[b].reshape(3, 3)
            sy, _, _ = cos_blend(ts, 0.7 * T)
            yaw_f = self.swing_yaw0 + sy * (self._wrap(st.heading - self.swing_yaw0))
            a_r = g.swing_kp * rot_err(Rf, rotz(yaw_f)) - g.swing_kd * vel[3:]
            tasks.append((J, jd, np.concatenate([a_p, a_r]), g.w_swing))
        # posture
        qe = self.q_nom[self.post_q] - d.qpos[self.post_q]
        qde = -d.qvel[self.post_dofs]
        a_post = g.post_kp * qe + g.post_kd * qde
        # hip yaw follows heading difference of the leg: leave it to the swing-foot task
        tau, _ = self.wbc.solve(self.mode, tasks, (self.post_dofs, a_post, self.post_w))
        d.ctrl[:] = tau
        # log
        self.log.t.append(round(self.t, 4))
        self.log.com.append(c.tolist())
        self.log.vel.append(v.tolist())
        self.log.com_ref.append(c_ref.tolist())
        self.log.vel_ref.append(v_ref.tolist())
        self.log.torso_z.append(float(d.xpos[r.torso][2]))
        zt = Rt[:, 2]
        self.log.torso_rp.append(float(math.degrees(math.acos(max(-1.0, min(1.0, zt[2]))))))
        self.log.mode.append(self.mode)
        self.log.step.append(self.k)
        if self.swing_side is not None:
            self.log.p_st.append(
                self.wbc.sole_point("left" if self.swing_side == "right" else "right").tolist()
            )
        else:
            self.log.p_st.append(
                (0.5 * (self.wbc.sole_point("left") + self.wbc.sole_point("right"))).tolist()
            )
        self.log.heading.append(float(self.heading))

    @staticmethod
    def _wrap(a):
        return (a + math.pi) % (2 * math.pi) - math.pi
