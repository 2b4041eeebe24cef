"""What a minimal unrealizable core costs, against one solve of the same game.

For each unrealizable variant in tests/specc/analysis/variants: CPU seconds of one
``specc.synth.solve`` (realizability only, the cheapest solve) and of ``find_core`` (the core
and the assumptions it needs), measured alternately in this process, median of ``--repeat``
runs; the core's size and its number of realizability checks. ``--cells`` also times the
cell-level core (the robot's moves minimised too) on the map variants.

    python3 -m bench.why_cores [--repeat 3] [--cells] [NAME ...]
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from specc.analysis.core import find_core
from specc.pipeline import load_games
from specc.synth import SynthOptions, solve

VARIANTS = Path(__file__).resolve().parents[1] / "tests" / "specc" / "analysis" / "variants"


def cpu(f, *args, **kw):
    c0 = time.process_time()
    r = f(*args, **kw)
    return time.process_time() - c0, r


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("names", nargs="*", help="variant file names (default: all)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--cells", action="store_true", help="also the cell-level core of maps")
    args = ap.parse_args(argv)
    paths = [VARIANTS / n for n in args.names] or sorted(VARIANTS.glob("*.spec"))
    opts = SynthOptions(strategy="none", progress=False)
    print(f"{'variant':42} {'solve s':>8} {'core s':>8} {'ratio':>6} {'core':>5} {'checks':>7}")
    for p in paths:
        game = load_games(str(p))[0]
        modes = [False] + ([True] if args.cells and "cells" in game.meta else [])
        for cells in modes:
            ts, tc = [], []
            for _ in range(max(1, args.repeat)):
                t, res = cpu(solve, game, opts)
                assert not res.realizable, p.name
                ts.append(t)
                t, core = cpu(find_core, game, opts, cells=cells)
                tc.append(t)
            s, c = statistics.median(ts), statistics.median(tc)
            name = p.name + (" --cells" if cells else "")
            print(
                f"{name:42} {s:8.2f} {c:8.2f} {c / s:6.1f} {len(core.clauses):5d} "
                f"{core.stats['checks']:7d}",
                flush=True,
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
