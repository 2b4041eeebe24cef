"""Loading a root ``.spec`` file and its imports: each file read once (UTF-8, a leading BOM
dropped) and parsed, import cycles and missing files diagnosed, the items inlined in order
(``Checker.seq``: an import's items at the import)."""

from __future__ import annotations

import os

from specc.diagnostics import Diagnostic
from specc.diagnostics.emit import register_source
from specc.lang import ast as A
from specc.lang.checker import Checker
from specc.lang.parser import parse_text


def _read(path: str) -> str | None:
    try:
        with open(path, encoding="utf-8-sig") as f:  # a leading BOM is not part of the text
            return f.read()
    except (OSError, UnicodeDecodeError):
        return None


def load_files(root: str, ck: Checker) -> list:
    """Parse ``root`` and its imports (each once); files in dependency order (imports first)."""
    order: list[A.SourceFile] = []
    done: dict[str, A.SourceFile] = {}
    text = _read(root)
    if text is None:
        ck.diags.append(
            Diagnostic(
                "E0001",
                f"cannot read {root}: "
                + (
                    "no such file" if not os.path.exists(root) else "not a readable UTF-8 text file"
                ),
                help="check the path; specc reads .spec, .structuredslugs and .slugsin files",
            )
        )
        return order

    seq: list = []  # (item, file) in inlined order: an import's items at the import

    def visit(path: str, text: str, chain: list[str]):
        register_source(path, text)  # for the diagnostics' source excerpts
        src, diags = parse_text(text, path)
        ck.diags.extend(diags)
        done[os.path.normpath(path)] = src
        for it in src.items:
            if not isinstance(it, A.Import):
                seq.append((it, src))
                continue
            target = os.path.normpath(os.path.join(os.path.dirname(path), it.path))
            if target in chain:
                cyc = " -> ".join(chain[chain.index(target) :] + [target])
                ck.err(
                    "E1208",
                    f"import cycle: {cyc}",
                    it.path_sp,
                    file=src,
                    help="a file may not import itself, directly or through other files; "
                    "move the shared items into a library both import",
                )
                continue
            if target in done:
                continue
            t2 = _read(target)
            if t2 is None:
                ck.err(
                    "E1207",
                    f'cannot import "{it.path}": {target} '
                    + ("does not exist" if not os.path.exists(target) else "is not readable"),
                    it.path_sp,
                    file=src,
                    help="import paths are relative to the importing file",
                )
                continue
            if len(chain) > 200:
                continue
            visit(target, t2, chain + [target])
        order.append(src)

    visit(root, text, [os.path.normpath(root)])
    ck.root = order[-1] if order else None
    ck.seq = seq
    return order
