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


def run_episode(
    artifacts,
    *,
    steps: int = 200,
    seed: int = 0,
    policy: str = "random",
    script=None,
    physics: str = "rom",
    backend: str = "c",
    stop_duration: float = 2.0,
    on_infeasible: str = "stop",
    planner: str = "psp",
    build_dir=None,
) -> Result:
    """One run of the loop on an artifact folder (see :mod:`runtime.tamp.cli`)."""
    from runtime.tamp.artifacts import open_artifacts
    from runtime.tamp.obstacles import load_script, make_policy
    from runtime.tamp.physics import make_physics

    phys = make_physics(physics)
    arts = open_artifacts(artifacts, backend, build_dir=build_dir)
    cells = load_script(script, arts.world) if policy == "script" else None
    pol = make_policy(policy, arts.world, seed, cells)
    opt = Options(
        steps=steps,
        seed=seed,
        policy=policy,
        stop_duration=stop_duration,
        on_infeasible=on_infeasible,
        planner=planner,
    )
    try:
        return Episode(arts, phys, pol, opt).run()
    finally:
        phys.close()


__all__ = ["Episode", "Options", "Result", "run_episode"]
