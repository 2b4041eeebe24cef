"""``report.json``: what one input file's compile produced, game by game.

Deterministic by default: its "measured" entries (CPU seconds per phase, wall seconds, peak BDD
nodes: all differ run to run) are null unless ``specc compile --measure`` asks for them, and
``canonical`` nulls them, so that ``--check`` never calls a measured report stale.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from pathlib import Path

REPORT = "report.json"
REPORT_FORMAT = "specc-report"
# engine statistics copied into report.json: deterministic ones only. Never "seconds", and not
# "peak_nodes" (it depends on when CUDD collects garbage: measured to differ by a few nodes
# between runs); those go to the report's "measured" entries, written only on request
# (``specc compile --measure``) and ignored by ``--check``.
MEASURED = "measured"
REPORT_STATS = (
    "iterations",
    "cpre_steps",
    "strategy_nodes",
    "explicit_nodes",
    "relation_nodes",
    "winning_states",
    "non_blocking",  # present (true) only for strategies synthesized with --non-blocking
)


def dumps_report(obj) -> bytes:
    return (json.dumps(obj, sort_keys=True, indent=1, ensure_ascii=False) + "\n").encode("utf-8")


def measured_entry(stats: Mapping) -> dict:
    """The nondeterministic engine statistics of one game: CPU seconds per phase, wall seconds,
    peak BDD nodes."""
    out: dict = {}
    if isinstance(stats.get("seconds"), Mapping):
        # parsing is measured per input file (the report's own "measured" entry)
        out["cpu_seconds"] = {
            k: round(float(v), 3) for k, v in stats["seconds"].items() if k != "parse"
        }
    if stats.get("wall_seconds") is not None:
        out["wall_seconds"] = round(float(stats["wall_seconds"]), 3)
    if stats.get("peak_nodes") is not None:
        out["peak_nodes"] = int(stats["peak_nodes"])
    return out


def read_report(directory) -> dict | None:
    p = Path(directory) / REPORT
    try:
        return json.loads(p.read_text("utf-8"))
    except (OSError, ValueError):
        return None


def listed_files(report: dict | None) -> set[str]:
    out: set[str] = set()
    if not report or report.get("format") != REPORT_FORMAT:
        return out
    groups = [g.get("files") or {} for g in report.get("games", [])]
    groups.append(report.get("files") or {})  # files of the spec, not of one game (world.json)
    for files in groups:
        for name in files:
            if isinstance(name, str) and "/" not in name and not name.startswith("."):
                out.add(name)
    return out


def canonical(data: bytes) -> bytes | None:
    """A report's canonical bytes with every "measured" entry set to null (None if unreadable)."""
    try:
        obj = json.loads(data)
    except ValueError:
        return None
    if not isinstance(obj, dict):
        return None
    obj[MEASURED] = None
    for g in obj.get("games") or []:
        if isinstance(g, dict):
            g[MEASURED] = None
    return dumps_report(obj)
