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


def test_the_projects_pre_commit_config_runs_these_checks():
    """.pre-commit-config.yaml (for working on specc) is valid and runs the checks the suite
    runs: ruff check, ruff format, mypy, and the stale check of generated/ before a push."""
    import yaml

    r = subprocess.run(
        [sys.executable, "-m", "pre_commit", "validate-config", ".pre-commit-config.yaml"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    config = yaml.safe_load((ROOT / ".pre-commit-config.yaml").read_text())
    hooks = {h["id"]: h for repo in config["repos"] for h in repo["hooks"]}
    assert hooks["ruff-check"]["entry"].startswith("python3 -m ruff check")
    assert hooks["ruff-format"]["entry"].startswith("python3 -m ruff format")
    assert hooks["mypy"]["entry"] == "python3 -m mypy"
    assert hooks["generated-current"]["entry"] == "python3 -m specc compile --check"
    assert hooks["generated-current"]["stages"] == ["pre-push"]
