"""Every diagnostic code raised anywhere in specc has a long help (`specc explain CODE`).

The oracle is the source itself: every string literal that looks like a code and is passed to
``Diagnostic(...)`` (or a stage's error helper) must be documented."""

import re
from pathlib import Path

from specc.diagnostics.codes import lookup

ROOT = Path(__file__).resolve().parents[3]
CODE = re.compile(r'"([EWR][0-9]{4})"')


def test_every_raised_code_has_long_help():
    found = {}
    for path in sorted((ROOT / "specc").rglob("*.py")):
        for m in CODE.finditer(path.read_text()):
            found.setdefault(m.group(1), path.relative_to(ROOT))
    assert len(found) > 100
    missing = {c: str(p) for c, p in found.items() if lookup(c) is None}
    assert missing == {}
