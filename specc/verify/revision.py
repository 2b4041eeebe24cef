"""Materialise a spec as it was at a git revision, with the files it may import.

``specc diff specs/x.spec --rev origin/main`` compares the working file with the one at the
revision. Imports are relative to the importing file, so the spec's whole directory (sub-folders
included) at that revision is exported into a temporary folder with the same relative layout.
"""

from __future__ import annotations

import io
import subprocess
import tarfile
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from specc.diagnostics import Diagnostic, SpeccError


def _git(args: list[str], cwd: Path) -> bytes:
    try:
        proc = subprocess.run(["git", *args], cwd=cwd, capture_output=True, check=False)
    except FileNotFoundError:
        raise SpeccError(
            Diagnostic(
                "E0801",
                "git is not installed",
                help="install git, or pass two files: specc diff OLD NEW",
            )
        ) from None
    if proc.returncode != 0:
        msg = proc.stderr.decode(errors="replace").strip().splitlines()
        raise SpeccError(
            Diagnostic(
                "E0802",
                f"git {' '.join(args[:2])} failed: "
                + (msg[-1] if msg else f"exit {proc.returncode}"),
                help="check that the file is in a git repository and the "
                "revision exists (git rev-parse REV)",
            )
        )
    return proc.stdout


@contextmanager
def file_at_revision(path: str, rev: str) -> Iterator[str]:
    """Yield a temporary path holding ``path`` as it was at ``rev`` (with its directory)."""
    p = Path(path)
    if not p.exists():
        raise SpeccError(
            Diagnostic(
                "E0001",
                f"cannot read {path}: no such file",
                help="give the path of a spec in the working tree",
            )
        )
    top = Path(_git(["rev-parse", "--show-toplevel"], p.resolve().parent).decode().strip())
    rel = p.resolve().relative_to(top)
    rel_dir = rel.parent.as_posix() or "."
    data = _git(["archive", "--format=tar", rev, "--", rel_dir], top)
    with tempfile.TemporaryDirectory(prefix="specc-rev-") as tmp:
        with tarfile.open(fileobj=io.BytesIO(data)) as tar:
            tar.extractall(tmp, filter="data")
        out = Path(tmp) / rel
        if not out.is_file():
            raise SpeccError(
                Diagnostic(
                    "E0803",
                    f"{rel} does not exist at revision {rev}",
                    help="the file is new; compare against a revision that has it",
                )
            )
        # Keep the user's spelling of the path in diagnostics-visible names where possible.
        yield str(out)
