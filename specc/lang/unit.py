"""One root ``.spec`` file (and its imports) through the language's passes, in order:
``load`` (files, declarations, domain blocks), then, once the domain stages have added their
variables (``add_variables``), ``clauses`` (the GR(1) sections) and ``user_game``.

The language never calls a domain stage: ``specc.pipeline`` runs them between the passes.
"""

from __future__ import annotations

import os
from pathlib import Path

from specc.diagnostics import Diagnostic, Severity, Span
from specc.ir.game import SECTIONS, Game
from specc.ir.types import Variable
from specc.lang import ast as A
from specc.lang import declarations
from specc.lang.checker import Checker
from specc.lang.clauses import check_clauses
from specc.lang.domain import build_domain
from specc.lang.files import load_files


class Unit:
    """The checks of one root file. ``domain`` is its ``DomainSpec`` (None without domain
    blocks); ``diagnostics()`` everything found so far, deduplicated, in order."""

    def __init__(self, path: str):
        self.path = str(path)
        ck = self.ck = Checker()
        ck.root_dir = os.path.dirname(self.path) or "."
        files = load_files(self.path, ck)
        self.loaded = bool(files)
        self.domain = None
        self._clauses: list = []
        self.sections: dict | None = None
        if not files:
            return
        ck.files = files
        if not ck.has_errors() and not any(not isinstance(it, A.SpecDecl) for it, _f in ck.seq):
            # an empty file would pass check, solve as REALIZABLE and compile to C that does
            # nothing: almost always the wrong file
            ck.diags.append(
                Diagnostic(
                    "E1601",
                    "the spec declares nothing: no variables, clauses or domain blocks",
                    self._start(),
                    help="check that this is the file you meant; a spec needs variables and "
                    "clauses, or a map",
                )
            )
        self._clauses, blocks = declarations.declare_items(ck)
        if blocks:
            self.domain = build_domain(ck, blocks)

    def _start(self) -> Span:
        return Span(self.path, 1, 1, 1, 2)

    @property
    def name(self) -> str:
        """The spec's name: ``spec NAME;`` or the file stem."""
        return self.ck.spec_name or Path(self.path).stem

    @property
    def expect(self) -> str:
        """The verdict the root file expects: ``realizable`` unless ``expect unrealizable;``."""
        return self.ck.expect

    def has_errors(self) -> bool:
        return self.ck.has_errors()

    def add_diagnostics(self, diags) -> None:
        self.ck.diags.extend(diags)

    def add_variables(self, variables, stage: str = "navigation", cells=None) -> None:
        """A domain stage's variables, in scope for the user's clauses (``cells``: which
        values are which map cells, for cell literals)."""
        declarations.add_variables(self.ck, variables, stage, cells)

    def silence(self, names) -> None:
        """Names that exist but could not be given a type (a stage did not run because of
        earlier errors): their uses are not reported as undeclared."""
        self.ck.broken.update(names)

    def clauses(self) -> dict:
        """Check the clauses (after the domain stages' variables are in scope):
        ``{section: [Clause, ...]}``."""
        self.sections = check_clauses(self.ck, self._clauses)
        ck = self.ck
        has_map = self.domain is not None and self.domain.map is not None
        if (
            not ck.has_errors()
            and not has_map
            and ck.vars
            and not any(self.sections[s] for s in ("sys_init", "sys_safety", "sys_liveness"))
        ):
            ck.diags.append(
                Diagnostic(
                    "W1602",
                    "the spec has no guarantees: the system may do anything, so it is "
                    "trivially realizable",
                    self._start(),
                    help="add what the system must do: `guarantee always ...;` or "
                    "`guarantee always eventually ...;`",
                    severity=Severity.WARNING,
                )
            )
        return self.sections

    def user_variables(self) -> tuple[Variable, ...]:
        """The variables the files declare (not the domain stages'), in declaration order."""
        return tuple(
            Variable(v.name, v.type, v.owner, Span(v.file.path, *v.sp))
            for v in self.ck.vars.values()
            if not v.nav
        )

    def user_game(self, name: str | None = None) -> Game:
        """The plain GR(1) game of the user's own declarations and clauses."""
        sections = self.sections if self.sections is not None else self.clauses()
        return Game(
            name or self.name,
            self.user_variables(),
            **{s: tuple(sections[s]) for s in SECTIONS},
            meta={"source": Path(self.path).name, "expect": self.expect},
        )

    def diagnostics(self) -> list:
        seen = set()
        out = []
        for d in self.ck.diags:
            key = (d.code, d.message, d.span)
            if key not in seen:
                seen.add(key)
                out.append(d)
        return out

    def errors(self) -> list:
        return [d for d in self.diagnostics() if d.severity is Severity.ERROR]
