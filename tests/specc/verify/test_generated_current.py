"""The committed generated/ matches specs/ (the project's own stale-artifact check), and the
check really fails when a spec changes without recompiling (shown in a temporary clone)."""

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from specc.project import find_config

ROOT = Path(__file__).resolve().parents[3]
GEN = ROOT / "generated"
SOURCES = [
    str(Path(p).resolve().relative_to(ROOT)) for p in find_config(ROOT).paths("artifacts") or []
]


def _check(cwd: Path, specs) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "specc", "compile", "--check", *specs],
        cwd=cwd,
        capture_output=True,
        text=True,
    )


def test_generated_is_current():
    assert SOURCES, "pyproject.toml [tool.specc] artifacts lists no spec"
    proc = _check(ROOT, [])  # the declared artifacts, into the declared folder
    assert proc.returncode == 0, (
        "generated/ is stale; run: specc compile\n" + proc.stdout + proc.stderr
    )


def test_every_generated_folder_has_its_spec():
    folders = {p.name for p in GEN.iterdir() if p.is_dir()}
    assert folders == {Path(s).stem for s in SOURCES}


def test_every_other_spec_says_why_it_is_not_compiled_here():
    listed = {Path(s).name for s in SOURCES}
    readme = (GEN / "README.md").read_text()
    missing = [
        p.name
        for p in sorted((ROOT / "specs").glob("*.spec"))
        if p.name not in listed and f"`{p.name}`" not in readme
    ]
    assert missing == []


@pytest.mark.skipif(shutil.which("git") is None, reason="git not installed")
def test_stale_check_fails_after_editing_a_spec(tmp_path):
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    clone = tmp_path / "clone"
    subprocess.run(["git", "clone", "-q", str(ROOT), str(clone)], check=True)
    spec = "specs/corridor.spec"
    if not (clone / spec).exists() or not (clone / "generated" / "corridor").exists():
        pytest.skip("corridor artifacts not committed yet")
    assert _check(clone, [spec]).returncode == 0
    path = clone / spec
    path.write_text(path.read_text().replace("const N = 5;", "const N = 6;"))
    proc = _check(clone, [spec])
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "corridor" in proc.stdout + proc.stderr
