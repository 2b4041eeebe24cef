"""Strategy artifacts at run time: one interface over the table and the generated C code.

    from runtime.strategy import load
    ctl = load("generated/corridor/corridor.strategy.json")  # Python table (or .strategy.bin)
    ctl = load("generated/corridor/corridor.c")              # the C code, via ctypes
    outputs = ctl.init(first_inputs)
    outputs = ctl.step(next_inputs)   # InputDomainError / AssumptionViolation / NotInitialised

Errors carry ``.code`` = the C ABI's return code (SPECC_E_DOMAIN 2, SPECC_E_ASSUMPTION 3,
SPECC_E_UNINIT 4); a rejected call leaves the controller's state unchanged. Imports nothing from
the compiler.
"""

from __future__ import annotations

from pathlib import Path

from runtime.strategy.controller import Controller, TableController
from runtime.strategy.errors import (
    SPECC_E_ASSUMPTION,
    SPECC_E_DOMAIN,
    SPECC_E_NULL,
    SPECC_E_UNINIT,
    SPECC_OK,
    ArtifactError,
    AssumptionViolation,
    InputDomainError,
    NotInitialised,
    StrategyError,
)
from runtime.strategy.table import StrategyTable, VarInfo, load_bin, load_json, load_table

__all__ = [
    "load",
    "open_game",
    "Controller",
    "TableController",
    "CController",
    "StrategyTable",
    "VarInfo",
    "load_table",
    "load_json",
    "load_bin",
    "StrategyError",
    "InputDomainError",
    "AssumptionViolation",
    "NotInitialised",
    "ArtifactError",
    "SPECC_OK",
    "SPECC_E_NULL",
    "SPECC_E_DOMAIN",
    "SPECC_E_ASSUMPTION",
    "SPECC_E_UNINIT",
]


def __getattr__(name):
    if name == "CController":
        from runtime.strategy.cbinding import CController

        return CController
    raise AttributeError(name)


def load(path, **kwargs) -> Controller:
    """A controller for an artifact: ``.strategy.json`` / ``.strategy.bin`` (table) or ``.c``
    (C via ctypes; ``build_dir=`` and ``extra_flags=`` are passed on)."""
    p = str(path)
    if p.endswith(".c") or p.endswith(".so"):
        from runtime.strategy.cbinding import CController

        return CController(path, **kwargs)
    if p.endswith(".json") or p.endswith(".bin"):
        return TableController(load_table(path))
    raise ArtifactError(f"{path}: not a strategy artifact (.strategy.json, .strategy.bin, .c)")


def open_game(directory, game: str, backend: str = "table", **kwargs) -> Controller:
    """``backend``: ``table`` (JSON), ``bin`` (binary table) or ``c``."""
    d = Path(directory)
    suffix = {"table": ".strategy.json", "bin": ".strategy.bin", "c": ".c"}[backend]
    return load(d / f"{game}{suffix}", **kwargs)
