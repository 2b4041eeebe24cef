"""Everything ``specc why`` (and ``specc show``) learns about one game, in one place.

``analyse(game, path, options)`` solves the game and then: when it is unrealizable, finds a
minimal core, explains it on the map and follows the counterstrategy for a counterplay; when it
is realizable, checks well-separation and vacuity. ``diagnostics()`` and ``to_json()`` give the
results in the CLI's formats.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field

from specc.diagnostics import Diagnostic, Severity, Span


@dataclass
class MapContext:
    """The domain of a navigation game: its blocks, layout and source spans."""

    domain: object
    lay: object
    smap: object

    @classmethod
    def of(cls, game, path):
        from specc.analysis.sourcemap import SourceMap

        if path is None or game.meta.get("generator") != "specc.domain.navigation":
            return None
        from specc.domain.navigation import layout
        from specc.pipeline import parse_domain

        domain = parse_domain(path)
        return cls(domain, layout(domain), SourceMap.load(path))


@dataclass
class Analysis:
    game: object
    path: str | None
    result: object  # SynthResult
    ctx: MapContext | None
    core: object = None
    explanation: object = None  # specc.analysis.explain.Explanation of a map's core
    counterplay: object = None
    separation: object = None
    vacuity: list = field(default_factory=list)
    seconds: dict = field(default_factory=dict)

    @property
    def realizable(self) -> bool:
        return self.result.realizable

    # ---- output -----------------------------------------------------------------------------
    def file_span(self) -> Span | None:
        return Span(self.path, 1, 1, 1, 2) if self.path else None

    def diagnostics(self) -> list[Diagnostic]:
        from specc.analysis import vacuity
        from specc.analysis.report import core_diagnostics

        out = []
        smap = self.ctx.smap if self.ctx else None
        domain = self.ctx.domain if self.ctx else None
        if self.core is not None:
            out += core_diagnostics(self.core, smap, domain, self.explanation)
        if self.separation is not None and not self.separation.separated:
            out.append(self._separation_diagnostic())
        out += vacuity.diagnostics(self.game, self.vacuity, self.file_span())
        return out

    def _separation_diagnostic(self) -> Diagnostic:
        from specc.analysis.provenance import origins, span

        sep = self.separation
        game = self.game
        sp = self.file_span()
        what = "leave the environment without a legal move (its safety assumptions break)"
        if sep.assumption is not None:
            cid = ("env_liveness", sep.assumption)
            c = game.env_liveness[sep.assumption]
            o = origins(game)[cid]
            sp = (
                span(
                    o, c, self.ctx.smap if self.ctx else None, self.ctx.domain if self.ctx else None
                )
                or sp
            )
            asm = f"its assumption '{c.label}'" if c.label else "its liveness assumption"
            what = f"keep the environment from ever again meeting {asm}"
        where = "from an initial state" if sep.from_initial else "from a reachable state"
        return Diagnostic(
            "W1620",
            f"not well-separated: {where} the system can {what}",
            sp,
            help="a strategy may win by blocking the environment instead of meeting its goals (the "
            "play below shows how); `--non-blocking` (synth, compile) refuses such strategies",
            severity=Severity.WARNING,
        )

    def sentences(self) -> list[str]:
        if self.explanation is not None:
            return list(self.explanation.sentences)
        if self.core is not None and self.core.assumptions == []:
            return [
                "no assumption takes part: these guarantees conflict whatever the environment does"
            ]
        return []

    def to_json(self) -> dict:
        from specc.analysis.report import core_json

        d = {"game": self.game.name, "realizable": self.realizable}
        smap = self.ctx.smap if self.ctx else None
        domain = self.ctx.domain if self.ctx else None
        if self.core is not None:
            d.update(core_json(self.core, smap, domain))
            d["explanation"] = self.sentences()
            if self.explanation is not None:
                from specc.analysis.report import explanation_json

                d["map"] = explanation_json(self.explanation, smap)
        else:
            d.update(core=[], assumptions=None)
        if self.counterplay is not None:
            d["counterplay"] = self.counterplay.to_json()
        if self.separation is not None:
            s = self.separation
            d["well_separated"] = s.separated
            if not s.separated:
                d["blocking"] = {
                    "from_initial": s.from_initial,
                    "assumption": s.assumption,
                    "reachable_blocking_states": s.blocking_states,
                    "example": s.example.to_json() if s.example else None,
                }
        return d


def analyse(game, path=None, options=None, assumptions=True, cells=False, play=False) -> Analysis:
    """Solve ``game`` and analyse it (module docstring). ``play``: keep the explicit strategy
    of a realizable game too (for the terminal play); an unrealizable game always gets its
    explicit counterstrategy."""
    from specc.synth import SynthOptions, solve

    opts = options or SynthOptions(progress=False)
    c0 = time.process_time()
    res = solve(game, dataclasses.replace(opts, strategy="explicit" if play else "none"))
    if not res.realizable and res.strategy is None:
        res = solve(game, dataclasses.replace(opts, strategy="explicit"))
    c1 = time.process_time()
    ctx = MapContext.of(game, path)
    a = Analysis(game, path, res, ctx)
    a.seconds["solve"] = round(c1 - c0, 3)
    if not res.realizable:
        from specc.analysis.core import find_core
        from specc.analysis.plays import counterplay

        a.core = find_core(game, opts, assumptions=assumptions, cells=cells)
        a.seconds["core"] = round(time.process_time() - c1, 3)
        if ctx is not None:
            from specc.analysis.explain import explain

            a.explanation = explain(a.core, ctx.lay, ctx.domain)

        if res.strategy is not None:
            a.counterplay = counterplay(res.strategy, game, ctx.lay if ctx else None)
    else:
        from specc.analysis import separation, vacuity
        from specc.analysis.subgame import Subgames

        sub = Subgames(game, opts)
        a.vacuity = vacuity.check(game, opts, sub)
        a.separation = separation.check(game, opts, sub)
        a.seconds["analysis"] = round(time.process_time() - c1, 3)
    return a
