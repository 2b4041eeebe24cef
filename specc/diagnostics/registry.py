"""The one registry of diagnostic codes: every code specc reports, with a title and a long help
(``specc explain CODE``, the help line of a diagnostic raised without its own, SARIF's rules).

The codes are kept as plain tables (code -> (title, long help)), one module per stage, in this
package, each importing nothing: the stages import ``specc.diagnostics`` for the ``Diagnostic``
type, so a table beside a stage would make the registry import the stage back. The ROM library
(``specc.rom``), which the runtime uses too, imports nothing else from specc and raises its own
``RomError``; its codes' long help is ``rom_codes`` here.

Numbering (a code never changes meaning; retired codes stay reserved):

- ``E00xx`` reading input files and the project configuration (``codes``, ``stage_codes``)
- ``E01xx`` the SLUGS and TLSF readers and writers (``slugs_codes``, ``stage_codes``)
- ``E04xx`` bit-blasting, ``E06xx`` export and pictures, ``E07xx`` artifacts, ``E08xx`` diff, verification
  and the navigation stage, ``E09xx`` synthesis and benchmarks (``stage_codes``)
- ``E1xxx``/``W1xxx`` the .spec language and its warnings (``codes``); ``E16xx``/``W16xx``
  what a spec means: cores, vacuity, well-separation (``analysis_codes``)
- ``L01xx`` the locomotion stage (``locomotion_codes``)
- ``R01xx`` the reduced-order model (``rom_codes``)

The runtime's codes (``RT`` and four digits, ``runtime/errors.py``) are its own.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass

from specc.diagnostics.analysis_codes import CODES as ANALYSIS
from specc.diagnostics.codes import CODES as LANGUAGE
from specc.diagnostics.locomotion_codes import CODES as LOCOMOTION
from specc.diagnostics.rom_codes import CODES as ROM
from specc.diagnostics.slugs_codes import CODES as SLUGS
from specc.diagnostics.stage_codes import CODES as STAGES

CODE = re.compile(r"[EWLR][0-9]{4}")


@dataclass(frozen=True)
class CodeInfo:
    code: str
    title: str
    help: str  # the long help, as ``specc explain`` prints it
    table: str  # the stage table it is registered by


def build(tables: Mapping[str, Mapping[str, tuple[str, str]]]) -> dict[str, CodeInfo]:
    """The registry of ``tables`` (stage -> its table), sorted by code. A code in two tables, a
    code not of the form ``CODE``, or an empty title or help is a bug: ValueError."""
    out: dict[str, CodeInfo] = {}
    for table, codes in tables.items():
        for code, (title, text) in codes.items():
            if not CODE.fullmatch(code):
                raise ValueError(f"{table}: {code!r} is not a diagnostic code (E/W/L/R + 4 digits)")
            if code in out:
                raise ValueError(f"{code} is registered by {out[code].table} and by {table}")
            if not title.strip() or not text.strip():
                raise ValueError(f"{table}: {code} needs a title and a long help")
            out[code] = CodeInfo(code, title, text, table)
    return dict(sorted(out.items()))


TABLES = {
    "language": LANGUAGE,
    "slugs": SLUGS,
    "stages": STAGES,
    "locomotion": LOCOMOTION,
    "rom": ROM,
    "analysis": ANALYSIS,
}
REGISTRY: dict[str, CodeInfo] = build(TABLES)


def lookup(code: str) -> CodeInfo | None:
    """The registered code (case and surrounding spaces ignored), or None."""
    return REGISTRY.get(code.strip().upper())
