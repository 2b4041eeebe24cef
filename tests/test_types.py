"""The stage interfaces type-check: mypy over the modules ``[tool.mypy]`` in pyproject.toml
names (the IR, the pipeline, the engine's options and results, the BDD protocol, the artifacts,
the ROM library, the runtime's strategy loader, the diagnostics)."""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_the_interfaces_type_check():
    r = subprocess.run([sys.executable, "-m", "mypy"], cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    checked = re.search(r"no issues found in (\d+) source files", r.stdout)
    assert checked and int(checked.group(1)) >= 40, r.stdout  # the configured modules, all read
