"""Printing diagnostics from the CLI, in the format asked for (``specc.diagnostics.emit``)."""

from __future__ import annotations

import sys

from specc.diagnostics.emit import render


def print_diagnostics(diagnostics, fmt: str = "full", stream=None) -> None:
    stream = stream or sys.stderr
    text = render(diagnostics, fmt)
    if text:
        stream.write(text if text.endswith("\n") else text + "\n")
