"""``run_episode``: one run of the loop on an artifact folder, from Python (the command line of
``runtime.tamp.cli`` calls it)."""

from __future__ import annotations

from runtime.errors import RuntimeFault
from runtime.tamp.loop import Options, Result
from runtime.tamp.physics import Physics, RomPhysics


def make_physics(name: str, obstacle_radius: float = 0.3) -> Physics:
    """``rom`` (the PSP's plan replayed) or ``mujoco`` (the biped, loaded only when asked)."""
    if name == "rom":
        return RomPhysics()
    if name == "mujoco":
        from runtime.tamp.mujoco_physics import MujocoPhysics

        return MujocoPhysics(obstacle_radius=obstacle_radius)
    raise RuntimeFault("RT0302", f"unknown physics {name!r}", "use rom or mujoco")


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
    from runtime.tamp.loop import Episode
    from runtime.tamp.obstacles import load_script, make_policy

    arts = open_artifacts(artifacts, backend, build_dir=build_dir)
    cells = load_script(script, arts.world) if policy == "script" else None
    pol = make_policy(policy, arts.world, seed, cells)
    phys = make_physics(physics)  # last: bad input is reported before the biped loads
    opt = Options(
        steps=steps,
        seed=seed,
        policy=policy,
        stop_duration=stop_duration,
        on_infeasible=on_infeasible,
        planner=planner,
    )
    try:
        res = Episode(arts, phys, pol, opt).run()
        res.snapshots = phys.snapshots()
        return res
    finally:
        phys.close()
