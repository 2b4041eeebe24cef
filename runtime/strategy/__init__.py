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

from runtime.strategy.cbinding import CController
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
from runtime.strategy.loader import load, open_game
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
