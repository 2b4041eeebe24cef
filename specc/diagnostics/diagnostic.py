"""The one diagnostic type shared by every stage."""

from __future__ import annotations

import enum
from dataclasses import dataclass

from specc.diagnostics.span import Span


class Severity(enum.Enum):
    ERROR = "error"
    WARNING = "warning"


@dataclass(frozen=True)
class Diagnostic:
    code: str  # stable, e.g. "E0101"; long help via `specc explain CODE`
    message: str
    span: Span | None = None
    help: str = ""
    severity: Severity = Severity.ERROR

    def short(self) -> str:
        where = f"{self.span}: " if self.span else ""
        return f"{where}{self.code} {self.message}"


class SpeccError(Exception):
    """Raised by any stage for bad input; carries diagnostics. The CLI prints them and exits with
    the status of the verb's contract (never a traceback)."""

    def __init__(self, diagnostics, exit_code: int = 2):
        if isinstance(diagnostics, Diagnostic):
            diagnostics = [diagnostics]
        self.diagnostics = list(diagnostics)
        self.exit_code = exit_code
        super().__init__("\n".join(d.short() for d in self.diagnostics))
