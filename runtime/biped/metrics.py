"""Metrics of one scenario run (deterministic: derived from the simulation only)."""

from __future__ import annotations

import math

import numpy as np


def _r(x, n=4):
    return round(float(x), n)


def _heading_proj(vec2, th):
    return math.cos(th) * vec2[0] + math.sin(th) * vec2[1]


def apex_velocities(pl, ctl):
    """Per single-support step: sagittal (heading-frame) CoM velocity when the CoM passes over
    the stance foot, measured vs. the plan's LIP reference at its own apex."""
    lg = ctl.log
    t = np.array(lg.t)
    k_arr = np.array(lg.step)
    com = np.array(lg.com)
    vel = np.array(lg.vel)
    pst = np.array(lg.p_st)
    out = []
    for k, st in enumerate(pl.steps):
        idx = np.nonzero(k_arr == k)[0]
        if len(idx) < 3:
            continue
        th = pl.steps[k - 1].heading if k > 0 else pl.heading0
        # measured apex
        rel = np.array([_heading_proj(com[i, :2] - pst[i, :2], th) for i in idx])
        cross = np.nonzero((rel[:-1] < 0) & (rel[1:] >= 0))[0]
        # plan apex
        i0 = int(round(pl.t_switch[k] / pl.dt))
        i1 = int(round((pl.t_switch[k] + st.T) / pl.dt))
        p_ref = pl.stance_pos[k]
        relr = np.array([_heading_proj(pl.com[i, :2] - p_ref[:2], th) for i in range(i0, i1)])
        crr = np.nonzero((relr[:-1] < 0) & (relr[1:] >= 0))[0]
        if len(cross) == 0 or len(crr) == 0:
            continue
        i = idx[cross[0] + 1]
        v_meas = _heading_proj(vel[i, :2], th)
        v_plan = _heading_proj(pl.vel[i0 + crr[0] + 1, :2], th)
        rec = {
            "step": k,
            "v_meas": _r(v_meas),
            "v_plan": _r(v_plan),
            "err": _r(v_meas - v_plan),
            "t": _r(t[i], 3),
        }
        if pl.apex_v and k - 1 >= 0 and k - 1 < len(pl.apex_v):
            rec["v_psp"] = _r(pl.apex_v[k - 1])
        out.append(rec)
    return out


def compute(name, r, pl, ctl, res, short):
    lg = ctl.log
    tz = np.array(lg.torso_z)
    tilt = np.array(lg.torso_rp)
    tds = lg.touchdowns
    e_plan = [
        float(np.linalg.norm(np.array(td["landed"][:2]) - np.array(td["planned"][:2])))
        for td in tds
    ]
    e_cmd = [
        float(np.linalg.norm(np.array(td["landed"][:2]) - np.array(td["commanded"][:2])))
        for td in tds
    ]
    ez = [float(td["landed"][2] - td["planned"][2]) for td in tds]
    apex = apex_velocities(pl, ctl)
    # skip the first step (start from rest) and the closing step in the apex statistics
    ap = [a for a in apex if 0 < a["step"] < len(pl.steps) - 1]
    com = np.array(lg.com)
    vel = np.array(lg.vel)
    met = {
        "scenario": name,
        "short": bool(short),
        "plan_source": pl.source,
        "fell": res["fell"],
        "fell_t": res["fell_t"],
        "sim_time": _r(res["sim_time"], 3),
        "planned_duration": _r(pl.duration, 3),
        "completed": (not res["fell"])
        and res["sim_time"] >= res.get("duration", pl.duration) - 0.01,
        "steps_planned": len(pl.steps),
        "steps_taken": len(tds),
        "torso_height_min": _r(tz.min()),
        "torso_height_max": _r(tz.max()),
        "torso_tilt_max_deg": _r(tilt.max(), 2),
        "qp_failures": int(ctl.wbc.fail),
        "final_com": [_r(x) for x in com[-1]],
        "final_com_speed": _r(np.linalg.norm(vel[-1, :2])),
        "distance_x": _r(com[-1, 0] - com[0, 0]),
        "final_heading_deg": _r(math.degrees(pl.steps[-1].heading) if pl.steps else 0.0, 2),
    }
    R = r.d.xmat[r.torso].reshape(3, 3)
    met["final_torso_yaw_deg"] = _r(math.degrees(math.atan2(R[1, 0], R[0, 0])), 2)
    if tds:
        met["placement_error_vs_plan_m"] = {
            "median": _r(np.median(e_plan)),
            "max": _r(np.max(e_plan)),
            "per_step": [_r(e) for e in e_plan],
        }
        met["placement_error_vs_command_m"] = {
            "median": _r(np.median(e_cmd)),
            "max": _r(np.max(e_cmd)),
        }
        met["placement_height_error_max_m"] = _r(np.max(np.abs(ez)))
        met["touchdown_timing_s"] = {
            "per_step": [
                _r(td["t"] - (tds[i - 1]["t"] if i else pl.t_pre), 3) for i, td in enumerate(tds)
            ],
            "planned": [_r(s.T, 3) for s in pl.steps],
        }
    if ap:
        errs = [abs(a["err"]) for a in ap]
        met["apex_velocity"] = {
            "max_abs_err": _r(max(errs)),
            "median_abs_err": _r(np.median(errs)),
            "per_step": ap,
        }
    met["com_ref_error_final_m"] = _r(np.linalg.norm(com[-1, :2] - pl.com[-1, :2]))
    return met
