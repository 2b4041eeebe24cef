"""Golden tests: the full text (`--output-format full`) of one diagnostic per code.

Regenerate after an intended change with ``SPECC_UPDATE_GOLDEN=1 pytest tests/specc/diagnostics``
and review the diff: these files are the user-visible contract.
"""

import os
import re
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from cases import CASES  # noqa: E402

from specc.cli.check import check_paths  # noqa: E402
from specc.diagnostics.codes import CODES  # noqa: E402
from specc.diagnostics.emit import render  # noqa: E402

GOLDEN = Path(__file__).parent / "golden"


def _run(code, tmp_path, monkeypatch):
    files = CASES[code]
    monkeypatch.chdir(tmp_path)
    for name, text in files.items():
        Path(name).parent.mkdir(parents=True, exist_ok=True)
        Path(name).write_text(text, encoding="utf-8")
    target = next(iter(files), "missing.spec")
    diags, _failure = check_paths([target])
    return diags, render(diags, "full")


def test_at_least_30_codes_covered():
    assert len(CASES) >= 30
    assert set(CASES) <= set(CODES), set(CASES) - set(CODES)


@pytest.mark.parametrize("code", sorted(CASES))
def test_golden(code, tmp_path, monkeypatch):
    diags, text = _run(code, tmp_path, monkeypatch)
    assert code in {d.code for d in diags}, text
    # the first line of every diagnostic is `path:line:col: CODE message` (or `CODE message`)
    for d in diags:
        if d.span is not None:
            assert re.match(r"^[\w./-]+:\d+:\d+: [EW]\d{4} ", d.short()), d.short()
    golden = GOLDEN / f"{code}.txt"
    if os.environ.get("SPECC_UPDATE_GOLDEN"):
        golden.write_text(text, encoding="utf-8")
    assert golden.exists(), f"missing golden file {golden}; run with SPECC_UPDATE_GOLDEN=1"
    assert text == golden.read_text(encoding="utf-8")


def test_every_code_has_long_help():
    for code, (title, text) in CODES.items():
        assert title and len(text) > 40, code


def test_every_code_the_front_end_emits_is_documented():
    import specc.lang

    src = Path(specc.lang.__file__).parent
    used = set()
    for f in src.glob("*.py"):
        used |= set(re.findall(r'"([EW]1\d{3})"', f.read_text()))
    assert used, "no codes found"
    assert used <= set(CODES), used - set(CODES)
    # E1106 is a guard the iterative parser never meets; W1501 needs a crashing domain stage
    # (tests/specc/lang/test_domain.py)
    undocumented_cases = {c for c in used if c not in CASES} - {"E1106", "W1501"}
    assert undocumented_cases == set(), undocumented_cases
