"""Scenarios on any robot model: stand, walk (10 m, PSP keyframes when runtime.psp is
importable), turn (90 degrees in four 22.5-degree steps), stairs (0.1 m up and down), stop,
push. Each builds a footstep plan from the robot's own constants (``robot.params``), walks it
with the online ``Walker`` and measures the run.

``run_scenario(name, model=None, joint_map=None, short=False, out=None, **opts)`` returns
(metrics, timing) and, with ``out``, writes ``metrics.json`` (deterministic), ``timing.json``
(clock numbers), plots and frames.
"""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from runtime.errors import RuntimeFault

from . import plan as P
from .controller import Gains
from .walker import Walker

SCENARIOS = ("stand", "walk", "turn", "stairs", "stop", "push")
# the stairs: a 0.1 m platform from x = 1.06 m to x = 2.26 m (1 m either side of the path)
PLATFORM = (1.06, 2.26, 0.10)


def stairs_scene(spec: mujoco.MjSpec) -> None:
    x0, x1, h = PLATFORM
    spec.worldbody.add_geom(
        name="platform",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[(x1 - x0) / 2, 1.0, h / 2],
        pos=[(x0 + x1) / 2, 0.0, h / 2],
        rgba=[0.6, 0.5, 0.4, 1.0],
        friction=[1.0, 0.02, 0.01],
    )


def stairs_ground(x, y):
    x0, x1, h = PLATFORM
    return h if x0 <= x <= x1 else 0.0


def psp_straight(distance, width, d_step=0.38, v0=0.3, max_steps=60):
    """Sagittal keyframes from runtime.psp (step lengths, apex velocities, T_ALIP); lateral
    footholds at +-width/2. Returns (steps, apex velocities) or None without runtime.psp."""
    try:
        from runtime.psp import ApexState, PhaseSpacePlanner
    except ImportError:
        return None
    st = ApexState(foot=(0.0, -width / 2, 0.0), stance=-1, v_apex=v0)
    psp = PhaseSpacePlanner(st)
    steps, vap = [], []
    x = 0.0
    side = "left"
    while x < distance - 1e-6 and len(steps) < max_steps:
        res = psp.step(min(d_step, distance - x))
        x = float(res.foot_n[0])
        T = float(res.t_alip) if steps else float(res.t_fhws) + 0.4
        y = width / 2 if side == "left" else -width / 2
        steps.append(P.Footstep(side, np.array([x, y, 0.0]), 0.0, T))
        vap.append(float(res.v_apex_n))
        side = "right" if side == "left" else "left"
    y = width / 2 if side == "left" else -width / 2
    steps.append(P.Footstep(side, np.array([x, y, 0.0]), 0.0, steps[-1].T))
    return steps, vap


def make_plan(name, width, short=False, opts=None) -> P.Plan:
    opts = opts or {}
    T = float(opts.get("T", 0.4))
    if name == "stand":
        pl = P.Plan([], t_pre=0.0, t_post=1.0 if short else 10.0)
    elif name == "walk":
        dist = 0.8 if short else float(opts.get("distance", 10.0))
        got = None if opts.get("no_psp") else psp_straight(dist, width)
        if got is not None:
            pl = P.Plan(
                got[0],
                apex_v=got[1],
                source=f"runtime.psp keyframes (sagittal), lateral width {width:.2f} m",
            )
        else:
            L = float(opts.get("length", 0.35))
            pl = P.straight(int(math.ceil(dist / L)) + 1, L, width, T)
    elif name == "turn":
        pl = P.turn(1 if short else 2, 0.25, width, T, n_turn=4, n_after=0 if short else 2)
    elif name == "stairs":
        n = 11
        xs = [0.3 * (i + 1) for i in range(n - 1)]
        zs = [stairs_ground(x, 0.0) for x in xs] + [0.0]
        pl = P.straight(n, 0.3, width, float(opts.get("T", 0.45)), step_heights=zs)
        if short:  # up only: stop on the platform
            pl.steps = pl.steps[:5]
            last = pl.steps[-1]
            side = "right" if last.side == "left" else "left"
            pl.steps.append(
                P.Footstep(side, np.array([last.pos[0], -last.pos[1], last.pos[2]]), 0.0, last.T)
            )
    elif name == "stop":
        pl = P.straight(4 if short else 8, 0.3, width, T)
        pl.t_post = 1.0 if short else 3.0
    elif name == "push":
        pl = P.straight(8 if short else 14, float(opts.get("length", 0.25)), width, T)
    else:
        raise RuntimeFault(
            "RT0301", f"unknown scenario '{name}'", "one of: " + ", ".join(SCENARIOS)
        )
    if short and name != "stand":
        pl.t_pre, pl.t_post = 0.8, 0.8
    return pl


