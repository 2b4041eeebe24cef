"""Opening a strategy artifact by file or by (folder, game): a table (JSON or binary) in
Python, or the generated C code through ctypes."""

from __future__ import annotations

from pathlib import Path

from runtime.strategy.cbinding import CController
from runtime.strategy.controller import Controller, TableController
from runtime.strategy.errors import ArtifactError
from runtime.strategy.table import load_table


def load(path, **kwargs) -> Controller:
    """A controller for an artifact: ``.strategy.json`` / ``.strategy.bin`` (table) or ``.c``
    (C via ctypes; ``build_dir=`` and ``extra_flags=`` are passed on)."""
    p = str(path)
    if p.endswith(".c") or p.endswith(".so"):
        return CController(path, **kwargs)
    if p.endswith(".json") or p.endswith(".bin"):
        return TableController(load_table(path))
    raise ArtifactError(f"{path}: not a strategy artifact (.strategy.json, .strategy.bin, .c)")


def open_game(directory, game: str, backend: str = "table", **kwargs) -> Controller:
    """``backend``: ``table`` (JSON), ``bin`` (binary table) or ``c``."""
    d = Path(directory)
    suffix = {"table": ".strategy.json", "bin": ".strategy.bin", "c": ".c"}[backend]
    return load(d / f"{game}{suffix}", **kwargs)
