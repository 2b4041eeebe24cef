"""The .spec language front end: grammar (``spec.lark``), parser, AST with spans, checks and
lowering to the GR(1) IR. Syntax reference: ``specc/lang/REFERENCE.md``.

Public interface (``specc/CONTRACTS.md``)::

    load_games(path, warnings=None) -> list[Game]  # SpeccError(diagnostics, exit_code=1) on
                                                   # errors; warnings appended to the list
    check_files(paths) -> list[Diagnostic]
    parse_domain(path) -> DomainSpec
"""

from __future__ import annotations

__all__ = ["load_games", "check_files", "parse_domain", "parse_text"]


def parse_text(text: str, path: str = "<input>"):
    from specc.lang.parser import parse_text as _p

    return _p(text, path)


def load_games(path: str, warnings: list | None = None):
    from specc.lang.compile import load_games as _l

    return _l(path, warnings)


def check_files(paths):
    from specc.lang.compile import check_files as _c

    return _c(paths)


def parse_domain(path: str):
    from specc.lang.compile import parse_domain as _d

    return _d(path)