@dataclass
class Log:
    t: list = field(default_factory=list)
    com: list = field(default_factory=list)
    vel: list = field(default_factory=list)
    com_ref: list = field(default_factory=list)
    vel_ref: list = field(default_factory=list)
    torso_z: list = field(default_factory=list)
    tilt: list = field(default_factory=list)
    mode: list = field(default_factory=list)
    step: list = field(default_factory=list)
    p_st: list = field(default_factory=list)
    heading: list = field(default_factory=list)

    def record(self, w: Walker) -> None:
        r, d, gt, ctl = w.robot, w.data, w.gait, w.ctl
        mujoco.mj_subtreeVel(r.m, d)
        self.t.append(float(d.time))
        self.com.append(d.subtree_com[r.root].copy())
        self.vel.append(d.subtree_linvel[r.root].copy())
        self.com_ref.append(np.asarray(ctl.c_ref).copy())
        self.vel_ref.append(np.asarray(ctl.v_ref).copy())
        self.torso_z.append(float(d.xpos[r.torso][2]))
        self.tilt.append(math.degrees(math.acos(max(-1.0, min(1.0, d.xmat[r.torso][8])))))
        self.mode.append(gt.mode)
        self.step.append(gt.started - 1 if gt.phase == "single" else -1)
        if gt.phase == "single":
            self.p_st.append(r.sole_point(gt.stance_side).copy())
        else:
            self.p_st.append(0.5 * (r.sole_point("left") + r.sole_point("right")))
        self.heading.append(gt.heading)


