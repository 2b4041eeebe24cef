"""Source spans: where a construct came from, for diagnostics and source-level reports."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True, order=True)
class Span:
    """A half-open region of a source file. Lines and columns are 1-based.

    ``path`` is the path as the user gave it (never made absolute: artifacts must not record
    machine paths).
    """

    path: str
    line: int
    col: int
    end_line: int
    end_col: int

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.col}"
