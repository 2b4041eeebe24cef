"""Well-separation: can the system force the environment to break its assumptions?

A spec is *well-separated* (Maoz and Ringert, FSE 2016) if from no reachable state the system
can force a violation of the assumptions while keeping its own safety. Otherwise a strategy
may "win" by blocking the environment rather than by meeting its goals.

The environment's region for its assumptions, against every system that keeps its safety:

    W_A = nu Z. AND_i mu Y. EPre( (A_i & Z') | Y' )

(``EPre(w) = exists x'. ENV & forall y'. SYS -> w``; with no liveness ``nu Z. EPre(Z')``:
it can move forever). Its complement is where the system can force the violation:

    B = mu Z. OR_i nu Y. CPre( (~A_i | Z') & Y' )

(``CPre`` is the engine's controllable predecessor: an environment without a legal move counts
as a violation). The spec is well-separated iff no reachable state (from the initial states,
by moves both sides' safety allows) lies in B. The example play walks to the first such state
(breadth first, so one of the nearest), then the system plays its blocking strategy (stay in
the layer Y of B that keeps A_i false, or drop to a lower layer of Z), while the environment
tries its best: each step it takes a move that brings it cooperatively closest to meeting A_i.
"""

from __future__ import annotations

from dataclasses import dataclass

from specc.analysis.plays import MAX_STEPS, Play
from specc.analysis.subgame import Subgames, clause_ids
from specc.ir import Game
from specc.synth import SynthOptions
from specc.synth.nonblocking import assumption_region, joint_pre


@dataclass
class Separation:
    separated: bool
    from_initial: bool  # the system can block from an initial state
    assumption: int | None  # env liveness index the example keeps from holding (None: safety)
    example: Play | None
    blocking_states: int  # reachable states from which the system can block


def blocking_layers(rel):
    """B of the module docstring, as layers [(Z_{k-1}, [(i, Y_{k,i}), ...]), ...]."""
    mgr = rel.mgr
    live = [(i, a) for i, a in enumerate(rel.env_live) if a != mgr.true] or [(None, mgr.true)]
    Z = mgr.false
    layers = []
    while True:
        Zp = rel.primed(Z)
        per = []
        Zn = Z
        for i, a in live:
            Y = mgr.true
            while True:
                Yn = rel.cpre(((~a if i is not None else mgr.false) | Zp) & rel.primed(Y))
                if Yn == Y:
                    break
                Y = Yn
            per.append((i, Y))
            Zn = Zn | Y
        if Zn == Z:
            return Z, layers
        layers.append((Z, per))
        Z = Zn


def check(
    game: Game, options: SynthOptions | None = None, sub: Subgames | None = None
) -> Separation:
    sub = sub or Subgames(game, options)
    rel = sub.assemble(clause_ids(game))
    mgr = rel.mgr
    dom = rel.dom_x & rel.dom_y
    WA = assumption_region(rel)
    init = rel.env_init & rel.sys_init
    T = rel.env_trans & rel.sys_trans
    # breadth-first layers of the reachable states
    layers = [init]
    seen = init
    while True:
        img = mgr.rename(mgr.and_exists(layers[-1], T, rel.XY), rel.unprime) & ~seen
        if img == mgr.false:
            break
        layers.append(img)
        seen = seen | img
    bad = seen & dom & ~WA
    n_bad = mgr.count(bad, rel.XY)
    if bad == mgr.false:
        return Separation(True, False, None, None, 0)
    from_initial = (init & bad) != mgr.false
    play = _example(sub, rel, layers, bad)
    return Separation(False, from_initial, play.goal, play, n_bad)


# ---- the example play --------------------------------------------------------------------


