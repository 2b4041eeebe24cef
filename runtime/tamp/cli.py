"""``python -m runtime.tamp ARTIFACT_DIR [--steps N] [--seed S] [--obstacles random|greedy|script
FILE] [--physics rom|mujoco] [--backend c|table|bin] [--out DIR]``

Runs the whole loop on one artifact folder (``specc compile SPEC -o DIR`` of a spec with a map
and a robot block) and writes ``metrics.json`` (deterministic), ``timing.json`` (CPU times,
real-time factor), ``trace.json`` (every keyframe and turn) and the pictures (``map.png``,
``belief.png``, ``tracking.png``; with MuJoCo also ``frames/`` and ``walk.gif``) to ``--out``
(default ``tamp_out``). Exit status: 0 iff the run completed without a collision or a fall; 1
when it did not (the reason is in ``metrics.json`` and on stderr); 2 on bad input (a clear
message, never a traceback).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from runtime.errors import RuntimeFault, run_cli


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="python -m runtime.tamp",
        description="Run compiled navigation and action strategies with the phase-space planner "
        "among moving obstacles.",
    )
    ap.add_argument("artifacts", metavar="ARTIFACT_DIR", help="folder written by specc compile")
    ap.add_argument("--steps", type=int, default=200, help="high-level actions (default 200)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument(
        "--obstacles",
        nargs="+",
        default=["random"],
        metavar="POLICY",
        help="random | greedy | script FILE (default random)",
    )
    ap.add_argument("--physics", default="rom", choices=("rom", "mujoco"))
    ap.add_argument(
        "--planner",
        default="psp",
        choices=("psp", "waypoints"),
        help="middle level: the phase-space planner (default) or the action games' own motion "
        "model (no dynamics; for navigation-level runs)",
    )
    ap.add_argument(
        "--on-infeasible",
        default="stop",
        choices=("stop", "cross"),
        help="a commanded step the phase-space planner cannot execute: stop the run (default) "
        "or replay the plan that crosses the legs, counted in leg_crossings",
    )
    ap.add_argument("--backend", default="c", choices=("c", "table", "bin"))
    ap.add_argument("--out", default="tamp_out", metavar="DIR")
    ap.add_argument("--stop-duration", type=float, default=2.0, metavar="S")
    ap.add_argument("--no-plots", action="store_true", help="skip the pictures")
    return ap


def dumps(obj) -> bytes:
    return (json.dumps(obj, sort_keys=True, indent=1) + "\n").encode("utf-8")


def write_atomic(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def policy_args(values: list):
    """(policy name, script path or None) from ``--obstacles``."""
    name = values[0]
    if name == "script":
        if len(values) != 2:
            raise RuntimeFault(
                "RT0302", "--obstacles script needs one FILE", "--obstacles script FILE"
            )
        return name, values[1]
    if len(values) != 1 or name not in ("random", "greedy"):
        raise RuntimeFault(
            "RT0302",
            f"--obstacles {' '.join(values)}: unknown policy",
            "use random, greedy or script FILE",
        )
    return name, None


def run(args) -> int:
    from runtime.tamp import run_episode

    if args.steps < 1:
        raise RuntimeFault(
            "RT0302", f"--steps {args.steps}: needs at least one step", "e.g. --steps 200"
        )
    if not args.stop_duration > 0:
        raise RuntimeFault(
            "RT0302",
            f"--stop-duration {args.stop_duration}: must be positive",
            "seconds a navigation stop lasts, e.g. 2",
        )
    name, script = policy_args(args.obstacles)
    res = run_episode(
        args.artifacts,
        steps=args.steps,
        seed=args.seed,
        policy=name,
        script=script,
        physics=args.physics,
        backend=args.backend,
        stop_duration=args.stop_duration,
        on_infeasible=args.on_infeasible,
        planner=args.planner,
    )
    out = Path(args.out)
    write_outputs(res, out, plots=not args.no_plots)
    m = res.metrics
    print(
        f"{m['spec']}: {m['steps']} steps, {m['turns']} turns, {m['waypoint_corrections']} "
        f"waypoint corrections, {m['goals_reached']} goals, {m['collisions']} collisions, "
        f"{m['falls']} falls, min obstacle clearance {m['min_obstacle_distance_m']} m, belief "
        f"{'sound' if m['belief_sound'] else 'UNSOUND'} -> {out}/"
    )
    if m["stopped"]:
        print(f"stopped: {m['stopped']['reason']}", file=sys.stderr)
    return 0 if res.ok else 1


def write_outputs(res, out: Path, plots: bool = True) -> None:
    from runtime.tamp.trace import trace_document

    write_atomic(out / "metrics.json", dumps(res.metrics))
    write_atomic(out / "timing.json", dumps(res.timing))
    write_atomic(out / "trace.json", dumps(trace_document(res)))
    if plots:
        from runtime.tamp import plots as P

        P.draw_all(res, out)
        if res.snapshots is not None:
            from runtime.tamp.render import write_frames

            print(f"frames: {write_frames(res.snapshots, out)}", file=sys.stderr)


def headless() -> None:
    """Render without a display: MuJoCo picks its GL platform when it is first imported."""
    os.environ.setdefault("MUJOCO_GL", "egl")


def main(argv=None) -> int:
    args = parser().parse_args(argv)
    headless()
    return run_cli(lambda: run(args))
