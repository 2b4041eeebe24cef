"""runtime.tamp: the whole system in one loop (Fig. 2 of the paper).

A spec with a map and a robot block compiles (``specc compile SPEC -o DIR``) to a navigation
strategy, one action-planner strategy per coarse move and ``world.json``; this package runs
them: observation and belief (``observe``), the navigation strategy at every cell entry, the
action strategy and the phase-space planner at every keyframe (``keyframes``), the physics
behind one interface (``physics``: ``rom`` replays the PSP's plan; ``mujoco`` walks a biped),
obstacles with random, greedy or scripted policies (``obstacles``), monitors (``monitors``),
metrics, timing and pictures.

    python -m runtime.tamp ARTIFACT_DIR [--steps N] [--seed S]
        [--obstacles random|greedy|script FILE] [--physics rom|mujoco] [--out DIR]

``run_episode(ARTIFACT_DIR, ...)`` is the same from Python.
"""

from __future__ import annotations

from runtime.tamp.loop import Episode, Options, Result
from runtime.tamp.run import run_episode

__all__ = ["Episode", "Options", "Result", "run_episode"]
