"""Diagnostics: one ``Diagnostic`` type with a stable code and a source span, and thin emitters.

Format (after ruff's): ``path:line:col: CODE message``, the source line with a gutter and
carets under the span, then ``= help: ...``. The codes: ``specc.diagnostics.registry``.
"""

from specc.diagnostics.diagnostic import Diagnostic, Severity, SpeccError
from specc.diagnostics.span import Span

__all__ = ["Span", "Diagnostic", "Severity", "SpeccError"]
