"""Thin emitters for diagnostics: ``full``, ``concise``, ``json``, ``github`` and ``sarif``.

``render(diagnostics, fmt) -> str`` (the CLI's handler calls it). ``full`` follows ruff::

    specs/x.spec:3:18: E1201 undeclared name `dor`
      |
    3 | guarantee always dor;
      |                  ^^^ E1201
      |
      = help: did you mean `door`?

Source text comes from ``register_source`` (the front end registers every file it parses) or,
failing that, from the file itself. Output is deterministic: diagnostics keep the order given
(the front end emits them in file order), JSON keys are sorted.
"""

from __future__ import annotations

import json
from collections.abc import Iterable

from specc.diagnostics.diagnostic import Diagnostic, Severity

FORMATS = ("full", "concise", "json", "github", "sarif")
SARIF_SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"

_SOURCES: dict[str, list[str]] = {}


def register_source(path: str, text: str) -> None:
    _SOURCES[path] = text.splitlines()


def _lines(path: str) -> list[str] | None:
    if path in _SOURCES:
        return _SOURCES[path]
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
    except (OSError, UnicodeDecodeError):
        return None
    _SOURCES[path] = lines
    return lines


def _sev(d: Diagnostic) -> str:
    return "warning" if d.severity is Severity.WARNING else "error"


def _header(d: Diagnostic) -> str:
    where = f"{d.span}: " if d.span else ""
    return f"{where}{d.code} {d.message}"


def _help_of(d: Diagnostic) -> str:
    """The diagnostic's own help, else the first sentence of its code's long help (so a stage
    that raised a code without advice still tells the user something to act on)."""
    if d.help:
        return d.help
    from specc.diagnostics.registry import lookup

    info = lookup(d.code) if d.code else None
    if info is None:
        return ""
    text = " ".join(info.help.split())
    first = text.split(". ")[0].rstrip(".")
    return f"{first} (`specc explain {d.code}`)"


def _full_one(d: Diagnostic) -> str:
    out = [_header(d)]
    help_ = _help_of(d)
    sp = d.span
    lines = _lines(sp.path) if sp else None
    if sp and lines is not None and 1 <= sp.line <= len(lines):
        src = lines[sp.line - 1].expandtabs(1)
        last = sp.end_line if sp.end_line >= sp.line else sp.line
        gw = len(str(sp.line))
        pad = " " * gw
        start = max(sp.col, 1)
        if last == sp.line:
            end = max(sp.end_col, start + 1)
        else:
            end = len(src) + 1  # a multi-line span: mark to the end of its first line
        end = min(end, max(len(src) + 1, start + 1))
        carets = "^" * max(1, end - start)
        out.append(f"{pad} |")
        out.append(f"{sp.line} | {src}".rstrip())
        out.append(f"{pad} | {' ' * (start - 1)}{carets} {d.code}")
        out.append(f"{pad} |")
        if help_:
            out.append(f"{pad} = help: {help_}")
    elif help_:
        out.append(f"  = help: {help_}")
    return "\n".join(out)


def _summary(diags: list) -> str:
    n_err = sum(1 for d in diags if d.severity is Severity.ERROR)
    n_warn = len(diags) - n_err
    parts = []
    if n_err:
        parts.append(f"{n_err} error{'s' if n_err != 1 else ''}")
    if n_warn:
        parts.append(f"{n_warn} warning{'s' if n_warn != 1 else ''}")
    return "Found " + " and ".join(parts) + "."


def render_full(diags: list) -> str:
    if not diags:
        return ""
    return "\n\n".join(_full_one(d) for d in diags) + "\n\n" + _summary(diags) + "\n"


def render_concise(diags: list) -> str:
    if not diags:
        return ""
    return "".join(_header(d) + "\n" for d in diags) + _summary(diags) + "\n"


def _to_json(d: Diagnostic) -> dict:
    sp = d.span
    return {
        "code": d.code,
        "message": d.message,
        "severity": _sev(d),
        "help": d.help,
        "location": None
        if sp is None
        else {
            "path": sp.path,
            "line": sp.line,
            "column": sp.col,
            "end_line": sp.end_line,
            "end_column": sp.end_col,
        },
    }


def render_json(diags: list) -> str:
    return json.dumps([_to_json(d) for d in diags], indent=2, sort_keys=True) + "\n"


def _gh_escape(s: str, prop: bool = False) -> str:
    s = s.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")
    if prop:
        s = s.replace(":", "%3A").replace(",", "%2C")
    return s


def render_github(diags: list) -> str:
    """GitHub Actions workflow commands: ``::error file=F,line=L,col=C,...::message``."""
    out = []
    for d in diags:
        props = []
        sp = d.span
        if sp:
            props.append(f"file={_gh_escape(sp.path, True)}")
            props.append(f"line={sp.line}")
            props.append(f"col={sp.col}")
            if sp.end_line >= sp.line:
                props.append(f"endLine={sp.end_line}")
                if sp.end_line == sp.line and sp.end_col > sp.col:
                    props.append(f"endColumn={sp.end_col}")
        props.append(f"title={_gh_escape(d.code, True)}")
        msg = f"{d.code} {d.message}" + (f"\n\nhelp: {d.help}" if d.help else "")
        out.append(f"::{_sev(d)} {','.join(props)}::{_gh_escape(msg)}")
    return "".join(line + "\n" for line in out)


def render_sarif(diags: list) -> str:
    from specc import __version__
    from specc.diagnostics.registry import lookup

    rule_ids = sorted({d.code for d in diags})
    rules = []
    for code in rule_ids:
        info = lookup(code)
        rule = {"id": code}
        if info is not None:
            rule["shortDescription"] = {"text": info.title}
            rule["fullDescription"] = {"text": info.help}
            rule["help"] = {"text": info.help}
        rules.append(rule)
    index = {c: i for i, c in enumerate(rule_ids)}
    results = []
    for d in diags:
        r = {
            "ruleId": d.code,
            "ruleIndex": index[d.code],
            "level": _sev(d),
            "message": {"text": d.message + (f"\nhelp: {d.help}" if d.help else "")},
        }
        sp = d.span
        if sp:
            region = {"startLine": sp.line, "startColumn": sp.col}
            if sp.end_line >= sp.line:
                region["endLine"] = sp.end_line
                if sp.end_line > sp.line or sp.end_col > sp.col:
                    region["endColumn"] = sp.end_col
            r["locations"] = [
                {
                    "physicalLocation": {
                        "artifactLocation": {"uri": sp.path.replace("\\", "/")},
                        "region": region,
                    }
                }
            ]
        results.append(r)
    log = {
        "$schema": SARIF_SCHEMA,
        "version": "2.1.0",
        "runs": [
            {
                "tool": {
                    "driver": {
                        "name": "specc",
                        "version": __version__,
                        "rules": rules,
                    }
                },
                "columnKind": "unicodeCodePoints",
                "results": results,
            }
        ],
    }
    return json.dumps(log, indent=2, sort_keys=True) + "\n"


_RENDER = {
    "full": render_full,
    "concise": render_concise,
    "json": render_json,
    "github": render_github,
    "sarif": render_sarif,
}


def render(diagnostics: Iterable[Diagnostic], fmt: str = "full") -> str:
    diags = list(diagnostics)
    try:
        fn = _RENDER[fmt]
    except KeyError:
        raise ValueError(
            f"unknown output format {fmt!r}; use one of {', '.join(FORMATS)}"
        ) from None
    return fn(diags)
