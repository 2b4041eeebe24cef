"""The ROM library's error: an infeasible or ill-posed reduced-order model.

``specc.rom`` imports nothing else from specc (the runtime uses it too), so it has its own
exception; the compiler turns it into a diagnostic (``specc.diagnostics.rom``)."""

from __future__ import annotations


class RomError(ValueError):
    """``code`` (``R01xx``; ``specc explain CODE`` has its long help), a message naming the
    theorem and the numbers, a help line, and ``span``: where the model came from, opaque to
    the library (the compiler passes the robot block's source span)."""

    def __init__(self, code: str, message: str, help: str = "", span=None):
        super().__init__(f"{code} {message}")
        self.code = code
        self.message = message
        self.help = help
        self.span = span
