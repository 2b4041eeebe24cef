"""Walking controller: ALIP foot placement + cosine-blend references + whole-body QP.

Per control tick (500 Hz; the simulation runs at 1 kHz):
  1. state: CoM, CoM velocity, angular momentum about the stance contact (MuJoCo subtree
     momenta), feet, contact forces;
  2. phases of the online gait (``gait.Gait``): weight shift, touchdown of the swing foot
     (normal force above ``touch_frac`` of the weight after half the step), stop;
  3. ALIP foot placement (``alip_foothold``) for the swing foot, updated until 80% of the
     swing and then frozen (the commanded foothold);
  4. task references: swing foot (half-period cosine blend in xy, cosine rise/fall in z above
     the ground under its path), torso (roll/pitch 0, yaw cosine-blended to the step's
     heading), CoM (height; horizontal acceleration g/h (c - p_stance) + PD to the reference,
     the paper's ankle-actuated CoM regulation), joint posture;
  5. whole-body QP (``wbc.WBC``) -> joint torques -> actuator commands.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import mujoco
import numpy as np

from .bias import PointBias
from .gait import Gait, cos_blend, other
from .robot import SIDES, Robot
from .wbc import WBC, Tasks

__all__ = ["Controller", "Gains", "alip_foothold", "alip_predict", "cos_blend"]


def yaw_err(R, yaw):
    """Rotation vector (world frame, small-angle) taking R toward the yaw-only rotation
    Rd = Rz(yaw): ``0.5 vee(Rd R' - R Rd')``, in plain floats (it runs for the torso and the
    swing sole every control tick); R the 9 entries of a rotation, row-major as MuJoCo's
    ``xmat``."""
    c, s = math.cos(yaw), math.sin(yaw)
    r0, r1, r2, r3, r4, r5, r6, r7, _ = R
    return (
        0.5 * (r5 - s * r6 - c * r7),
        0.5 * (c * r6 - s * r7 - r2),
        0.5 * (s * r0 + c * r1 - c * r3 + s * r4),
    )


def yaw_of(R) -> float:
    return math.atan2(R[1, 0], R[0, 0])


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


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
    # plain floats (this runs every control tick); Rh = [[ch, sh], [-sh, ch]] into the frame
    ch, sh = math.cos(heading), math.sin(heading)

    def fr(x, y):  # world -> heading frame
        return ch * x + sh * y, -sh * x + ch * y

    co, si = math.cosh(lam * tau), math.sinh(lam * tau)
    beta = float(absolute)  # weight of the stance-foot offset (1: the full ALIP law)
    k_cot = 1.0 / (math.tanh(lam * Tn) * mh * lam)
    px, py = fr(p_st[0], p_st[1])
    prx, pry = fr(p_st_ref[0], p_st_ref[1])
    rx, ry = fr(c_now[0] - p_st[0], c_now[1] - p_st[1])
    Lx, Ly = fr(L_now[0], L_now[1])
    rrx, rry = fr(c_ref[0] - p_st_ref[0], c_ref[1] - p_st_ref[1])
    Lrx, Lry = fr(L_ref[0], L_ref[1])
    mc = reach["max_correction"]
    delta = []
    for r, L, rr, Lr, p, pr in ((rx, Lx, rrx, Lrx, px, prx), (ry, Ly, rry, Lry, py, pry)):
        ce = beta * p + r * co + L * si / (mh * lam)  # predicted CoM at the step end
        cer = beta * pr + rr * co + Lr * si / (mh * lam)
        Le = mh * lam * r * si + L * co
        Ler = mh * lam * rr * si + Lr * co
        dl = (1.0 + kpos) * (ce - cer) + (Le - Ler) * k_cot
        delta.append(min(max(dl, -mc), mc))
    fx, fy = fr(foot_plan[0], foot_plan[1])
    relx = min(max(fx + delta[0] - px, -reach["sagittal"]), reach["sagittal"])
    lo, hi = reach["lateral"]
    rely = fy + delta[1] - py
    rely = min(max(rely, lo), hi) if side == "left" else min(max(rely, -hi), -lo)
    wx, wy = px + relx, py + rely
    f = np.array([ch * wx - sh * wy, sh * wx + ch * wy])  # back to the world frame
    return f, np.array([ch * delta[0] - sh * delta[1], sh * delta[0] + ch * delta[1]])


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
    alip_kpos: float = 0.0
    centroidal_L: bool = False
    ankle_absorb: float = 0.03
    post_kp: float = 40.0
    post_kd: float = 12.0
    w_com_xy_ds: float = 10.0
    w_com_xy_ss: float = 10.0
    w_com_z: float = 20.0
    w_torso: float = 5.0
    w_swing: float = 20.0
    w_leg_post: float = 0.02
    w_arm_post: float = 1.0
    freeze: float = 0.8
    alip_mpc: bool = False  # foot placement by ALIP-MPC (alip_mpc.py) instead of the closed form
    mpc_every: int = 10  # MPC re-solved every this many control ticks during the swing
    mpc_horizon: int = 2


class Controller:
    def __init__(
        self,
        robot: Robot,
        gait: Gait,
        gains: Gains | None = None,
        ground=None,
        use_alip: bool = True,
        wbc: WBC | None = None,
    ):
        self.r = robot
        self.gait = gait
        self.g = gains or Gains()
        p = robot.params
        self.p = p
        self.wbc = wbc or WBC(robot)
        self.reach = {
            "sagittal": p.sagittal_reach,
            "lateral": (p.lateral_min, p.lateral_max),
            "max_correction": p.max_correction,
        }
        self.ground = ground or (lambda x, y: 0.0)
        self.use_alip = use_alip
        self.mh = robot.mass * gait.h
        self.lam = gait.omega
        self.q_nom = robot.d.qpos.copy()
        m = robot.m
        # posture: every actuated joint; legs weakly, the upper body (arms) firmly
        act = np.sort(robot.act_dof)
        upper = set(robot.upper_dofs.tolist())
        self.post_dofs = act
        self.post_w = np.array(
            [self.g.w_arm_post if x in upper else self.g.w_leg_post for x in act]
        )
        dof_q = {int(m.jnt_dofadr[j]): int(m.jnt_qposadr[j]) for j in range(m.njnt)}
        self.post_q = np.array([dof_q[int(x)] for x in act])
        self._q_post = self.q_nom[self.post_q]  # the posture's targets
        self.swing_p0 = None
        self.swing_cmd = None
        self.swing_yaw0 = 0.0
        self.z_apex = 0.0
        self.alip_delta = np.zeros(2)
        self.tasks = Tasks(m.nv)
        # Jdot qd of the torso and both soles: one call of generated C per tick (bias.py)
        self._bias = PointBias(
            m,
            [robot.torso] + [robot.feet[f].body for f in SIDES],
            [np.zeros(3)] + [robot.feet[f].p for f in SIDES],
            frames=[np.eye(3)] + [robot.feet[f].R for f in SIDES],
        )
        self._bias_row = {f: 1 + i for i, f in enumerate(SIDES)}
        self._mpc = None
        self.keepout: list = []  # half-planes (n_x, n_y, d): footholds kept in n . f <= d
        self._mpc_tick = 0
        self._mpc_f = None
        self.events: list[dict] = []
        self.push = None
        self.tick_times: list[float] = []
        self.t = 0.0

    # ---------------------------------------------------------------- state
    def com_state(self):
        r = self.r
        mujoco.mj_subtreeVel(r.m, r.d)
        return (
            r.d.subtree_com[r.root].copy(),
            r.d.subtree_linvel[r.root].copy(),
            r.d.subtree_angmom[r.root].copy(),
        )

    def L_about(self, c, v, Lc, p):
        """(L_y, -L_x) of the angular momentum about p = m h (vx, vy) for the LIP, in floats:
        c, v the CoM and its velocity, Lc the centroidal momentum (used with
        ``Gains.centroidal_L``)."""
        cx, cy, cz = c.tolist()
        vx, vy, vz = v.tolist()
        ax, ay, az = cx - p[0], cy - p[1], cz - p[2]
        m = self.r.mass
        Lx, Ly = m * (ay * vz - az * vy), m * (az * vx - ax * vz)
        if self.g.centroidal_L:
            Lx, Ly = Lx + float(Lc[0]), Ly + float(Lc[1])
        return np.array((Ly, -Lx))

    # ---------------------------------------------------------------- phases
    def _start_swing(self):
        gt = self.gait
        self._mpc_tick = 0
        st = gt.current
        self.swing_p0 = self.r.sole_point(st.side).copy()
        self.swing_cmd = gt.planned(st)
        _, R = self.r.sole(st.side)
        self.swing_yaw0 = yaw_of(R)
        # apex above the higher foothold and the ground under the straight path
        p0, p1 = self.swing_p0, self.swing_cmd
        zs = [self.ground(*(p0[:2] + s * (p1[:2] - p0[:2]))) for s in np.linspace(0, 1, 9)]
        self.z_apex = max(p0[2], p1[2], *zs) + self.p.clearance

    @property
    def mpc(self):
        """The ALIP-MPC, in use with ``Gains.alip_mpc`` or whenever keep-out half-planes are
        set (the closed form cannot respect them)."""
        if self._mpc is None and (self.g.alip_mpc or self.keepout):
            from .alip_mpc import AlipMPC

            self._mpc = AlipMPC(self.mh, self.lam, horizon=self.g.mpc_horizon)
        return self._mpc if (self.g.alip_mpc or self.keepout) else None

    def _mpc_foothold(self, c, piv, L_now, c_ref, v_ref, p_plan_st, tau):
        """ALIP-MPC foothold for the current swing (alip_mpc.AlipMPC) over the next steps."""
        gt = self.gait
        steps = [gt.current, *gt.queue[: self.mpc.N - 1]]
        Ts = [tau] + [s.T for s in steps[1:]]
        Ts.append(gt.queue[len(steps) - 1].T if len(gt.queue) >= len(steps) else steps[-1].T)
        f = self.mpc.solve(
            np.concatenate([c[:2] - piv, L_now]),
            np.concatenate([c_ref[:2] - p_plan_st, self.mh * v_ref[:2]]),
            piv,
            p_plan_st,
            np.array([gt.planned(s)[:2] for s in steps]),
            np.array(Ts),
            np.array([s.heading for s in steps]),
            np.array([self.reach["sagittal"], *self.reach["lateral"]]),
            np.array([1.0 if s.side == "left" else -1.0 for s in steps]),
            self.keepout,
            self.p.b_safety,
        )
        return None if f is None else f[0]

    def _touchdown(self, t):
        st = self.gait.current
        ev = self.gait.touchdown(t, self.r.sole_point(st.side))
        _, R = self.r.sole(st.side)
        ev["yaw"] = yaw_of(R)
        ev["commanded"] = self.swing_cmd.copy()
        ev["alip_delta"] = self.alip_delta.copy()
        ev["t_planned_T"] = st.T
        self.events.append(ev)
        if self.gait.phase == "single":
            self._start_swing()

    # ---------------------------------------------------------------- one tick
    def step(self, t):
        t0 = time.perf_counter()
        self.t = t
        self._step(t)
        self.tick_times.append(time.perf_counter() - t0)

    def _step(self, t):
        r, d, g, gt = self.r, self.r.d, self.g, self.gait
        m = r.m
        c, v, Lc = self.com_state()
        bias, _ = self._bias(d)  # Jdot qd of the torso and the soles; the soles' poses
        pose = self._bias.pose
        if gt.update(t):
            self._start_swing()
        elif gt.phase == "single":
            ts = gt.t_step(t)
            if (
                ts > 0.5 * gt.current.T
                and r.touch(gt.swing_side) > self.p.touch_frac * r.mass * 9.81
            ):
                self._touchdown(t)
        c_ref, v_ref, a_ref = gt.com_ref(t)
        self.c_ref, self.v_ref = c_ref, v_ref
        T = self.tasks
        T.clear()
        swing = gt.swing_side
        # CoM: ankle-actuated regulation in single support, PD to the reference in double
        k = T.rows(3)
        mujoco.mj_jacSubtreeCom(m, d, T.J[k], r.root)
        (cx, cy, cz), (vx, vy, vz) = c.tolist(), v.tolist()
        (rx, ry, rz), (ux, uy, uz), (ax, ay, az) = c_ref.tolist(), v_ref.tolist(), a_ref.tolist()
        if swing is None:
            kp, kd = g.com_kp, g.com_kd
            a_x = ax + kp * (rx - cx) + kd * (ux - vx)
            a_y = ay + kp * (ry - cy) + kd * (uy - vy)
            w_xy = g.w_com_xy_ds
        else:
            px, py, _ = pose[self._bias_row[other(swing)], :3].tolist()
            kp, kd, gh = g.ss_com_kp, g.ss_com_kd, 9.81 / gt.h
            a_x = gh * (cx - px) + kp * (rx - cx) + kd * (ux - vx)
            a_y = gh * (cy - py) + kp * (ry - cy) + kd * (uy - vy)
            w_xy = g.w_com_xy_ss
        T.jd[k] = 0.0
        T.a[k] = (a_x, a_y, az + g.z_kp * (rz - cz) + g.z_kd * (uz - vz))
        T.w[k] = (w_xy, w_xy, g.w_com_z)
        # torso orientation: roll = pitch = 0, yaw blended to the step's heading
        yaw_d = gt.heading
        if swing is not None:
            s, _, _ = cos_blend(gt.t_step(t), gt.current.T)
            yaw_d = gt.heading_prev + s * wrap(gt.heading - gt.heading_prev)
        k = T.rows(3)
        mujoco.mj_jac(m, d, None, T.J[k], d.xpos[r.torso], r.torso)
        T.jd[k] = bias[0, 3:]
        ex, ey, ez = yaw_err(d.xmat[r.torso].tolist(), yaw_d)
        wx, wy, wz = self._bias.vel[0, 3:].tolist()  # the torso's angular velocity
        kp, kd = g.torso_kp, g.torso_kd
        T.a[k] = (kp * ex - kd * wx, kp * ey - kd * wy, kp * ez - kd * wz)
        T.w[k] = g.w_torso
        if swing is not None:
            self._swing_task(t, c, v, Lc, c_ref, v_ref, bias, pose)
        qe = self._q_post - d.qpos[self.post_q]
        a_post = g.post_kp * qe - g.post_kd * d.qvel[self.post_dofs]
        ctrl, _ = self.wbc.solve(gt.mode, T, (self.post_dofs, a_post, self.post_w))
        d.ctrl[:] = ctrl

    def _swing_task(self, t, c, v, Lc, c_ref, v_ref, bias, pose):
        r, d, g, gt = self.r, self.r.d, self.g, self.gait
        st = gt.current
        T = st.T
        ts = gt.t_step(t)
        stance = other(st.side)
        p_st = pose[self._bias_row[stance], :3]
        planned = gt.planned(st)
        if ts < g.freeze * T:
            # pivot of the ALIP prediction: the planned stance foothold, moved with the actual
            # foot only beyond what the ankle can absorb (g.ankle_absorb)
            p_plan_st = gt.feet[stance][:2]
            (sx, sy, sz), (qx, qy) = p_st.tolist(), p_plan_st.tolist()
            ox, oy, aa = sx - qx, sy - qy, g.ankle_absorb
            px, py = qx + ox - min(max(ox, -aa), aa), qy + oy - min(max(oy, -aa), aa)
            piv = np.array((px, py))
            L_now = self.L_about(c, v, Lc, (px, py, sz))
            if self.mpc is not None:
                if self._mpc_tick % g.mpc_every == 0:
                    self._mpc_f = self._mpc_foothold(
                        c, piv, L_now, c_ref, v_ref, p_plan_st, max(T - ts, 0.0)
                    )
                self._mpc_tick += 1
                f = self._mpc_f
            if self.mpc is None or f is None:
                f, _ = alip_foothold(
                    c[:2],
                    piv,
                    L_now,
                    c_ref[:2],
                    p_plan_st,
                    self.mh * v_ref[:2],
                    max(T - ts, 0.0),
                    gt.next_T(),
                    self.mh,
                    self.lam,
                    planned[:2],
                    st.heading,
                    st.side,
                    self.reach,
                    kpos=g.alip_kpos,
                )
            self.alip_delta = f - planned[:2]
            if self.use_alip:
                self.swing_cmd = np.array([f[0], f[1], planned[2]])
        tgt = self.swing_cmd
        p0 = self.swing_p0
        dz = tgt[2] - p0[2]
        if dz > 0.02:  # step up: lift first, then move over the edge
            t_a, t_b = 0.3 * T, T
        elif dz < -0.02:  # step down: clear the edge first, then descend
            t_a, t_b = 0.0, 0.7 * T
        else:
            t_a, t_b = 0.0, T
        # the swing sole's reference (pd, vd, ad): cosine blend in xy, rise and fall in z
        s, sd, sdd = cos_blend(ts - t_a, t_b - t_a)
        (x0, y0, z0), (x1, y1, z1) = p0.tolist(), tgt.tolist()
        dx, dy = x1 - x0, y1 - y0
        zt = self.z_apex
        if ts < 0.5 * T:
            s2, sd2, sdd2 = cos_blend(ts, 0.5 * T)
            za, dzz = z0, zt - z0
        else:
            s2, sd2, sdd2 = cos_blend(ts - 0.5 * T, 0.5 * T)
            za, dzz = zt, z1 - zt
        pz, vz = za + s2 * dzz, sd2 * dzz
        if ts > T:  # late: keep descending slowly until contact
            pz, vz = z1 - 0.2 * (ts - T), -0.2
        pd = (x0 + s * dx, y0 + s * dy, pz)
        vd = (sd * dx, sd * dy, vz)
        ad = (sdd * dx, sdd * dy, sdd2 * dzz)
        f = r.feet[st.side]
        j = self._bias_row[st.side]
        p, Rf = pose[j, :3], pose[j, 3:]
        tk = self.tasks
        k = tk.rows(6)
        J = tk.J[k]
        mujoco.mj_jac(r.m, d, J[:3], J[3:], p, f.body)
        tk.jd[k] = bias[j]
        vel = self._bias.vel[j].tolist()  # J qd of the swing sole
        sy, _, _ = cos_blend(ts, 0.7 * T)
        yaw_f = self.swing_yaw0 + sy * wrap(st.heading - self.swing_yaw0)
        kp, kd = g.swing_kp, g.swing_kd
        lin = zip(ad, pd, p.tolist(), vd, vel[:3], strict=True)
        ang = zip(yaw_err(Rf.tolist(), yaw_f), vel[3:], strict=True)
        tk.a[k] = [a + kp * (q - x) + kd * (w - u) for a, q, x, w, u in lin] + [
            kp * e - kd * u for e, u in ang
        ]
        tk.w[k] = g.w_swing
