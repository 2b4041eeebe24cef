"""``specc synth FILE``: solve a GR(1) game (``.spec``, ``.structuredslugs``, ``.slugsin``).

Output contract: the first stdout line is ``REALIZABLE`` or ``UNREALIZABLE`` (the overall verdict:
realizable iff every game in the file is). When a file yields several games (a ``.spec`` with a
navigation and action games), one line ``REALIZABLE name`` / ``UNREALIZABLE name`` per game
follows. Then a short summary per game (CPU seconds per phase, peak BDD nodes, strategy size) and
the semantics sentence. Exit status: 0 realizable, 1 unrealizable, 2 error (bad input, timeout,
node limit, internal error).

``-o OUT`` writes the explicit strategy (or the counterstrategy) in SLUGS' ``--explicitStrategy
--jsonOutput`` JSON (``--json-strategy``: specc's own strategy JSON instead); with several games
OUT is a directory and each game goes to ``<name>.json``.
"""

from __future__ import annotations

import json
import sys
import time

from specc.cli import flags
from specc.cli.engine import add_engine_arguments, engine_options

HELP = "solve a GR(1) game; first line REALIZABLE/UNREALIZABLE; exit 0 / 1 / 2 (error)"


def add_arguments(parser) -> None:
    flags.add_files(parser, one=True)
    parser.add_argument(
        "--strategy",
        choices=("none", "symbolic", "explicit"),
        default=None,
        help="strategy to build (default: explicit with -o, else none)",
    )
    flags.add_output(
        parser,
        "write the explicit strategy (SLUGS JSON): to PATH if it has a file extension, else "
        "to PATH/<game>.json",
    )
    flags.add_init(parser)
    parser.add_argument(
        "--bias-for-action",
        action="store_true",
        help="prefer moves that progress towards the goal over waiting on the "
        "environment's liveness (SLUGS --biasForAction)",
    )
    flags.add_backend(parser)
    flags.add_limits(parser)
    flags.add_non_blocking(parser)
    parser.add_argument(
        "--json-strategy",
        action="store_true",
        help="with -o: write specc's own strategy JSON instead of SLUGS'",
    )
    add_engine_arguments(parser)
    parser.add_argument(
        "--stats-json",
        action="store_true",
        help="print the statistics as one JSON object per game after the summary",
    )
    flags.add_output_format(parser)


def strategy_json(strategy, game) -> str:
    """specc's own strategy JSON (sorted keys, integers only)."""
    d = {
        "format": "specc-strategy",
        "version": 1,
        "kind": strategy.kind,
        "game": game.name,
        "inputs": [v.to_json() for v in strategy.inputs],
        "outputs": [v.to_json() for v in strategy.outputs],
        "initial": list(strategy.initial),
        "nodes": [
            {
                "id": n.id,
                "goal": n.goal,
                "rank": n.rank,
                "inputs": list(n.inputs),
                "outputs": list(n.outputs),
                "successors": list(n.successors),
            }
            for n in strategy.nodes
        ],
    }
    return json.dumps(d, sort_keys=True, separators=(",", ":")) + "\n"


def _load(path):
    from specc.diagnostics import SpeccError
    from specc.pipeline import load_games

    t = time.process_time()
    warnings: list = []
    try:
        games = load_games(path, warnings)
    except SpeccError as e:
        raise SpeccError(e.diagnostics, exit_code=2) from None
    dt = time.process_time() - t
    if warnings:  # on stderr: stdout's first line stays the verdict
        from specc.cli.output import print_diagnostics

        print_diagnostics(warnings)
    for g in games:
        g.meta.setdefault("parse_seconds", dt / max(1, len(games)))
    return games


def run(args) -> int:
    from specc.atomic import write_atomic
    from specc.cli.inputs import stdin_as_file
    from specc.ir import InitMode, semantics_text
    from specc.synth import SynthOptions, solve

    flags.resolve(args)
    with stdin_as_file([args.file]) as (paths, _tmp):
        games = _load(paths[0])
    strategy = args.strategy or ("explicit" if args.output else "none")
    if args.output and strategy != "explicit":
        from specc.diagnostics import Diagnostic, SpeccError

        raise SpeccError(
            Diagnostic(
                "E0908",
                "-o needs an explicit strategy",
                help="drop --strategy, or use --strategy explicit",
            )
        )
    mode = InitMode(args.init)
    kw = engine_options(args)
    opts = SynthOptions(
        init=mode,
        strategy=strategy,
        bias_for_action=args.bias_for_action,
        non_blocking=args.non_blocking,
        backend=args.backend,
        timeout=args.timeout,
        node_limit=args.node_limit,
        **kw,
    )
    results = []
    t0 = time.perf_counter()
    for g in games:
        if opts.timeout is not None:
            left = args.timeout - (time.perf_counter() - t0)
            opts.timeout = max(left, 0.001)
        results.append(solve(g, opts))
    ok = all(r.realizable for r in results)
    out = sys.stdout
    out.write("REALIZABLE\n" if ok else "UNREALIZABLE\n")
    if len(results) > 1:
        for r in results:
            out.write(f"{'REALIZABLE' if r.realizable else 'UNREALIZABLE'} {r.game.name}\n")
    for r in results:
        s = r.stats
        sec = s["seconds"]
        phases = ", ".join(
            f"{k} {sec.get(k, 0.0):.2f}" for k in ("parse", "build", "fixpoint", "strategy")
        )
        size = []
        if s.get("strategy_nodes") is not None:
            size.append(f"symbolic strategy {s['strategy_nodes']} BDD nodes")
        if s.get("explicit_nodes") is not None:
            kind = r.strategy.kind if r.strategy is not None else "strategy"
            size.append(f"explicit {kind} {s['explicit_nodes']} nodes")
        out.write(
            f"game {r.game.name}: {'realizable' if r.realizable else 'unrealizable'}; "
            f"CPU s: {phases}; peak BDD nodes {s['peak_nodes']}; "
            f"{s['cpre_steps']} CPre steps in {s['iterations']} rounds"
            + (f"; {'; '.join(size)}" if size else "")
            + (
                f"; winning states {s['winning_states']}"
                if s.get("winning_states") is not None
                else ""
            )
            + "\n"
        )
        if args.stats_json:
            out.write(json.dumps({"game": r.game.name, **s}, sort_keys=True) + "\n")
    out.write("semantics: " + semantics_text(mode) + "\n")
    if args.output:
        from pathlib import Path

        def text(r):
            if args.json_strategy:
                return strategy_json(r.strategy, r.game)
            from specc.slugs import strategy_to_slugs_json

            return strategy_to_slugs_json(r.strategy, r.game)

        if len(results) == 1 and Path(args.output).suffix and not Path(args.output).is_dir():
            write_atomic(args.output, text(results[0]))
        else:
            for r in results:
                write_atomic(Path(args.output) / f"{r.game.name}.json", text(r))
    return 0 if ok else 1
