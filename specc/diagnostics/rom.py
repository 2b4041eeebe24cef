"""The ROM library's errors as the compiler's diagnostics."""

from __future__ import annotations

from contextlib import contextmanager

from specc.diagnostics.diagnostic import Diagnostic, SpeccError
from specc.rom.errors import RomError


def rom_diagnostic(e: RomError) -> Diagnostic:
    return Diagnostic(code=e.code, message=e.message, span=e.span, help=e.help)


@contextmanager
def rom_errors_as_diagnostics():
    """Re-raise a ``RomError`` from the block as a ``SpeccError`` (exit status 2)."""
    try:
        yield
    except RomError as e:
        raise SpeccError(rom_diagnostic(e)) from None
