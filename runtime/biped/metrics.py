"""Metrics of one scenario run (deterministic: derived from the simulation only)."""

from __future__ import annotations

import math

import numpy as np


def _r(x, n=4):
    return round(float(x), n)


def _proj(vec2, th):
    return math.cos(th) * vec2[0] + math.sin(th) * vec2[1]


def apex_velocities(pl, log):
    """Per single-support step: sagittal (heading-frame) CoM velocity when the CoM passes over
    the stance foot, measured vs. the reference's own velocity when the reference CoM passes
    over the planned stance foot."""
    k_arr = np.array(log.step)
    com, vel = np.array(log.com), np.array(log.vel)
    cr, vr = np.array(log.com_ref), np.array(log.vel_ref)
    pst = np.array(log.p_st)
    t = np.array(log.t)
    out = []
    for k in range(len(pl.steps)):
        idx = np.nonzero(k_arr == k)[0]
        if len(idx) < 3:
            continue
        th = pl.steps[k - 1].heading if k > 0 else 0.0
        rel = np.array([_proj(com[i, :2] - pst[i, :2], th) for i in idx])
        relr = np.array([_proj(cr[i, :2] - pst[i, :2], th) for i in idx])
        cross = np.nonzero((rel[:-1] < 0) & (rel[1:] >= 0))[0]
        crr = np.nonzero((relr[:-1] < 0) & (relr[1:] >= 0))[0]
        if len(cross) == 0 or len(crr) == 0:
            continue
        i, j = idx[cross[0] + 1], idx[crr[0] + 1]
        v_meas, v_plan = _proj(vel[i, :2], th), _proj(vr[j, :2], th)
        rec = {
            "step": k,
            "v_meas": _r(v_meas),
            "v_plan": _r(v_plan),
            "err": _r(v_meas - v_plan),
            "t": _r(t[i], 3),
        }
        if pl.apex_v and 0 <= k - 1 < len(pl.apex_v):
            rec["v_psp"] = _r(pl.apex_v[k - 1])
        out.append(rec)
    return out


def compute(name, w, pl, log, short):
    tz, tilt = np.array(log.torso_z), np.array(log.tilt)
    tds = w.touchdowns
    e_plan = [float(np.linalg.norm(td.pos[:2] - td.planned[:2])) for td in tds]
    cmd = {ev["index"]: ev["commanded"] for ev in w.ctl.events}
    e_cmd = [float(np.linalg.norm(td.pos[:2] - cmd[td.index][:2])) for td in tds]
    ez = [float(td.pos[2] - td.planned[2]) for td in tds]
    apex = apex_velocities(pl, log)
    ap = [a for a in apex if 0 < a["step"] < len(pl.steps) - 1]
    com, vel = np.array(log.com), np.array(log.vel)
    fell = w.fallen
    r = w.robot
    R = r.d.xmat[r.torso].reshape(3, 3)
    met = {
        "scenario": name,
        "short": bool(short),
        "plan_source": pl.source,
        "model_dofs": int(len(r.dofs)),
        "fell": fell,
        "sim_time": _r(log.t[-1], 3),
        "completed": (not fell) and len(tds) == len(pl.steps),
        "steps_planned": len(pl.steps),
        "steps_taken": len(tds),
        "torso_height_min": _r(tz.min()),
        "torso_height_max": _r(tz.max()),
        "torso_tilt_max_deg": _r(tilt.max(), 2),
        "qp_failures": int(w.ctl.wbc.fail),
        "final_com": [_r(x) for x in com[-1]],
        "final_com_speed": _r(np.linalg.norm(vel[-1, :2])),
        "distance_x": _r(com[-1, 0] - com[0, 0]),
        "final_heading_deg": _r(math.degrees(pl.steps[-1].heading) if pl.steps else 0.0, 2),
        "final_torso_yaw_deg": _r(math.degrees(math.atan2(R[1, 0], R[0, 0])), 2),
        "com_drift_m": _r(np.linalg.norm(com[-1, :2] - com[0, :2])) if not pl.steps else None,
        "com_ref_error_final_m": _r(np.linalg.norm(com[-1, :2] - np.array(log.com_ref)[-1, :2])),
    }
    if fell:
        met["fell_t"] = _r(log.t[-1], 3)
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
                _r(td.t - (tds[i - 1].t if i else pl.t_pre), 3) for i, td in enumerate(tds)
            ],
            "planned": [_r(s.T, 3) for s in pl.steps],
        }
        met["replan_shift_final_m"] = [_r(x) for x in tds[-1].shift]
    if ap:
        errs = [abs(a["err"]) for a in ap]
        met["apex_velocity"] = {
            "max_abs_err": _r(max(errs)),
            "median_abs_err": _r(np.median(errs)),
            "per_step": ap,
        }
    return met
