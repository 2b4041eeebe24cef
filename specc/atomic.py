"""Atomic file writes: an interrupted run leaves the previous files intact.

A file is written to a hidden temporary name in the same directory (``.<name>.<random>.tmp``),
fsynced, then renamed over the old one with ``os.replace`` (atomic on POSIX). ``write_atomic``
does that for one file; ``write_files`` writes every file of a set to its temporary name first
and renames them only then, in the order given, so a failure while writing leaves every old file
as it was, and a failure between renames leaves each file either old or new, never partial.
Files get the usual ``0666 & ~umask`` (``mkstemp`` alone would make them 0600).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping, Sequence
from pathlib import Path

Data = bytes | str

TEMP_SUFFIX = ".tmp"


def temp_pattern(name: str) -> str:
    """The glob of the temporary files a write of ``name`` makes (to clean up after a kill)."""
    return f".{name}.*{TEMP_SUFFIX}"


def _umask() -> int:
    m = os.umask(0o022)
    os.umask(m)
    return m


def _write_temp(directory: Path, name: str, data: Data, mode: int) -> str:
    if isinstance(data, str):
        data = data.encode("utf-8")
    fd, tmp = tempfile.mkstemp(prefix=f".{name}.", suffix=TEMP_SUFFIX, dir=directory)
    try:
        with os.fdopen(fd, "wb") as f:
            os.fchmod(f.fileno(), mode)
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
    except BaseException:
        _unlink(tmp)
        raise
    return tmp


def _unlink(path) -> None:
    try:
        os.unlink(path)
    except FileNotFoundError:
        pass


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


def write_atomic(path: str | os.PathLike, data: Data) -> None:
    """Replace ``path`` by ``data`` in one rename."""
    write_files(Path(path).parent, {Path(path).name: data})


def write_files(
    directory: str | os.PathLike, files: Mapping[str, Data], order: Sequence[str] | None = None
) -> None:
    """Write every ``name -> content`` under ``directory``: all temporary files first, then the
    renames in ``order`` (default: sorted names)."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    order = sorted(files) if order is None else list(order)
    mode = 0o666 & ~_umask()
    temps: dict[str, str] = {}
    try:
        for name in order:
            temps[name] = _write_temp(directory, name, files[name], mode)
        for name in order:
            os.replace(temps[name], directory / name)
            del temps[name]
        _fsync_dir(directory)
    finally:
        for tmp in temps.values():
            _unlink(tmp)
