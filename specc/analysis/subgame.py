"""Realizability of a game with some of its clauses left out, with every clause lowered once.

Core extraction (``specc.analysis.core``) and the assumption analyses ask the same question of
many sub-games of one game: "is it realizable with only these clauses?". Building the relations
from the ``Game`` each time would lower and bit-blast every clause again (half of a solve on a
map spec), so ``Subgames`` lowers each clause to a BDD once, in one manager, and assembles the
relations of a selection from those BDDs (``specc.synth.solver.Relations`` fields), then runs
the engine's own fixpoint with its early exit on unrealizability. The semantics are the
engine's (``specc.ir.semantics_text``).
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
        from specc.bdd import Manager
        from specc.synth import _check_options, _reorder_method, _resolve_auto
        from specc.synth.solver import Relations

        opts = options or SynthOptions(progress=False)
        opts = dataclasses.replace(opts, strategy="none", counterstrategy=False, progress=False)
        _check_options(opts)
        self.game = game
        c0 = time.process_time()
        self.opts = opts = _resolve_auto(game, opts)
        mgr = self.mgr = Manager(opts.backend)
        dynamic = opts.reorder == "dynamic"
        mgr.set_reordering(dynamic and opts.backend == "cudd", _reorder_method(game, opts))
        # the relations of the game without clauses: variables, bits, domains
        self.rel = rel = Relations(Game(game.name, game.variables), mgr, opts)
        bb = rel.bb
        self.bdd = {
            s: bb.lower_many([c.expr for c in getattr(game, s)], what=s.replace("_", " "))
            for s in SECTIONS
        }
        self._dom_xp = mgr.conj(bb.domain(v, True) for v in game.inputs)
        self._dom_yp = mgr.conj(bb.domain(v, True) for v in game.outputs)
        self._primed = set(rel.Xp) | set(rel.Yp)
        self._env_key = None
        self.solves = 0  # realizability checks run (not answered from a cache)
        self.build_seconds = time.process_time() - c0
        self.check_seconds = 0.0

    # ---- assembling the relations of a selection ---------------------------------------
    def _split(self, parts):
        mgr = self.mgr
        moves = [bool(mgr.support(p) & self._primed) for p in parts]
        inv = [p for p, m in zip(parts, moves) if not m]
        return mgr.conj(inv), [p for p, m in zip(parts, moves) if m]

    def assemble(self, keep: Iterable[ClauseId], within=None):
        """Set ``self.rel`` to the relations of the clauses ``keep``; ``within`` (a BDD over
        the unprimed bits) is added to the system's state invariant: states outside it lose."""
        from specc.synth.solver import cluster_limit

        mgr, rel = self.mgr, self.rel
        sel = {s: [] for s in SECTIONS}
        for s, i in keep:
            sel[s].append(i)
        for s in sel:
            sel[s].sort()
        pick = {s: [self.bdd[s][i] for i in sel[s]] for s in SECTIONS}
        env_key = tuple(tuple(sel[s]) for s in ASSUMPTIONS)
        if env_key != self._env_key:
            rel.env_init = mgr.conj(pick["env_init"] + [rel.dom_x])
            env_parts = [p for p in pick["env_safety"] + [self._dom_xp] if p != mgr.true]
            rel.env_inv, rel.env_parts = self._split(env_parts)
            rel.env_live = pick["env_liveness"] or [mgr.true]
            self._env_key = env_key
        rel.sys_init = mgr.conj(pick["sys_init"] + [rel.dom_y])
        sys_parts = [p for p in pick["sys_safety"] + [self._dom_yp] if p != mgr.true]
        rel.sys_inv, rel.sys_parts = self._split(sys_parts)
        if within is not None:
            rel.sys_inv = rel.sys_inv & within
        rel.sys_live = pick["sys_liveness"] or [mgr.true]
        rel.cluster(cluster_limit(self.opts))
        return rel

    # ---- questions -----------------------------------------------------------------------
    def realizable(self, keep: Iterable[ClauseId], within=None) -> bool:
        from specc.synth.solver import _Limits, gr1_fixpoint

        c0 = time.process_time()
        rel = self.assemble(keep, within)
        lim = _Limits(self.opts, self.mgr, time.perf_counter())
        try:
            fp = gr1_fixpoint(rel, self.opts, lim, record=False, early_exit=True)
        finally:
            lim.done()
        self.solves += 1
        self.check_seconds += time.process_time() - c0
        self.last_Z = fp.Z if fp.complete else None
        return fp.realizable

    def env_winning(self, keep: Iterable[ClauseId]):
        """The environment's winning region of the selection (the dual fixpoint)."""
        from specc.synth.solver import _Limits, env_fixpoint

        rel = self.assemble(keep)
        lim = _Limits(self.opts, self.mgr, time.perf_counter())
        try:
            return env_fixpoint(rel, lim)
        finally:
            lim.done()
