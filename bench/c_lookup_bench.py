#!/usr/bin/env python3
"""C strategy lookups per second, artifact sizes and compile times.

    python bench/c_lookup_bench.py --spec FILE            # a spec, solved with specc.synth
    python bench/c_lookup_bench.py --grid 16              # the shared suite's gridgame, N=16
    python bench/c_lookup_bench.py --synthetic 50000      # a random 50,000-node table

Builds the generated C with ``cc -O2`` three times (as generated, ``-DSPECC_DIRECT_INDEX``:
direct index then binary search, ``-DSPECC_BINARY_SEARCH_ONLY``), replays a precomputed random walk through the strategy (every
call a valid ``step``, ``init`` after dead ends) for ``--seconds`` and prints one JSON object:
nodes, edges, calls per second (wall clock, and per CPU second of the process, which is less
sensitive to a loaded machine), artifact bytes, and seconds per phase. Single-threaded; on a
shared machine take the best of ``--repeat`` runs.
"""

from __future__ import annotations

import argparse
import json
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from specc.emit import emit_file, write_artifacts  # noqa: E402
from specc.emit.cdriver import STRICT, bench_driver, build  # noqa: E402
from specc.emit.synthetic import fake_result, random_strategy  # noqa: E402
from specc.emit.table import build_table, sha256_hex  # noqa: E402


def _load(path: str):
    from specc.pipeline import load_games

    return load_games(path)


def _strategy_from_json(path: Path):
    from specc.ir import BoolType, EnumType, ExplicitStrategy, IntType, Node, Owner, Variable

    doc = json.loads(path.read_text())

    def var(d):
        t = {
            "bool": lambda: BoolType(),
            "int": lambda: IntType(d.get("lo", 0), d.get("hi", 0)),
            "enum": lambda: EnumType(tuple(d.get("values", ()))),
        }[d["type"]]()
        return Variable(d["name"], t, Owner(d["owner"]))

    nodes = [
        Node(i, g, tuple(x), tuple(y), tuple(sc), r)
        for i, (g, x, y, sc, r) in enumerate(doc["nodes"])
    ]
    s = ExplicitStrategy(
        doc["kind"],
        tuple(map(var, doc["inputs"])),
        tuple(map(var, doc["outputs"])),
        nodes,
        tuple(doc["initial"]),
    )
    return s, doc["game"]


