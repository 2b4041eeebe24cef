"""The project around the specs: ``[tool.specc]`` defaults, which files are specs, which specs
are artifacts.

Configuration is found as ruff finds its own: from the current directory upward, the first
``specc.toml`` (top-level keys) or ``pyproject.toml`` with a ``[tool.specc]`` table; paths in it
are relative to that file's folder. Keys (kebab-case, as ruff's)::

    [tool.specc]
    specs = ["specs"]              # what `specc check` and `specc ls` take when given no FILE
    artifacts = ["specs/patrol.spec", "specs/corridor.spec"]   # compiled into `output`
    output = "generated"           # `specc compile -o` default
    init = "slugs"                 # or "robotics"
    backend = "cudd"               # or "autoref"
    output-format = "full"         # diagnostics: full, concise, json, github, sarif
    jobs = 1                       # `specc compile -j` default

Files: a directory argument is searched recursively for ``*.spec``; a ``.spec`` found that way
which is not a specc spec (an RPM or PyInstaller spec: decided by content, ``is_specc_text``) is
skipped, while a file named on the command line is always read (unless ``--skip-foreign``, for
pre-commit hooks that pass every ``.spec``). ``-`` is standard input.

Artifacts: with ``artifacts`` declared, exactly those specs are compiled into ``output`` and
checked for staleness (a library such as ``specs/lib/grid.spec`` is never in the list, so it
never gets artifacts). Without it, the specs given, less the ones another given spec imports
(libraries are import-only by construction).
"""

from __future__ import annotations

import glob
import os
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

from specc.diagnostics import Diagnostic, SpeccError

STDIN = "-"
SPEC_SUFFIXES = (".spec", ".structuredslugs", ".structureslugs", ".slugsin", ".tlsf")
KEYS = ("specs", "artifacts", "output", "init", "backend", "output-format", "jobs")

# a specc file starts (after white space) with a comment in specc's syntax or with an item
_SPECC_START = re.compile(
    r"\s*(?://|/\*|(?:spec|const|define|env|sys|assume|guarantee|map|regions|obstacle|sensor"
    r"|task|robot|locomotion)\b|import\s*\"|\Z)"
)


def is_specc_text(text: str) -> bool:
    """True if ``text`` reads as a specc spec rather than an RPM spec (``Name:``, ``%global``,
    ``#`` comments) or a PyInstaller spec (Python): specc files begin with ``//``, ``/*`` or an
    item keyword (``import`` followed by a quoted path), or are empty."""
    return bool(_SPECC_START.match(text))


def is_specc_file(path: str) -> bool:
    if not str(path).endswith(".spec"):
        return True  # the SLUGS and TLSF formats have their own extensions
    try:
        with open(path, encoding="utf-8-sig", errors="replace") as f:
            return is_specc_text(f.read(4096))
    except OSError:
        return True  # let the reader say what is wrong with it


@dataclass
class Config:
    """``[tool.specc]`` of the nearest configuration file (empty when there is none)."""

    path: Path | None = None
    values: dict = field(default_factory=dict)

    @property
    def root(self) -> Path:
        return self.path.parent if self.path is not None else Path(".")

    def get(self, key: str, default=None):
        return self.values.get(key, default)

    def paths(self, key: str) -> list[str] | None:
        """The paths (globs expanded, relative to the current directory) of a list key."""
        items = self.values.get(key)
        if items is None:
            return None
        out: list[str] = []
        for item in items:
            pattern = str(self.root / item)
            hits = sorted(glob.glob(pattern, recursive=True)) if glob.has_magic(item) else [pattern]
            out += [_rel(h) for h in hits]
        return out


def _rel(p: str) -> str:
    try:
        return os.path.relpath(p)
    except ValueError:  # another drive (Windows)
        return p


def _load_toml(path: Path) -> dict:
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover - Python 3.10
        import tomli as tomllib
    try:
        with open(path, "rb") as f:
            return tomllib.load(f)
    except (OSError, ValueError) as e:
        raise SpeccError(
            Diagnostic("E0010", f"cannot read {path}: {e}", help="fix the TOML syntax"),
            exit_code=2,
        ) from None


