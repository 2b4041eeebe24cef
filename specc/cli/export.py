"""``specc export --format slugsin|structuredslugs|tlsf|json|aiger FILE [-o OUT]``: translate a
spec.

``slugsin`` and ``structuredslugs`` use the SLUGS writers (``specc.slugs``) so any spec can be
cross-checked with SLUGS; ``tlsf`` is SYNTCOMP's format (``specc.tlsf``: GR(1) as LTL, integers
bit-encoded) for Strix, ltlsynt and the other LTL synthesis tools; ``json`` is specc's own dump
of the game (``game_to_json``); ``aiger`` solves the game and writes the strategy as an AIGER
circuit (``specc.emit.aiger``, as ltlsynt writes controllers); ``dot`` points to ``compile
--dot``. A spec with several games (navigation and action games) exports the one named by
``--game`` (default: the first). ``-o`` is a file, or a folder that gets ``<game>.<format>``.
Exit 0, or 2 on any error (the input's own errors included: export is not a checker)."""

from __future__ import annotations

import json
import os
import sys

from specc.cli import flags

HELP = "translate a spec to slugsin, structuredslugs, tlsf, json (the game) or aiger (its strategy)"
FORMATS = ("slugsin", "structuredslugs", "tlsf", "json", "aiger", "dot")
EXTENSIONS = {"aiger": "aag", "structuredslugs": "structuredslugs"}


def add_arguments(parser) -> None:
    flags.add_files(parser, one=True)
    parser.add_argument("--format", required=True, choices=FORMATS, help="what to write")
    flags.add_output(
        parser, "output file, or a folder that gets <game>.<format> (default: standard output)"
    )
    parser.add_argument("--game", metavar="NAME", help="which game, when the spec has several")
    flags.add_init(parser)
    flags.add_backend(parser)
    flags.add_output_format(parser)


def game_to_json(game, base: str = ".") -> dict:
    """The game as JSON data: variables, and per section its clauses, with expressions as one
    node table (children before parents; shared sub-formulas appear once). Span paths are
    relative to ``base`` (the exported file's folder): no absolute paths."""
    from specc.ir import expr as X

    ids: dict = {}
    nodes: list = []

    def node_json(n):
        if isinstance(n, X.Const):
            d = {"k": "const", "value": n.value if isinstance(n.value, int) else bool(n.value)}
            if isinstance(n.value, bool):
                d["value"] = bool(n.value)
            if n.type is not None and hasattr(n.type, "values"):
                d["enum"] = n.type.values[n.value]
            return d
        if isinstance(n, X.Var):
            return {"k": "var", "name": n.name, "primed": n.primed}
        kind = type(n).__name__.lower()
        d = {"k": kind, "args": [ids[id(c)] for c in n.children()]}
        if isinstance(n, (X.Cmp, X.Arith)):
            d["op"] = n.op
        return d

    sections = {}
    for s, clauses in game.sections():
        out = []
        for c in clauses:
            for n in X.postorder(c.expr):
                if id(n) not in ids:
                    nodes.append(node_json(n))
                    ids[id(n)] = len(nodes) - 1
            sp = c.span
            out.append(
                {
                    "expr": ids[id(c.expr)],
                    "label": c.label,
                    "span": None
                    if sp is None
                    else {
                        "path": _rel(sp.path, base),
                        "line": sp.line,
                        "col": sp.col,
                        "end_line": sp.end_line,
                        "end_col": sp.end_col,
                    },
                }
            )
        sections[s] = out
    from specc import __version__

    return {
        "format": "specc-game",
        "format_version": 1,
        "compiler": __version__,
        "name": game.name,
        "variables": [v.to_json() for v in game.variables],
        "sections": sections,
        "nodes": nodes,
        "meta": {
            k: v for k, v in sorted(game.meta.items()) if isinstance(v, (str, int, float, bool))
        },
    }


def _rel(path: str, base: str) -> str:
    try:
        return os.path.relpath(path, base).replace(os.sep, "/")
    except ValueError:
        return os.path.basename(path)


def export_text(game, fmt: str, base: str = ".") -> str:
    from specc.diagnostics import Diagnostic, SpeccError

    if fmt == "json":
        return json.dumps(game_to_json(game, base), indent=1, sort_keys=True) + "\n"
    if fmt == "tlsf":
        from specc.tlsf import write_tlsf

        return write_tlsf(game)
    if fmt in ("slugsin", "structuredslugs"):
        try:
            import specc.slugs as slugs

            fn = getattr(slugs, f"write_{fmt}")
        except (ImportError, AttributeError):
            raise SpeccError(
                Diagnostic(
                    "E0601",
                    f"export to {fmt} is not available in this build (specc.slugs has no writer)",
                    help="use --format json",
                )
            ) from None
        return fn(game)
    raise SpeccError(
        Diagnostic(
            "E0601",
            "export to dot draws a strategy: use `specc compile FILE -o DIR --dot`",
            help="compile writes <game>.dot with the other artifacts",
        )
    )


def aiger_text(game, args) -> str:
    """Solve ``game`` and give its strategy as AIGER (E0604 when it is unrealizable)."""
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.emit.aiger import strategy_aiger
    from specc.emit.table import build_table
    from specc.ir import InitMode
    from specc.synth import SynthOptions, solve

    r = solve(
        game, SynthOptions(init=InitMode(args.init), strategy="explicit", backend=args.backend)
    )
    if not r.realizable or r.strategy is None:
        raise SpeccError(
            Diagnostic(
                "E0604",
                f"game {game.name} is unrealizable: there is no strategy to write as a circuit",
                help="`specc compile` writes the counterstrategy table",
            )
        )
    table = build_table(r.strategy, game.name, max(1, len(game.sys_liveness)))
    return strategy_aiger(table).decode("utf-8")


def run(args) -> int:
    from specc.cli.inputs import stdin_as_file
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.pipeline import load_games

    flags.resolve(args)
    with stdin_as_file([args.file]) as (paths, _tmp):
        try:
            games = load_games(paths[0])
        except SpeccError as e:
            raise SpeccError(e.diagnostics, exit_code=2) from None
    game = games[0]
    if args.game:
        named = [g for g in games if g.name == args.game]
        if not named:
            raise SpeccError(
                Diagnostic(
                    "E0602",
                    f"no game named {args.game!r} in {args.file}",
                    help="games: " + ", ".join(g.name for g in games),
                )
            )
        game = named[0]
    if args.format == "aiger":
        text = aiger_text(game, args)
    else:
        text = export_text(game, args.format, os.path.dirname(args.file) or ".")
    if args.output:
        from pathlib import Path

        from specc.atomic import write_atomic

        out = Path(args.output)
        if out.is_dir() or not out.suffix:
            out = out / f"{game.name}.{EXTENSIONS.get(args.format, args.format)}"
        write_atomic(str(out), text)
    else:
        sys.stdout.write(text)
    return 0
