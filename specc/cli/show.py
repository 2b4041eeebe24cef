"""``specc show FILE -o DIR``: draw a spec's map as PNG and SVG.

Writes ``DIR/<file stem>.png`` and ``.svg``: the map (static cells, goals, stairs, heights, the
start), the belief regions, each obstacle's allowed cells and the sensor's view from a cell
(``--from ROW,COL``, default the start). ``--play`` also solves the spec and draws a play as
frames, ``DIR/<game>_<kind>.png``: the counterplay of an unrealizable spec, else a play of the
strategy (the environment taking, at each step, the first move it has not taken before). The
same input gives byte-identical files. Exit status: 0, or 2 on bad input (a spec without a
map included).
"""

from __future__ import annotations

HELP = "draw a spec's map (and with --play a play of it) as PNG and SVG"


def add_arguments(parser) -> None:
    parser.add_argument("file", metavar="FILE", help="a .spec file with a map")
    parser.add_argument("-o", "--output", metavar="DIR", required=True, help="folder to write to")
    parser.add_argument(
        "--from",
        dest="view_from",
        metavar="ROW,COL",
        default=None,
        help="the cell the sensor's view is drawn from (default: the start cell)",
    )
    parser.add_argument(
        "--play", action="store_true", help="also solve the spec and draw a play as frames"
    )
    parser.add_argument(
        "--frames", type=int, default=12, metavar="N", help="at most N frames (default 12)"
    )
    parser.add_argument(
        "--format",
        default="png,svg",
        metavar="LIST",
        help="comma-separated formats among png, svg (default png,svg)",
    )


def _bad(msg: str, help_: str):
    from specc.diagnostics import Diagnostic, SpeccError

    return SpeccError(Diagnostic("E0605", msg, help=help_), exit_code=2)


def _cell(text: str, g):
    try:
        r, c = (int(x) for x in text.split(","))
    except ValueError:
        raise _bad(f"--from {text!r} is not a cell", "write ROW,COL, e.g. --from 2,0") from None
    if not g.in_bounds((r, c)) or (r, c) in g.static:
        raise _bad(f"--from {r},{c} is not a free cell of the map", "pick a free cell") from None
    return (r, c)


def run(args) -> int:
    from pathlib import Path

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from specc.diagnostics import SpeccError
    from specc.show.mapfig import overview
    from specc.show.save import FORMATS, save

    formats = tuple(f.strip() for f in args.format.split(",") if f.strip())
    if not formats or set(formats) - set(FORMATS):
        raise _bad(f"unknown format in {args.format!r}", "use png, svg or png,svg")
    if not args.file.endswith(".spec"):
        raise _bad(f"{args.file}: specc show draws .spec files", "give a .spec file with a map")
    from specc.pipeline import parse_domain

    try:
        domain = parse_domain(args.file)
    except SpeccError as e:
        raise SpeccError(e.diagnostics, exit_code=2) from None
    if domain.map is None:
        raise _bad(f"{args.file} has no map", "add a `map` block (specc/lang/REFERENCE.md)")
    view = _cell(args.view_from, domain.map) if args.view_from else None
    out = Path(args.output)
    name = Path(args.file).stem
    written = []
    fig = overview(domain, view)
    written += save(fig, out / name, formats)
    plt.close(fig)
    if args.play:
        from specc.analysis.plays import strategy_play
        from specc.analysis.session import MapContext
        from specc.pipeline import load_games
        from specc.show.playfig import frames
        from specc.synth import SynthOptions, solve

        game = load_games(args.file)[0]
        res = solve(game, SynthOptions(progress=False))
        ctx = MapContext.of(game, args.file)
        if res.realizable:
            play = strategy_play(res.strategy, game)
        else:
            from specc.analysis.plays import counterplay

            play = counterplay(res.strategy, game, ctx.lay)
        fig = frames(play, domain, ctx.lay, max_frames=max(1, args.frames))
        written += save(fig, out / f"{game.name}_{play.kind}", formats)
        plt.close(fig)
    for p in written:
        print(p)
    return 0
