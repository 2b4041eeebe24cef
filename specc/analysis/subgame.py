"""Realizability of a game with some of its clauses left out, with every clause lowered once.

Core extraction (``specc.analysis.core``) and the assumption analyses ask the same question of
many sub-games of one game: "is it realizable with only these clauses?". Building the relations
from the ``Game`` each time would lower and bit-blast every clause again (half of a solve on a
map spec), so ``Subgames`` keeps each clause's BDD (``Relations(keep_clauses=True)``), sets the
relations of a selection from them (``Relations.set_clauses``) and runs the engine's own
fixpoint, which stops as soon as an initial state is lost. The semantics, the variable order and
the reordering policy are the engine's (``specc.synth``).
"""

from __future__ import annotations

import dataclasses
import time
from collections.abc import Iterable

from specc.ir import SECTIONS, Game
from specc.synth import SynthOptions

GUARANTEES = ("sys_init", "sys_safety", "sys_liveness")
ASSUMPTIONS = ("env_init", "env_safety", "env_liveness")

ClauseId = tuple[str, int]  # (section, index in the game's section)


def clause_ids(game: Game, sections: Iterable[str] = SECTIONS) -> list[ClauseId]:
    return [(s, i) for s in sections for i in range(len(getattr(game, s)))]


class Subgames:
    """Realizability (and the environment's winning region) of sub-games of ``game``."""

    def __init__(self, game: Game, options: SynthOptions | None = None):
        from specc.bdd import new_manager
        from specc.synth.options import check_options, reorder_method, resolve_auto
        from specc.synth.solver import Relations

        opts = options or SynthOptions(progress=False)
        opts = dataclasses.replace(opts, strategy="none", progress=False)
        check_options(opts)
        self.game = game
        c0 = time.process_time()
        self.opts = opts = resolve_auto(game, opts)
        mgr = self.mgr = new_manager(opts.backend)
        mgr.set_reordering(
            opts.reorder == "dynamic" and opts.backend == "cudd", reorder_method(game, opts)
        )
        self.rel = Relations(game, mgr, opts, keep_clauses=True)
        self.bdd = self.rel.clauses
        self.solves = 0  # realizability checks run (not answered from a cache)
        self.last_Z = None  # the winning region of the last realizable check
        self.build_seconds = time.process_time() - c0

    def assemble(self, keep: Iterable[ClauseId], within=None):
        """Set ``self.rel`` to the relations of the clauses ``keep``; ``within`` (a BDD over
        the unprimed bits) is added as a system state invariant: states outside it lose."""
        sel = {s: [] for s in SECTIONS}
        for s, i in sorted(keep):
            sel[s].append(self.bdd[s][i])
        if within is not None:
            sel["sys_safety"].append(within)
        self.rel.set_clauses(**sel)
        return self.rel

    def realizable(self, keep: Iterable[ClauseId], within=None) -> bool:
        from specc.synth.limits import Limits
        from specc.synth.solver import gr1_fixpoint

        rel = self.assemble(keep, within)
        lim = Limits(self.opts, self.mgr, time.perf_counter())
        try:
            fp = gr1_fixpoint(rel, self.opts, lim, record=False, early_exit=True)
        finally:
            lim.done()
        self.solves += 1
        self.last_Z = fp.Z if fp.realizable else None
        return fp.realizable

    def close(self) -> None:
        """Drop every BDD this object holds (before its manager goes)."""
        self.bdd = self.last_Z = None
        self.rel = None
