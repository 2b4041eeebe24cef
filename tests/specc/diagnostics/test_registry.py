"""The diagnostics registry: every code that appears anywhere in specc's sources is registered
once, with a title and a long help, and ``specc explain`` prints it.

The oracle is the source text itself (every ``E``/``W``/``L``/``R`` + four digits in specc's
modules, templates and documents), not the tables: a code raised without a table entry, or
named in a document but never registered, fails here."""

import ast
import contextlib
import io
import re
import subprocess
import sys
from pathlib import Path

import pytest

from specc.cli import main
from specc.diagnostics.registry import CODE, REGISTRY, TABLES, build, lookup

ROOT = Path(__file__).resolve().parents[3]
SPECC = ROOT / "specc"
IN_TEXT = re.compile(r"(?<![A-Za-z0-9_])[EWLR][0-9]{4}(?![0-9])")
SOURCES = (".py", ".md", ".lark", ".in", ".json")


def _codes_in_sources() -> dict[str, str]:
    found: dict[str, str] = {}
    for path in sorted(SPECC.rglob("*")):
        if path.is_file() and path.suffix in SOURCES:
            for m in IN_TEXT.finditer(path.read_text(encoding="utf-8")):
                found.setdefault(m.group(0), str(path.relative_to(ROOT)))
    return found


FOUND = _codes_in_sources()


def test_every_code_in_the_sources_is_registered():
    assert len(FOUND) > 100  # the scan sees the codes (so that an empty scan cannot pass)
    assert {c: p for c, p in FOUND.items() if lookup(c) is None} == {}


def test_every_registered_code_has_a_title_and_a_long_help():
    for info in REGISTRY.values():
        assert CODE.fullmatch(info.code), info.code
        assert info.title.strip() and len(info.help.strip()) > 20, info.code
        assert info.title == info.title.strip() and not info.title.endswith("."), info.code


def _explain(*args) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["explain", *args])
    return rc, out.getvalue(), err.getvalue()


@pytest.mark.parametrize("code", sorted(FOUND))
def test_specc_explain_prints_every_code(code):
    rc, out, err = _explain(code)
    info = REGISTRY[code]
    assert rc == 0 and err == ""
    assert out == f"{code}: {info.title}\n\n{info.help.rstrip()}\n"


def test_explain_list_is_the_registry_and_unknown_codes_exit_2():
    rc, out, _ = _explain("--list")
    assert rc == 0 and [ln.split()[0] for ln in out.splitlines()] == list(REGISTRY)
    rc, out, err = _explain("E0999")
    assert rc == 2 and out == "" and "unknown code 'E0999'" in err
    assert _explain(" r0101 ")[0] == 0  # case and spaces do not matter


def test_a_code_is_registered_once():
    with pytest.raises(ValueError, match="E0001 is registered by a and by b"):
        build({"a": {"E0001": ("t", "help")}, "b": {"E0001": ("t", "help")}})
    with pytest.raises(ValueError, match="not a diagnostic code"):
        build({"a": {"X0001": ("t", "help")}})
    with pytest.raises(ValueError, match="title and a long help"):
        build({"a": {"E0001": ("", "help")}})
    assert sum(len(t) for t in TABLES.values()) == len(REGISTRY)


TABLE_MODULES = {
    "language": "specc/diagnostics/codes.py",
    "slugs": "specc/diagnostics/slugs_codes.py",
    "stages": "specc/diagnostics/stage_codes.py",
    "locomotion": "specc/diagnostics/locomotion_codes.py",
    "rom": "specc/diagnostics/rom_codes.py",
    "analysis": "specc/diagnostics/analysis_codes.py",
}


def test_stage_tables_are_plain_data():
    """A table module imports nothing, so looking a code up never pulls a stage in (numpy,
    CUDD): ``specc check`` pays for the tables only."""
    assert set(TABLE_MODULES) == set(TABLES)
    for rel in TABLE_MODULES.values():
        tree = ast.parse((ROOT / rel).read_text(encoding="utf-8"))
        imports = [
            n
            for n in ast.walk(tree)
            if isinstance(n, (ast.Import, ast.ImportFrom))
            and getattr(n, "module", "") != "__future__"
        ]
        assert imports == [], rel


def test_looking_a_code_up_imports_no_stage():
    code = (
        "import sys; from specc.diagnostics.registry import lookup; lookup('R0101'); "
        "print(sorted(m for m in sys.modules if m.startswith(('specc', 'numpy', 'dd'))))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True
    ).stdout
    loaded = ast.literal_eval(out)
    assert loaded and all(m == "specc" or m.startswith("specc.diagnostics") for m in loaded), loaded
