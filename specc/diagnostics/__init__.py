"""Diagnostics: one ``Diagnostic`` type with a stable code and a source span, and thin emitters.

Contract (DESIGN.md section 4, after ruff): ``path:line:col: CODE message``, the source line with a
gutter and carets under the span, then ``= help: ...``.
"""

from specc.diagnostics.diagnostic import Diagnostic, Severity, SpeccError
from specc.diagnostics.span import Span

__all__ = ["Span", "Diagnostic", "Severity", "SpeccError"]
