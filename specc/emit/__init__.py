"""Artifacts of ``specc compile``: strategy tables (JSON + binary), C code, DOT, report.json.

Everything here is a pure function of the synthesis results and the input bytes, so re-running
gives byte-identical files and ``specc compile --check`` can recompile in memory and compare.

- ``emit_file(results, source_name=..., source_sha256=..., ...) -> {relative name: bytes}``: the
  files of one input file (written under ``DIR/<file stem>/``).
- ``write_artifacts(directory, files)``: write every file to a temporary name first, then rename
  each (``report.json`` last); an interrupted run leaves each previous file intact.
- ``check_artifacts(directory, files) -> [(name, reason)]``: stale files (hash, then bytes).

``report.json`` is deterministic by default: its "measured" entries (CPU seconds per phase, wall
seconds, peak BDD nodes: all differ run to run) are null unless ``specc compile --measure`` asks
for them, and ``check_artifacts`` ignores them, so a measured report is never "stale".
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Iterable, Mapping
from pathlib import Path

from specc.emit.c import ERROR_CODES, generate_c
from specc.emit.dot import generate_dot
from specc.emit.names import c_name, check_unique
from specc.emit.table import (
    FORMAT,
    VERSION,
    build_table,
    compiler_id,
    sha256_hex,
    table_bin,
    table_json,
)
from specc.ir import InitMode, semantics_text

REPORT = "report.json"
REPORT_FORMAT = "specc-report"
STRATEGY_FORMS = ("table", "bdd", "auto")
# auto: the table form up to this many successor entries, the BDD form beyond
AUTO_TABLE_MAX_EDGES = 2_000_000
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
)

__all__ = [
    "emit_file",
    "emit_game",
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


def _dumps_report(obj) -> bytes:
    return (json.dumps(obj, sort_keys=True, indent=1, ensure_ascii=False) + "\n").encode("utf-8")


def _bdd_nodes(header: bytes) -> int:
    import re

    m = re.search(rb"BDD form, (\d+) BDD nodes", header)
    return int(m.group(1)) if m else 0


def _n_goals(game) -> int:
    return max(len(game.sys_liveness), 1)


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
            from specc.emit.bddc import generate_bdd_c

            files.update(generate_bdd_c(result, cname, source_sha256=source_sha256, semantics=sem))
            entry.update(kind="strategy", strategy_form="bdd")
            entry["bdd_nodes"] = _bdd_nodes(files[f"{cname}.h"])
        return files, entry
    table = build_table(strategy, game.name, _n_goals(game))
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
            from specc.emit.bddc import generate_bdd_c  # raises SpeccError if not available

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
) -> dict[str, bytes]:
    """All files of one input file, ``report.json`` included. ``measured`` (file-level timings,
    e.g. parse CPU seconds) turns on the nondeterministic "measured" entries of the report;
    without it the report is byte-identical across runs."""
    results = list(results)
    names = check_unique([r.game.name for r in results])
    files: dict[str, bytes] = {}
    games = []
    for r in results:
        f, entry = emit_game(
            r,
            names[r.game.name],
            source_sha256=source_sha256,
            init_mode=init_mode,
            dot=dot,
            strategy_form=strategy_form,
            measured=measured is not None,
        )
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
    files[REPORT] = _dumps_report(report)
    return files


def read_report(directory) -> dict | None:
    p = Path(directory) / REPORT
    try:
        return json.loads(p.read_text("utf-8"))
    except (OSError, ValueError):
        return None


def _listed_files(report: dict | None) -> set[str]:
    out: set[str] = set()
    if not report or report.get("format") != REPORT_FORMAT:
        return out
    for g in report.get("games", []):
        for name in g.get("files") or {}:
            if isinstance(name, str) and "/" not in name and not name.startswith("."):
                out.add(name)
    return out


def _umask() -> int:
    m = os.umask(0o022)
    os.umask(m)
    return m


def _fsync_dir(directory: Path) -> None:
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


STALE_TEMP_SECONDS = 600


def _remove_stale_temps(directory: Path, names) -> None:
    """Remove temporary files a killed compile left behind (``.<name>.*.tmp``, > 10 min old)."""
    import time

    now = time.time()
    for name in names:
        for p in directory.glob(f".{name}.*.tmp"):
            try:
                if now - p.stat().st_mtime > STALE_TEMP_SECONDS:
                    p.unlink()
            except OSError:
                pass


def write_artifacts(directory, files: Mapping[str, bytes], *, remove_obsolete: bool = True) -> None:
    """Write all files to temporary names, then rename each (sorted, ``report.json`` last).

    A crash before the renames leaves every previous file as it was; a crash between renames
    leaves each file either old or new, never partial (``--check`` then reports the old ones).
    Files the previous report listed that are no longer produced are removed at the end."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    old = _listed_files(read_report(directory))
    _remove_stale_temps(directory, files)
    order = sorted(n for n in files if n != REPORT) + ([REPORT] if REPORT in files else [])
    temps: dict[str, str] = {}
    mode = 0o666 & ~_umask()
    try:
        for name in order:
            data = files[name]
            if isinstance(data, str):
                data = data.encode("utf-8")
            fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=".tmp", dir=directory)
            temps[name] = tmp
            os.fchmod(fd, mode)  # mkstemp makes 0600; artifacts get the usual 0666 & ~umask
            with os.fdopen(fd, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
        for name in order:
            os.replace(temps[name], directory / name)
            del temps[name]
        _fsync_dir(directory)
    finally:
        for tmp in temps.values():
            try:
                os.unlink(tmp)
            except FileNotFoundError:
                pass
    if remove_obsolete:
        for name in sorted(old - set(files)):
            try:
                os.unlink(directory / name)
            except FileNotFoundError:
                pass


def _without_measured(data: bytes) -> bytes | None:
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
    return _dumps_report(obj)


def check_artifacts(directory, files: Mapping[str, bytes]) -> list[tuple[str, str]]:
    """``[(name, reason)]`` for each file that differs from ``files``: reason ``missing``,
    ``stale`` (content differs) or ``obsolete`` (listed by the committed report, no longer
    produced). A report that differs only in its "measured" entries is current."""
    directory = Path(directory)
    problems = []
    for name in sorted(files):
        want = files[name]
        p = directory / name
        try:
            have = p.read_bytes()
        except FileNotFoundError:
            problems.append((name, "missing"))
            continue
        except OSError as e:
            problems.append((name, f"unreadable ({e.strerror})"))
            continue
        if have == want:
            continue
        if name == REPORT:
            canon = _without_measured(have)
            if canon is not None and canon == _without_measured(want):
                continue  # only the measured (nondeterministic) entries differ
        problems.append((name, "stale"))
    for name in sorted(_listed_files(read_report(directory)) - set(files)):
        if (directory / name).exists():
            problems.append((name, "obsolete"))
    return problems
