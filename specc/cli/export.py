"""``specc export --format slugsin|structuredslugs|json|dot FILE [-o OUT]``: translate a spec.

``slugsin`` and ``structuredslugs`` use the SLUGS writers (``specc.slugs``) so any spec can be
cross-checked with SLUGS; ``json`` is specc's own dump of the game (``game_to_json``); ``dot``
draws the synthesized strategy (it solves the game). A spec with several games (navigation and
action games) exports the one named by ``--game`` (default: the first). Exit 0, or 2 on any
error (the input's own errors included: export is not a checker)."""

from __future__ import annotations

import json
import os
import sys

HELP = "translate a spec to slugsin, structuredslugs, json (the game) or dot (its strategy)"


def add_arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE", help=".spec, .structuredslugs or .slugsin file")
    parser.add_argument(
        "--format", required=True, choices=("slugsin", "structuredslugs", "json", "dot")
    )
    parser.add_argument("-o", "--output", metavar="OUT", help="output file (default stdout)")
    parser.add_argument("--game", metavar="NAME", help="which game, when the spec has several")
    parser.add_argument(
        "--output-format",
        default="full",
        choices=("full", "concise", "json", "github", "sarif"),
        help="diagnostics format",
    )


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


def run(args) -> int:
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.pipeline import load_games

    try:
        games = load_games(args.file)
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
    text = export_text(game, args.format, os.path.dirname(args.file) or ".")
    if args.output:
        from specc.atomic import write_atomic

        write_atomic(args.output, text)
    else:
        sys.stdout.write(text)
    return 0
