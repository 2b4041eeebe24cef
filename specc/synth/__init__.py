"""GR(1) synthesis on BDDs: winning region, realizability, strategies and counterstrategies.

``solve(game, SynthOptions(...)) -> SynthResult`` (specc/CONTRACTS.md). The fixpoint and its
optimisations are described in ``specc.synth.solver``, strategy construction in
``specc.synth.strategy``. Semantics: ``specc.ir.semantics_text``.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from specc.bdd import REORDER_METHODS, new_manager
from specc.diagnostics import Diagnostic, SpeccError
from specc.ir import ExplicitStrategy, Game, InitMode
from specc.synth.solver import (
    Relations,
    SynthOptions,
    _Limits,
    _Settle,
    env_fixpoint,
    gr1_fixpoint,
)
from specc.synth.strategy import SymbolicStrategy, build_counter, build_explicit, build_symbolic

__all__ = ["solve", "SynthOptions", "SynthResult", "SymbolicStrategy"]

STRATEGIES = ("none", "symbolic", "explicit")
REORDER = ("auto", "managed", "sift-once-then-freeze", "dynamic", "off")


@dataclass
class SynthResult:
    game: Game
    realizable: bool
    strategy: ExplicitStrategy | None
    symbolic: SymbolicStrategy | None
    stats: dict = field(default_factory=dict)
    _rel: object = None
    _Z: object = None
    _complete: bool = True
    _mode: InitMode = InitMode.SLUGS
    _opts: object = None

    # ---- winning-region queries (source-level values, unprimed) ------------------------
    def _winning(self):
        if not self._complete:
            lim = _Limits(SynthOptions(progress=False), self._rel.mgr, time.perf_counter())
            fp = gr1_fixpoint(self._rel, self._opts, lim, record=False, early_exit=False)
            self._Z, self._complete = fp.Z, True
        rel = self._rel
        return self._Z & rel.dom_x & rel.dom_y

    def is_winning(self, state: dict) -> bool:
        rel = self._rel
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
        rel = self._rel
        return rel.mgr.count(self._winning(), rel.XY)

    def _examples(self, u, vars_, k):
        return [
            {v.name: x for v, x in zip(vars_, vals)} for vals in self._rel.bb.smallest(u, vars_, k)
        ]

    def winning_examples(self, k: int) -> list[dict]:
        """The k lexicographically smallest winning states (variables in declaration order)."""
        return self._examples(self._winning(), self.game.variables, k)

    def losing_initial_examples(self, k: int) -> list[dict]:
        """SLUGS init: environment initial states with no winning system answer (inputs only);
        robotics init: initial states (inputs and outputs) that are not winning."""
        rel = self._rel
        mgr = rel.mgr
        W = self._winning()
        if self._mode is InitMode.SLUGS:
            bad = rel.env_init & ~mgr.and_exists(rel.sys_init, W, rel.Y)
            return self._examples(bad, self.game.inputs, k)
        bad = rel.env_init & rel.sys_init & ~W
        return self._examples(bad, self.game.variables, k)


def _check_options(o: SynthOptions) -> None:
    def bad(what, val, allowed):
        raise SpeccError(
            Diagnostic("E0905", f"unknown {what} {val!r}", help=f"use one of: {', '.join(allowed)}")
        )

    if o.strategy not in STRATEGIES:
        bad("strategy kind", o.strategy, STRATEGIES)
    if o.reorder not in REORDER:
        bad("reordering policy", o.reorder, REORDER)
    if o.algorithm not in ("recycle", "plain"):
        bad("algorithm", o.algorithm, ("recycle", "plain"))
    if o.backend not in ("cudd", "autoref"):
        bad("BDD backend", o.backend, ("cudd", "autoref"))
    if o.reorder_method != "auto" and o.reorder_method not in REORDER_METHODS:
        bad("reordering method", o.reorder_method, ("auto",) + tuple(REORDER_METHODS))
    if not isinstance(o.init, InitMode):
        bad("init mode", o.init, [m.value for m in InitMode])


def word_level_share(game: Game) -> float:
    """Share of the state bits that belong to integer/enum variables of 3 or more bits."""
    from specc.bitblast import var_bits

    total = wide = 0
    for v in game.variables:
        k = var_bits(v)
        total += k
        if k >= 3:
            wide += k
    return wide / total if total else 0.0


def _resolve_auto(game: Game, opts: SynthOptions) -> SynthOptions:
    if opts.reorder != "auto":
        return opts
    import dataclasses

    from specc.bitblast.order import paired_share, word_groups

    formulas = [c.expr for c in game.env_safety + game.sys_safety]
    if word_level_share(game) >= 0.5:
        # word-level games keep the blocked MSB-first order: gridgame N=24 took 1.65 s so, 1.8 s
        # with ox~oy/rx~ry interleaved and 6.8 s with ox~rx/oy~ry (CPU s, reordering off) ...
        order = "blocked_msb" if opts.order == "blocked" else opts.order
        if opts.order == "blocked" and paired_share(game.variables, formulas) >= 0.5:
            # ... unless most bits are words related by order comparisons (robx < obsx + 2):
            # moving_obstacle_24x24_7.structuredslugs > 120 s blocked, 0.52 s interleaved
            order = "interleave"
        return dataclasses.replace(opts, reorder="off", order=order)
    if (
        opts.order == "blocked"
        and any(w.endswith("@") for w in word_groups(game.variables))
        and paired_share(game.variables, formulas) >= 0.5
    ):
        # SLUGS' bit-level grid games (bit groups x@0.0.23, x@1, ...): interleaving the compared
        # coordinates with reordering off beats sifting (moving_obstacle_24x24_7: 0.32 vs
        # 0.77 s; 32x32_11: 1.68 vs 2.74 s); factory_assembly (a third of its bits paired) does
        # not finish in a minute that way, so it keeps dynamic sifting. Measured on SLUGS' bit
        # groups only, so native games (.spec) keep their order.
        return dataclasses.replace(opts, reorder="off", order="interleave")
    return dataclasses.replace(opts, reorder="dynamic")


def _reorder_method(game: Game, opts: SynthOptions) -> str:
    if opts.reorder_method != "auto":
        return opts.reorder_method
    from specc.bitblast import var_bits

    def bits(vs):
        return sum(var_bits(v) for v in vs)

    return "sift" if bits(game.outputs) > bits(game.inputs) else "lazy-sift"


def solve(game: Game, options: SynthOptions | None = None) -> SynthResult:
    opts = options or SynthOptions()
    _check_options(opts)
    problems = game.validate()
    if problems:
        raise SpeccError(
            [
                Diagnostic("E0906", f"game {game.name!r}: {p}", help="fix the specification")
                for p in problems
            ]
        )
    t0 = time.perf_counter()
    c0 = time.process_time()
    try:
        mgr = new_manager(opts.backend)
    except ImportError as e:  # pragma: no cover - depends on the installation
        raise SpeccError(
            Diagnostic(
                "E0907",
                f"BDD backend {opts.backend!r} unavailable: {e}",
                help="install dd with CUDD, or use --backend autoref",
            )
        ) from None
    lim = _Limits(opts, mgr, t0)
    secs = {"parse": game.meta.get("parse_seconds", 0.0)}
    opts = _resolve_auto(game, opts)
    dynamic = opts.reorder == "dynamic" or opts.algorithm == "plain"
    # CUDD's heuristic for dynamic reordering (CPU s, same run, lazy sifting vs dd.cudd's group
    # sifting): robot_grid_gr_1 1.2-1.3 vs 1.6-2.1, gr_2 2.1-2.4 vs 2.8-3.2, gr_3 3.7-4.5 vs
    # 6.4-7.2, amba_gr1_4 1.3-1.5 vs 1.8-1.9; sift-converge was as good on robot_grid gr_2/3
    # but not on gr_1 or AMBA. The plain baseline keeps dd's default.
    # "auto" (the default): CUDD's plain sifting when the game has more output bits than input
    # bits (AMBA), lazy sifting otherwise. CPU s, parse + build + fixpoint, `specc bench`
    # min of 3-4 runs alternating with the previous lazy-only engine, load 0.8-1.9 on 2 CPUs:
    # amba_gr1_3 0.60-0.61 vs 0.76-1.02 (every run pair), amba_gr1_4 1.59-2.08 vs 1.40-1.89
    # (mixed: within noise), amba_gr1_5 4.74-5.42 vs 4.68-4.91 (within noise). Input-heavy
    # games keep lazy sifting: robot_grid_gr_2 1.28-1.48 with sift vs 0.99-1.05 lazy. Sifting
    # only while building, lazy in the fixpoint: amba_gr1_3 0.66, amba_gr1_4 1.56-2.17,
    # amba_gr1_5 6.05 (not better). CUDD's linear sifting (AMBA 3 in 0.09 s, CUDD then
    # reporting nodes still referenced at shutdown) is not used: it replaces variables by XOR
    # combinations, which named quantification does not track (not investigated further).
    method = "group-sift" if opts.algorithm == "plain" else _reorder_method(game, opts)
    mgr.set_reordering(dynamic and opts.backend == "cudd", method)
    try:
        sift_once = (
            opts.reorder in ("sift-once-then-freeze", "managed")
            and opts.algorithm != "plain"
            and opts.backend == "cudd"
        )
        if sift_once:
            mgr.set_reordering(True, method)  # sifting while building keeps conjunctions small
        rel = Relations(game, mgr, opts)
        if sift_once:
            mgr.reorder()
            mgr.set_reordering(False)
            if opts.reorder == "managed":
                lim.start_managed()
        if (
            opts.reorder == "dynamic"
            and opts.algorithm != "plain"
            and opts.reorder_settle > 0
            and mgr.cheap_polls()
        ):
            lim.settle = _Settle(mgr, rel.XY, method, opts.reorder_settle, opts.reorder_regrow)
        c1 = time.process_time()
        secs["build"] = c1 - c0
        want_strategy = opts.strategy != "none"
        fp = gr1_fixpoint(rel, opts, lim, record=want_strategy, early_exit=True)
        c2 = time.process_time()
        secs["fixpoint"] = c2 - c1
        strategy = None
        symbolic = None
        complete = fp.complete
        Z = fp.Z
        lim.managed = False
        settle, lim.settle = lim.settle, None
        if fp.realizable and want_strategy:
            if opts.backend == "cudd":
                mgr.set_reordering(False)
            symbolic = build_symbolic(rel, fp, opts.bias_for_action)
            if opts.strategy == "explicit":
                strategy = build_explicit(rel, symbolic, opts.init, lim, opts.max_explicit_nodes)
        elif not fp.realizable and want_strategy and opts.counterstrategy:
            if opts.backend == "cudd":
                mgr.set_reordering(False)
            efp = env_fixpoint(rel, lim)
            Z = ~efp.W
            complete = True
            strategy = build_counter(rel, efp, opts.init, lim, opts.max_explicit_nodes)
        secs["strategy"] = time.process_time() - c2
    finally:
        lim.done()
    lim.check("done")
    stats = {
        "seconds": {k: round(v, 3) for k, v in secs.items()},
        "peak_nodes": max(lim.peak, mgr.peak_nodes()),
        "iterations": fp.iterations,
        "cpre_steps": fp.cpre_steps,
        "round_steps": getattr(fp, "round_steps", None),
        "strategy_nodes": symbolic.nodes() if symbolic is not None else None,
        "explicit_nodes": len(strategy) if strategy is not None else None,
        "relation_nodes": list(rel.relation_nodes()),
        "wall_seconds": round(time.perf_counter() - t0, 3),
        "managed_reorders": lim.reorders,
        "reorder_freezes": [settle.freezes, settle.thaws] if settle is not None else None,
    }
    res = SynthResult(
        game,
        fp.realizable,
        strategy,
        symbolic,
        stats,
        _rel=rel,
        _Z=Z,
        _complete=complete,
        _mode=opts.init,
        _opts=opts,
    )
    if complete:
        stats["winning_states"] = res.count_winning()
    else:
        stats["winning_states"] = None
    return res
