"""``specc check [FILE...] [--output-format full|concise|json|github|sarif]``: parse and check, no
solving. Diagnostics go to stdout (they are this verb's output), each file's in source order.
FILE may be a folder (searched for spec files; RPM and PyInstaller ``.spec`` files in it are
skipped by content) or ``-`` (standard input); no FILE: ``[tool.specc] specs``. Exit status: 0
no errors (warnings allowed), 1 errors in the input, 2 tool failure (unreadable file, unknown
format, no file to check, internal error)."""

from __future__ import annotations

import sys
from pathlib import Path

from specc.cli import flags

HELP = "parse and check .spec files (no solving); exit 0 clean, 1 errors, 2 tool failure"

FAILURE_CODES = {"E0001", "E0002"}


def add_arguments(parser) -> None:
    flags.add_files(parser, required=False)
    flags.add_output_format(parser, what="diagnostics format (full: ruff style with carets)")
    flags.add_skip_foreign(parser)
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
        elif suffix in (".structuredslugs", ".slugsin", ".txt", ".tlsf"):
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
                    help="use a .spec, .structuredslugs, .slugsin or .tlsf file",
                )
            ]
        if any(d.code in FAILURE_CODES for d in ds):
            failure = True
        diags.extend(source_order(ds))
    return diags, failure


def source_order(diags) -> list:
    """Diagnostics by file (in the order the files first appear), then line and column; those
    without a place first. Stable: equal places keep their order."""
    first: dict = {}
    for d in diags:
        if d.span is not None:
            first.setdefault(d.span.path, len(first))
    return sorted(
        diags,
        key=lambda d: (
            (-1, 0, 0) if d.span is None else (first[d.span.path], d.span.line, d.span.col)
        ),
    )


def run(args) -> int:
    from specc.cli.inputs import files_of, relabel, stdin_as_file
    from specc.diagnostics import Diagnostic, Severity, SpeccError
    from specc.diagnostics.emit import render
    from specc.project import find_config

    config = find_config()
    flags.resolve(args, config)
    files = files_of(args, config)
    if not files and not args.files and config.get("specs") is None:
        raise SpeccError(
            Diagnostic(
                "E0003",
                "no file to check",
                help="give files or folders (specc check specs/), - for standard input, or "
                'list them in pyproject.toml: [tool.specc] specs = ["specs"]',
            )
        )
    with stdin_as_file(files) as (paths, tmp):
        diags, failure = check_paths(paths)
        diags = relabel(diags, tmp)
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