def find_config(start: str | os.PathLike = ".") -> Config:
    """The nearest ``specc.toml`` or ``pyproject.toml`` with ``[tool.specc]`` at or above
    ``start``; keys are checked (unknown keys and bad types are errors, exit 2)."""
    d = Path(start).resolve()
    for folder in (d, *d.parents):
        own = folder / "specc.toml"
        if own.is_file():
            return _checked(own, _load_toml(own))
        py = folder / "pyproject.toml"
        if py.is_file():
            table = _load_toml(py).get("tool", {}).get("specc")
            if table is not None:
                return _checked(py, table)
    return Config()


_CHOICES = {
    "init": ("slugs", "robotics"),
    "backend": ("cudd", "autoref"),
    "output-format": ("full", "concise", "json", "github", "sarif"),
}


def _checked(path: Path, table) -> Config:
    def bad(msg: str):
        return SpeccError(
            Diagnostic(
                "E0011",
                f"{path}: [tool.specc] {msg}",
                help="see `specc --help` and the README's configuration section for the keys",
            ),
            exit_code=2,
        )

    if not isinstance(table, dict):
        raise bad("must be a table")
    for k, v in table.items():
        if k not in KEYS:
            raise bad(f"unknown key {k!r} (known: {', '.join(KEYS)})")
        if k in ("specs", "artifacts"):
            if not isinstance(v, list) or not all(isinstance(x, str) for x in v):
                raise bad(f"{k} must be a list of paths")
        elif k == "output" and not isinstance(v, str):
            raise bad("output must be a path")
        elif k == "jobs" and (not isinstance(v, int) or isinstance(v, bool) or v < 1):
            raise bad("jobs must be a positive integer")
        elif k in _CHOICES and v not in _CHOICES[k]:
            raise bad(f"{k} must be one of {', '.join(_CHOICES[k])}")
    return Config(path, dict(table))


def expand(args: list[str], *, skip_foreign: bool = False) -> list[str]:
    """Files named by ``args``: directories searched recursively for spec files (sorted;
    foreign ``.spec`` files skipped), ``-`` kept as is, files kept (foreign ones dropped with
    ``skip_foreign``). Duplicates keep their first place."""
    out: list[str] = []
    seen: set[str] = set()

    def add(p: str):
        key = os.path.normpath(p)
        if key not in seen:
            seen.add(key)
            out.append(p)

    for a in args:
        if a == STDIN:
            add(a)
        elif os.path.isdir(a):
            for root, dirs, files in os.walk(a):
                dirs[:] = sorted(d for d in dirs if not d.startswith("."))
                for f in sorted(files):
                    p = os.path.join(root, f)
                    if f.endswith(SPEC_SUFFIXES) and is_specc_file(p):
                        add(p)
        elif skip_foreign and not is_specc_file(a):
            continue
        else:
            add(a)
    return out


_IMPORT = re.compile(r'^\s*import\s*"([^"\n]*)"\s*;', re.M)


def imported_by(paths: list[str]) -> set[str]:
    """Normalized paths of the files that the ``.spec`` files in ``paths`` import (directly)."""
    out: set[str] = set()
    for p in paths:
        if p == STDIN or not p.endswith(".spec"):
            continue
        try:
            text = Path(p).read_text(encoding="utf-8-sig", errors="replace")
        except OSError:
            continue
        text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
        text = re.sub(r"//[^\n]*", "", text)
        for m in _IMPORT.finditer(text):
            out.add(os.path.normpath(os.path.join(os.path.dirname(p), m.group(1))))
    return out


def artifact_specs(files: list[str], config: Config) -> tuple[list[str], list[str]]:
    """(specs that are artifacts, specs that are not) among ``files``: with ``artifacts``
    declared, those listed; otherwise all but the ones another of ``files`` imports."""
    declared = config.paths("artifacts")
    if declared is not None:
        keep = {os.path.normpath(p) for p in declared}
        yes = [f for f in files if f == STDIN or os.path.normpath(f) in keep]
    else:
        libs = imported_by(files)
        yes = [f for f in files if os.path.normpath(f) not in libs]
    return yes, [f for f in files if f not in yes]
