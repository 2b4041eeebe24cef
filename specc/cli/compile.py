"""``specc compile FILE... -o DIR``: synthesize and write the artifacts of each FILE into
``DIR/<file stem>/`` (strategy table JSON + binary, C code and header, optional DOT, report.json).

``--check``: recompile in memory and compare with ``DIR`` instead of writing; list stale files.

Exit status: compile 0 all realizable, 1 some game unrealizable (its counterstrategy table is
written), 2 error; ``--check`` 0 current, 1 stale, 2 error.

report.json is byte-identical across runs by default. ``--measure`` fills its "measured"
entries (CPU seconds per phase, wall seconds, peak BDD nodes, per game and for parsing), which
differ on every run; ``--check`` ignores them. ``--timings FILE`` writes wall timings of every
stage as JSON to a separate file, ``-v`` prints them.
"""

from __future__ import annotations

import hashlib
import json
import sys
import time
from pathlib import Path

HELP = "synthesize and write strategy artifacts (tables, C code, report), or check them"


def add_arguments(parser) -> None:
    parser.add_argument(
        "files", nargs="+", metavar="FILE", help=".spec, .structuredslugs or .slugsin file(s)"
    )
    parser.add_argument(
        "-o",
        "--output",
        required=True,
        metavar="DIR",
        help="artifact folder; each FILE goes to DIR/<file stem>/",
    )
    parser.add_argument(
        "--check", action="store_true", help="recompile in memory and fail (exit 1) if DIR differs"
    )
    parser.add_argument("--dot", action="store_true", help="also write <game>.dot (Graphviz)")
    parser.add_argument(
        "--strategy-form",
        choices=("table", "bdd", "auto"),
        default="auto",
        help="C code from the explicit table, from the strategy BDD, or table "
        "unless it is too large (default auto)",
    )
    parser.add_argument(
        "--init",
        choices=("slugs", "robotics"),
        default="slugs",
        help="initial-condition semantics (default slugs: for every initial "
        "environment state there is a winning initial system state)",
    )
    parser.add_argument("--backend", choices=("cudd", "autoref"), default="cudd")
    parser.add_argument(
        "--timeout",
        type=float,
        default=None,
        metavar="SECONDS",
        help="per game synthesis time limit (exit 2 when exceeded)",
    )
    parser.add_argument(
        "--node-limit",
        type=int,
        default=None,
        metavar="N",
        help="live BDD node limit (exit 2 when exceeded)",
    )
    parser.add_argument(
        "--timings",
        metavar="FILE",
        help="write seconds per phase as JSON to FILE (not an artifact)",
    )
    parser.add_argument(
        "--measure",
        action="store_true",
        help="record CPU seconds per phase and peak BDD nodes in report.json "
        "(its 'measured' entries; nondeterministic, ignored by --check)",
    )
    parser.add_argument("-v", "--verbose", action="store_true", help="print timings to stderr")
    parser.add_argument(
        "--output-format",
        default="full",
        choices=("full", "concise", "json", "github", "sarif"),
        help="diagnostics format",
    )


# explicit strategies larger than this many nodes are not tabled: with --strategy-form auto or
# bdd the game is solved again for the symbolic strategy only and the C code uses the BDD form
MAX_EXPLICIT_NODES = 2_000_000


def _solve(game, args):
    from specc.diagnostics import SpeccError
    from specc.ir import InitMode
    from specc.synth import SynthOptions, solve

    def opts(strategy):
        o = SynthOptions(
            init=InitMode(args.init),
            strategy=strategy,
            backend=args.backend,
            timeout=args.timeout,
            node_limit=args.node_limit,
        )
        if hasattr(o, "max_explicit_nodes"):
            o.max_explicit_nodes = MAX_EXPLICIT_NODES
        return o

    try:
        return solve(game, opts("explicit"))
    except SpeccError as e:
        too_big = any(d.code == "E0904" for d in e.diagnostics)
        if not too_big or args.strategy_form == "table":
            raise
        print(
            f"specc: game {game.name}: explicit strategy too large for a table; writing the "
            "BDD form of the C code only",
            file=sys.stderr,
        )
        return solve(game, opts("symbolic"))


