"""Benchmark of the TAMP loop's keyframe decision, with its baseline measured in the same run.

    python bench/decision_bench.py [ARTIFACT_DIR] [--seeds N] [--steps N] [--repeat N]
                                   [--backend c|table|bin] [--physics rom|mujoco] [--json]

A keyframe decision (``timing.json`` ``keyframe_decision``) is the action strategy's step on the
realised fine state, Algorithm 1 with the lookahead over its cheapest samples, the plan and
Proposition V.1, the lateral transition, plus, on a coarse move's first keyframe, the
observation, the navigation step and the action game's start. Prints, in CPU time (process_time):

* ``decide`` (Algorithm 1 alone, 51 samples): the generated-C sweep (``runtime.psp.csweep``)
  against the numpy sweep and the scalar loop, interleaved case by case;
* the loop's keyframe decision, median and p90 over every keyframe of ``--seeds`` episodes per
  repeat (default tamp_small, ROM physics), with the phase-space planner (the steps that run:
  the shipped action strategies ask it for a step it cannot execute after a few) and with the
  games' waypoint model (long runs), the generated sweep against numpy's, episode by episode;
  the strategy step, the planner and the real-time factor beside them, and the PSP's keyframe
  decisions by the number of lookahead checks they made (the median of a two-peaked spread says
  little by itself).

Goal (issue 14): keyframe decision <= 100 us median (the paper: 0.5 ms per walking step). The
machine may be shared: the ratio to the baseline measured in the same run is the robust number.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from bench.psp_bench import decision_cases  # noqa: E402
from runtime.psp import csweep, decide_loop  # noqa: E402
from runtime.psp import decision as D  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
KERNELS = ("c", "numpy")


def _stats(xs):
    s = sorted(xs)
    return {
        "n": len(s),
        "median_us": round(statistics.median(s) * 1e6, 2),
        "p90_us": round(s[int(0.9 * (len(s) - 1))] * 1e6, 2),
    }


def bench_decide(repeat: int, params) -> dict:
    """Algorithm 1 on random steps, each kernel and the scalar loop timed on the same case."""
    cases = decision_cases()
    times: dict = {k: [] for k in (*KERNELS, "loop")}
    for _ in range(repeat):
        for c in cases:
            for k in KERNELS:
                csweep.use(k)
                D._SWEEPS.clear()  # no memo hits: every call computes its sweep
                t0 = time.process_time()
                D.decide(*c, p=params)
                times[k].append(time.process_time() - t0)
            t0 = time.process_time()
            decide_loop(*c, p=params)
            times["loop"].append(time.process_time() - t0)
    csweep.use("c")
    return {k: _stats(v) for k, v in times.items()}


@contextlib.contextmanager
def counting_lookahead():
    """Yields a list that gets, per planned keyframe in order, the number of lookahead checks
    (``CoarseMove._next_feasible`` calls) its decision made: the PSP's decision time depends on
    it (one check when the cheapest sample's next step is executable, eight when none is)."""
    from runtime.tamp.keyframes import CoarseMove

    plan, check = CoarseMove.plan, CoarseMove._next_feasible
    counts: list = []

    def counted_plan(self):
        counts.append(0)
        return plan(self)

    def counted_check(self, *a):
        counts[-1] += 1
        return check(self, *a)

    CoarseMove.plan, CoarseMove._next_feasible = counted_plan, counted_check
    try:
        yield counts
    finally:
        CoarseMove.plan, CoarseMove._next_feasible = plan, check


def bench_loop(art, planner, backend, physics, seeds, steps, repeat) -> dict:
    """Every keyframe's decision time over the episodes, per kernel (interleaved)."""
    from runtime.tamp import run_episode

    out: dict = {
        k: {"kf": [], "strategy": [], "psp": [], "rtf": [], "steps": [], "checks": {}}
        for k in KERNELS
    }
    run_episode(art, steps=3, planner=planner, backend=backend)  # builds the C libraries
    for _ in range(repeat):
        for seed in range(seeds):
            for k in KERNELS:
                csweep.use(k)
                D._SWEEPS.clear()  # the same episode ran before: no memo from it
                with counting_lookahead() as counts:
                    r = run_episode(
                        art,
                        steps=steps,
                        seed=seed,
                        planner=planner,
                        backend=backend,
                        physics=physics,
                    )
                o = out[k]
                kfs = r.trace.keyframes
                for n, x in zip(counts, kfs):  # a plan that stops the run has no record
                    o["checks"].setdefault(n, []).append(x.decision_cpu_s)
                o["kf"] += [x.decision_cpu_s for x in kfs]
                o["strategy"] += [x.strategy_cpu_s for x in kfs]
                o["psp"] += [x.psp_cpu_s for x in kfs]
                o["rtf"].append(r.timing["real_time_factor"])
                o["steps"].append(r.metrics["steps"])
    csweep.use("c")
    res = {}
    for k, o in out.items():
        res[k] = {
            "keyframe_decision": _stats(o["kf"]),
            "action_strategy_step": _stats(o["strategy"]),
            "psp_step": _stats(o["psp"]),
            "real_time_factor_median": statistics.median(o["rtf"]),
            "steps_per_episode": sorted(set(o["steps"])),
            "by_lookahead_checks": {n: _stats(v) for n, v in sorted(o["checks"].items())},
        }
    return res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("artifacts", nargs="?", default=os.path.join(ROOT, "generated", "tamp_small"))
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--backend", default="c", choices=("c", "table", "bin"))
    ap.add_argument("--physics", default="rom", choices=("rom", "mujoco"))
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    if csweep.kernel() is None:
        print(
            "no casadi or C compiler: the generated sweep is unavailable, both columns are the numpy sweep"
        )
    from runtime.tamp.artifacts import open_artifacts

    world = open_artifacts(a.artifacts, "bin").world
    straight, _ = D.params_from_robot(world.robot, b_safety=world.fine.b_safety)
    out = {
        "decide": bench_decide(a.repeat, straight),
        "loop": {
            planner: bench_loop(
                a.artifacts, planner, a.backend, a.physics, a.seeds, a.steps, a.repeat
            )
            for planner in ("psp", "waypoints")
        },
        "load_average_1min": round(os.getloadavg()[0], 2),
        "cpus": os.cpu_count(),
    }
    if a.json:
        print(json.dumps(out, sort_keys=True, indent=2))
        return 0
    d = out["decide"]
    print(
        f"decide (Algorithm 1, {len(straight.samples())} samples): median "
        f"{d['c']['median_us']:.1f} us generated-C sweep vs {d['numpy']['median_us']:.1f} us numpy sweep "
        f"(x{d['numpy']['median_us'] / d['c']['median_us']:.1f}) vs "
        f"{d['loop']['median_us']:.1f} us scalar loop"
    )
    for planner, res in out["loop"].items():
        c, n = res["c"], res["numpy"]
        kc, kn = c["keyframe_decision"], n["keyframe_decision"]
        print(
            f"{planner:9s} keyframe decision ({kc['n']} keyframes, {a.physics}, {a.backend}, "
            f"steps/episode {c['steps_per_episode']}): median {kc['median_us']:.1f} us, p90 "
            f"{kc['p90_us']:.1f} us (numpy sweep: {kn['median_us']:.1f} / {kn['p90_us']:.1f} us); "
            f"strategy step {c['action_strategy_step']['median_us']:.1f} us, planner "
            f"{c['psp_step']['median_us']:.1f} us; real-time factor "
            f"{c['real_time_factor_median']:.1f} (numpy {n['real_time_factor_median']:.1f})"
        )
    by = out["loop"]["psp"]["c"]["by_lookahead_checks"]
    print(
        "psp keyframe decision by lookahead checks: "
        + "; ".join(
            f"{n}: {b['n']} keyframes, median {b['median_us']:.1f} us" for n, b in by.items()
        )
    )
    print(f"goal 100 us median (paper 500 us); load average {out['load_average_1min']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
