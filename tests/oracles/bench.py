"""The shared benchmark folder for tests: located by ``bench.shared`` (the one locator), and
skipped with the reason when it is absent."""

from __future__ import annotations

from pathlib import Path

import pytest

from bench.shared import ABSENT, expected, shared_bench_dir

BENCH: Path | None = shared_bench_dir()  # None when absent
SPECS: list[dict] = expected(BENCH) if BENCH is not None else []
needs_bench = pytest.mark.skipif(BENCH is None, reason=ABSENT)


def bench_dir() -> Path:
    """The folder; skips the calling test when it is absent."""
    if BENCH is None:
        pytest.skip(ABSENT)
    return BENCH
