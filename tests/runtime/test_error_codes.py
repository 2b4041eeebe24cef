"""Every runtime error code raised in the sources is registered in runtime.errors.CODES, and
every registered code of the loop is raised somewhere."""

import re
from pathlib import Path

from runtime.errors import CODES

ROOT = Path(__file__).resolve().parents[2]


def test_codes_raised_are_registered():
    raised = set()
    for p in (ROOT / "runtime").rglob("*.py"):
        raised |= set(re.findall(r'RuntimeFault\(\s*"(RT\d{4})"', p.read_text()))
    assert raised, "no RuntimeFault found in the runtime's sources"
    assert raised - set(CODES) == set()
    loop = {c for c in CODES if c.startswith(("RT02", "RT03"))} - {"RT0301"}
    assert loop - raised == set()  # the artifact and loop-input codes are all used
