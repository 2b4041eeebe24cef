"""Printing diagnostics from the CLI. The language front end owns the real emitters
(``specc.diagnostics.emit``); this module falls back to the short form when they are absent."""

from __future__ import annotations

import sys


def print_diagnostics(diagnostics, fmt: str = "full", stream=None) -> None:
    stream = stream or sys.stderr
    try:
        from specc.diagnostics.emit import render
    except ImportError:
        for d in diagnostics:
            print(d.short(), file=stream)
            if d.help:
                print(f"  = help: {d.help}", file=stream)
        return
    text = render(diagnostics, fmt)
    if text:
        stream.write(text if text.endswith("\n") else text + "\n")
