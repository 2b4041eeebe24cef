"""Shared helpers of the SLUGS readers and writers: diagnostics, section names, file reading.

The stage's diagnostic codes (E01xx) and their help: ``specc.diagnostics.slugs_codes``.
"""

from __future__ import annotations

from pathlib import Path

from specc.diagnostics import Diagnostic, Span, SpeccError
from specc.diagnostics.slugs_codes import CODES

# SLUGS section header -> IR section (None: variable declarations)
SECTION_OF_HEADER = {
    "[INPUT]": "input",
    "[OUTPUT]": "output",
    "[ENV_INIT]": "env_init",
    "[SYS_INIT]": "sys_init",
    "[ENV_TRANS]": "env_safety",
    "[SYS_TRANS]": "sys_safety",
    "[ENV_LIVENESS]": "env_liveness",
    "[SYS_LIVENESS]": "sys_liveness",
}
HEADER_OF_SECTION = {v: k for k, v in SECTION_OF_HEADER.items()}

# Headers SLUGS knows but specc does not support, with the reason.
UNSUPPORTED_HEADERS = {
    "[OUTPUT_S]": "slow outputs belong to SLUGS' --IROSfastslow semantics",
    "[OUTPUT_F]": "fast outputs belong to SLUGS' --IROSfastslow semantics",
    "[OUTPUT_A]": "interleaved output groups belong to SLUGS' --interleave semantics",
    "[OUTPUT_B]": "interleaved output groups belong to SLUGS' --interleave semantics",
    "[OBSERVABLE_INPUT]": "partial observation belongs to SLUGS' incomplete-information synthesis",
    "[UNOBSERVABLE_INPUT]": "partial observation belongs to SLUGS' incomplete-information synthesis",
    "[CONTROLLABLE_INPUT]": "controllable inputs belong to SLUGS' incomplete-information synthesis",
}


def span(path: str, line: int, col: int, end_col: int | None = None) -> Span:
    return Span(path, line, col, line, end_col if end_col is not None else col + 1)


def error(code: str, message: str, sp: Span | None = None, help: str = "") -> SpeccError:
    return SpeccError(
        Diagnostic(code, message, sp, help or CODES.get(code, ("", ""))[1]), exit_code=2
    )


def read_text(path) -> str:
    p = Path(path)
    try:
        data = p.read_bytes()
    except (OSError, ValueError) as e:
        raise error(
            "E0108",
            f"cannot read {path}: {e.strerror or e}",
            None,
            "check the path and the file's permissions",
        ) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data[: e.start].count(b"\n") + 1
        col = e.start - (data.rfind(b"\n", 0, e.start) + 1) + 1
        raise error(
            "E0108",
            f"{path} is not UTF-8 text (byte 0x{data[e.start]:02x})",
            span(str(path), line, col),
        ) from None
