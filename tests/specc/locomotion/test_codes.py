"""Every locomotion code (L01xx) raised in specc.locomotion has a long help (`specc explain`)."""

import re
from pathlib import Path

from specc.diagnostics.codes import lookup

SRC = Path(__file__).resolve().parents[3] / "specc" / "locomotion"


def test_every_locomotion_code_has_long_help():
    codes = set()
    for path in SRC.glob("*.py"):
        codes |= set(re.findall(r'"(L0[0-9]{3})"', path.read_text()))
    assert {"L0105", "L0106", "L0107"} <= codes
    assert {c for c in codes if lookup(c) is None} == set()
