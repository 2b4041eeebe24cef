"""The files of one input file: strategy tables (JSON + binary), C code, DOT, ``report.json``.

Everything here is a pure function of the synthesis results and the input bytes, so re-running
gives byte-identical files and ``specc compile --check`` can recompile in memory and compare.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping

from specc.emit.bddc import generate_bdd_c
from specc.emit.c import ERROR_CODES, generate_c
from specc.emit.dot import generate_dot
from specc.emit.names import check_unique
from specc.emit.report import (
    MEASURED,
    REPORT,
    REPORT_FORMAT,
    REPORT_STATS,
    dumps_report,
    measured_entry,
)
from specc.emit.table import VERSION, build_table, compiler_id, sha256_hex, table_bin, table_json
from specc.emit.value_text import entries
from specc.emit.values import value_table
from specc.ir import InitMode, semantics_text

STRATEGY_FORMS = ("table", "bdd", "auto")
# auto: the table form up to this many successor entries, the BDD form beyond
AUTO_TABLE_MAX_EDGES = 2_000_000


def _bdd_nodes(header: bytes) -> int:
    m = re.search(rb"BDD form, (\d+) BDD nodes", header)
    return int(m.group(1)) if m else 0


def _n_goals(game) -> int:
    return max(len(game.sys_liveness), 1)


def emit_game(
    result,
    cname: str,
    *,
    source_sha256: str,
    init_mode: InitMode = InitMode.SLUGS,
    dot: bool = False,
    strategy_form: str = "auto",
    measured: bool = False,
) -> tuple[dict[str, bytes], dict]:
    """The files of one game and its report entry (with ``measured`` statistics on request)."""
    if strategy_form not in STRATEGY_FORMS:
        raise ValueError(f"unknown strategy form {strategy_form!r}")
    game = result.game
    sem = semantics_text(init_mode)
    files: dict[str, bytes] = {}
    entry: dict = {
        "game": game.name,
        "artifact": cname,
        "realizable": bool(result.realizable),
        "inputs": len(game.inputs),
        "outputs": len(game.outputs),
    }
    stats = getattr(result, "stats", None) or {}
    for k in REPORT_STATS:
        if k in stats and stats[k] is not None:
            entry[k] = stats[k]
    entry[MEASURED] = measured_entry(stats) if measured else None
    strategy = result.strategy
    if strategy is None:
        entry["kind"] = None
        entry["strategy_form"] = None
        if (
            result.realizable
            and getattr(result, "symbolic", None) is not None
            and strategy_form in ("bdd", "auto")
        ):
            # no explicit table (too large): the BDD form only
            files.update(generate_bdd_c(result, cname, source_sha256=source_sha256, semantics=sem))
            entry.update(kind="strategy", strategy_form="bdd")
            entry["bdd_nodes"] = _bdd_nodes(files[f"{cname}.h"])
        return files, entry
    table = build_table(strategy, game.name, _n_goals(game))
    # what the integers mean, where it is not the integer itself (plain ints carry no table)
    table.values = {
        k: e
        for k, e in entries(value_table(game)).items()
        if e.get("meaning") != "value" or e["type"] == "enum"
    }
    entry.update(
        kind=table.kind,
        table_nodes=table.n_nodes,
        table_edges=table.n_edges,
        initial_nodes=len(table.initial),
    )
    kw = dict(source_sha256=source_sha256, semantics=sem, init_mode=init_mode.value)
    files[f"{cname}.strategy.json"] = table_json(table, **kw)
    files[f"{cname}.strategy.bin"] = table_bin(table, **kw)
    if dot:
        files[f"{cname}.dot"] = generate_dot(table, source_sha256=source_sha256)
    if table.kind == "strategy":
        form = strategy_form
        if form == "auto":
            form = "table" if table.n_edges <= AUTO_TABLE_MAX_EDGES else "bdd"
        if form == "bdd":
            files.update(generate_bdd_c(result, cname, source_sha256=source_sha256, semantics=sem))
            entry["bdd_nodes"] = _bdd_nodes(files[f"{cname}.h"])
        else:
            files.update(generate_c(table, cname, source_sha256=source_sha256, semantics=sem))
        entry["strategy_form"] = form
    else:
        entry["strategy_form"] = None  # no C for a counterstrategy
    return files, entry


def emit_file(
    results: Iterable,
    *,
    source_name: str,
    source_sha256: str,
    init_mode: InitMode = InitMode.SLUGS,
    dot: bool = False,
    strategy_form: str = "auto",
    measured: Mapping | None = None,
    extra: Mapping[str, bytes] | None = None,
) -> dict[str, bytes]:
    """All files of one input file, ``report.json`` included. ``measured`` (file-level timings,
    e.g. parse CPU seconds) turns on the nondeterministic "measured" entries of the report;
    without it the report is byte-identical across runs. ``extra``: files of the input that
    belong to no one game (``world.json``), listed in the report's "files"."""
    results = list(results)
    names = artifact_names(r.game for r in results)
    parts = [
        emit_game(
            r,
            names[r.game.name],
            source_sha256=source_sha256,
            init_mode=init_mode,
            dot=dot,
            strategy_form=strategy_form,
            measured=measured is not None,
        )
        for r in results
    ]
    return assemble_file(
        parts,
        source_name=source_name,
        source_sha256=source_sha256,
        init_mode=init_mode,
        measured=measured,
        extra=extra,
    )


def artifact_names(games) -> dict[str, str]:
    """Game name -> artifact (C) name of the games of one file (E0701 on a clash)."""
    return check_unique([g.name for g in games])


def assemble_file(
    parts: list,
    *,
    source_name: str,
    source_sha256: str,
    init_mode: InitMode = InitMode.SLUGS,
    measured: Mapping | None = None,
    extra: Mapping[str, bytes] | None = None,
) -> dict[str, bytes]:
    """The files of one input file from ``emit_game``'s ``(files, entry)`` of each of its games,
    in game order (``specc compile -j`` emits the games in other processes), with
    ``report.json``; ``extra``: files of the input that belong to no one game (``world.json``),
    listed in the report's "files"."""
    files: dict[str, bytes] = {}
    games = []
    for f, entry in parts:
        entry = dict(entry)
        entry["files"] = {
            n: {"bytes": len(b), "sha256": sha256_hex(b)} for n, b in sorted(f.items())
        }
        files.update(f)
        games.append(entry)
    report = {
        "format": REPORT_FORMAT,
        "version": VERSION,
        "compiler": compiler_id(),
        "source": source_name,
        "source_sha256": source_sha256,
        "init_mode": init_mode.value,
        "semantics": semantics_text(init_mode),
        "realizable": all(g["realizable"] for g in games),
        "games": games,
        "error_codes": ERROR_CODES,
        MEASURED: dict(measured) if measured is not None else None,
    }
    if extra:
        files.update(extra)
        report["files"] = {
            n: {"bytes": len(b), "sha256": sha256_hex(b)} for n, b in sorted(extra.items())
        }
    files[REPORT] = dumps_report(report)
    return files
