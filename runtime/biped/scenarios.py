"""Scenarios: stand, walk (10 m straight, PSP keyframes when runtime.psp is importable), turn
(90 degrees in four 22.5-degree steps), stairs (0.1 m up and down), stop, push.

``run_scenario(name, short=False, out=None, **opts)`` simulates, computes metrics and (when
``out`` is given) writes ``metrics.json`` (deterministic), ``timing.json`` (wall-clock numbers,
not deterministic), plots and frames.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from . import plan as P
from .controller import Controller, Gains
from .robot import SIDES, load_default, standing_pose
from .sim import run

SCENARIOS = ("stand", "walk", "turn", "stairs", "stop", "push")
PELVIS_Z = 1.04
WIDTH = 0.22
# terrain for "stairs": a 0.1 m platform from x=1.06 to x=2.26
PLATFORM = (1.06, 2.26, 0.10)


def _terrain(name):
    if name != "stairs":
        return ()
    x0, x1, h = PLATFORM
    return (("platform", ((x0 + x1) / 2, 0.0, h / 2), ((x1 - x0) / 2, 1.0, h / 2)),)


def ground_height(name, xy):
    if name != "stairs":
        return 0.0
    x0, x1, h = PLATFORM
    return h if x0 <= xy[0] <= x1 else 0.0


def _setup(name):
    r = load_default(_terrain(name))
    standing_pose(r, PELVIS_Z, foot_y=WIDTH / 2)
    c = r.d.subtree_com[r.root].copy()
    feet = {
        s: (r.d.xpos[r.foot[s]] + r.d.xmat[r.foot[s]].reshape(3, 3) @ r.sole_center[s])
        for s in SIDES
    }
    return r, c, feet


def psp_straight(distance, feet0, h, d_step=0.38, v0=0.3, max_steps=60):
    """Sagittal keyframes from runtime.psp (step lengths, apex velocities, T_ALIP); lateral
    footholds at +-WIDTH/2 (see MODEL.md: the PSP lateral plan is wider than this model's
    hips allow). Returns (steps, apex velocities) or None when runtime.psp is unavailable."""
    try:
        from runtime.psp import ApexState, PhaseSpacePlanner
    except Exception:
        return None
    # the PSP starts at an apex over the right foot; the first step lands the left foot
    st = ApexState(
        foot=(float(feet0["right"][0]), float(feet0["right"][1]), 0.0), stance=-1, v_apex=v0
    )
    psp = PhaseSpacePlanner(st)
    steps, vap = [], []
    x = float(feet0["right"][0])
    side = "left"
    while x < distance - 1e-6 and len(steps) < max_steps:
        d = min(d_step, distance - x)
        res = psp.step(d)
        x = float(res.foot_n[0])
        T = float(res.t_alip) if steps else float(res.t_fhws) + 0.4
        y = WIDTH / 2 if side == "left" else -WIDTH / 2
        steps.append(P.Footstep(side, np.array([x, y, 0.0]), 0.0, T))
        vap.append(float(res.v_apex_n))
        side = "right" if side == "left" else "left"
    y = WIDTH / 2 if side == "left" else -WIDTH / 2
    steps.append(P.Footstep(side, np.array([x, y, 0.0]), 0.0, steps[-1].T))
    return steps, vap


def make_plan(name, feet, h, short=False, opts=None):
    opts = opts or {}
    T = float(opts.get("T", 0.4))
    if name == "stand":
        pl = P.Plan(
            feet0=feet,
            heading0=0.0,
            steps=[],
            h=h,
            t_pre=0.6 if short else 5.0,
            t_post=0.4 if short else 1.5,
        )
    elif name == "walk":
        dist = 0.8 if short else float(opts.get("distance", 10.0))
        got = None if opts.get("no_psp") else psp_straight(dist, feet, h)
        if got is not None:
            steps, vap = got
            pl = P.Plan(
                feet0=feet,
                heading0=0.0,
                steps=steps,
                h=h,
                apex_v=vap,
                source=f"runtime.psp keyframes (sagittal), lateral width {WIDTH:.2f} m",
            )
        else:
            L = float(opts.get("length", 0.35))
            n = int(math.ceil(dist / L)) + 1
            pl = P.straight(n, L, WIDTH, T, h, feet0=feet)
    elif name == "turn":
        pl = P.turn(1 if short else 2, 0.25, WIDTH, T, h, n_turn=4, n_after=0 if short else 2)
        pl.feet0 = feet
    elif name == "stairs":
        n = 11
        xs = [0.3 * (i + 1) for i in range(n - 1)]
        x0, x1, hh = PLATFORM
        zs = [hh if x0 <= x <= x1 else 0.0 for x in xs] + [0.0]
        pl = P.straight(n, 0.3, WIDTH, float(opts.get("T", 0.45)), h, feet0=feet, step_heights=zs)
        if short:  # up only: stop on the platform
            pl.steps = pl.steps[:5]
            last = pl.steps[-1]
            pl.steps.append(
                P.Footstep(
                    "right" if last.side == "left" else "left",
                    np.array([last.pos[0], -last.pos[1], last.pos[2]]),
                    0.0,
                    last.T,
                )
            )
    elif name == "stop":
        n = 4 if short else 8
        pl = P.straight(n, 0.3, WIDTH, T, h, feet0=feet)
        pl.t_post = 1.0 if short else 3.0
    elif name == "push":
        n = 8 if short else 14
        pl = P.straight(n, float(opts.get("length", 0.25)), WIDTH, T, h, feet0=feet)
    else:
        raise ValueError(name)
    if short and name != "stand":
        pl.t_pre, pl.t_post = 0.8, 0.8
    return P.build_reference(pl)


def run_scenario(name, short=False, out=None, frames=True, **opts):
    if name not in SCENARIOS:
        from specc.diagnostics import Diagnostic, SpeccError

        raise SpeccError(
            Diagnostic(
                "E0903", f"unknown scenario '{name}'", help="one of: " + ", ".join(SCENARIOS)
            )
        )
    r, c, feet = _setup(name)
    pl = make_plan(name, feet, float(c[2]), short, opts)
    ctl = Controller(r, pl, gains=Gains(**opts.get("gains", {})))
    push = None
    if name == "push":
        k = int(opts.get("push_step", 2 if short else 5))
        dv = float(opts.get("dv", 0.3))
        direction = opts.get("dir", "y")
        dur = 0.1
        t_mid = pl.t_switch[k] + 0.5 * pl.steps[k].T
        vec = {
            "x": np.array([1.0, 0, 0]),
            "y": np.array([0, 1.0, 0]),
            "-x": np.array([-1.0, 0, 0]),
            "-y": np.array([0, -1.0, 0]),
        }[direction]
        ctl.push = (t_mid - 0.5 * dur, dur, vec * r.mass * dv / dur)
        push = {
            "step": k,
            "dv": dv,
            "dir": direction,
            "duration": dur,
            "force_N": round(r.mass * dv / dur, 3),
            "t_plan": round(t_mid - 0.5 * dur, 4),
        }
    snaps = []
    snap_times = list(np.linspace(0.0, 0.98 * pl.duration, 5)[1:]) if (out and frames) else []

    def on_tick(t):
        if snap_times and t >= snap_times[0]:
            snap_times.pop(0)
            snaps.append((round(t, 3), r.d.qpos.copy()))

    duration = min(pl.duration, float(opts.get("duration", pl.duration)))
    res = run(r, ctl, duration, on_tick=on_tick, ground_fn=lambda xy: ground_height(name, xy))
    from .metrics import compute

    met = compute(name, r, pl, ctl, res, short)
    if push:
        met["push"] = push
        # CoM velocity jump actually produced by the push (measured over the push window)
        lt = np.array(ctl.log.t)
        v = np.array(ctl.log.vel)
        vr = np.array(ctl.log.vel_ref)
        i0 = int(np.searchsorted(lt, ctl.push[0]))
        i1 = int(np.searchsorted(lt, ctl.push[0] + ctl.push[1]))
        if i1 < len(lt):
            # velocity change over the push window beyond the plan's own change
            jump = (v[i1, :2] - v[i0, :2]) - (vr[i1, :2] - vr[i0, :2])
            met["push"]["measured_dv"] = round(float(np.linalg.norm(jump)), 4)
    timing = {
        "wall_s": round(res["wall"], 3),
        "sim_s": round(res["sim_time"], 3),
        "real_time_factor": round(res["sim_time"] / res["wall"], 3),
        "cpu_s": round(res["cpu"], 3),
        "real_time_factor_cpu": round(res["sim_time"] / max(res["cpu"], 1e-9), 3),
        "qp_solve_ms": _stats(np.array(ctl.wbc.solve_times) * 1e3),
        "tick_ms": _stats(np.array(ctl.tick_times) * 1e3),
        "note": "wall-clock numbers; not deterministic. real_time_factor_cpu uses the "
        "process CPU time (what an unloaded core would give)",
    }
    if out:
        outp = Path(out)
        outp.mkdir(parents=True, exist_ok=True)
        (outp / "metrics.json").write_text(json.dumps(met, indent=1, sort_keys=True) + "\n")
        (outp / "timing.json").write_text(json.dumps(timing, indent=1, sort_keys=True) + "\n")
        from .plots import plot_all

        plot_all(outp, name, pl, ctl)
        if frames:
            from .frames import render_frames

            msg = render_frames(r, snaps, outp, name)
            met["frames"] = msg
            (outp / "metrics.json").write_text(json.dumps(met, indent=1, sort_keys=True) + "\n")
    return met, timing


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
    directions=("x", "-x", "y", "-y"), dvs=(0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 1.0), short=True
):
    """For each direction, run the push scenario with increasing dv until the robot falls;
    report the largest commanded dv (and the measured CoM velocity jump) it survived."""
    out = {}
    for d in directions:
        rows = []
        best = None
        for dv in dvs:
            met, _ = run_scenario("push", short=short, dv=dv, dir=d)
            ok = bool(met["completed"])
            rows.append(
                {
                    "dv": dv,
                    "survived": ok,
                    "measured_dv": met["push"].get("measured_dv"),
                    "max_placement_dev_m": met.get("placement_error_vs_plan_m", {}).get("max"),
                }
            )
            if not ok:
                break
            best = rows[-1]
        out[d] = {"largest_survived": best, "runs": rows}
    return out