def _python_table_rate(directory: Path, cname: str, steps: int = 200_000) -> float:
    from runtime.strategy import load

    ctl = load(directory / f"{cname}.strategy.json")
    t = ctl.table
    rng = random.Random(0)
    inits = [tuple(t.node_inputs[i].tolist()) for i in t.initial]
    start, succ = t.succ_start.tolist(), t.succ.tolist()
    ins = [tuple(r) for r in t.node_inputs.tolist()]
    trace, node = [], None
    for _ in range(steps):
        if node is None or start[node] == start[node + 1]:
            k = rng.randrange(len(t.initial))
            trace.append((True, inits[k]))
            node = int(t.initial[k])
        else:
            node = succ[rng.randrange(start[node], start[node + 1])]
            trace.append((False, ins[node]))
    t0 = time.perf_counter()
    for is_init, x in trace:
        (ctl.init if is_init else ctl.step)(x)
    return steps / (time.perf_counter() - t0)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--spec", help="a .spec / .structuredslugs / .slugsin file")
    g.add_argument("--grid", type=int, help="gridgame.py size N (needs ../shared/bench)")
    g.add_argument("--synthetic", type=int, help="a random strategy with this many nodes")
    g.add_argument("--table", help="an existing <game>.strategy.json (no synthesis)")
    ap.add_argument("--seconds", type=float, default=1.0, help="timed seconds per variant")
    ap.add_argument("--repeat", type=int, default=3, help="runs per variant (best is kept)")
    ap.add_argument("--trace", type=int, default=1 << 20, help="random-walk length")
    ap.add_argument("--keep", help="keep the artifacts in this folder")
    ap.add_argument("-o", "--output", help="also write the JSON here")
    args = ap.parse_args(argv)
    if not (args.spec or args.grid or args.synthetic or args.table):
        args.grid = 16
    res: dict = {"seconds": {}}
    t0 = time.perf_counter()
    if args.table:
        s, name = _strategy_from_json(Path(args.table))
        result = fake_result(s, name)
        source = Path(args.table).read_bytes()
        res["source"] = f"table {Path(args.table).name}"
    elif args.synthetic:
        s = random_strategy(args.synthetic, seed=1)
        result = fake_result(s, "synthetic")
        source = f"synthetic {args.synthetic}".encode()
        res["source"] = f"synthetic random strategy, {args.synthetic} nodes"
    else:
        from specc.synth import solve

        if args.grid:
            from bench.shared import ABSENT, shared_bench_dir

            root = shared_bench_dir()
            if root is None:
                print(f"{ABSENT}; use --synthetic", file=sys.stderr)
                return 2
            gen = root / "gridgame.py"
            text = subprocess.run(
                [sys.executable, str(gen), "--format", "slugs", "--size", str(args.grid)],
                capture_output=True,
                text=True,
                check=True,
            ).stdout
            spec = Path(tempfile.mkdtemp()) / f"grid{args.grid}.structuredslugs"
            spec.write_text(text)
            res["source"] = f"gridgame.py --size {args.grid}"
        else:
            spec = Path(args.spec)
            res["source"] = spec.name
        source = spec.read_bytes()
        (game,) = _load(str(spec))[:1]
        tp = time.perf_counter()
        result = solve(game)
        res["seconds"]["synthesis"] = round(time.perf_counter() - tp, 3)
        res["engine_seconds"] = result.stats.get("seconds")
    te = time.perf_counter()
    files = emit_file(
        [result], source_name="bench", source_sha256=sha256_hex(source), strategy_form="table"
    )
    res["seconds"]["emit"] = round(time.perf_counter() - te, 3)
    cname = [f for f in files if f.endswith(".c")][0][:-2]
    out = Path(args.keep) if args.keep else Path(tempfile.mkdtemp())
    write_artifacts(out, files)
    table = build_table(result.strategy, result.game.name, max(len(result.game.sys_liveness), 1))
    res.update(
        nodes=table.n_nodes,
        edges=table.n_edges,
        initial=len(table.initial),
        inputs=len(table.inputs),
        outputs=len(table.outputs),
    )
    res["artifact_bytes"] = {k: len(v) for k, v in sorted(files.items())}
    c = out / f"{cname}.c"
    tc = time.perf_counter()
    r = build([c], out / "strict.o", STRICT + ("-O2", "-c"))
    res["seconds"]["cc_strict_O2"] = round(time.perf_counter() - tc, 3)
    if r.returncode or r.stderr:
        print(r.stderr, file=sys.stderr)
        return 1
    res["object_bytes"] = (out / "strict.o").stat().st_size
    import re

    m = re.search(r"Direct index: (on|off) \((\d+)% of the edges\)", c.read_text())
    res["direct_index"] = {"generated": m.group(1), "hit_percent": int(m.group(2))} if m else None
    (out / "bench.c").write_text(bench_driver(table, cname))
    # the driver (with its oracle copy of the table) is compiled once, the strategy per variant
    r = build([out / "bench.c"], out / "driver.o", ("-std=c99", "-O2", "-c", f"-I{out}"))
    if r.returncode:
        print(r.stderr, file=sys.stderr)
        return 1
    res["calls_per_second"] = {}
    res["calls_per_cpu_second"] = {}
    for variant, flags in (
        ("generated_default", ()),
        ("direct_then_binary", ("-DSPECC_DIRECT_INDEX",)),
        ("binary_only", ("-DSPECC_BINARY_SEARCH_ONLY",)),
    ):
        exe = out / f"bench_{variant}"
        r = build([out / "driver.o", c], exe, ("-std=c99", "-O2") + flags)
        if r.returncode:
            print(r.stderr, file=sys.stderr)
            return 1
        best = best_cpu = 0.0
        for _ in range(args.repeat):
            p = subprocess.run(
                [str(exe), str(args.trace), str(args.seconds)],
                capture_output=True,
                text=True,
                timeout=120,
            )
            if p.returncode:
                print(p.stdout + p.stderr, file=sys.stderr)
                return 1
            d = json.loads(p.stdout)
            best = max(best, d["calls_per_second"])
            best_cpu = max(best_cpu, d["calls_per_cpu_second"])
        res["calls_per_second"][variant] = round(best)
        res["calls_per_cpu_second"][variant] = round(best_cpu)
    if getattr(result, "symbolic", None) is not None:
        bdir = out / "bdd"
        bfiles = emit_file(
            [result], source_name="bench", source_sha256=sha256_hex(source), strategy_form="bdd"
        )
        write_artifacts(bdir, bfiles)
        res["bdd_form_bytes"] = {
            k: len(v) for k, v in sorted(bfiles.items()) if k.endswith((".c", ".h"))
        }
        exe = bdir / "bench_bdd"
        tc = time.perf_counter()
        r = build([bdir / f"{cname}.c"], bdir / "strategy.o", ("-std=c99", "-O2", "-c"))
        res["seconds"]["cc_bdd_form_O2"] = round(time.perf_counter() - tc, 3)
        if r.returncode == 0:  # the driver again, against this form's header (state size)
            (bdir / "bench.c").write_text(bench_driver(table, cname))
            r = build([bdir / "bench.c", bdir / "strategy.o"], exe, ("-std=c99", "-O2"))
        if r.returncode:
            print(r.stderr, file=sys.stderr)
            return 1
        best = best_cpu = 0.0
        for _ in range(args.repeat):
            p = subprocess.run(
                [str(exe), str(args.trace), str(args.seconds)],
                capture_output=True,
                text=True,
                timeout=300,
            )
            if p.returncode:
                print(p.stdout + p.stderr, file=sys.stderr)
                return 1
            d = json.loads(p.stdout)
            best, best_cpu = (
                max(best, d["calls_per_second"]),
                max(best_cpu, d["calls_per_cpu_second"]),
            )
        res["calls_per_second"]["bdd_form"] = round(best)
        res["calls_per_cpu_second"]["bdd_form"] = round(best_cpu)
    res["python_table_steps_per_second"] = round(_python_table_rate(out, cname))
    res["seconds"]["total"] = round(time.perf_counter() - t0, 3)
    text = json.dumps(res, indent=1, sort_keys=True)
    print(text)
    if args.output:
        Path(args.output).write_text(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
