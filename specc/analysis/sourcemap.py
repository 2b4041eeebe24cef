"""Where each item of a spec's domain blocks is written: the source spans of map cells, legend
entries, block settings and task goals.

The domain model (``specc.domain.model``) keeps one span per block; reports about generated
clauses need finer ones (the character of a map cell in its grid row, an obstacle's ``moves``
setting, the goal name in ``visit A, B;``). ``SourceMap.load(path)`` parses the spec and its
imports again with the language's own parser and indexes those spans. Parsing is cheap next to
solving, and the map is only read, never changed.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field

from specc.diagnostics import Span


@dataclass
class BlockSpans:
    """Spans inside one domain block: its keyword, its settings by key, legend entries by
    symbol, and grid rows (text, span of the text inside the quotes)."""

    kind: str
    name: str
    head: Span
    settings: dict = field(default_factory=dict)  # key -> Span of the whole setting
    values: dict = field(default_factory=dict)  # key -> [(text of a name value, Span)]
    legend: dict = field(default_factory=dict)  # symbol -> Span of the legend entry
    rows: list = field(default_factory=list)  # [(text, Span)]

    def setting(self, key: str) -> Span:
        return self.settings.get(key, self.head)

    def cell(self, cell) -> Span | None:
        """The span of the character of ``cell`` = (row, col) in the grid."""
        r, c = cell
        if not 0 <= r < len(self.rows):
            return None
        text, sp = self.rows[r]
        if not 0 <= c < len(text):
            return None
        return Span(sp.path, sp.line, sp.col + c, sp.line, sp.col + c + 1)

    def cells(self, row: int, c0: int, c1: int) -> Span | None:
        """The span of columns c0..c1 (inclusive) of grid row ``row``."""
        a, b = self.cell((row, c0)), self.cell((row, c1))
        if a is None or b is None:
            return None
        return Span(a.path, a.line, a.col, b.line, b.end_col)


@dataclass
class SourceMap:
    """Spans of the domain blocks of one spec (and its imports), by block kind."""

    path: str
    map: BlockSpans | None = None
    regions: BlockSpans | None = None
    sensor: BlockSpans | None = None
    task: BlockSpans | None = None
    robot: BlockSpans | None = None
    obstacles: dict = field(default_factory=dict)  # name -> BlockSpans

    @classmethod
    def load(cls, path: str) -> SourceMap:
        from specc.lang import parse_text

        out = cls(path)
        seen: set = set()
        todo = [path]
        while todo:
            p = todo.pop()
            key = os.path.normpath(p)
            if key in seen:
                continue
            seen.add(key)
            try:
                with open(p, encoding="utf-8-sig") as f:
                    text = f.read()
            except (OSError, UnicodeDecodeError):
                continue
            src, _diags = parse_text(text, p)
            for it in src.items:
                kind = type(it).__name__
                if kind == "Import":
                    todo.append(os.path.join(os.path.dirname(p), it.path))
                elif kind == "Block":
                    out._add(src, it)
        return out

    def _add(self, src, b) -> None:
        kind = "robot" if b.kind == "locomotion" else b.kind
        bs = BlockSpans(kind, b.name or "", src.span(b.kind_sp))
        for s in b.settings:
            bs.settings.setdefault(s.key, src.span(s.sp))
            names = [(v.v, src.span(v.sp)) for g in s.groups for v in g if v.kind == "name"]
            bs.values.setdefault(s.key, []).extend(names)
        for entries in b.legends:
            for en in entries:
                bs.legend.setdefault(en.char, src.span(en.sp))
        if b.grids:
            bs.rows = [(text, src.span(sp)) for text, sp in b.grids[0].rows]
        if kind == "obstacle":
            self.obstacles.setdefault(bs.name, bs)
        elif getattr(self, kind, 1) is None:
            setattr(self, kind, bs)

    def obstacle(self, name: str) -> BlockSpans | None:
        if name in self.obstacles:
            return self.obstacles[name]
        # an obstacle block without a name is called obstacle<k> by the front end
        unnamed = [b for n, b in self.obstacles.items() if not n]
        if name.startswith("obstacle") and name[8:].isdigit() and unnamed:
            return unnamed[0]
        return None

    def goal(self, name: str) -> Span | None:
        """The goal's name in the task's ``visit`` setting."""
        if self.task is not None:
            for text, sp in self.task.values.get("visit", []):
                if text == name:
                    return sp
        return None
