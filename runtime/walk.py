"""``python -m runtime.walk SCENARIO [--short] [--out DIR]``: run a biped scenario in MuJoCo.

Scenarios: stand, walk, turn, stairs, stop, push. Writes metrics.json (deterministic),
timing.json (wall clock), com_footholds.png, velocity_tracking.png, torso.png and frame_*.png
into DIR (default: out/walk/SCENARIO).
"""

from __future__ import annotations

import argparse
import json
import os
import sys

os.environ.setdefault("MUJOCO_GL", "egl")


def main(argv=None) -> int:
    from runtime.biped.scenarios import SCENARIOS, run_scenario
    from specc.diagnostics import SpeccError

    ap = argparse.ArgumentParser(prog="python -m runtime.walk", description=__doc__.split("\n")[0])
    ap.add_argument("scenario", choices=SCENARIOS)
    ap.add_argument("--short", action="store_true", help="brief version for CI")
    ap.add_argument("--out", default=None, help="output directory")
    ap.add_argument("--no-frames", action="store_true")
    ap.add_argument("--dv", type=float, default=0.3, help="push: CoM velocity jump (m/s)")
    ap.add_argument("--dir", default="y", choices=["x", "-x", "y", "-y"], help="push direction")
    ap.add_argument("--no-psp", action="store_true", help="walk: hand-written keyframes")
    ap.add_argument(
        "--sweep", action="store_true", help="push: sweep dv per direction, write push_sweep.json"
    )
    a = ap.parse_args(argv)
    out = a.out or os.path.join("out", "walk", a.scenario)
    if a.sweep and a.scenario == "push":
        from pathlib import Path

        from runtime.biped.scenarios import push_sweep

        res = push_sweep(short=a.short)
        Path(out).mkdir(parents=True, exist_ok=True)
        (Path(out) / "push_sweep.json").write_text(json.dumps(res, indent=1, sort_keys=True) + "\n")
        print(json.dumps({d: v["largest_survived"] for d, v in res.items()}, sort_keys=True))
        return 0
    try:
        met, timing = run_scenario(
            a.scenario,
            short=a.short,
            out=out,
            frames=not a.no_frames,
            dv=a.dv,
            dir=a.dir,
            no_psp=a.no_psp,
        )
    except SpeccError as e:
        print(str(e), file=sys.stderr)
        return e.exit_code
    keys = ("scenario", "fell", "completed", "steps_taken", "torso_tilt_max_deg")
    summary = {k: met.get(k) for k in keys}
    for k in ("placement_error_vs_plan_m", "apex_velocity"):
        if k in met:
            summary[k] = {kk: v for kk, v in met[k].items() if kk != "per_step"}
    summary["real_time_factor"] = timing["real_time_factor"]
    summary["real_time_factor_cpu"] = timing["real_time_factor_cpu"]
    summary["qp_solve_ms"] = timing["qp_solve_ms"]
    print(json.dumps(summary, sort_keys=True))
    return 0 if met["completed"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
