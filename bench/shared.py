"""Where the shared benchmark folder is: ``../shared/bench`` beside the repository (its
``expected.json`` lists SLUGS' verdicts and CPU seconds), or ``SPECC_BENCH_DIR``. Read in place,
never copied into the project."""

from __future__ import annotations

import json
import os
from pathlib import Path

ABSENT = "../shared/bench is not present (set SPECC_BENCH_DIR to its path)"


def shared_bench_dir() -> Path | None:
    """The folder, or None when it is absent (no ``expected.json`` there)."""
    env = os.environ.get("SPECC_BENCH_DIR")
    if env:
        p = Path(env)
    else:
        root = Path(__file__).resolve().parents[1]  # the repository (bench/ is in it)
        p = root.parent / "shared" / "bench"
    return p if (p / "expected.json").is_file() else None


def expected(root: Path) -> list[dict]:
    """The entries of ``expected.json``: file, verdict, SLUGS' CPU seconds."""
    return json.loads((root / "expected.json").read_text())["specs"]
