"""The runtime's own error type and codes.

The runtime reads artifacts and robot models that users bring, so bad input is expected and
must end in a clear message and a non-zero exit, never a traceback. The compiler's
diagnostics (``specc.diagnostics``) are not imported here: the runtime depends on the compiler
only through the artifacts and the ROM library ``specc.rom``.

Codes are ``RT`` plus four digits (``R`` alone is the ROM library's), grouped by what was
wrong:

- ``RT01xx`` robot models (MJCF, joint maps, per-robot parameter files)
- ``RT02xx`` compiled artifacts (missing, malformed, from another spec)
- ``RT03xx`` scenario and loop inputs (maps, obstacle scripts, options)
- ``RT09xx`` internal failures of the runtime itself

Each code is registered once in ``CODES`` with a one-line title; ``tests/runtime`` checks that
every code raised in the runtime's sources is registered.
"""

from __future__ import annotations

import sys
from collections.abc import Callable

CODES: dict[str, str] = {
    "RT0101": "the robot model cannot be loaded",
    "RT0102": "the joint map does not fit the robot model",
    "RT0103": "the robot model lacks an element the runtime needs",
    "RT0104": "the robot model has an element the controller cannot represent",
    "RT0105": "a per-robot parameter is invalid",
    "RT0106": "no standing pose satisfies the robot's closed chains and parameters",
    "RT0107": "a footstep given to the online walker is invalid",
    "RT0150": "a robot-model element the runtime does not use (warning)",
    "RT0201": "the artifact folder cannot be read",
    "RT0202": "a strategy the world lists is missing",
    "RT0203": "the artifacts come from different specs",
    "RT0204": "world.json is malformed or of another format version",
    "RT0205": "a strategy does not fit the world (map or robot mismatch)",
    "RT0206": "a strategy cannot be loaded",
    "RT0301": "unknown scenario",
    "RT0302": "bad loop option",
    "RT0303": "the obstacle script cannot be read",
    "RT0304": "the obstacle script breaks the spec's assumptions",
    "RT0305": "the world has no robot start",
    "RT0306": "the physics backend is not available",
    "RT0901": "internal runtime error",
}


class RuntimeFault(Exception):
    """Bad input to the runtime: a code from ``CODES``, a message naming the element at fault,
    and a hint saying what to do."""

    def __init__(self, code: str, message: str, hint: str = ""):
        if code not in CODES:
            raise ValueError(f"unregistered runtime code {code!r}")
        self.code = code
        self.message = message
        self.hint = hint
        super().__init__(f"{code} {message}")

    def render(self) -> str:
        text = f"error[{self.code}]: {self.message}"
        if self.hint:
            text += f"\n  = help: {self.hint}"
        return text


def run_cli(main: Callable[[], int]) -> int:
    """Run a runtime command line: a ``RuntimeFault`` is printed on stderr with exit 2."""
    try:
        return main()
    except RuntimeFault as e:
        print(e.render(), file=sys.stderr)
        return 2
