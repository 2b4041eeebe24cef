"""The project's own documents point at things that exist: every repository path named in
ARCHITECTURE.md and CONTRIBUTING.md exists, and in the architecture's tour every name a step
gives (`BLOCK_KWS`, `check_options`, ...) is found in a file that step names, so that the tour
stays a walk through the code as it is."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOCS = ("ARCHITECTURE.md", "CONTRIBUTING.md")
TICKED = re.compile(r"`([^`\n]+)`")
TOP = ("specc/", "runtime/", "tests/", "bench/", "generated/", "specs/", "examples/", ".ci/")
NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def _paths(text: str) -> list[str]:
    out = []
    for t in TICKED.findall(text):
        t = t.split()[0].rstrip(",;:")
        if t.startswith(TOP) and not any(x in t for x in ("<", "*", "...")):
            out.append(t)
    return out


@pytest.mark.parametrize("doc", DOCS)
def test_named_paths_exist(doc):
    paths = _paths((ROOT / doc).read_text(encoding="utf-8"))
    assert len(paths) >= 5
    assert [p for p in paths if not (ROOT / p).exists()] == []


def _is_code_name(t: str) -> bool:
    """A name the code defines: snake_case, CamelCase or UPPER_CASE (not a word, a diagnostic
    code such as ``E15xx``, or a flag)."""
    if not NAME.fullmatch(t):
        return False
    return "_" in t or bool(re.match(r"[A-Z][a-z]", t)) or t.isupper()


def _steps(text: str):
    """The numbered steps of the tour (ARCHITECTURE.md's last section)."""
    tour = text[text.index("## A short tour") :]
    return [s for s in re.split(r"\n(?=\d+\. |### )", tour) if re.match(r"\d+\. ", s)]


def _text_of(path: str) -> str:
    p = ROOT / path
    files = [p] if p.is_file() else sorted(q for q in p.rglob("*") if q.is_file())
    return "\n".join(q.read_text(encoding="utf-8", errors="replace") for q in files)


def test_the_tours_names_are_in_the_files_it_names():
    steps = _steps((ROOT / "ARCHITECTURE.md").read_text(encoding="utf-8"))
    assert len(steps) >= 15
    checked = 0
    for step in steps:
        paths = _paths(step)
        names = [t for t in TICKED.findall(step) if _is_code_name(t)]
        if not paths:
            continue
        text = "\n".join(_text_of(p) for p in paths)
        missing = [n for n in names if not re.search(rf"\b{re.escape(n)}\b", text)]
        assert missing == [], (step[:60], missing)
        checked += len(names)
    assert checked >= 20
