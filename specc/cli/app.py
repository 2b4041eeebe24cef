"""The ``specc`` command line: one entry point, one module per verb.

Each verb module ``specc.cli.<verb>`` defines ``HELP`` (one line), ``add_arguments(parser)`` and
``run(args) -> int`` (its exit status, per verb in README.md's command table). Verb modules are
imported only when used, so ``specc check`` does not pay for CUDD or MuJoCo. Bad input never
yields a traceback: a ``SpeccError`` prints its diagnostics, anything else is reported as an
internal error (exit 2).
"""

from __future__ import annotations

import argparse
import sys

from specc import __version__

VERBS = (
    "check",
    "compile",
    "synth",
    "why",
    "show",
    "export",
    "explain",
    "diff",
    "ls",
    "rom",
    "bench",
)


def _load(verb: str):
    """The module of ``verb``, imported only when the verb is used (so that ``specc check``
    does not pay for the engine)."""
    if verb == "check":
        from specc.cli import check as mod
    elif verb == "compile":
        from specc.cli import compile as mod
    elif verb == "synth":
        from specc.cli import synth as mod
    elif verb == "why":
        from specc.cli import why as mod
    elif verb == "show":
        from specc.cli import show as mod
    elif verb == "export":
        from specc.cli import export as mod
    elif verb == "explain":
        from specc.cli import explain as mod
    elif verb == "diff":
        from specc.cli import diff as mod
    elif verb == "ls":
        from specc.cli import ls as mod
    elif verb == "rom":
        from specc.cli import rom as mod
    elif verb == "bench":
        from specc.cli import bench as mod
    else:
        raise KeyError(verb)
    return mod


def build_parser(verbs=None) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="specc",
        description="Compile formal robot-task specifications to GR(1) strategies.",
    )
    parser.add_argument("--version", action="version", version=f"specc {__version__}")
    sub = parser.add_subparsers(dest="verb", metavar="VERB")
    for verb in verbs or VERBS:
        mod = _load(verb)
        p = sub.add_parser(verb, help=mod.HELP, description=mod.HELP)
        mod.add_arguments(p)
        p.set_defaults(_run=mod.run)
    return parser


def main(argv=None) -> int:
    from specc.cli.output import print_diagnostics
    from specc.diagnostics import SpeccError

    argv = list(sys.argv[1:] if argv is None else argv)
    # Build only the verb asked for: keeps start-up cheap and isolates broken verbs.
    verbs = [argv[0]] if argv and argv[0] in VERBS else None
    parser = build_parser(verbs)
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:  # argparse: 2 on bad usage, 0 on --help
        return int(e.code or 0)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        return int(args._run(args))
    except SpeccError as e:
        print_diagnostics(e.diagnostics, getattr(args, "output_format", "full"))
        return e.exit_code
    except KeyboardInterrupt:
        print("specc: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    except Exception as e:  # noqa: BLE001 - the contract: never a bare traceback
        import traceback

        print(f"specc: internal error: {type(e).__name__}: {e}", file=sys.stderr)
        print(
            "This is a bug in specc; please report it with the input that caused it.",
            file=sys.stderr,
        )
        if _debug():
            traceback.print_exc()
        return 2


def _debug() -> bool:
    import os

    return bool(os.environ.get("SPECC_DEBUG"))
