"""Benchmark: the navigation games of specs/nav_*.spec (issue 4), solved in-process with a choice
of encoding, variable order and reordering policy, to compare levers in one run on one load.

Prints one JSON line per run: CPU seconds per engine phase, peak BDD nodes, relation and strategy
BDD sizes, explicit strategy nodes, winning states, state bits.

    python bench/nav_bench.py nav_two_rooms_2obs nav_two_rooms_2obs_joint
    python bench/nav_bench.py nav_two_rooms_2obs --old            # the pre-compact encoding
    python bench/nav_bench.py nav_hardware --order interleaved --reorder sift-once-then-freeze
    python bench/nav_bench.py --roaming                           # joint vs individual, below

``--roaming``: the two-obstacle 10x5 map with both obstacles free to go anywhere (stairs
included) instead of one per room, individual and joint belief. In the shipped reconstruction
each obstacle's regions are disjoint from the other's, so the joint belief determines both
individual ones and the two games are the same up to renaming; only when the obstacles share
regions does the joint belief forget something (which obstacle is where) and can be cheaper.
Measured (2 cores, load 4): individual 36 bits, 149.9 CPU s (fixpoint 89.8, symbolic strategy
58.6), 167,421 strategy nodes; joint 30 bits, 149.3 s (87.3, 61.0), 136,448 nodes: ratio 1.0.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from specc.bitblast import var_bits  # noqa: E402
from specc.domain import navigation as nav  # noqa: E402
from specc.domain.scenarios import SCENARIOS, two_rooms  # noqa: E402
from specc.synth import REORDER, SynthOptions, solve  # noqa: E402


def roaming(belief: str):
    dom = two_rooms(2, belief)
    return replace(dom, obstacles=tuple(replace(o, forbidden=frozenset()) for o in dom.obstacles))


def run(name: str, dom, args) -> dict:
    c0 = time.process_time()
    lay = nav.layout(dom)
    order = "legacy" if args.old else args.order
    game = nav.build_game(lay, name, dom, var_order=order, compact=not args.old)
    c1 = time.process_time()
    opts = SynthOptions(strategy=args.strategy, progress=False, reorder=args.reorder)
    res = solve(game, opts)
    c2 = time.process_time()
    st = res.stats
    bits = sum(var_bits(v) for v in game.variables)
    return {
        "game": name,
        "encoding": "old" if args.old else "compact",
        "order": order,
        "reorder": args.reorder,
        "bits": bits,
        "realizable": res.realizable,
        "lower_cpu": round(c1 - c0, 2),
        "solve_cpu": round(c2 - c1, 2),
        "seconds": st["seconds"],
        "peak_nodes": st["peak_nodes"],
        "relation_nodes": st["relation_nodes"],
        "cpre_steps": st["cpre_steps"],
        "strategy_nodes": st["strategy_nodes"],
        "explicit_nodes": st["explicit_nodes"],
        "winning_states": st["winning_states"],
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("names", nargs="*", help="scenario names (specs/nav_*.spec stems)")
    ap.add_argument(
        "--old",
        action="store_true",
        help="the encoding and variable order before issue 4's second session",
    )
    ap.add_argument("--order", default="robot_first", choices=nav.VAR_ORDERS)
    ap.add_argument("--reorder", default="auto", choices=REORDER)
    ap.add_argument("--strategy", default="explicit", choices=("none", "symbolic", "explicit"))
    ap.add_argument(
        "--roaming",
        action="store_true",
        help="two_rooms 2 obstacles free to roam, individual and joint belief",
    )
    args = ap.parse_args()
    todo = [(n, SCENARIOS[n]()) for n in args.names]
    if args.roaming:
        todo += [("roam_individual", roaming("individual")), ("roam_joint", roaming("joint"))]
    for name, dom in todo:
        print(json.dumps(run(name, dom, args)), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