class _Explicit:
    """Concrete states and moves of the game (dicts of source-level integers)."""

    def __init__(self, sub: Subgames, rel):
        self.sub, self.rel, self.mgr, self.bb = sub, rel, rel.mgr, rel.bb
        self.game = sub.game

    def cube(self, values: dict, primed=False):
        a = self.bb.assignment(values, primed)
        return self.mgr.conj(self.mgr.var(b) if v else ~self.mgr.var(b) for b, v in a.items())

    def pick(self, u, variables, primed=False) -> dict | None:
        vals = self.bb.smallest(
            u if not primed else self.mgr.rename(u, self.rel.unprime), variables, 1
        )
        if not vals:
            return None
        return {v.name: x for v, x in zip(variables, vals[0])}

    def moves(self, u, variables, limit=256) -> list:
        """Up to ``limit`` value dicts of ``variables`` (unprimed bits of ``u``), smallest
        first."""
        return [
            {v.name: x for v, x in zip(variables, vals)}
            for vals in self.bb.smallest(u, variables, limit)
        ]


def _example(sub, rel, layers, bad) -> Play:
    mgr = rel.mgr
    ex = _Explicit(sub, rel)
    game = sub.game
    allv = game.variables
    # the nearest blocking state, then back to an initial state
    k = next(i for i, L in enumerate(layers) if (L & bad) != mgr.false)
    s = ex.pick(layers[k] & bad, allv)
    path = [s]
    T = rel.env_trans & rel.sys_trans
    for j in range(k - 1, -1, -1):
        nxt = mgr.rename(ex.cube(path[-1]), rel.prime)
        pred = mgr.exist(rel.Xp + rel.Yp, T & nxt) & layers[j]
        path.append(ex.pick(pred, allv))
    path.reverse()
    _, blk = blocking_layers(rel)
    coop = _coop_distance(rel)
    states = list(path)
    seen = {}
    loop = None
    cur = states[-1]
    goal = mode = None
    while len(states) < MAX_STEPS:
        key = tuple(sorted(cur.items())) + (goal,)
        if key in seen:
            loop = seen[key]
            states.pop()
            break
        seen[key] = len(states) - 1
        c = ex.cube(cur)
        # the system's blocking choice: the layer (k, i) it was in while the state stays in
        # its Y and has not dropped to a lower layer (switching i inside a layer could let
        # every A_i hold in turn), else the lowest layer k and its first Y containing cur
        if mode is None or (c & mode[1]) == mgr.false or (c & mode[0]) != mgr.false:
            mode = next((Zprev, Y, i) for Zprev, per in blk for i, Y in per if (c & Y) != mgr.false)
        Zprev, Y, goal = mode
        keep_off = ~rel.env_live[goal] if goal is not None else mgr.false
        choice = (keep_off | rel.primed(Zprev)) & rel.primed(Y)
        env_u = mgr.rename(mgr.exist(rel.X + rel.Y, c & rel.env_trans), rel.unprime)
        cands = ex.moves(env_u, game.inputs)
        if not cands:
            break  # the environment has no legal move: it broke its safety
        best = None
        for xn in cands:
            xc = mgr.rename(ex.cube(xn), rel.prime)
            ans = c & xc & rel.sys_trans & choice
            yn = ex.pick(
                mgr.rename(mgr.exist(rel.X + rel.Y + rel.Xp, ans), rel.unprime), game.outputs
            )
            if yn is None:
                continue
            nxt = dict(xn, **yn)
            d = _dist(ex, coop, nxt, goal)
            if best is None or d < best[0]:
                best = (d, nxt)
        if best is None:
            break
        cur = best[1]
        states.append(cur)
    play = Play(game, "blocking", states, loop, goal=goal)
    play.notes[len(path) - 1] = "from here the system can keep the environment from its assumptions"
    if loop is None:
        play.notes[len(states) - 1] = "the environment has no legal move left"
    return play


def _coop_distance(rel):
    """Per env liveness i, cooperative layers to meeting it: [[L_i^1, L_i^2, ...], ...]."""
    out = []
    for a in rel.env_live:
        layers = [joint_pre(rel, a)]
        below = layers[0]
        while True:
            nxt = below | joint_pre(rel, rel.primed(below))
            if nxt == below:
                break
            layers.append(nxt)
            below = nxt
        out.append(layers)
    return out


def _dist(ex, coop, state, i) -> int:
    if i is None:
        return 0
    c = ex.cube(state)
    for k, L in enumerate(coop[i]):
        if (c & L) != ex.mgr.false:
            return k
    return len(coop[i])
