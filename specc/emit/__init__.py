"""Artifacts of ``specc compile``: strategy tables (JSON + binary), C code, DOT, report.json.

- ``artifacts``: ``emit_file(results, ...) -> {relative name: bytes}`` (one input file's files,
  written under ``DIR/<file stem>/``) and ``emit_game``.
- ``report``: ``report.json`` (deterministic unless ``--measure``), ``read_report``.
- ``write``: ``write_artifacts`` (every file to a temporary name first, then the renames,
  ``report.json`` last) and ``check_artifacts`` (stale, missing, obsolete files).
- ``table``, ``c``, ``bddc``, ``dot``, ``names``: the formats themselves.
"""

from specc.emit.artifacts import (
    STRATEGY_FORMS,
    artifact_names,
    assemble_file,
    emit_file,
    emit_game,
)
from specc.emit.c import ERROR_CODES
from specc.emit.names import c_name
from specc.emit.report import REPORT, read_report
from specc.emit.table import FORMAT, VERSION
from specc.emit.write import check_artifacts, write_artifacts

__all__ = [
    "emit_file",
    "emit_game",
    "assemble_file",
    "artifact_names",
    "write_artifacts",
    "check_artifacts",
    "read_report",
    "c_name",
    "ERROR_CODES",
    "FORMAT",
    "VERSION",
    "REPORT",
    "STRATEGY_FORMS",
]
