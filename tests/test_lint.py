"""The tree passes ruff's lint rules and its formatter (both configured in pyproject.toml).
A lint or format failure is a real failure, so both run in the default suite."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TREES = ["specc", "runtime", "bench", "tests"]


def _ruff(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "ruff", *args, "--no-cache", *TREES],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )


def test_ruff_lint_clean():
    r = _ruff("check")
    assert r.returncode == 0, r.stdout + r.stderr


def test_ruff_format_clean():
    r = _ruff("format", "--check")
    assert r.returncode == 0, r.stdout + r.stderr
