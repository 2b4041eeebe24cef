"""``trace.json``: every navigation turn and keyframe of a run (deterministic), for pictures,
tests and people who want to look at what happened."""

from __future__ import annotations

import math


def _r(x):
    if isinstance(x, float):
        return round(x, 6) if math.isfinite(x) else None
    if isinstance(x, (list, tuple)):
        return [_r(v) for v in x]
    return x


def keyframe_dict(k) -> dict:
    return {
        "index": k.index,
        "game": k.game,
        "t": _r(k.t),
        "action": list(k.action),
        "d": k.d,
        "dtheta_deg": k.dtheta_deg,
        "dz": k.dz,
        "v_apex_n": _r(k.v_apex_n),
        "dy1": _r(k.dy1),
        "dy2": _r(k.dy2),
        "tracking_ok": k.tracking_ok,
        "tracking_reasons": list(k.tracking_reasons),
        "lat": k.lat,
        "corrected": k.corrected,
        "tnd": k.tnd,
        "waypoint": _r(list(k.waypoint)),
        "waypoint_estimate": _r(list(k.waypoint_estimate)),
        "foothold": _r(list(k.foothold)),
        "crossed": k.crossed,
        "leg_crossing": k.leg_crossing,
        "sagittal_offset": _r(k.sagittal_offset),
        "clearance": _r(k.clearance),
    }


def trace_document(res) -> dict:
    turns = [{k: v for k, v in t.items() if k != "nav_cpu_s"} for t in res.trace.turns]
    return {
        "format": "tamp-trace",
        "version": 1,
        "turns": turns,
        "keyframes": [keyframe_dict(k) for k in res.trace.keyframes],
        "footholds": [[s, *_r(list(p))] for s, *p in res.trace.footholds],
    }
