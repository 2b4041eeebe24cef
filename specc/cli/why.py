"""``specc why FILE``: why a spec fails, and whether it is the spec you meant.

For an unrealizable game: a minimal unrealizable core (a set of guarantees that cannot hold
together, each of which is needed) and the assumptions it needs, as diagnostics at the clauses
and map items they come from; an explanation on the map; a play of the environment's winning
moves in source names. For a realizable one: whether the system can force the environment to
break its assumptions (well-separation, with a play that shows how) and vacuity warnings.

``--output-format`` as ``specc check`` (the JSON is one object with a top-level ``core`` list);
``--play`` then lets you play the system against the counterstrategy, or the environment against
the strategy; ``--pictures DIR`` draws the map and the play. Exit status: 0 realizable (warnings
allowed), 1 unrealizable, 2 bad input or tool failure.
"""

from __future__ import annotations

import json
import sys

from specc.cli.engine import add_engine_arguments, engine_options

HELP = "explain an unrealizable spec (minimal core, counterplay) or check a realizable one"


def add_arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE", help=".spec, .structuredslugs or .slugsin file")
    parser.add_argument(
        "--output-format",
        default="full",
        choices=("full", "concise", "json", "github", "sarif"),
        help="output format (default full: diagnostics with source and carets, then the play)",
    )
    parser.add_argument("--game", default=None, help="analyse only the game of this name")
    parser.add_argument(
        "--no-assumptions",
        action="store_true",
        help="do not compute the assumptions the core needs (saves solves)",
    )
    parser.add_argument(
        "--cells",
        action="store_true",
        help="minimise the robot's moves on the map too (a core that lists the cells of the "
        "region the robot cannot leave; one realizability check per cell)",
    )
    parser.add_argument(
        "--play",
        action="store_true",
        help="then play in the terminal: the system's side against the counterstrategy "
        "(unrealizable) or the environment's against the strategy (realizable)",
    )
    parser.add_argument(
        "--pictures",
        metavar="DIR",
        default=None,
        help="write pictures of the map and of the play (PNG and SVG) to DIR",
    )
    parser.add_argument(
        "--robotics-init",
        action="store_true",
        help="initial condition: every state allowed by both initial conditions must be winning",
    )
    parser.add_argument(
        "--measure",
        action="store_true",
        help="add CPU seconds and solve counts to the output (they differ between runs)",
    )
    add_engine_arguments(parser)


def _games(args):
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.pipeline import load_games

    warnings: list = []
    try:
        games = load_games(args.file, warnings)
    except SpeccError as e:
        raise SpeccError(e.diagnostics, exit_code=2) from None
    if args.game is not None:
        games = [g for g in games if g.name == args.game]
        if not games:
            raise SpeccError(
                Diagnostic("E0602", f"{args.file} has no game {args.game!r}"), exit_code=2
            )
    return games, warnings


def run(args) -> int:
    from specc.analysis.session import analyse
    from specc.diagnostics.emit import render
    from specc.ir import InitMode, semantics_text
    from specc.synth import SynthOptions

    games, warnings = _games(args)
    mode = InitMode.ROBOTICS if args.robotics_init else InitMode.SLUGS
    opts = SynthOptions(init=mode, progress=False, **engine_options(args))
    path = args.file if args.file.endswith(".spec") else None
    results = [
        analyse(g, path, opts, not args.no_assumptions, args.cells, play=args.play) for g in games
    ]
    seen = {w.code for w in warnings if w.code == "W1602"}  # the language's own check said so
    diags = list(warnings) + [d for a in results for d in a.diagnostics() if d.code not in seen]
    fmt = args.output_format
    out = sys.stdout
    if fmt == "json":
        main = next((a for a in results if not a.realizable), results[0])
        d = {
            "file": args.file,
            "realizable": all(a.realizable for a in results),
            **main.to_json(),
            "games": [a.to_json() for a in results],
            "diagnostics": json.loads(render(diags, "json")),
            "semantics": semantics_text(mode),
        }
        if args.measure:
            d["seconds"] = {a.game.name: a.seconds for a in results}
            d["solves"] = {a.game.name: a.core.stats for a in results if a.core is not None}
        out.write(json.dumps(d, indent=2, sort_keys=True) + "\n")
    elif fmt in ("github", "sarif"):
        out.write(render(diags, fmt))
    else:
        for a in results:
            out.write(_summary(a) + "\n")
        text = render(diags, fmt)
        if text:
            out.write("\n" + text)
        if fmt == "full":
            for a in results:
                out.write(_details(a, args.measure))
            out.write("semantics: " + semantics_text(mode) + "\n")
    out.flush()
    if args.pictures:
        _pictures(results, args.pictures)
    if args.play:
        from specc.analysis.terminal import play_session

        a = next((a for a in results if not a.realizable), results[0])
        play_session(a)
    return 0 if all(a.realizable for a in results) else 1


def _summary(a) -> str:
    if a.realizable:
        ws = a.separation
        sep = "well-separated" if ws is None or ws.separated else "NOT well-separated"
        return f"game {a.game.name}: REALIZABLE; {sep}; {len(a.vacuity)} vacuity warning(s)"
    c = a.core
    s = c.stats
    return (
        f"game {a.game.name}: UNREALIZABLE; a minimal core of {len(c.clauses)} guarantee"
        f"{'s' if len(c.clauses) != 1 else ''} (of {s['candidates']}"
        + (
            f"; {s['background']} clauses of the map's rules and bookkeeping kept"
            if s["background"]
            else ""
        )
        + f"), found in {s['core_checks']} realizability checks"
    )


def _details(a, measure: bool) -> str:
    lines = []
    sentences = a.sentences()
    if sentences:
        lines.append(f"why, {'on the map of ' if a.ctx else 'in '}{a.game.name}:")
        lines += [f"  - {s}" for s in sentences]
    if a.counterplay is not None:
        lines.append(
            f"counterplay of {a.game.name}: the environment wins like this (step, then the "
            "values that change):"
        )
        lines.append(a.counterplay.text().rstrip("\n"))
    sep = a.separation
    if sep is not None and not sep.separated and sep.example is not None:
        lines.append(
            f"blocking play of {a.game.name}: the system keeps the environment from its assumptions:"
        )
        lines.append(sep.example.text().rstrip("\n"))
    if measure:
        lines.append(f"CPU seconds of {a.game.name}: {a.seconds}")
        if a.core is not None:
            lines.append(f"core statistics: {a.core.stats}")
    return ("\n".join(lines) + "\n\n") if lines else ""


def _pictures(results, directory) -> None:
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from specc.show.mapfig import overview
    from specc.show.playfig import frames
    from specc.show.save import save

    out = Path(directory)
    for a in results:
        if a.ctx is None:
            continue
        fig = overview(a.ctx.domain)
        save(fig, out / a.game.name)
        plt.close(fig)
        play = a.counterplay or (a.separation.example if a.separation else None)
        if play is not None:
            fig = frames(play, a.ctx.domain, a.ctx.lay)
            save(fig, out / f"{a.game.name}_{play.kind}")
            plt.close(fig)
