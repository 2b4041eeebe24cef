"""``specc ls [FILE...] [--artifacts]``: the spec files of the project, one per line, as the other
verbs find them: folders searched, ``.spec`` files that are not specc's (RPM, PyInstaller)
left out, no FILE: ``[tool.specc] specs``. ``--artifacts``: only the specs that have artifacts
(``[tool.specc] artifacts``; without it, those no other listed spec imports). For scripts (the
GitHub action diffs the changed specs it lists). Exit 0, or 2 when there is nothing to list."""

from __future__ import annotations

import sys

from specc.cli import flags

HELP = "list the project's spec files (folders searched, foreign .spec files left out)"


def add_arguments(parser) -> None:
    flags.add_files(parser, required=False)
    parser.add_argument(
        "--artifacts", action="store_true", help="only the specs compiled into artifacts"
    )


def run(args) -> int:
    from specc.cli.inputs import files_of
    from specc.project import artifact_specs, find_config, is_specc_file

    config = find_config()
    args.skip_foreign = True  # a listing never includes files specc would not read
    files = [
        f
        for f in files_of(
            args, config, "artifacts" if args.artifacts and not args.files else "specs"
        )
        if f != "-" and is_specc_file(f)
    ]
    if args.artifacts:
        files, _ = artifact_specs(files, config)
    for f in files:
        sys.stdout.write(f + "\n")
    return 0
