"""Strategies that win without blocking the environment (``SynthOptions.non_blocking``).

A GR(1) strategy may win by making the environment's assumptions impossible instead of
meeting its own goals: a robot parks in the only cell next to an obstacle's home, the obstacle's
fairness (home infinitely often) can never hold again, and the robot need not visit its goals.
Such a spec is not *well-separated* (Maoz and Ringert, FSE 2016; ``specc.analysis.separation``
detects it). This module restricts the system so that it never does that.

Definitions, over the game's relations (both sides keep their safety):

- ``EPre(w) = exists x'. ENV & forall y'. SYS -> w`` (the engine's ``Relations.epre``) and
  ``W_A = nu Z. AND_i mu Y. EPre((A_i & Z') | Y')``: the states from which the environment can
  meet every liveness assumption A_i infinitely often *whatever the system does* (with none,
  ``nu Z. EPre(Z')``: it can move forever). Outside W_A the system can block it.
- ``JPre(t) = exists x'. ENV & exists y'. SYS & t``: the joint (cooperative) predecessor, and
  ``Coop = nu Z. AND_i mu Y. JPre((A_i & Z') | Y')``: the states from which *some* play meets
  the assumptions (the two players cooperating).
- ``L_i^1 = JPre(A_i & Coop')``, ``L_i^(k+1) = L_i^k | JPre(L_i^k' & Coop')``: cooperative
  distance layers to A_i; from a state in layer k, a transition is *good for i* if it meets A_i
  into Coop or enters layer k - 1.

The system's extra safety guarantee, each part applied only when the answers the earlier parts
leave include one that satisfies it:

1. *never leave Coop*: if the environment's move x' admits an answer y' with (x', y') in Coop,
   the system answers with such a y';
2. *let the environment through where it could block it*: in a state outside W_A, for each
   liveness A_i in the order of the spec, if x' admits an answer good for i, the system answers
   with one.

The initial condition likewise picks an initial state in Coop when there is one. Inside W_A
nothing changes: there the environment needs no help, so a well-separated spec (every reachable
state in W_A) keeps its winning region and strategies.

What it guarantees, with one environment liveness (every map spec; most specs): from every state
of Coop that a play reaches, the environment can meet its assumptions against the strategy. In
W_A it plays its own winning strategy; outside, it plays a move that admits a good answer, the
strategy answers with a good one, and the distance to A_1 falls until A_1 holds or the play
enters W_A. With several liveness assumptions the order of the spec is a priority and the
guarantee holds for the first; the restriction is sufficient, not necessary (a strategy that
cooperates in another order is refused). States outside Coop are those from which no play meets
the assumptions at all.
"""

from __future__ import annotations


def assumption_region(rel):
    """``W_A`` of the module docstring."""
    return _gen_buchi(rel, rel.epre)


def _gen_buchi(rel, pre):
    mgr = rel.mgr
    live = [a for a in rel.env_live if a != mgr.true] or [mgr.true]
    Z = mgr.true
    while True:
        Zp = rel.primed(Z)
        Zn = Z
        for a in live:
            Y = mgr.false
            target = a & Zp
            while True:
                Yn = pre(target | rel.primed(Y))
                if Yn == Y:
                    break
                Y = Yn
            Zn = Zn & Y
        if Zn == Z:
            return Z
        Z = Zn


def joint_pre(rel, t):
    """exists x'. ENV & exists y'. SYS & t  (t over current and next bits)."""
    mgr = rel.mgr
    return rel.env_inv & mgr.exist(rel.Xp, rel.env_trans & rel.sys_inv & rel.esys0(t))


def cooperative_region(rel):
    """``Coop`` of the module docstring."""
    return _gen_buchi(rel, lambda t: joint_pre(rel, t))


def good_moves(rel, coop, a):
    """``good(x, y, x', y')`` for liveness ``a``: from a state in layer k, a transition that
    meets ``a`` into Coop or enters layer k - 1 (nothing outside the layers)."""
    mgr = rel.mgr
    coop_p = rel.primed(coop)
    hit = a & coop_p
    layer = joint_pre(rel, hit)  # layer 1
    good = layer & hit
    below = layer
    while True:
        nxt = joint_pre(rel, rel.primed(below) & coop_p) | below
        new = nxt & ~below
        if new == mgr.false:
            return good
        good = good | (new & (hit | rel.primed(below)))
        below = nxt


def constraint(rel, coop=None):
    """The non-blocking guarantee C(x, y, x', y') of the module docstring: SYS & C is what the
    system may still answer."""
    mgr = rel.mgr
    if coop is None:
        coop = cooperative_region(rel)
    outside = ~assumption_region(rel)
    targets = [rel.primed(coop)] + [
        ~outside | good_moves(rel, coop, a) for a in rel.env_live if a != mgr.true
    ]
    sys_trans = rel.sys_trans
    C = mgr.true
    for t in targets:
        possible = mgr.exist(rel.Yp, sys_trans & C & t)
        C = C & (~possible | t)
    return C


def restrict(rel) -> object:
    """Add the non-blocking guarantee to ``rel`` (its system safety and its initial
    condition); returns Coop."""
    mgr = rel.mgr
    coop = cooperative_region(rel)
    rel.sys_parts = list(rel.sys_parts) + [constraint(rel, coop)]
    rel.cluster(rel.limit)
    init_ok = mgr.exist(rel.Y, rel.sys_init & coop)
    rel.sys_init = rel.sys_init & (~init_ok | coop)
    return coop
