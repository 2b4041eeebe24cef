"""Per-robot constants: from the joint map's ``"params"``, else the model, else its geometry.

Scenario code never holds a robot's numbers. Each constant is resolved, first found wins:

1. the ``"params"`` object of the joint-map / per-robot JSON file (``--map``);
2. an MJCF ``<custom><numeric name="specc:NAME" data="..."/></custom>`` in the model itself;
3. a rule on the model's geometry (documented per field below).

Every value is checked (finite, in range); a bad one is ``RT0105`` naming the field and source.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import mujoco

from runtime.errors import RuntimeFault

PREFIX = "specc:"


@dataclass
class RobotParams:
    # nominal standing pelvis (root body) height above the soles; rule: 0.88 x the highest
    # pelvis height at which the standing IK reaches flat feet below the hips
    pelvis_height: float = math.nan
    # lateral distance between the sole centres; rule: the distance between the feet at qpos0
    step_width: float = math.nan
    # largest sagittal distance of a foothold from the stance foot; rule: 0.55 x leg length
    sagittal_reach: float = math.nan
    # lateral foothold range from the stance foot (min, max); rule: (0.55, 2.0) x step width
    lateral_min: float = math.nan
    lateral_max: float = math.nan
    # largest foot-placement correction per step (m)
    max_correction: float = 0.3
    # swing-foot apex above the higher of the two footholds / the ground below the path (m)
    clearance: float = 0.08
    # a touchdown needs this fraction of the body weight on the swing foot
    touch_frac: float = 0.03
    # friction coefficient the QP assumes (below the model's, for margin)
    mu: float = 0.7
    # landing beyond this distance from the planned foothold re-anchors the rest of the plan
    replan_dist: float = 0.05
    # keep-out margin of the ALIP-MPC footholds from the caller's half-planes (the paper's 0.52 m
    # is the CoM's margin to an obstacle cell; footholds use the foot's half width by default)
    b_safety: float = 0.05
    # "rigid" (springs held rigid in the QP) or "model" (springs are QP coordinates)
    springs: str = "rigid"

    def as_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


_RANGES = {
    "pelvis_height": (0.2, 3.0),
    "step_width": (0.05, 1.0),
    "sagittal_reach": (0.05, 2.0),
    "lateral_min": (0.0, 1.0),
    "lateral_max": (0.05, 2.0),
    "max_correction": (0.0, 1.0),
    "clearance": (0.0, 0.5),
    "touch_frac": (0.0, 1.0),
    "mu": (0.05, 2.0),
    "replan_dist": (0.0, 1.0),
    "b_safety": (0.0, 2.0),
}


def _check(name: str, value, source: str):
    if name == "springs":
        if value not in ("rigid", "model"):
            raise RuntimeFault(
                "RT0105", f"parameter 'springs' = {value!r} from {source}", "'rigid' or 'model'"
            )
        return value
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise RuntimeFault(
            "RT0105", f"parameter '{name}' = {value!r} from {source} is not a number"
        ) from None
    lo, hi = _RANGES[name]
    if not (math.isfinite(v) and lo <= v <= hi):
        raise RuntimeFault(
            "RT0105",
            f"parameter '{name}' = {v} from {source} is outside [{lo}, {hi}]",
        )
    return v


def from_sources(m: mujoco.MjModel, given: dict) -> tuple[RobotParams, dict]:
    """Params set by the map (``given``) or the model's custom numerics; the rest stay NaN
    (filled by the loader's geometric rules). Returns (params, source of each field)."""
    p = RobotParams()
    src = {}
    names = {f.name for f in fields(RobotParams)}
    for k in given:
        if k not in names:
            raise RuntimeFault(
                "RT0105",
                f"unknown parameter '{k}' in the map's \"params\"",
                "known: " + ", ".join(sorted(names)),
            )
    for i in range(m.nnumeric):
        nm = m.numeric(i).name
        if not nm.startswith(PREFIX):
            continue
        k = nm[len(PREFIX) :]
        if k not in names or k == "springs":
            raise RuntimeFault("RT0105", f"unknown parameter '{k}' in the model's <numeric {nm}>")
        adr = m.numeric_adr[i]
        setattr(p, k, _check(k, m.numeric_data[adr], f"the model's <numeric {nm}>"))
        src[k] = "model"
    for k, v in given.items():
        setattr(p, k, _check(k, v, 'the map\'s "params"'))
        src[k] = "map"
    return p, src
