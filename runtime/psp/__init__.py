"""runtime.psp: the middle-level phase-space planner (Sections III-V, VII of the paper).

* :mod:`runtime.psp.decision` -- keyframe decision maker, Algorithm 1 (vectorised + reference).
* :mod:`runtime.psp.planner` -- online OWS planner in the global frame (heading changes,
  lateral plan, T_ALIP for the low level).
* :mod:`runtime.psp.tracking` -- Proposition V.1 check and the waypoint shift.
* :mod:`runtime.psp.recovery` -- capture-point foot relocation, eq. (7).
* :mod:`runtime.psp.regions` -- controllable regions by backward reachability (Sec. IV-B).
* :mod:`runtime.psp.table1` -- Table I reproduction (``python -m runtime.psp.table1``).

The ROM formulas live in :mod:`specc.rom` (shared with the compiler).
"""

from runtime.psp.decision import (
    HARDWARE,
    TABLE_III,
    TABLE_III_STEERING,
    Decision,
    DecisionParams,
    decide,
    decide_loop,
    params_for,
)
from runtime.psp.planner import ApexState, InfeasibleStep, OWSResult, PhaseSpacePlanner
from runtime.psp.recovery import Recovery, capture_foot, guard_velocity, recover
from runtime.psp.tracking import TrackingResult, check_tracking

__all__ = [
    "HARDWARE",
    "TABLE_III",
    "TABLE_III_STEERING",
    "Decision",
    "DecisionParams",
    "decide",
    "decide_loop",
    "params_for",
    "ApexState",
    "InfeasibleStep",
    "OWSResult",
    "PhaseSpacePlanner",
    "Recovery",
    "capture_foot",
    "guard_velocity",
    "recover",
    "TrackingResult",
    "check_tracking",
]
