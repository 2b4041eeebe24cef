"""The runtime's own codes (``runtime/errors.py``): every ``RT`` code in the runtime's sources is
registered with a title, and none is a compiler code. The runtime never imports the compiler's
diagnostics registry; this test does, to compare the two."""

import re
from pathlib import Path

import pytest

from runtime.errors import CODES, RuntimeFault
from specc.diagnostics.registry import REGISTRY

ROOT = Path(__file__).resolve().parents[2]
RUNTIME = ROOT / "runtime"
RT_CODE = re.compile(r"RT[0-9]{4}")
RT_IN_TEXT = re.compile(r"(?<![A-Za-z0-9_])RT[0-9]{4}(?![0-9])")
COMPILER_CODE = re.compile(r"""["'][EWLR][0-9]{4}["']""")  # a compiler code as a literal


def _sources():
    return sorted(p for p in RUNTIME.rglob("*.py") if "results" not in p.parts)


def test_every_runtime_code_in_the_sources_is_registered():
    found = {}
    for p in _sources():
        for m in RT_IN_TEXT.finditer(p.read_text(encoding="utf-8")):
            found.setdefault(m.group(0), str(p.relative_to(ROOT)))
    assert set(CODES) <= set(found)  # the scan sees the table itself
    assert {c: p for c, p in found.items() if c not in CODES} == {}
    for code, title in CODES.items():
        assert RT_CODE.fullmatch(code) and title.strip(), code


def test_no_runtime_code_is_a_compiler_code():
    assert set(CODES) & set(REGISTRY) == set()
    assert not any(RT_CODE.fullmatch(c) for c in REGISTRY)


def _compiler_codes_in(paths) -> dict[str, list[str]]:
    out = {}
    for p in paths:
        hits = COMPILER_CODE.findall(p.read_text(encoding="utf-8"))
        if hits:
            out[str(p.relative_to(ROOT))] = sorted(set(hits))
    return out


def test_the_runtime_raises_no_compiler_code():
    assert _compiler_codes_in(_sources()) == {}


def test_an_unregistered_code_is_refused():
    with pytest.raises(ValueError, match="unregistered runtime code"):
        RuntimeFault("RT9999", "m")
    assert RuntimeFault("RT0301", "no such scenario", "one of: walk").render() == (
        "error[RT0301]: no such scenario\n  = help: one of: walk"
    )
