"""The import graph of specc, runtime and bench, read from the source (ast over every module,
relative imports resolved, imports inside functions included): no cycle among modules, no
import by string, the runtime imports only ``specc.rom`` from the compiler, the compiler never
imports the runtime, and package faces (``__init__.py``) only re-export."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("specc", "runtime", "bench")
FACE_STATEMENTS = 40  # a face: a docstring, imports, __all__ and a few constants


def _modules() -> dict[str, Path]:
    out = {}
    for pkg in PACKAGES:
        for p in sorted((ROOT / pkg).rglob("*.py")):
            parts = list(p.relative_to(ROOT).with_suffix("").parts)
            if parts[-1] == "__init__":
                parts.pop()
            out[".".join(parts)] = p
    return out


MODULES = _modules()


def _is_package(name: str) -> bool:
    return MODULES[name].name == "__init__.py"


def _resolve(module: str, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = module.split(".")
    if not _is_package(module):
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _target(name: str) -> str | None:
    """The project module ``name`` is, or the innermost project module it is in."""
    while name:
        if name in MODULES:
            return name
        name = name.rpartition(".")[0]
    return None


def _imports(module: str, tree: ast.AST) -> list[tuple[str, int]]:
    """(imported project module, line) for every import statement of the module."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                t = _target(a.name)
                if t:
                    out.append((t, node.lineno))
        elif isinstance(node, ast.ImportFrom):
            base = _resolve(module, node)
            for a in node.names:
                # `from pkg import sub` imports the module pkg.sub when there is one
                t = _target(f"{base}.{a.name}") if f"{base}.{a.name}" in MODULES else None
                t = t or _target(base)
                if t:
                    out.append((t, node.lineno))
    return out


def _string_imports(tree: ast.AST) -> list[int]:
    """Lines that import a module named by a string: importlib.import_module, __import__."""
    out = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        f = node.func
        name = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else ""
        if name in ("import_module", "__import__", "find_spec", "spec_from_file_location"):
            out.append(node.lineno)
    return out


TREES = {m: ast.parse(p.read_text(encoding="utf-8"), str(p)) for m, p in MODULES.items()}
GRAPH = {m: _imports(m, t) for m, t in TREES.items()}


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module, or a self-import (Tarjan,
    iterative)."""
    index, low, on, stack, out = {}, {}, set(), [], []
    counter = 0
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            for w in it:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                    break
                if w in on:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on.discard(w)
                        comp.append(w)
                        if w == v:
                            break
                    if len(comp) > 1 or v in graph[v]:
                        out.append(sorted(comp))
    return out


def test_the_graph_is_read():
    """The walk sees the arrows it must see (so that an empty graph cannot pass)."""
    assert {"specc.pipeline", "specc.lang.unit", "runtime.psp.planner"} <= set(MODULES)
    targets = {t for t, _ in GRAPH["specc.pipeline"]}
    assert {"specc.lang", "specc.domain.navigation", "specc.locomotion"} <= targets
    assert "specc.rom" in {t for t, _ in GRAPH["runtime.psp.decision"]}


def test_relative_imports_resolve_against_the_package():
    def edges(module, source):
        return sorted({t for t, _ in _imports(module, ast.parse(source))})

    # in a module: its package; in a face: the package itself; `from . import m`: the module m
    assert edges("specc.lang.unit", "from .checker import Checker") == ["specc.lang.checker"]
    assert edges("specc.lang", "from .unit import Unit") == ["specc.lang.unit"]
    assert edges("specc.lang.unit", "from . import ast") == ["specc.lang.ast"]
    assert edges("specc.lang.unit", "from ..ir import Game") == ["specc.ir"]
    assert edges("specc.lang.unit", "def f():\n    from specc.rom import G") == ["specc.rom"]


def test_no_import_cycle():
    graph = {m: {t for t, _ in edges} for m, edges in GRAPH.items()}
    assert _cycles(graph) == []


def _stage(module: str) -> str:
    """The package a module belongs to (``specc.lang`` for ``specc.lang.unit``), or the module
    itself when it is not in a sub-package (``specc.pipeline``, ``bench.harness``: ``bench``)."""
    parts = module.split(".")
    if parts[0] == "bench":
        return "bench"
    if len(parts) > 1 and _is_package(".".join(parts[:2])):
        return ".".join(parts[:2])
    return module


def test_no_import_cycle_among_packages():
    """The stages' arrows point one way (ARCHITECTURE.md draws them): with every module
    collapsed into its package the graph is still acyclic, e.g. ``specc.diagnostics`` never
    imports a stage that imports it."""
    graph: dict[str, set[str]] = {}
    for m, edges in GRAPH.items():
        graph.setdefault(_stage(m), set()).update(
            _stage(t) for t, _ in edges if _stage(t) != _stage(m)
        )
    for targets in list(graph.values()):
        for t in targets:
            graph.setdefault(t, set())
    assert _cycles(graph) == []
    assert {"specc.lang", "specc.diagnostics", "specc.synth"} <= set(graph)


def test_the_cycle_finder_finds_cycles():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"a"}}) == [["a"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_by_string():
    found = {m: lines for m, t in TREES.items() if (lines := _string_imports(t))}
    assert found == {}


def _reachable(module: str) -> set[str]:
    seen: set[str] = set()
    todo = [module]
    while todo:
        for t, _ in GRAPH.get(todo.pop(), ()):
            if t not in seen:
                seen.add(t)
                todo.append(t)
    return seen


def test_the_compiler_never_imports_the_runtime():
    """Not directly, nor through another module (``specc bench`` runs bench/, which must not
    reach the runtime either)."""
    bad = {
        m: sorted(t for t in _reachable(m) if t.startswith("runtime"))
        for m in GRAPH
        if m.startswith("specc")
    }
    assert {m: ts for m, ts in bad.items() if ts} == {}


def _runtime_compiler_imports() -> dict[str, list[str]]:
    out = {}
    for m, edges in GRAPH.items():
        if not m.startswith("runtime"):
            continue
        bad = sorted({t for t, _ in edges if t.startswith("specc") and t != "specc.rom"})
        bad = [t for t in bad if not t.startswith("specc.rom.")]
        if bad:
            out[m] = bad
    return out


def test_runtime_imports_only_the_rom_library():
    assert _runtime_compiler_imports() == {}


def test_the_rom_library_imports_nothing_else_from_specc():
    bad = {
        m: sorted({t for t, _ in edges if not t.startswith("specc.rom")})
        for m, edges in GRAPH.items()
        if m == "specc.rom" or m.startswith("specc.rom.")
    }
    assert {m: ts for m, ts in bad.items() if ts} == {}


FACE_OWNED_ELSEWHERE: set = set()


def _face_problems(module: str) -> list[str]:
    tree = TREES[module]
    problems = [
        f"line {n.lineno}: {type(n).__name__} {getattr(n, 'name', '')}".strip()
        for n in tree.body
        if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef))
        or isinstance(n, (ast.If, ast.For, ast.While, ast.Try, ast.With))
    ]
    if len(tree.body) > FACE_STATEMENTS:
        problems.append(f"{len(tree.body)} statements")
    return problems


@pytest.mark.parametrize("face", sorted(m for m in MODULES if _is_package(m)))
def test_package_faces_only_re_export(face):
    problems = _face_problems(face)
    if face in FACE_OWNED_ELSEWHERE and problems:
        pytest.xfail(f"{face} belongs to another branch: {problems}")
    assert problems == []
