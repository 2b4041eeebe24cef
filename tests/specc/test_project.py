"""specc.project: configuration found as ruff finds its own, spec files told from RPM and
PyInstaller ones by content, directories searched, libraries never artifacts."""

import os
from pathlib import Path

import pytest

from specc.diagnostics import SpeccError
from specc.project import (
    artifact_specs,
    expand,
    find_config,
    imported_by,
    is_specc_text,
)

ROOT = Path(__file__).resolve().parents[2]

RPM = """Name:           robot
Version:        1.0
Release:        1%{?dist}
Summary:        A robot
%description
The robot package.
"""
PYINSTALLER = """# -*- mode: python ; coding: utf-8 -*-
import os
block_cipher = None
a = Analysis(['robot.py'])
"""
PYINSTALLER_NO_COMMENT = "import sys\nblock_cipher = None\n"


@pytest.mark.parametrize(
    "text,specc",
    [
        (RPM, False),
        (PYINSTALLER, False),
        (PYINSTALLER_NO_COMMENT, False),
        ("%global debug_package %{nil}\nName: x\n", False),
        ("spec door;\nenv x: bool;\n", True),
        ("// a library\ndefine at(x, y) := x == y;\n", True),
        ('import "lib/grid.spec";\n', True),
        ("/* header */ sys x: bool;\n", True),
        ("\n\n   map m {\n}\n", True),
        ("", True),
    ],
)
def test_specc_files_are_told_by_content(text, specc):
    assert is_specc_text(text) is specc


def test_every_shipped_spec_reads_as_specc():
    files = sorted((ROOT / "specs").rglob("*.spec")) + sorted((ROOT / "examples").rglob("*.spec"))
    assert files and all(is_specc_text(f.read_text()) for f in files)


def _repo(tmp_path):
    (tmp_path / "specs" / "lib").mkdir(parents=True)
    (tmp_path / "packaging").mkdir()
    (tmp_path / "specs" / "lib" / "grid.spec").write_text("define same(a, b) := a == b;\n")
    (tmp_path / "specs" / "door.spec").write_text(
        'spec door;\nimport "lib/grid.spec";\nsys x: bool;\nguarantee always same(x, x);\n'
    )
    (tmp_path / "specs" / "b.spec").write_text("spec b;\nsys y: bool;\nguarantee always y;\n")
    (tmp_path / "packaging" / "robot.spec").write_text(RPM)
    return tmp_path


def test_directories_are_searched_and_foreign_specs_skipped(tmp_path, monkeypatch):
    monkeypatch.chdir(_repo(tmp_path))
    assert expand(["."]) == [
        os.path.join(".", "specs", "b.spec"),
        os.path.join(".", "specs", "door.spec"),
        os.path.join(".", "specs", "lib", "grid.spec"),
    ]
    # named files are read, whatever they hold, unless the caller skips foreign ones
    assert expand(["packaging/robot.spec", "-"]) == ["packaging/robot.spec", "-"]
    assert expand(["packaging/robot.spec", "specs/b.spec"], skip_foreign=True) == ["specs/b.spec"]
    assert expand(["specs/b.spec", "specs/../specs/b.spec"]) == ["specs/b.spec"]


def test_libraries_are_not_artifacts(tmp_path, monkeypatch):
    monkeypatch.chdir(_repo(tmp_path))
    files = expand(["specs"])
    assert imported_by(files) == {os.path.normpath("specs/lib/grid.spec")}
    yes, no = artifact_specs(files, find_config())
    assert yes == ["specs/b.spec", "specs/door.spec"] and no == ["specs/lib/grid.spec"]


def test_the_declared_list_decides(tmp_path, monkeypatch):
    repo = _repo(tmp_path)
    (repo / "pyproject.toml").write_text(
        '[project]\nname = "x"\n\n[tool.specc]\nartifacts = ["specs/d*.spec"]\noutput = "gen"\n'
    )
    (repo / "specs" / "deep").mkdir()
    monkeypatch.chdir(repo / "specs" / "deep")  # found upward, paths relative to the file
    cfg = find_config()
    assert cfg.path == repo / "pyproject.toml" and cfg.get("output") == "gen"
    assert cfg.paths("artifacts") == [os.path.join("..", "door.spec")]
    monkeypatch.chdir(repo)
    yes, no = artifact_specs(expand(["specs"]), find_config())
    assert yes == ["specs/door.spec"] and set(no) == {"specs/b.spec", "specs/lib/grid.spec"}


def test_nearest_config_wins_and_pyproject_without_table_is_passed_over(tmp_path, monkeypatch):
    (tmp_path / "specc.toml").write_text('output = "top"\n')
    sub = tmp_path / "a" / "b"
    sub.mkdir(parents=True)
    (tmp_path / "a" / "pyproject.toml").write_text("[tool.ruff]\nline-length = 99\n")
    monkeypatch.chdir(sub)
    assert find_config().get("output") == "top"
    (tmp_path / "a" / "pyproject.toml").write_text('[tool.specc]\noutput = "mid"\n')
    assert find_config().get("output") == "mid"


@pytest.mark.parametrize(
    "body,words",
    [
        ("jobs = 0", "positive"),
        ('init = "fast"', "slugs, robotics"),
        ('artefacts = ["x"]', "unknown key 'artefacts'"),
        ('specs = "specs"', "list of paths"),
        ("output = [", "cannot read"),
    ],
)
def test_bad_configuration_is_a_diagnostic(tmp_path, monkeypatch, body, words):
    (tmp_path / "specc.toml").write_text(body + "\n")
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SpeccError) as e:
        find_config()
    assert e.value.exit_code == 2 and words in e.value.diagnostics[0].message
