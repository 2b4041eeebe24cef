"""Benchmark: the action-planner games of a spec (default: the paper's 26 x 26, Table III), phase
by phase, in CPU seconds: lowering with the entry contract (explicit attractors), then per game
the engine's build, fixpoint and strategy (symbolic + explicit table), with the table's nodes, the
initial nodes, the symbolic strategy's BDD nodes and the peak live nodes.

    python bench/action_bench.py [specs/action_paper.spec] [--strategy explicit|symbolic|none]
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("spec", nargs="?", default=str(ROOT / "specs" / "action_paper.spec"))
    ap.add_argument("--strategy", default="explicit", choices=("explicit", "symbolic", "none"))
    a = ap.parse_args()
    from specc.pipeline import load_games
    from specc.synth import SynthOptions, solve

    print(f"load average {os.getloadavg()[0]:.2f}")
    c = time.process_time()
    games = [g for g in load_games(a.spec) if g.meta.get("kind") == "action"]
    load = time.process_time() - c
    print(
        f"lower + entry contract: {load:.2f} CPU s, {len(games)} games, "
        f"{games[0].meta.get('entry_states') if games else 0} entry states"
    )
    total = load
    print("game     turn      build  fixpoint  strategy  explicit  initial  symbolic     peak")
    for g in games:
        c = time.process_time()
        r = solve(g, SynthOptions(strategy=a.strategy, progress=False))
        total += time.process_time() - c
        s = r.stats
        sec = s["seconds"]
        init = len(r.strategy.initial) if r.strategy is not None else "-"
        print(
            f"{g.name.rsplit('_', 1)[-1]:>4} {g.meta['turn']:>8} {sec['build']:9.2f} "
            f"{sec['fixpoint']:9.2f} {sec['strategy']:9.2f} {s.get('explicit_nodes') or '-':>9} "
            f"{init:>8} {s.get('strategy_nodes') or '-':>9} {s['peak_nodes']:>8}"
            + ("" if r.realizable else "  UNREALIZABLE")
        )
    print(f"total {total:.2f} CPU s (without artifact writing)")


if __name__ == "__main__":
    main()
