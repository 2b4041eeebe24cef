"""The specc runtime: executes compiled strategies on a robot model.

Reads only the artifacts in ``generated/`` and the shared ROM library ``specc.rom``; it never
imports the compiler's other stages. Packages: ``strategy`` (artifact loader and C binding),
``psp`` (phase-space planner and keyframe decision maker), ``biped`` (MuJoCo Digit-class model,
ALIP foot placement, whole-body control).
"""
