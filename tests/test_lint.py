"""The tree passes ruff's pyflakes rules (configured in pyproject.toml): no unused or undefined
names. A lint failure is a real failure, so it runs in the default suite."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_ruff_pyflakes_clean():
    r = subprocess.run([sys.executable, "-m", "ruff", "check", "--no-cache", "specc", "runtime",
                        "bench", "tests"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
