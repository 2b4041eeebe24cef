"""Benchmark of the phase-space planner (runtime.psp), with baselines measured in the same run.

    python bench/psp_bench.py [--repeat N] [--quick] [--json]

Prints medians of:
* one full OWS decision: Algorithm 1 over its 51 samples (v_inc = 0.01 in [0.2, 0.7]) with the
  sagittal and lateral plans of every sample (``runtime.psp.decide``), against the scalar loop
  written as Algorithm 1 (``decide_loop``): goal <= 0.05 ms (the paper: 0.5 ms);
* one online planner step (decision + plan + Prop. V.1 check + global frame),
* one controllable-region synthesis of a Table I transition (both half steps), against the
  plain fixpoint rounds (``RegionParams(sweep=False)``): goal <= 0.5 s (the paper: 3.6 s).

The machine may be shared: medians over repeats, and the ratio to a baseline measured in the
same run is the robust number.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import numpy as np  # noqa: E402

from runtime.psp import ApexState, PhaseSpacePlanner, decide, decide_loop  # noqa: E402
from runtime.psp import decision as D  # noqa: E402
from runtime.psp.regions import RegionParams, synthesize_step  # noqa: E402


def _median_us(fn, args_list, repeat):
    times = []
    for _ in range(repeat):
        for a in args_list:
            D._SWEEPS.clear()  # the decision memo: every call computes (repeats would hit it)
            t0 = time.perf_counter_ns()
            fn(*a)
            times.append(time.perf_counter_ns() - t0)
    return statistics.median(times) / 1000.0


def decision_cases(n=50, seed=0) -> list:
    """Straight steps ``(d, v_c, dy1_c, dy2_c, stance, dtheta_deg)`` around Table III."""
    rng = np.random.default_rng(seed)
    return [
        (
            float(rng.choice([0.21, 0.31, 0.42, 0.52])),
            float(rng.uniform(0.25, 0.65)),
            float(rng.uniform(0.0, 0.15)),
            float(rng.uniform(0.1, 0.18)),
            int(rng.choice([-1, 1])),
            0.0,
        )
        for _ in range(n)
    ]


def bench_decision(repeat):
    cases = decision_cases()
    for c in cases[:5]:
        decide(*c), decide_loop(*c)  # warm up
    vec = _median_us(decide, cases, repeat)
    loop = _median_us(decide_loop, cases, max(1, repeat // 4))
    return {
        "decide_median_us": round(vec, 2),
        "decide_loop_median_us": round(loop, 2),
        "speedup": round(loop / vec, 2),
        "goal_us": 50.0,
        "paper_us": 500.0,
    }


def bench_planner(repeat):
    times = []
    for _ in range(repeat):
        pl = PhaseSpacePlanner(ApexState())
        D._SWEEPS.clear()  # the same 20 steps as the last repeat: no memo from it
        for _ in range(20):
            t0 = time.perf_counter_ns()
            pl.step(0.42)
            times.append(time.perf_counter_ns() - t0)
    return {"planner_step_median_us": round(statistics.median(times) / 1000.0, 2)}


def bench_regions(repeat, quick):
    cases = (
        [(0.416, (0.45, 0.7))]
        if quick
        else [(0.312, (0.2, 0.45)), (0.416, (0.45, 0.7)), (0.52, (0.2, 0.45))]
    )
    fast, base, cpu = [], [], []
    for d, m in cases:
        for _ in range(repeat):
            c0 = time.process_time()
            fast.append(synthesize_step(d, m, RegionParams()).seconds)
            cpu.append(time.process_time() - c0)
        base.append(synthesize_step(d, m, RegionParams(sweep=False)).seconds)
    f, b = statistics.median(fast), statistics.median(base)
    return {
        "synthesis_median_s": round(f, 3),
        "synthesis_median_cpu_s": round(statistics.median(cpu), 3),
        "fixpoint_baseline_median_s": round(b, 3),
        "speedup": round(b / f, 2),
        "goal_s": 0.5,
        "paper_s": 3.6,
        "transitions": [[d, list(m)] for d, m in cases],
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=20)
    ap.add_argument("--quick", action="store_true", help="fewer repeats (smoke run)")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    rep = 3 if a.quick else a.repeat
    out = {
        "decision": bench_decision(rep),
        "planner": bench_planner(max(1, rep // 4)),
        "regions": bench_regions(max(1, min(rep, 5)), a.quick),
        "load_average_1min": round(os.getloadavg()[0], 2),
        "cpus": os.cpu_count(),
    }
    if a.json:
        print(json.dumps(out, sort_keys=True, indent=2))
        return 0
    d, r = out["decision"], out["regions"]
    print(
        f"OWS decision (Algorithm 1, 51 samples, lateral plan): median {d['decide_median_us']:.1f}"
        f" us vectorised vs {d['decide_loop_median_us']:.1f} us scalar loop "
        f"(x{d['speedup']:.1f}); goal 50 us, paper 500 us"
    )
    print(f"online planner step: median {out['planner']['planner_step_median_us']:.1f} us")
    print(
        f"controllable-region synthesis (FHWS + SHWS): median {r['synthesis_median_s']:.3f} s "
        f"wall ({r['synthesis_median_cpu_s']:.3f} s CPU) "
        f"vs {r['fixpoint_baseline_median_s']:.3f} s plain fixpoint (x{r['speedup']:.2f}); "
        f"goal 0.5 s, paper 3.6 s"
    )
    print(f"load average {out['load_average_1min']} on {out['cpus']} cpus")
    return 0


if __name__ == "__main__":
    sys.exit(main())
