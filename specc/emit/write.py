"""Writing artifacts into ``DIR/<file stem>/`` and checking them (``specc compile --check``)."""

from __future__ import annotations

import os
import time
from collections.abc import Mapping
from pathlib import Path

from specc.atomic import temp_pattern, write_files
from specc.emit.report import REPORT, canonical, listed_files, read_report

STALE_TEMP_SECONDS = 600


def _remove_stale_temps(directory: Path, names) -> None:
    """Remove temporary files a killed compile left behind (``.<name>.*.tmp``, > 10 min old)."""
    now = time.time()
    for name in names:
        for p in directory.glob(temp_pattern(name)):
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
    old = listed_files(read_report(directory))
    _remove_stale_temps(directory, files)
    order = sorted(n for n in files if n != REPORT) + ([REPORT] if REPORT in files else [])
    write_files(directory, files, order)
    if remove_obsolete:
        for name in sorted(old - set(files)):
            try:
                os.unlink(directory / name)
            except FileNotFoundError:
                pass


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
            canon = canonical(have)
            if canon is not None and canon == canonical(want):
                continue  # only the measured (nondeterministic) entries differ
        problems.append((name, "stale"))
    for name in sorted(listed_files(read_report(directory)) - set(files)):
        if (directory / name).exists():
            problems.append((name, "obsolete"))
    return problems
