"""Syntax-error recovery: a missing `;` and an unclosed `{` are blamed where they are, and
nothing after them is reported as a consequence.

Two golden files (``golden/recovery_*.txt``, the full ``specc check`` text; regenerate with
``SPECC_UPDATE_GOLDEN=1``), and an oracle over every shipped spec: delete one `;` (or one
block's `}`) from a file that checks clean, and the only diagnostic must name that spot (the
`{` the deleted `}` belonged to, found from the intact file).
"""

import os
import random
import re
from pathlib import Path

import pytest

from specc.cli.check import check_paths
from specc.diagnostics.emit import render
from specc.lang.parser import _SCAN, parse_text

from .shipped import shipped_specs

GOLDEN = Path(__file__).parent / "golden"

MISSING_SEMI = """\
spec door;
env door_open: bool
sys pos: 0..3;
assume always eventually door_open;
guarantee shut: always !door_open' -> pos' != 2;
guarantee always eventually pos == 3;
"""

UNCLOSED_GRID = """\
spec room;
map m {
  legend { 'A' goal A; }
  grid {
    "A..."
    ".#.."

}
task { visit A; }
"""


def _check(tmp_path, monkeypatch, text):
    monkeypatch.chdir(tmp_path)
    Path("case.spec").write_text(text, encoding="utf-8")
    diags, _ = check_paths(["case.spec"])
    return diags, render(diags, "full")


@pytest.mark.parametrize(
    "name,text,want",
    [
        ("recovery_missing_semi", MISSING_SEMI, [("E1105", 2, 19)]),
        ("recovery_unclosed_grid", UNCLOSED_GRID, [("E1103", 4, 8)]),
    ],
)
def test_golden(name, text, want, tmp_path, monkeypatch):
    diags, out = _check(tmp_path, monkeypatch, text)
    assert [(d.code, d.span.line, d.span.col) for d in diags] == want, out
    golden = GOLDEN / f"{name}.txt"
    if os.environ.get("SPECC_UPDATE_GOLDEN"):
        golden.write_text(out, encoding="utf-8")
    assert out == golden.read_text(encoding="utf-8")


def test_diagnostics_in_source_order():
    text = 'sys x: bool;\nmap m {\n  grid {\n    ".."\n\n}\nguarantee always x &&;\nguarantee always x @;\nsys y: bool\n'
    _src, diags = parse_text(text, "t.spec")
    pos = [(d.span.line, d.span.col) for d in diags]
    assert pos == sorted(pos) and len(pos) == 4, diags


def _clean_specs():
    out = []
    for p in shipped_specs():
        diags, _ = check_paths([str(p)])
        if not diags:
            out.append(p)
    assert len(out) >= 10
    return out


def _copy_with(tmp_path, src: Path, text: str) -> Path:
    """``text`` written where ``src`` would be, in a fresh copy of src's folder (so that its
    imports resolve to intact files)."""
    import shutil

    n = len(list(tmp_path.iterdir()))
    dst = tmp_path / f"{n}" / src.parent.name
    shutil.copytree(src.parent, dst, ignore=shutil.ignore_patterns("generated"))
    p = dst / src.name
    p.write_text(text, encoding="utf-8")
    return p


def _tokens(text):
    return [m for m in _SCAN.finditer(text) if not m.group().startswith(("//", "/*"))]


def test_a_deleted_semicolon_is_the_only_error(tmp_path):
    rng = random.Random(19)
    tried = 0
    for spec in _clean_specs():
        text = spec.read_text(encoding="utf-8")
        toks = _tokens(text)
        # statement ends followed by a new line: the `;` the user forgets
        ends = [
            m.start()
            for i, m in enumerate(toks[:-1])
            if m.group() == ";" and "\n" in text[m.end() : toks[i + 1].start()]
        ]
        for pos in rng.sample(ends, min(4, len(ends))):
            broken = text[:pos] + text[pos + 1 :]
            p = _copy_with(tmp_path, spec, broken)
            diags, _ = check_paths([str(p)])
            line = text.count("\n", 0, pos) + 1
            col = pos - text.rfind("\n", 0, pos)  # the caret: the token before the `;`
            assert [(d.code, d.span.line) for d in diags] == [("E1105", line)], (
                spec.name,
                line,
                [d.short() for d in diags],
            )
            assert diags[0].span.col == col - 1, (spec.name, diags[0].short())
            tried += 1
    assert tried >= 30


def test_a_deleted_closing_brace_blames_its_own_brace(tmp_path):
    tried = 0
    for spec in _clean_specs():
        text = spec.read_text(encoding="utf-8")
        stack, pairs = [], []
        for m in _tokens(text):
            if m.group() == "{":
                stack.append(m.start())
            elif m.group() == "}":
                pairs.append((stack.pop(), m.start()))
        for opening, closing in pairs:
            line_start = text.rfind("\n", 0, closing) + 1
            line_end = text.find("\n", closing)
            # a `}` alone on its line, closing an indented block that is not the file's last
            if text[line_start:line_end].strip() != "}" or not text[line_end:].strip():
                continue
            if not re.match(r"\{[ \t]*(//[^\n]*)?\n", text[opening:]):
                continue
            broken = text[:line_start] + text[line_end + 1 :]
            p = _copy_with(tmp_path, spec, broken)
            diags, _ = check_paths([str(p)])
            line = text.count("\n", 0, opening) + 1
            assert [(d.code, d.span.line) for d in diags][:1] == [("E1103", line)], (
                spec.name,
                line,
                [d.short() for d in diags],
            )
            assert len(diags) == 1, (spec.name, [d.short() for d in diags])
            tried += 1
    assert tried >= 10
