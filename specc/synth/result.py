"""``SynthResult``: the verdict, the strategy and the winning-region queries of one solve."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from specc.bdd.protocol import Node
from specc.ir import ExplicitStrategy, Game, InitMode
from specc.synth.limits import Limits
from specc.synth.options import SynthOptions
from specc.synth.solver import Relations, gr1_fixpoint
from specc.synth.strategy import SymbolicStrategy


@dataclass
class SynthResult:
    """What ``solve`` returns (specc/CONTRACTS.md); the winning-region queries take and give
    source-level values of unprimed variables."""

    game: Game
    realizable: bool
    strategy: ExplicitStrategy | None
    symbolic: SymbolicStrategy | None
    stats: dict = field(default_factory=dict)
    _rel: Relations | None = None  # the solved game's BDDs (None: a result built by hand)
    _Z: Node = None
    _complete: bool = True
    _mode: InitMode = InitMode.SLUGS
    _opts: SynthOptions = field(default_factory=SynthOptions)

    # ---- winning-region queries (source-level values, unprimed) ------------------------
    @property
    def _relations(self) -> Relations:
        if self._rel is None:
            raise ValueError("this result holds no BDDs (it was not made by solve)")
        return self._rel

    def _winning(self):
        rel = self._relations
        if not self._complete:
            lim = Limits(SynthOptions(progress=False), rel.mgr, time.perf_counter())
            fp = gr1_fixpoint(rel, self._opts, lim, record=False, early_exit=False)
            self._Z, self._complete = fp.Z, True
        return self._Z & rel.dom_x & rel.dom_y

    def is_winning(self, state: dict) -> bool:
        rel = self._relations
        mgr = rel.mgr
        names = {v.name for v in self.game.variables}
        if set(state) != names:
            raise ValueError(f"is_winning needs values for exactly {sorted(names)}")
        for v in self.game.variables:
            if int(state[v.name]) not in v.domain:
                return False
        a = rel.bb.assignment({k: int(x) for k, x in state.items()}, False)
        return mgr.let(a, self._winning()) == mgr.true

    def count_winning(self) -> int:
        rel = self._relations
        return rel.mgr.count(self._winning(), rel.XY)

    def _examples(self, u, vars_, k):
        return [
            {v.name: x for v, x in zip(vars_, vals)}
            for vals in self._relations.bb.smallest(u, vars_, k)
        ]

    def winning_examples(self, k: int) -> list[dict]:
        """The k lexicographically smallest winning states (variables in declaration order)."""
        return self._examples(self._winning(), self.game.variables, k)

    def losing_initial_examples(self, k: int) -> list[dict]:
        """SLUGS init: environment initial states with no winning system answer (inputs only);
        robotics init: initial states (inputs and outputs) that are not winning."""
        rel = self._relations
        mgr = rel.mgr
        W = self._winning()
        if self._mode is InitMode.SLUGS:
            bad = rel.env_init & ~mgr.and_exists(rel.sys_init, W, rel.Y)
            return self._examples(bad, self.game.inputs, k)
        bad = rel.env_init & rel.sys_init & ~W
        return self._examples(bad, self.game.variables, k)
