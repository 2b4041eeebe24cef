"""Load games from any input the CLI accepts, by file extension.

``.spec`` goes through the language front end (``specc.lang``), ``.structuredslugs`` and
``.slugsin`` (and SLUGS' ``.txt`` examples) through ``specc.slugs``. Each returns a list of games:
a ``.spec`` with a map and a locomotion model yields a navigation and an action-planner game.
Errors are raised as ``SpeccError`` with file:line:col diagnostics.
"""

from __future__ import annotations

from pathlib import Path

from specc.diagnostics import Diagnostic, SpeccError
from specc.ir import Game

SUFFIXES = (".spec", ".structuredslugs", ".structureslugs", ".slugsin", ".txt")


def load_games(path: str, warnings: list | None = None) -> list[Game]:
    """The games of ``path``; a ``.spec``'s warnings are appended to ``warnings`` when given
    (the SLUGS formats have none)."""
    p = Path(path)
    if not p.is_file():
        raise SpeccError(
            Diagnostic(
                "E0001",
                f"cannot read {path}: no such file",
                help="check the path; specc reads .spec, .structuredslugs and .slugsin files",
            )
        )
    suffix = p.suffix.lower()
    if suffix == ".spec":
        from specc.lang import load_games as load_spec

        return load_spec(path, warnings)
    if suffix in (".structuredslugs", ".structureslugs"):  # the latter: SLUGS' examples' typo
        from specc.slugs import read_structuredslugs

        return [read_structuredslugs(path)]
    if suffix in (".slugsin", ".txt"):
        from specc.slugs import read_slugsin

        return [read_slugsin(path)]
    raise SpeccError(
        Diagnostic(
            "E0002",
            f"{path}: unknown input format {suffix or '(none)'}",
            help="use a .spec, .structuredslugs or .slugsin file",
        )
    )
