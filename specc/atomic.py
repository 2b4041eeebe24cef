"""Atomic file writes: an interrupted run leaves the previous artifacts intact.

Write to a temporary file in the same directory, fsync, then ``os.replace`` (atomic on POSIX).
``write_tree`` replaces a whole set of files, each atomically; files are written in sorted order.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from pathlib import Path

Data = bytes | str


def write_atomic(path: str | os.PathLike, data: Data) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        # mkstemp makes the file 0600; artifacts get the usual 0666 minus the umask
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise


def write_tree(directory: str | os.PathLike, files: Mapping[str, Data]) -> None:
    """Write every ``relative name -> content`` under ``directory``, each file atomically."""
    directory = Path(directory)
    for name in sorted(files):
        write_atomic(directory / name, files[name])
