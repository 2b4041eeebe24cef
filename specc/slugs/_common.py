"""Shared helpers of the SLUGS readers and writers: diagnostics, section names, file reading.

Diagnostic codes of this stage (``specc explain CODE`` shows the long help):

- E0101 syntax error in a formula (premature end, stray tokens, unexpected token)
- E0102 unknown variable
- E0103 a variable that this section may not mention (e.g. a primed output in ENV_TRANS)
- E0104 unknown or unsupported section header
- E0105 a line outside of any section
- E0106 bad variable declaration (invalid or duplicate name, bad integer range)
- E0107 bad memory buffer (``$ N`` / ``? i``) in SLUGS' internal format
- E0108 the file cannot be read (missing, not UTF-8)
- E0109 type error (a number where a truth value is needed, or vice versa)
- E0110 a temporal operator that GR(1) sections cannot hold (F, G, U, W, nested next)
- E0120 the game cannot be written in the requested SLUGS format
- E0121 a strategy that does not fit the game it is written for
"""

from __future__ import annotations

from pathlib import Path

from specc.diagnostics import Diagnostic, Span, SpeccError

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

CODES_HELP = {
    "E0101": "A formula line could not be parsed. In .slugsin files formulas are in prefix "
    "(Polish) notation: `& a b`, `| a b`, `^ a b`, `! a`, `1`, `0`, buffers `$ N f1 .. fN` "
    "and references `? i`; every line holds exactly one formula.",
    "E0102": "A formula mentions a name that no [INPUT] or [OUTPUT] line declares.",
    "E0103": "ENV_INIT may mention current inputs only; SYS_INIT current inputs and outputs; "
    "ENV_TRANS anything but next outputs; SYS_TRANS and liveness sections anything.",
    "E0104": "Only [INPUT] [OUTPUT] [ENV_INIT] [SYS_INIT] [ENV_TRANS] [SYS_TRANS] [ENV_LIVENESS] "
    "[SYS_LIVENESS] are supported; other SLUGS sections belong to options specc does not "
    "offer.",
    "E0105": "Every declaration and formula must follow a section header such as [INPUT].",
    "E0106": "Declare a Boolean as `name`, an integer as `name:lo...hi` (lo <= hi, negative "
    "bounds allowed in .structuredslugs); names must be unique and contain no `'`.",
    "E0107": "`$ N f1 .. fN` stores N formulas and stands for the last one; inside it, `? i` "
    "(0 <= i < the number stored so far) recalls formula i of the innermost buffer.",
    "E0108": "The file must exist and be UTF-8 text.",
    "E0109": "Comparisons (=, !=, <, <=, >, >=) take integer expressions (integer variables, "
    "numerals, + - *); Boolean operators take Booleans or comparisons.",
    "E0110": "GR(1) sections hold state or transition formulas: use primes (x') or next(...) "
    "once; F, G, U and W are not allowed.",
    "E0120": "The game uses a construct that the target SLUGS format cannot represent.",
    "E0121": "The strategy's variables must be the game's inputs and outputs.",
}


def span(path: str, line: int, col: int, end_col: int | None = None) -> Span:
    return Span(path, line, col, line, end_col if end_col is not None else col + 1)


def error(code: str, message: str, sp: Span | None = None, help: str = "") -> SpeccError:
    return SpeccError(Diagnostic(code, message, sp, help or CODES_HELP.get(code, "")), exit_code=2)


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