def compile_file(path: str, args) -> tuple[dict, list, dict]:
    """(files, results, timings) of one input file, in memory."""
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.emit import emit_file
    from specc.ir import InitMode
    from specc.pipeline import load_games

    timings: dict = {}
    try:
        data = Path(path).read_bytes()
    except OSError as e:
        raise SpeccError(
            Diagnostic("E0001", f"cannot read {path}: {e.strerror}", help="check the path")
        ) from None
    sha = hashlib.sha256(data).hexdigest()
    t0, c0 = time.perf_counter(), time.process_time()
    warnings: list = []
    games = load_games(path, warnings)
    if warnings:
        from specc.cli.output import print_diagnostics

        print_diagnostics(warnings, getattr(args, "output_format", "full"))
    timings["parse"] = time.perf_counter() - t0
    parse_cpu = time.process_time() - c0
    results = []
    for g in games:
        t = time.perf_counter()
        r = _solve(g, args)
        timings[f"synth:{g.name}"] = time.perf_counter() - t
        stats = getattr(r, "stats", None) or {}
        if isinstance(stats.get("seconds"), dict):
            timings[f"engine:{g.name}"] = stats["seconds"]
        for k in ("peak_nodes", "wall_seconds"):  # nondeterministic: not in report.json
            if k in stats:
                timings[f"{k}:{g.name}"] = stats[k]
        results.append(r)
    t = time.perf_counter()
    files = emit_file(
        results,
        source_name=Path(path).name,
        source_sha256=sha,
        init_mode=InitMode(args.init),
        dot=args.dot,
        strategy_form=args.strategy_form,
        measured={"parse_cpu_seconds": round(parse_cpu, 3)}
        if getattr(args, "measure", False)
        else None,
    )
    timings["emit"] = time.perf_counter() - t
    return files, results, timings


def run(args) -> int:
    from specc.cli.output import print_diagnostics
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.emit import check_artifacts, write_artifacts

    out_root = Path(args.output)
    stems: dict[str, str] = {}
    for f in args.files:
        stem = Path(f).stem
        if stem in stems and stems[stem] != f:
            raise SpeccError(
                Diagnostic(
                    "E0705",
                    f"{stems[stem]} and {f} would both write {out_root / stem}/",
                    help="compile them into different -o folders, or rename one",
                )
            )
        stems[stem] = f
    status = 0
    all_timings: dict = {}
    stale_total = 0
    for f, stem in ((f, Path(f).stem) for f in args.files):
        target = out_root / stem
        try:
            t = time.perf_counter()
            files, results, timings = compile_file(f, args)
            if args.check:
                problems = check_artifacts(target, files)
                for name, reason in problems:
                    if args.output_format == "github":
                        print(
                            f"::error file={target / name}::{reason} artifact (compiled from "
                            f"{f}); run specc compile to regenerate it"
                        )
                    else:
                        print(f"{target / name}: {reason}")
                stale_total += len(problems)
            else:
                tw = time.perf_counter()
                write_artifacts(target, files)
                timings["write"] = time.perf_counter() - tw
                for r in results:
                    verdict = "REALIZABLE" if r.realizable else "UNREALIZABLE"
                    n = len(r.strategy) if r.strategy is not None else 0
                    kind = r.strategy.kind if r.strategy is not None else "no strategy"
                    print(f"{f}: game {r.game.name}: {verdict} ({kind}, {n} nodes) -> {target}/")
                    if not r.realizable:
                        status = max(status, 1)
            timings["total"] = time.perf_counter() - t
            all_timings[f] = timings
            if args.verbose:
                print(
                    f"{f}: "
                    + ", ".join(
                        f"{k} {v:.3f}s" for k, v in timings.items() if isinstance(v, float)
                    ),
                    file=sys.stderr,
                )
        except SpeccError as e:
            print_diagnostics(e.diagnostics, args.output_format)
            status = 2
    if args.check and status != 2:
        if stale_total:
            print(
                f"{stale_total} stale artifact file(s) under {out_root}/; run: specc compile "
                f"{' '.join(args.files)} -o {args.output}",
                file=sys.stderr,
            )
            status = 1
        else:
            status = 0
    if args.timings:
        Path(args.timings).write_text(json.dumps(all_timings, indent=1, sort_keys=True) + "\n")
    return status
