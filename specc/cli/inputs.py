"""The FILE arguments of the verbs: folders searched for spec files, ``-`` read from standard
input (as a ``.spec``; its imports are relative to the current directory), configured defaults.

Standard input is written to a hidden file in the current directory for the pipeline (which
reads files, and resolves imports beside them) and removed afterwards; diagnostics name it
``<stdin>``.
"""

from __future__ import annotations

import dataclasses
import os
import sys
import tempfile
from contextlib import contextmanager

from specc.diagnostics import SpeccError
from specc.project import STDIN, expand

STDIN_NAME = "<stdin>"


def files_of(args, config=None, key: str = "specs") -> list[str]:
    """``args.files`` expanded (folders searched, foreign ``.spec`` skipped with
    ``--skip-foreign``); none given: the configured ``key`` list."""
    given = list(getattr(args, "files", None) or [])
    if not given and config is not None:
        given = config.paths(key) or []
    return expand(given, skip_foreign=getattr(args, "skip_foreign", False))


def relabel(diags, tmp: str | None) -> list:
    if tmp is None:
        return list(diags)
    out = []
    for d in diags:
        if d.span is not None and os.path.abspath(d.span.path) == os.path.abspath(tmp):
            d = dataclasses.replace(d, span=dataclasses.replace(d.span, path=STDIN_NAME))
        out.append(d)
    return out


@contextmanager
def stdin_as_file(paths: list[str]):
    """Yield ``(paths with - replaced by a file holding standard input, that file or None)``."""
    if STDIN not in paths:
        yield list(paths), None
        return
    text = sys.stdin.read()
    try:
        from specc.diagnostics.emit import register_source

        register_source(STDIN_NAME, text)
    except ImportError:  # pragma: no cover
        pass
    try:
        fd, tmp = tempfile.mkstemp(prefix=".specc-stdin-", suffix=".spec", dir=".")
    except OSError:
        fd, tmp = tempfile.mkstemp(prefix="specc-stdin-", suffix=".spec")
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    try:
        yield [tmp if p == STDIN else p for p in paths], tmp
    except SpeccError as e:
        e.diagnostics = relabel(e.diagnostics, tmp)
        raise
    finally:
        os.unlink(tmp)
