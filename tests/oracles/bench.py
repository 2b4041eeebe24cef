"""Locating the shared benchmark folder (../shared/bench beside the repository)."""

from __future__ import annotations

import json
from pathlib import Path


def bench_dir(start: str) -> Path | None:
    for p in Path(start).resolve().parents:
        if (p / "pyproject.toml").is_file():
            b = p.parent / "shared" / "bench"
            return b if (b / "expected.json").is_file() else None
    return None


def expected(bench: Path) -> list[dict]:
    return json.loads((bench / "expected.json").read_text())["specs"]
