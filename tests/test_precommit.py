"""The pre-commit hooks (.pre-commit-hooks.yaml) in a user's repository: a scratch git
repository with specs/lib/ (import-only libraries), an RPM packaging/robot.spec and a
.pre-commit-config.yaml; `pre-commit run --all-files` passes, and fails when an artifact is
stale or a spec has an error. The hooks are taken from .pre-commit-hooks.yaml as they are, run
as `repo: local` hooks with this interpreter's specc (no download of the hook environment).
Also the README's check command (`specc compile --check`) in the same repository."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.skipif(shutil.which("git") is None, reason="git not installed")

RPM = (
    "Name: robot\nVersion: 1.0\nRelease: 1\nSummary: robot\nLicense: BSD\n%description\nA robot.\n"
)


def _local_config() -> str:
    hooks = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())
    for h in hooks:
        assert h["entry"].startswith("specc ")
        h["entry"] = f"{sys.executable} -m " + h["entry"].replace("specc ", "specc ", 1)
        h["language"] = "system"
    return yaml.safe_dump({"repos": [{"repo": "local", "hooks": hooks}]}, sort_keys=False)


def _run(cmd, cwd, **kw):
    env = dict(os.environ, PYTHONPATH=str(ROOT), PRE_COMMIT_HOME=str(cwd.parent / "pc-home"))
    return subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, env=env, **kw)


@pytest.fixture
def repo(tmp_path):
    r = tmp_path / "user"
    (r / "specs" / "lib").mkdir(parents=True)
    (r / "packaging").mkdir()
    for f in ("grid.spec", "worker.spec"):
        shutil.copy(ROOT / "specs" / "lib" / f, r / "specs" / "lib" / f)
    shutil.copy(ROOT / "specs" / "warehouse.spec", r / "specs")
    shutil.copy(ROOT / "specs" / "corridor.spec", r / "specs")
    (r / "packaging" / "robot.spec").write_text(RPM)
    (r / "pyproject.toml").write_text(
        '[tool.specc]\nspecs = ["specs"]\n'
        'artifacts = ["specs/warehouse.spec", "specs/corridor.spec"]\noutput = "generated"\n'
    )
    (r / ".pre-commit-config.yaml").write_text(_local_config())
    assert _run([sys.executable, "-m", "specc", "compile"], r).returncode == 0
    for cmd in (["git", "init", "-q"], ["git", "add", "-A"]):
        subprocess.run(cmd, cwd=r, check=True)
    return r


def test_hooks_pass_on_a_user_repository(repo):
    proc = _run([sys.executable, "-m", "pre_commit", "run", "--all-files"], repo)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.count("Passed") == 2, proc.stdout
    # the README's check command, here too
    proc = _run([sys.executable, "-m", "specc", "compile", "--check"], repo)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    proc = _run(
        [sys.executable, "-m", "specc", "compile", "--check", "specs", "-o", "generated"], repo
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr  # libraries are not artifacts


def test_hooks_fail_on_stale_artifacts_and_errors(repo):
    spec = repo / "specs" / "corridor.spec"
    spec.write_text(spec.read_text().replace("const N = 5;", "const N = 6;"))
    lib = repo / "specs" / "lib" / "grid.spec"
    subprocess.run(["git", "add", "-A"], cwd=repo, check=True)
    proc = _run([sys.executable, "-m", "pre_commit", "run", "--all-files"], repo)
    assert proc.returncode == 1 and "stale" in proc.stdout, proc.stdout
    lib.write_text(lib.read_text() + "\ndefine broken := ;\n")
    subprocess.run(["git", "add", "-A"], cwd=repo, check=True)
    proc = _run([sys.executable, "-m", "pre_commit", "run", "specc-check", "--all-files"], repo)
    assert proc.returncode == 1 and "grid.spec" in proc.stdout and "robot.spec" not in proc.stdout
