"""``specc bench [SPEC...] [--suite shared] [--json]``: CPU seconds per phase, peak BDD nodes,
strategy size, and ratios to a same-run plain baseline and to SLUGS. A thin command line over
``bench.harness`` (the repository's ``bench/`` package)."""

from __future__ import annotations

import sys

from specc.cli.engine import add_engine_arguments, engine_options

HELP = "benchmark the synthesis engine on spec files or the shared suite (CPU s per phase)"


def add_arguments(parser) -> None:
    parser.add_argument("specs", nargs="*", metavar="SPEC", help="spec files to measure")
    parser.add_argument(
        "--suite",
        choices=("shared",),
        default=None,
        help="the shared suite: AMBA n=2..5, robot_grid gr_1..3, moving "
        "obstacle up to 32x32, gridgame N=8..64 (generated on the fly)",
    )
    parser.add_argument(
        "--sizes", default=None, help="gridgame sizes for --suite shared, comma separated"
    )
    parser.add_argument(
        "--strategy",
        choices=("none", "symbolic", "explicit"),
        default="none",
        help="also build this strategy (default none: realizability only)",
    )
    parser.add_argument("--no-baseline", action="store_true", help="skip the plain baseline")
    parser.add_argument(
        "--timeout", type=float, default=600.0, metavar="S", help="per solver run (default 600)"
    )
    add_engine_arguments(parser)
    parser.add_argument(
        "--repeat",
        type=int,
        default=1,
        metavar="N",
        help="run each spec N times (the baseline too, alternating): report "
        "the median realizability time and the minimum",
    )
    parser.add_argument("--json", action="store_true", help="one JSON object per spec")


def run(args) -> int:
    from bench.harness import GRIDGAME_SIZES, file_cases, format_table, shared_suite, tempdir
    from bench.harness import run as run_cases
    from specc.diagnostics import Diagnostic, SpeccError

    if not args.specs and not args.suite:
        raise SpeccError(
            Diagnostic("E0911", "nothing to measure", help="pass spec files or --suite shared")
        )
    if args.repeat < 1:
        raise SpeccError(
            Diagnostic(
                "E0912",
                f"--repeat {args.repeat}: need at least one run",
                help="use --repeat 1 or more",
            )
        )
    kw = engine_options(args)
    with tempdir() as tmp:
        cases = file_cases(args.specs)
        if args.suite == "shared":
            sizes = (
                GRIDGAME_SIZES if not args.sizes else tuple(int(s) for s in args.sizes.split(","))
            )
            cases += shared_suite(tmp, sizes)
        rows = run_cases(
            cases,
            stream=sys.stdout if args.json else None,
            strategy=args.strategy,
            timeout=args.timeout,
            baseline=not args.no_baseline,
            repeat=args.repeat,
            **kw,
        )
    if not args.json:
        print(format_table(rows))
        print(
            "CPU seconds; real s = realizability (parse+build+fixpoint), the median of the "
            "runs, min s the fastest; ratios compare realizability; slugs s from "
            "expected.json (loaded machine) or side-by-side gridgame numbers."
        )
    bad = [
        r
        for r in rows
        if r.get("error")
        or (r.get("expected") and r.get("verdict") and r["expected"] != r["verdict"])
    ]
    return 1 if bad else 0
