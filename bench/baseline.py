"""The baseline ``specc bench`` measures the engine against: the textbook GR(1) fixpoint.

Bloem et al. (JCSS 2012): W = nu Z. AND_j mu Y. OR_i nu X. CPre(G_j & Z' | Y' | ~A_i & X'), with
monolithic transition relations, one fused product per CPre (``and_exists``), every nu X from
TRUE, Z narrowed once per round (Jacobi), a stop once the initial condition fails, and dd.cudd's own dynamic reordering (group sifting)
switched on before the first clause is built. None of the engine's levers (state invariants out
of the products, recycling, safety start, skipping, static orders): what a plain loop does on the
same bit-blasting, so the ratio the bench prints is the engine's contribution.

As a process, for side-by-side runs (``bench/side_by_side.py``) on any input ``specc synth``
reads; the first stdout line is the verdict, the phase times go to stderr:

    python -m bench.baseline FILE
"""

from __future__ import annotations

import sys
import time

from specc.bdd import new_manager
from specc.bitblast import BitBlaster
from specc.ir import Game, InitMode
from specc.synth.limits import Limits
from specc.synth.options import SynthOptions


def solve_plain(game: Game, timeout: float | None = None) -> dict:
    """Realizability of ``game`` (SLUGS' reading of the initial conditions), with the same
    statistics keys as the engine's ``SynthResult.stats`` for build, fixpoint and size."""
    c0 = time.process_time()
    mgr = new_manager("cudd")
    lim = Limits(SynthOptions(progress=False, timeout=timeout), mgr, time.perf_counter())
    mgr.set_reordering(True)
    bb = BitBlaster(mgr, game.variables, "blocked")
    for v in game.variables:
        for a, b in zip(bb.bits[v.name], bb.pbits[v.name]):
            mgr.group([a, b])
    ins, outs = game.inputs, game.outputs
    Y, Xp, Yp = bb.bit_names(outs, False), bb.bit_names(ins, True), bb.bit_names(outs, True)
    prime = bb.prime_map

    def lower(section):
        clauses = getattr(game, section)
        return bb.lower_many([c.expr for c in clauses], what=section.replace("_", " "))

    def dom(vs, primed):
        return [bb.domain(v, primed) for v in vs]

    env_init = mgr.conj(lower("env_init") + dom(ins, False))
    sys_init = mgr.conj(lower("sys_init") + dom(outs, False))
    env_trans = mgr.conj(lower("env_safety") + dom(ins, True))
    sys_trans = mgr.conj(lower("sys_safety") + dom(outs, True))
    env_live = lower("env_liveness") or [mgr.true]
    sys_live = lower("sys_liveness") or [mgr.true]

    def cpre(t):  # forall x'. ENV -> exists y'. SYS & t
        return ~mgr.and_exists(env_trans, ~mgr.and_exists(sys_trans, t, Yp), Xp)

    def primed(u):
        return mgr.rename(u, prime)

    def init_ok(Z):  # forall x. env_init -> exists y. sys_init & Z
        return (env_init & ~mgr.and_exists(sys_init, Z, Y)) == mgr.false

    c1 = time.process_time()
    steps = rounds = 0
    Z = mgr.true
    while True:
        rounds += 1
        Zp = primed(Z)
        Znew = mgr.true
        for g in sys_live:
            GZ = g & Zp
            Yv = mgr.false
            while True:
                Yp_ = primed(Yv)
                Ynew = mgr.false
                for a in env_live:
                    X = mgr.true
                    while True:
                        lim.check(f"plain baseline, round {rounds}")
                        Xn = cpre(GZ | Yp_ | (~a & primed(X)))
                        steps += 1
                        if Xn == X:
                            break
                        X = Xn
                    Ynew = Ynew | X
                if Ynew == Yv:
                    break
                Yv = Ynew
            Znew = Znew & Yv
        if Znew == Z:
            break
        Z = Znew
        if not init_ok(Z):  # Z only shrinks: unrealizable from here on
            break
    realizable = init_ok(Z)
    c2 = time.process_time()
    lim.done()
    return {
        "realizable": realizable,
        "init": InitMode.SLUGS.value,
        "seconds": {"build": c1 - c0, "fixpoint": c2 - c1, "strategy": 0.0},
        "peak_nodes": max(lim.peak, mgr.peak_nodes()),
        "cpre_steps": steps,
        "iterations": rounds,
    }


def main(argv=None) -> int:
    from specc.pipeline import load_games

    argv = sys.argv[1:] if argv is None else argv
    c0 = time.process_time()
    games = load_games(argv[0])
    parse = time.process_time() - c0
    stats = [solve_plain(g) for g in games]
    ok = all(s["realizable"] for s in stats)
    print("REALIZABLE" if ok else "UNREALIZABLE")
    for g, s in zip(games, stats):
        sec = s["seconds"]
        sys.stderr.write(
            f"plain {g.name}: parse {parse:.2f} s, build {sec['build']:.2f} s, fixpoint "
            f"{sec['fixpoint']:.2f} s, {s['cpre_steps']} CPre steps, peak {s['peak_nodes']} nodes\n"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
