"""specc.rom: the reduced-order locomotion model (ROM) shared by the compiler and the runtime.

Pure numpy; imports nothing else from specc (errors: ``specc.rom.errors.RomError``). Paper: Shamsah et al., T-RO 2023,
Sections III-V; equation/theorem numbers below are the paper's.

Conventions (details in :mod:`specc.rom.pendulum`)
--------------------------------------------------
* Units: m, s, m/s; angles in **radians** in the array functions, **degrees** in
  :class:`Keyframe`, :func:`plan_step`, the limits API and the CLI. ``g = 9.81``,
  ``h_apex = 0.985`` (Table III) by default, ``omega = sqrt(g / h_apex)``.
* Step frame: origin at the current stance foot; straight walking has the current apex at
  ``x = 0`` and the next apex/foot at ``x = d``. A heading change ``dtheta`` (> 0 = left) is
  applied at the current apex (new local frame, Fig. 6); the CoM is then a non-apex state at
  ``x0 = -stance * dy2 * sin(dtheta)`` and the next apex is at ``x0 + d``.
* ``stance``: +1 left foot, -1 right foot (the current stance foot). ``dy2`` is the magnitude of
  the lateral CoM-to-foot distance at the apex, ``dy1`` the magnitude of the lateral
  CoM-to-waypoint offset, both oriented towards the stance foot (so ``dy1 + dy2`` is the
  waypoint-to-foot distance of Definition V.1).

API
---
Pendulum and closed-form plans (:mod:`specc.rom.pendulum`, all broadcast over arrays):
``omega_from_h, h_from_omega, orbital_energy, flow, flow_matrix, time_between, switch_state,
half_step_times, turn_frame, plan_sagittal, lateral_step, com_height_line``.

Theorems and ranges (:mod:`specc.rom.theorems`): ``theorem_iv1[_bounds]`` (eq. 3),
``v_switch, v_switch_ok``, ``theorem_iv2[_bounds|_directional]`` (eq. 4), ``turn_case``,
``corollary_iv3, corollary_iv4, corollary_bounds`` (eqs. 5-6), ``dy1_viable`` (Def. V.1),
``dy2_viable_range`` (Def. V.2), ``step_violations``.

Model limits (:mod:`specc.rom.limits`): ``max_heading_change -> HeadingLimit`` (degrees and the
deciding bound), ``steps_for_turn, min_steps_for_turn, velocity_grid, transition_matrix,
viable_step_transitions, step_velocity_ranges, turning_library -> [TurnRule], analyze,
check_model`` (raises ``RomError``, codes R0101-R0105, explained by ``specc explain``).

Apex-velocity classes (:mod:`specc.rom.classes`): ``speed_classes, class_of, dy2_band,
safe_plans, class_transitions`` (which keyframes Algorithm 1 can execute from which speeds);
:mod:`specc.rom.band`: ``speed_bands -> SpeedBands`` (the slow and fast apex-velocity bands and
the keyframe successions sound between them, which the action games and the runtime's decision
maker share).

Scalar convenience (:mod:`specc.rom.step`): :class:`Keyframe`, :func:`plan_step` ->
:class:`StepPlan`.
"""

from specc.rom.band import FAST, SLOW, SpeedBands, speed_bands
from specc.rom.band import kind as band_kind
from specc.rom.band import target as band_target
from specc.rom.classes import class_of, class_transitions, dy2_band, safe_plans, speed_classes
from specc.rom.errors import RomError
from specc.rom.kernel import Kernel, lateral_kernel
from specc.rom.limits import (
    HeadingLimit,
    TurnRule,
    analyze,
    check_model,
    max_heading_change,
    min_steps_for_turn,
    step_velocity_ranges,
    steps_for_turn,
    transition_matrix,
    turning_library,
    velocity_grid,
    viable_step_transitions,
)
from specc.rom.pendulum import (
    H_APEX,
    G,
    com_height_line,
    flow,
    flow_matrix,
    h_from_omega,
    half_step_times,
    lateral_step,
    omega_from_h,
    orbital_energy,
    plan_sagittal,
    switch_state,
    time_between,
    turn_frame,
)
from specc.rom.step import Keyframe, StepPlan, plan_step
from specc.rom.theorems import (
    corollary_bounds,
    corollary_iv3,
    corollary_iv4,
    dy1_viable,
    dy2_viable_range,
    step_violations,
    theorem_iv1,
    theorem_iv1_bounds,
    theorem_iv2,
    theorem_iv2_bounds,
    theorem_iv2_directional,
    turn_case,
    v_switch,
    v_switch_ok,
)

__all__ = [
    "RomError",
    "class_of",
    "FAST",
    "SLOW",
    "SpeedBands",
    "band_kind",
    "band_target",
    "speed_bands",
    "Kernel",
    "lateral_kernel",
    "class_transitions",
    "dy2_band",
    "safe_plans",
    "speed_classes",
    "G",
    "H_APEX",
    "Keyframe",
    "StepPlan",
    "plan_step",
    "omega_from_h",
    "h_from_omega",
    "orbital_energy",
    "flow",
    "flow_matrix",
    "time_between",
    "switch_state",
    "half_step_times",
    "turn_frame",
    "plan_sagittal",
    "lateral_step",
    "com_height_line",
    "theorem_iv1",
    "theorem_iv1_bounds",
    "v_switch",
    "v_switch_ok",
    "theorem_iv2",
    "theorem_iv2_bounds",
    "theorem_iv2_directional",
    "turn_case",
    "corollary_bounds",
    "corollary_iv3",
    "corollary_iv4",
    "dy1_viable",
    "dy2_viable_range",
    "step_violations",
    "HeadingLimit",
    "TurnRule",
    "analyze",
    "check_model",
    "max_heading_change",
    "min_steps_for_turn",
    "step_velocity_ranges",
    "steps_for_turn",
    "transition_matrix",
    "turning_library",
    "velocity_grid",
    "viable_step_transitions",
]
