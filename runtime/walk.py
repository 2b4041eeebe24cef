"""``python -m runtime.walk SCENARIO [--model FILE.xml] [--map FILE.json] [--short] [--out DIR]``

Run a biped scenario in MuJoCo on any robot model (default: the simple Digit-class model;
``runtime/biped/digit_fidelity.xml`` is the Digit-fidelity one). Scenarios: stand, walk, turn,
stairs, stop, push. Writes metrics.json (deterministic), timing.json (clock numbers),
com_footholds.png, velocity_tracking.png, torso.png and frame_*.png into DIR (default:
out/walk/SCENARIO). Exit 0 iff the scenario completed without a fall; 2 on bad input.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")

from runtime.errors import RuntimeFault, run_cli  # noqa: E402


def _parser():
    from runtime.biped.scenarios import SCENARIOS

    ap = argparse.ArgumentParser(prog="python -m runtime.walk", description=__doc__.split("\n")[0])
    ap.add_argument("scenario", help="one of: " + ", ".join(SCENARIOS))
    ap.add_argument("--model", default=None, help="robot MJCF (default: the simple model)")
    ap.add_argument("--map", default=None, help="joint-name map / per-robot parameters (JSON)")
    ap.add_argument("--short", action="store_true", help="brief version for CI")
    ap.add_argument("--out", default=None, help="output directory")
    ap.add_argument("--no-frames", action="store_true")
    ap.add_argument("--dv", type=float, default=0.3, help="push: CoM velocity jump (m/s)")
    ap.add_argument("--dir", default="y", choices=["x", "-x", "y", "-y"], help="push direction")
    ap.add_argument("--no-psp", action="store_true", help="walk: hand-written keyframes")
    ap.add_argument(
        "--springs",
        choices=["rigid", "model"],
        default=None,
        help="how the QP treats passive springs (default: the robot's parameter)",
    )
    ap.add_argument(
        "--sweep", action="store_true", help="push: sweep dv per direction, write push_sweep.json"
    )
    return ap


def main(argv=None) -> int:
    from runtime.biped.robot import load
    from runtime.biped.scenarios import SCENARIOS, push_sweep, run_scenario

    a = _parser().parse_args(argv)
    if a.scenario not in SCENARIOS:
        raise RuntimeFault(
            "RT0301", f"unknown scenario '{a.scenario}'", "one of: " + ", ".join(SCENARIOS)
        )
    # load once up front: bad models and maps fail here, and the warnings are shown once
    robot = load(a.model, a.map)
    for msg in robot.warnings:
        print(f"warning[RT0150]: {msg}", file=sys.stderr)
    out = Path(a.out or os.path.join("out", "walk", a.scenario))
    if a.sweep and a.scenario == "push":
        res = push_sweep(a.model, a.map, short=a.short)
        out.mkdir(parents=True, exist_ok=True)
        tmp = out / "push_sweep.json.tmp"
        tmp.write_text(json.dumps(res, indent=1, sort_keys=True) + "\n")
        os.replace(tmp, out / "push_sweep.json")
        print(json.dumps({d: v["largest_survived"] for d, v in res.items()}, sort_keys=True))
        return 0
    met, timing = run_scenario(
        a.scenario,
        a.model,
        a.map,
        short=a.short,
        out=out,
        frames=not a.no_frames,
        dv=a.dv,
        dir=a.dir,
        no_psp=a.no_psp,
        springs=a.springs,
    )
    keys = ("scenario", "fell", "completed", "steps_taken", "torso_tilt_max_deg")
    summary = {k: met.get(k) for k in keys}
    for k in ("placement_error_vs_plan_m", "apex_velocity"):
        if k in met:
            summary[k] = {kk: v for kk, v in met[k].items() if kk != "per_step"}
    for k in ("real_time_factor", "real_time_factor_cpu", "qp_solve_ms", "tick_ms"):
        summary[k] = timing[k]
    print(json.dumps(summary, sort_keys=True))
    return 0 if met["completed"] else 1


if __name__ == "__main__":
    raise SystemExit(run_cli(main))
