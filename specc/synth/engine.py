"""``solve(game, options) -> SynthResult``: one GR(1) game from IR to verdict and strategy.

The phases, each timed in CPU seconds: build (bit-blast the game, conjoin its relations),
fixpoint (``specc.synth.solver``), strategy (``specc.synth.strategy``: the symbolic strategy and
its explicit table, or the counterstrategy from the dual fixpoint).
"""

from __future__ import annotations

import time

from specc.bdd import new_manager
from specc.diagnostics import Diagnostic, SpeccError
from specc.ir import Game
from specc.synth.limits import SETTLE_REGROW, Limits, Settle
from specc.synth.options import SynthOptions, check_options, reorder_method, resolve_auto
from specc.synth.result import SynthResult
from specc.synth.solver import Relations, env_fixpoint, gr1_fixpoint
from specc.synth.strategy import build_counter, build_explicit, build_symbolic


def _build(game: Game, opts: SynthOptions, method: str):
    """A fresh manager under ``opts``' reordering policy (CUDD heuristic ``method``), and the
    game's relations in it."""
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
    cudd = opts.backend == "cudd"
    mgr.set_reordering(opts.reorder == "dynamic" and cudd, method)
    if opts.reorder == "off" and opts.reorder_at > 0 and cudd:
        # a static order, sifted only once the manager outgrows it (SynthOptions.reorder_at)
        mgr.set_reordering(mgr.reorder_at(opts.reorder_at), method)
    sift_once = opts.reorder == "sift-once-then-freeze" and cudd
    if sift_once:
        mgr.set_reordering(True, method)  # sifting while building keeps conjunctions small
    rel = Relations(game, mgr, opts)
    if sift_once:
        mgr.reorder()
        mgr.set_reordering(False)
    if opts.non_blocking:
        from specc.synth.nonblocking import restrict

        restrict(rel)
    return mgr, rel


def solve(game: Game, options: SynthOptions | None = None) -> SynthResult:
    opts = options or SynthOptions()
    check_options(opts)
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
    secs = {"parse": game.meta.get("parse_seconds", 0.0)}
    asked = opts
    opts = resolve_auto(game, asked)
    # depends on the game and the asked heuristic only, not on what "auto" resolved to
    method = reorder_method(game, opts)
    mgr, rel = _build(game, opts, method)
    if opts.reorder_at > 0 and asked.reorder == "auto" and mgr.reorderings() > 0:
        # the static order outgrew its formulas while the relations were built: abandoned for
        # the general policy (specc.synth.options.resolve_auto)
        del rel
        opts = resolve_auto(game, asked, words=False)
        mgr, rel = _build(game, opts, method)
    cudd = opts.backend == "cudd"
    lim = Limits(opts, mgr, t0)
    try:
        if opts.reorder == "dynamic" and opts.reorder_settle > 0 and mgr.cheap_polls():
            lim.settle = Settle(mgr, rel.XY, method, opts.reorder_settle, SETTLE_REGROW)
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
        settle, lim.settle = lim.settle, None
        if fp.realizable and want_strategy:
            if cudd:
                mgr.set_reordering(False)
            symbolic = build_symbolic(
                rel, fp, opts.bias_for_action, determinise=opts.strategy == "explicit"
            )
            if opts.strategy == "explicit":
                strategy = build_explicit(rel, symbolic, opts.init, lim, opts.max_explicit_nodes)
        elif not fp.realizable and want_strategy:
            if cudd:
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
        "reorder_freezes": [settle.freezes, settle.thaws] if settle is not None else None,
        "non_blocking": opts.non_blocking or None,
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
    stats["winning_states"] = res.count_winning() if complete else None
    return res
