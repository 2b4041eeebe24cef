"""``specc compile [FILE...] [-o DIR]``: synthesize and write the artifacts of each FILE into
``DIR/<file stem>/`` (strategy table JSON + binary, C code and header, optional DOT,
report.json).

FILE may be a folder (searched for spec files) or ``-`` (standard input, written to
``DIR/stdin/``). With ``[tool.specc] artifacts`` declared, those are the files compiled when
none is given; given folders, and files checked against the configured folder, are narrowed to
them (the others, such as ``specs/lib/*.spec``, are skipped: they are not artifacts); without
it, to the specs no other given spec imports. A file named to be written is compiled. ``-o``
defaults to ``[tool.specc] output``.

``--check``: recompile in memory and compare with ``DIR`` instead of writing; list stale files.

Verdicts: a spec is expected to be realizable unless it says ``expect unrealizable;``. A file
whose verdict is not the expected one fails (exit 1) in both modes; with ``--check`` it is
reported even when its artifacts are current (a committed counterstrategy is no excuse).

``-j N``: the games (a spec's action games, several specs) are solved and emitted in N
processes; the artifacts are the same bytes as with ``-j 1``. The per-game lines on stdout
come in input order, each file's once all its games are done; on a terminal, stderr shows
``[done/total] FILE: game NAME (seconds)`` as each game finishes.

Exit status: 0 every verdict as expected (and, with ``--check``, nothing stale), 1 an unexpected
verdict (the counterstrategy table is written) or stale files, 2 error.

report.json is byte-identical across runs by default. ``--measure`` fills its "measured"
entries (CPU seconds per phase, wall seconds, peak BDD nodes, per game and for parsing), which
differ on every run; ``--check`` ignores them. ``--timings FILE`` writes wall timings of every
stage as JSON to a separate file, ``-v`` prints them.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
import time
from pathlib import Path

from specc.cli import flags

HELP = "synthesize and write strategy artifacts (tables, C code, report), or check them"


def add_arguments(parser) -> None:
    flags.add_files(parser, required=False)
    flags.add_output(
        parser, "artifact folder: each FILE goes to DIR/<file stem>/ (default [tool.specc] output)"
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
    flags.add_init(parser)
    flags.add_backend(parser)
    flags.add_limits(parser)
    flags.add_non_blocking(parser)
    flags.add_jobs(parser)
    flags.add_skip_foreign(parser)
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
    flags.add_output_format(parser)


# explicit strategies larger than this many nodes are not tabled: with --strategy-form auto or
# bdd the game is solved again for the symbolic strategy only and the C code uses the BDD form
MAX_EXPLICIT_NODES = 2_000_000


def _solve(game, args):
    from specc.diagnostics import SpeccError
    from specc.ir import InitMode
    from specc.synth import SynthOptions, solve

    def opts(strategy):
        return SynthOptions(
            init=InitMode(args.init),
            strategy=strategy,
            backend=args.backend,
            non_blocking=args.non_blocking,
            timeout=args.timeout,
            node_limit=args.node_limit,
            max_explicit_nodes=MAX_EXPLICIT_NODES,
        )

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


class _Job:
    """What a worker process needs: the games of every file, and the options."""

    games: list = []
    args = None


def _init_worker(games, args) -> None:
    _Job.games, _Job.args = games, args


def _emit_one(key: tuple) -> tuple:
    """Solve and emit game ``g`` of file ``k``: ``(key, (files, entry), verdict line data,
    timings)``. Runs in a worker process with ``-j``, in this one without."""
    from specc.emit import emit_game
    from specc.ir import InitMode

    k, g = key
    path, sha, games, names = _Job.games[k]
    game = games[g]
    args = _Job.args
    timings: dict = {}
    t = time.perf_counter()
    r = _solve(game, args)
    timings[f"synth:{game.name}"] = time.perf_counter() - t
    stats = getattr(r, "stats", None) or {}
    if isinstance(stats.get("seconds"), dict):
        timings[f"engine:{game.name}"] = stats["seconds"]
    for s in ("peak_nodes", "wall_seconds"):  # nondeterministic: not in report.json
        if s in stats:
            timings[f"{s}:{game.name}"] = stats[s]
    t = time.perf_counter()
    part = emit_game(
        r,
        names[game.name],
        source_sha256=sha,
        init_mode=InitMode(args.init),
        dot=args.dot,
        strategy_form=args.strategy_form,
        measured=bool(getattr(args, "measure", False)),
    )
    timings[f"emit:{game.name}"] = time.perf_counter() - t
    n = len(r.strategy) if r.strategy is not None else 0
    kind = r.strategy.kind if r.strategy is not None else "no strategy"
    return key, part, (game.name, bool(r.realizable), kind, n), timings


def _load(path: str, args):
    """(path, input SHA-256, games, artifact names, parse timings) of one file."""
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.emit import artifact_names
    from specc.pipeline import load_games

    try:
        data = Path(path).read_bytes()
    except OSError as e:
        raise SpeccError(
            Diagnostic("E0001", f"cannot read {path}: {e.strerror}", help="check the path")
        ) from None
    t0, c0 = time.perf_counter(), time.process_time()
    warnings: list = []
    games = load_games(path, warnings)
    if warnings:
        from specc.cli.output import print_diagnostics

        print_diagnostics(warnings, args.output_format)
    timings = {"parse": time.perf_counter() - t0, "parse_cpu": time.process_time() - c0}
    sha = hashlib.sha256(data).hexdigest()
    return (path, sha, games, artifact_names(games)), timings


def _run_jobs(keys: list, jobs: int, on_done):
    """Every key through ``_emit_one``, in ``jobs`` processes (1: here); ``on_done(result)`` as
    each finishes. Worker processes are forked where the platform can (the games are then not
    copied), else spawned."""
    if jobs <= 1 or len(keys) <= 1:
        for key in keys:
            on_done(_emit_one(key))
        return
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor, as_completed

    methods = mp.get_all_start_methods()
    ctx = mp.get_context("fork" if "fork" in methods else "spawn")
    with ProcessPoolExecutor(
        max_workers=min(jobs, len(keys)),
        mp_context=ctx,
        initializer=_init_worker,
        initargs=(_Job.games, _Job.args),
    ) as pool:
        futures = [pool.submit(_emit_one, key) for key in keys]
        for fut in as_completed(futures):
            on_done(fut.result())


def compile_file(path: str, args) -> tuple[dict, list, dict]:
    """(files, verdicts, timings) of one input file, in memory (the tests' entry point)."""
    flags.resolve(args)
    loaded, timings = _load(path, args)
    _Job.games, _Job.args = [loaded], args
    parts: dict = {}
    verdicts: dict = {}

    def done(res):
        key, part, verdict, t = res
        parts[key], verdicts[key] = part, verdict
        timings.update(t)

    _run_jobs([(0, g) for g in range(len(loaded[2]))], getattr(args, "jobs", 1) or 1, done)
    files = _assemble(loaded, [parts[(0, g)] for g in range(len(loaded[2]))], timings, args)
    return files, [verdicts[(0, g)] for g in range(len(loaded[2]))], timings


def _assemble(loaded, parts, timings, args) -> dict:
    from specc.emit import assemble_file
    from specc.ir import InitMode

    path, sha, games, _names = loaded
    return assemble_file(
        parts,
        source_name=Path(path).name,
        source_sha256=sha,
        init_mode=InitMode(args.init),
        measured={"parse_cpu_seconds": round(timings["parse_cpu"], 3)}
        if getattr(args, "measure", False)
        else None,
        extra=_world(path, games, sha),
    )


def _world(path: str, games: list, sha: str) -> dict:
    """``{"world.json": ...}`` for a spec with a map and a robot block (what the TAMP loop of
    ``runtime.tamp`` runs on), else nothing."""
    if not str(path).endswith(".spec"):
        return {}
    from specc.emit.world import NAME, has_world, world_json
    from specc.pipeline import parse_domain

    domain = parse_domain(path)
    if not has_world(domain):
        return {}
    return {NAME: world_json(domain, games, source_name=Path(path).name, source_sha256=sha)}


def _expected(loaded) -> str:
    return loaded[2][0].meta.get("expect", "realizable") if loaded[2] else "realizable"


def run(args) -> int:
    from specc.cli.inputs import files_of, stdin_as_file
    from specc.cli.output import print_diagnostics
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.emit import check_artifacts, write_artifacts
    from specc.project import artifact_specs, find_config

    config = find_config()
    flags.resolve(args, config)
    output = args.output or config.get("output")
    if output is None:
        raise SpeccError(
            Diagnostic(
                "E0003",
                "no artifact folder",
                help='give -o DIR, or set it in pyproject.toml: [tool.specc] output = "generated"',
            )
        )
    out_root = Path(output)
    files = files_of(args, config, key="artifacts")
    if not files:
        raise SpeccError(
            Diagnostic(
                "E0003",
                "no spec to compile",
                help="give files or folders, or declare the artifacts in pyproject.toml: "
                '[tool.specc] artifacts = ["specs/x.spec"]',
            )
        )
    configured = config.get("output")
    into_configured = configured is not None and os.path.abspath(output) == os.path.abspath(
        config.root / configured
    )
    if (
        not args.files
        or any(os.path.isdir(a) for a in args.files)
        or (args.check and into_configured)
    ):
        # the stale check and folders: only the artifacts (a file named to be written is)
        files, skipped = artifact_specs(files, config)
        for f in skipped if args.verbose else ():
            print(
                f"{f}: not an artifact (a library, or not in [tool.specc] artifacts)",
                file=sys.stderr,
            )
        if skipped and not args.verbose:
            print(
                f"specc: {len(skipped)} spec(s) that are not artifacts skipped (-v lists them)",
                file=sys.stderr,
            )
    stems: dict[str, str] = {}
    for f in files:
        stem = "stdin" if f == "-" else Path(f).stem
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
    with stdin_as_file(files) as (paths, tmp):
        loaded: list = []  # (given name, stem, loaded file) of the files that parsed
        for f, p in zip(files, paths):
            try:
                lf, t = _load(p, args)
                loaded.append((f, "stdin" if f == "-" else Path(f).stem, lf))
                all_timings[f] = t
            except SpeccError as e:
                from specc.cli.inputs import relabel

                print_diagnostics(relabel(e.diagnostics, tmp), args.output_format)
                status = 2
        _Job.games, _Job.args = [lf for _, _, lf in loaded], args
        keys = [(k, g) for k, (_, _, lf) in enumerate(loaded) for g in range(len(lf[2]))]
        parts: dict = {}
        verdicts: dict = {}
        progress = args.jobs > 1 and sys.stderr.isatty()
        count = [0]
        t_start = time.perf_counter()

        def done(res):
            key, part, verdict, t = res
            parts[key], verdicts[key] = part, verdict
            all_timings[loaded[key[0]][0]].update(t)
            count[0] += 1
            if progress:
                print(
                    f"[{count[0]}/{len(keys)}] {loaded[key[0]][0]}: game {verdict[0]} "
                    f"({time.perf_counter() - t_start:.1f} s)",
                    file=sys.stderr,
                )

        try:
            _run_jobs(keys, args.jobs, done)
        except SpeccError as e:
            print_diagnostics(e.diagnostics, args.output_format)
            return 2
        for k, (f, stem, lf) in enumerate(loaded):
            target = out_root / stem
            n = len(lf[2])
            try:
                t = time.perf_counter()
                artifacts = _assemble(lf, [parts[(k, g)] for g in range(n)], all_timings[f], args)
            except SpeccError as e:
                print_diagnostics(e.diagnostics, args.output_format)
                status = 2
                continue
            ok = all(verdicts[(k, g)][1] for g in range(n))
            expect = _expected(lf)
            surprise = ok != (expect == "realizable")
            if args.check:
                problems = check_artifacts(target, artifacts)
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
                write_artifacts(target, artifacts)
                all_timings[f]["write"] = time.perf_counter() - t
                for name, real, kind, nodes in (verdicts[(k, g)] for g in range(n)):
                    verdict = "REALIZABLE" if real else "UNREALIZABLE"
                    print(f"{f}: game {name}: {verdict} ({kind}, {nodes} nodes) -> {target}/")
            if surprise:
                bad = [
                    name for name, real, _, _ in (verdicts[(k, g)] for g in range(n)) if not real
                ]
                what = (
                    f"unrealizable (game {', '.join(bad)})"
                    if not ok
                    else "realizable, but the spec says `expect unrealizable;`"
                )
                msg = f"{f}: {what}"
                if args.output_format == "github":
                    print(f"::error file={f},title=specc::{what}")
                print(msg, file=sys.stderr)
                status = max(status, 1)
            if args.verbose:
                print(
                    f"{f}: "
                    + ", ".join(
                        f"{key} {v:.3f}s"
                        for key, v in all_timings[f].items()
                        if isinstance(v, float)
                    ),
                    file=sys.stderr,
                )
    if args.check and status != 2 and stale_total:
        print(
            f"{stale_total} stale artifact file(s) under {out_root}/; run: specc compile "
            f"{' '.join(files)} -o {output}",
            file=sys.stderr,
        )
        status = max(status, 1)
    if args.timings:
        Path(args.timings).write_text(json.dumps(all_timings, indent=1, sort_keys=True) + "\n")
    return status
