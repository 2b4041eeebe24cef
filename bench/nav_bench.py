"""Benchmark: the navigation games of specs/nav_*.spec (issue 4), solved in-process with a choice
of encoding, variable order and reordering policy, to compare levers in one run on one load.

Prints one JSON line per run: CPU seconds per engine phase, peak BDD nodes, relation and strategy
BDD sizes, explicit strategy nodes, winning states, state bits.

    python bench/nav_bench.py nav_two_rooms_2obs nav_two_rooms_2obs_joint
    python bench/nav_bench.py nav_hardware --order interleaved --reorder sift-once-then-freeze

``--order`` re-sorts the variables of the game's own encoding (``navigation.encoding``):
``robot_first`` (the game's), ``obstacles_first``, ``beliefs_first``, or ``interleaved`` (each
obstacle beside its own belief bits). The encoding before the compact one (every obstacle over
all free cells, a bit per region) is ``tests/oracles/nav_full.py``; its measurements are in
``bench/NOTES.md``.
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


VAR_ORDERS = ("robot_first", "obstacles_first", "beliefs_first", "interleaved")


def reordered(enc: nav.Encoding, var_order: str) -> nav.Encoding:
    """``enc`` with its variables sorted by ``var_order``'s groups (stable inside a group)."""

    def kind(v):
        return 1 if v.name.startswith("obs_") else 2 if v.name.startswith("belief_") else 0

    if var_order == "interleaved":  # each obstacle directly followed by its own belief bits
        by_name = {v.name: v for v in enc.variables}
        own = {n: b.values() for n, b in zip(enc.obs_names, enc.beliefs)}
        out = [v for v in enc.variables if kind(v) == 0]
        for v in enc.variables:
            if kind(v) == 1:
                out += [v] + [by_name[b] for b in own[v.name] if b in by_name]
        out += [v for v in enc.variables if v not in out]  # joint belief bits
        return replace(enc, variables=tuple(out), order=var_order)
    rank = {"robot_first": (0, 1, 2), "obstacles_first": (1, 0, 2), "beliefs_first": (2, 1, 0)}
    key = rank[var_order]
    return replace(
        enc, variables=tuple(sorted(enc.variables, key=lambda v: key[kind(v)])), order=var_order
    )


def run(name: str, dom, args) -> dict:
    c0 = time.process_time()
    lay = nav.layout(dom)
    order = args.order
    game = nav.build_game(lay, name, dom, reordered(nav.encoding(lay), order))
    c1 = time.process_time()
    opts = SynthOptions(strategy=args.strategy, progress=False, reorder=args.reorder)
    res = solve(game, opts)
    c2 = time.process_time()
    st = res.stats
    bits = sum(var_bits(v) for v in game.variables)
    return {
        "game": name,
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
    ap.add_argument("--order", default="robot_first", choices=VAR_ORDERS)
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
