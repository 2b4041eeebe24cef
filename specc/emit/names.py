"""Identifiers for artifacts: game names become C identifiers and file names."""

from __future__ import annotations

import re

from specc.diagnostics import Diagnostic, SpeccError

_C_KEYWORDS = frozenset(
    "auto break case char const continue default do double else enum extern float for goto if "
    "inline int long register restrict return short signed sizeof static struct switch typedef "
    "union unsigned void volatile while _Bool _Complex _Imaginary".split()
)


def c_name(game_name: str) -> str:
    """The lower-case C identifier of a game: ``specc_<c_name>_step`` etc. and ``<c_name>.c``.

    Non-alphanumeric characters become ``_``; a leading digit gets a ``g`` prefix. Deterministic,
    so artifact names are a pure function of the game name."""
    s = re.sub(r"[^0-9A-Za-z_]", "_", game_name).lower()
    if not s:
        s = "game"
    if s[0].isdigit():
        s = "g" + s
    if s in _C_KEYWORDS:
        s = s + "_"
    return s


def check_unique(game_names) -> dict[str, str]:
    """Map each game name to its C name; two games with the same C name are an error."""
    seen: dict[str, str] = {}
    out: dict[str, str] = {}
    for g in game_names:
        c = c_name(g)
        if c in seen and seen[c] != g:
            raise SpeccError(
                Diagnostic(
                    "E0701",
                    f"games {seen[c]!r} and {g!r} map to the same artifact name {c!r}",
                    help="rename one of the games; artifact names keep only letters, digits and _",
                )
            )
        seen[c] = g
        out[g] = c
    return out
