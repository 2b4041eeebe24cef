"""``specc check FILE... [--output-format full|concise|json|github|sarif]``: parse and check, no
solving. Diagnostics go to stdout (they are this verb's output). Exit status: 0 no errors
(warnings allowed), 1 errors in the input, 2 tool failure (unreadable file, unknown format,
internal error)."""

from __future__ import annotations

import sys
from pathlib import Path

HELP = "parse and check .spec files (no solving); exit 0 clean, 1 errors, 2 tool failure"

FAILURE_CODES = {"E0001", "E0002"}


def add_arguments(parser) -> None:
    parser.add_argument(
        "files",
        nargs="+",
        metavar="FILE",
        help=".spec files (.structuredslugs and .slugsin are checked by reading them)",
    )
    parser.add_argument(
        "--output-format",
        default="full",
        choices=("full", "concise", "json", "github", "sarif"),
        help="diagnostics format (default full: ruff style with source and carets)",
    )
    parser.add_argument(
        "-q", "--quiet", action="store_true", help="print nothing when there is nothing to report"
    )


def check_paths(paths) -> tuple[list, bool]:
    """All diagnostics of ``paths`` and whether a tool failure occurred."""
    from specc.diagnostics import Diagnostic, SpeccError
    from specc.pipeline import check_files

    diags = []
    failure = False
    for p in paths:
        suffix = Path(p).suffix.lower()
        if not Path(p).is_file():
            diags.append(
                Diagnostic(
                    "E0001",
                    f"cannot read {p}: no such file",
                    help="check the path; specc reads .spec, .structuredslugs and .slugsin files",
                )
            )
            failure = True
            continue
        if suffix == ".spec":
            ds = check_files([p])
        elif suffix in (".structuredslugs", ".slugsin", ".txt"):
            from specc.pipeline import load_games

            try:
                load_games(p)
                ds = []
            except SpeccError as e:
                ds = e.diagnostics
        else:
            ds = [
                Diagnostic(
                    "E0002",
                    f"{p}: unknown input format {suffix or '(none)'}",
                    help="use a .spec, .structuredslugs or .slugsin file",
                )
            ]
        if any(d.code in FAILURE_CODES for d in ds):
            failure = True
        diags.extend(ds)
    return diags, failure


def run(args) -> int:
    from specc.diagnostics import Severity
    from specc.diagnostics.emit import render

    diags, failure = check_paths(args.files)
    fmt = args.output_format
    text = render(diags, fmt)
    if not diags and fmt in ("full", "concise") and not args.quiet:
        text = "All checks passed.\n"
    if text:
        sys.stdout.write(text)
        sys.stdout.flush()
    if failure:
        return 2
    return 1 if any(d.severity is Severity.ERROR for d in diags) else 0