def run_scenario(name, model=None, joint_map=None, short=False, out=None, frames=True, **opts):
    if name not in SCENARIOS:
        raise RuntimeFault(
            "RT0301", f"unknown scenario '{name}'", "one of: " + ", ".join(SCENARIOS)
        )
    w = Walker(
        model,
        joint_map,
        scene=stairs_scene if name == "stairs" else None,
        ground=stairs_ground if name == "stairs" else None,
        springs=opts.get("springs"),
        use_alip=not opts.get("no_alip", False),
        gains=Gains(**opts.get("gains", {})),
    )
    r = w.robot
    pl = make_plan(name, r.params.step_width, short, opts)
    w.gait.timing.settle = max(pl.t_pre - w.gait.timing.shift, 0.0)
    for st in pl.steps:
        w.append(st)
    push = None
    if name == "push":
        k = int(opts.get("push_step", 2 if short else 5))
        dv = float(opts.get("dv", 0.3))
        direction = opts.get("dir", "y")
        dur = 0.1
        # the push lands mid-swing of step k (nominal timing)
        t_mid = (
            w.gait.timing.settle
            + w.gait.timing.shift
            + sum(s.T for s in pl.steps[:k])
            + 0.5 * pl.steps[k].T
        )
        vec = {"x": (1.0, 0, 0), "y": (0, 1.0, 0), "-x": (-1.0, 0, 0), "-y": (0, -1.0, 0)}[
            direction
        ]
        w.ctl.push = (t_mid - 0.5 * dur, dur, np.array(vec) * r.mass * dv / dur)
        push = {
            "step": k,
            "dv": dv,
            "dir": direction,
            "duration": dur,
            "force_N": round(r.mass * dv / dur, 3),
            "t_plan": round(t_mid - 0.5 * dur, 4),
        }
    log = Log()
    snaps = []
    n_steps = len(pl.steps)
    t_limit = float(opts.get("duration", 1e9))
    t_nominal = (
        pl.t_pre + sum(s.T for s in pl.steps) + (w.gait.timing.stop_ramp if pl.steps else 0.0)
    )
    t_end = min(t_nominal + pl.t_post, t_limit)
    wall0, cpu0 = time.perf_counter(), time.process_time()
    while w.data.time < t_end - 1e-9:
        w.tick()
        log.record(w)
        if w.fallen:
            break
        # late touchdowns extend the run: stand t_post after the last one
        if n_steps and len(w.touchdowns) == n_steps:
            t_end = min(
                max(t_end, w.touchdowns[-1].t + w.gait.timing.stop_ramp + pl.t_post), t_limit
            )
        elif n_steps and w.data.time > t_end - 1e-6 and w.data.time < t_nominal + 5.0:
            t_end = w.data.time + w.ctrl_dt
        if out and frames and len(snaps) < 4 and w.data.time >= (len(snaps) + 1) * t_end / 5:
            snaps.append((round(w.data.time, 3), w.data.qpos.copy()))
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    from .metrics import compute

    met = compute(name, w, pl, log, short)
    if push:
        lt = np.array(log.t)
        v, vr = np.array(log.vel), np.array(log.vel_ref)
        i0 = int(np.searchsorted(lt, w.ctl.push[0]))
        i1 = int(np.searchsorted(lt, w.ctl.push[0] + w.ctl.push[1]))
        if i1 < len(lt):
            jump = (v[i1, :2] - v[i0, :2]) - (vr[i1, :2] - vr[i0, :2])
            push["measured_dv"] = round(float(np.linalg.norm(jump)), 4)
        met["push"] = push
    sim = float(w.data.time)
    timing = {
        "wall_s": round(wall, 3),
        "sim_s": round(sim, 3),
        "real_time_factor": round(sim / max(wall, 1e-9), 3),
        "cpu_s": round(cpu, 3),
        "real_time_factor_cpu": round(sim / max(cpu, 1e-9), 3),
        "qp_solve_ms": _stats(np.array(w.ctl.wbc.solve_times) * 1e3),
        "tick_ms": _stats(np.array(w.ctl.tick_times) * 1e3),
        "note": "clock numbers, not deterministic; real_time_factor_cpu uses process CPU time",
    }
    if out:
        outp = Path(out)
        outp.mkdir(parents=True, exist_ok=True)
        from .plots import plot_all

        plot_all(outp, name, pl, log, w)
        if frames:
            from .frames import render_frames

            met["frames"] = render_frames(w.robot, snaps, outp, name)
        _write(outp / "metrics.json", met)
        _write(outp / "timing.json", timing)
    return met, timing


def _write(path: Path, obj) -> None:
    """Atomic write of sorted JSON."""
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(obj, indent=1, sort_keys=True) + "\n")
    os.replace(tmp, path)


def _stats(a):
    if len(a) == 0:
        return {}
    return {
        "median": round(float(np.median(a)), 3),
        "p95": round(float(np.percentile(a, 95)), 3),
        "max": round(float(np.max(a)), 3),
        "n": int(len(a)),
    }


def push_sweep(
    model=None,
    joint_map=None,
    directions=("x", "-x", "y", "-y"),
    dvs=(0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0),
    short=True,
    **opts,
):
    """For each direction, the push scenario with increasing dv until the robot falls; the
    largest commanded dv (and the measured CoM velocity jump) it survived."""
    out = {}
    for d in directions:
        rows, best = [], None
        for dv in dvs:
            met, _ = run_scenario(
                "push", model, joint_map, short=short, dv=dv, dir=d, frames=False, **opts
            )
            rows.append(
                {
                    "dv": dv,
                    "survived": bool(met["completed"]),
                    "measured_dv": met["push"].get("measured_dv"),
                    "max_placement_dev_m": met.get("placement_error_vs_plan_m", {}).get("max"),
                }
            )
            if not met["completed"]:
                break
            best = rows[-1]
        out[d] = {"largest_survived": best, "runs": rows}
    return out
