"""GR(1) synthesis on BDDs: winning region, realizability, strategies and counterstrategies.

``solve(game, SynthOptions(...)) -> SynthResult`` (specc/CONTRACTS.md). Semantics:
``specc.ir.semantics_text``.

- ``options``: ``SynthOptions``, their validation, what ``"auto"`` resolves to.
- ``engine``: ``solve`` (build, fixpoint, strategy; timed per phase).
- ``solver``: the relations and the GR(1) fixpoint (its note: the algorithm, its invariants).
- ``limits``: timeout, node limit, progress, settling reordering (between fixpoint steps).
- ``result``: ``SynthResult`` and its winning-region queries.
- ``strategy``, ``walk``: the symbolic strategy, explicit tables, counterstrategies.
"""

from specc.synth.engine import solve
from specc.synth.options import REORDER, STRATEGIES, SynthOptions
from specc.synth.result import SynthResult
from specc.synth.strategy import SymbolicStrategy

__all__ = ["solve", "SynthOptions", "SynthResult", "SymbolicStrategy", "REORDER", "STRATEGIES"]
