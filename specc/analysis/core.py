"""Minimal unrealizable cores: which guarantees conflict, and which assumptions the conflict needs.

A *core* of an unrealizable game is a set C of its guarantees such that the game with all its
assumptions and only the guarantees C is unrealizable, and dropping any one guarantee of C
makes it realizable (minimal, not minimum). Generated guarantees keep their role
(``specc.ir.origin``): definitions (belief update, goal memory, heading) and the world (the
robot's moves on the map) stay in every sub-game as background, and the core is chosen among the
requirements: what the user wrote, the task's goals, the start, no collision. ``cells=True``
minimises the world's clauses too (a core that lists the cells of the region the robot cannot
leave).

Algorithm. Realizability is monotone in the guarantees (more guarantees, fewer winning
strategies), so minimal unrealizable sets can be found by testing sets, every test answered from
a cache when monotonicity decides it (a subset of a realizable set is realizable, a superset of
an unrealizable one is not), the others by the engine's fixpoint on the sub-game
(``specc.analysis.subgame``: no clause is lowered twice; the fixpoint stops as soon as an
initial state is lost, and starts inside the winning regions of realizable subsets it knows):

1. Reachability. A safety guarantee that holds on every transition leaving a reachable state of
   the game, whatever the system answers, never removes a move the system could make; the
   game's reachable part, and so its winner, is the same without it. All such guarantees are
   dropped at once (``robot == p -> ...`` for every cell p the robot never reaches).
2. Groups, by QuickXplain (Junker, AAAI 2004; about 2k log(n/k) + 2k tests for k needed of n):
   the candidates as groups of one origin (each clause the user wrote, the visits of one goal,
   the robot's moves on the map), QuickXplain preferring earlier groups (the user's first).
3. Clauses, by deletion, inside the groups that remain (one test per clause; the dense groups,
   such as the cells of a region, need most of theirs).

*Assumptions the core needs*: a minimal set A' of the assumptions (by origin group, QuickXplain)
such that the core is still minimal with only A': every core minus one guarantee stays
realizable. (With fewer assumptions the core stays unrealizable, by monotonicity; A' is what
keeps each smaller set of its guarantees realizable, and the others play no part.)
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from specc.analysis.provenance import origins
from specc.analysis.subgame import ASSUMPTIONS, GUARANTEES, ClauseId, Subgames, clause_ids
from specc.domain.navigation import ROBOT
from specc.ir import DEFINITION, WORLD, Game
from specc.synth import SynthOptions


@dataclass
class Core:
    game: Game
    clauses: list  # ClauseId of the core's guarantees, in the game's order
    background: list  # definitions kept in every sub-game
    assumptions: list | None  # ClauseId of the assumptions the core needs (None: not computed)
    origins: dict  # ClauseId -> Origin
    stats: dict = field(default_factory=dict)
    # navigation: the robot's moves in the core's game (cell index -> next cell indices)
    robot_moves: dict | None = None


def quickxplain(test: Callable[[list], bool], items: Sequence) -> list:
    """A minimal subset X of ``items`` with ``test(X)``, for a monotone ``test`` (true on X
    stays true on every superset) that holds on ``items``. Junker's QuickXplain: items earlier
    in the list are preferred (the result is the minimal set found by keeping as many of the
    first items as possible). About 2k log(n/k) + 2k tests for k needed items of n."""
    items = list(items)
    return _qx(test, [], False, items) if items else []


def _qx(test, base: list, added: bool, cand: list) -> list:
    # module-level (not a closure): a recursive closure is a reference cycle that would keep
    # the BDDs ``test`` reaches alive until the garbage collector runs
    if added and test(base):
        return []
    if len(cand) == 1:
        return list(cand)
    k = len(cand) // 2
    c1, c2 = cand[:k], cand[k:]
    x2 = _qx(test, base + c1, True, c2)
    x1 = _qx(test, base + x2, bool(x2), c1)
    return x1 + x2


def deletion(test: Callable[[list], bool], items: Sequence) -> list:
    """A minimal subset X of ``items`` with ``test(X)`` (monotone, true on ``items``) by
    dropping one item at a time: ``len(items)`` tests, fewer than QuickXplain when most items
    are needed (the robot's moves from the cells of a region usually are)."""
    keep = list(items)
    for x in list(keep):
        rest = [y for y in keep if y is not x]
        if test(rest):
            keep = rest
    return keep


class _Oracle:
    """Realizability of (fixed clauses + a selection), cached by monotonicity.

    The winning region of a realizable selection R over-approximates that of every superset
    (more guarantees, fewer winning states), so a check starts the system's fixpoint inside the
    intersection of the winning regions of the realizable subsets it knows (``Subgames``'
    ``within``): the same verdict, reached in fewer steps."""

    def __init__(self, sub: Subgames, fixed: list):
        self.sub = sub
        self.fixed = fixed
        self.real: list[tuple[frozenset, object]] = []  # (selection, winning region)
        self.unreal: list[frozenset] = []
        self.hits = 0

    def unrealizable(self, sel) -> bool:
        s = frozenset(sel)
        if any(s <= r for r, _ in self.real) or any(u <= s for u in self.unreal):
            self.hits += 1
            return not any(s <= r for r, _ in self.real)
        within = None
        for r, W in self.real:
            if r <= s:
                within = W if within is None else within & W
        ok = self.sub.realizable(self.fixed + sorted(s), within)
        if ok:
            self.real.append((s, self.sub.last_Z))
        else:
            self.unreal.append(s)
        return not ok


def reachable(sub: Subgames, keep: list):
    """The states reachable from the initial states by moves both sides' safety allows."""
    rel = sub.assemble(keep)
    mgr = rel.mgr
    R = rel.env_init & rel.sys_init
    T = rel.env_trans & rel.sys_trans
    while True:
        img = mgr.rename(mgr.and_exists(R, T, rel.XY), rel.unprime)
        Rn = R | img
        if Rn == R:
            return R
        R = Rn


def vacuous_on(sub: Subgames, R, ids: list) -> list:
    """The safety guarantees among ``ids`` that hold on every transition out of ``R``."""
    rel = sub.rel
    mgr = rel.mgr
    base = R & rel.env_trans & sub.rel.dom_yp
    out = []
    for cid in ids:
        s, i = cid
        if s != "sys_safety":
            continue
        if (base & ~sub.bdd[s][i]) == mgr.false:
            out.append(cid)
    return out


def _group_key(o) -> tuple:
    if o.block == "spec":
        return ("spec", o.text)
    return (o.block, o.item, o.name, o.kind)


def _rank(cid: ClauseId, o) -> tuple:
    # prefer what the user wrote, then the task's goals, initial conditions, the rest
    sec = {"sys_liveness": 0, "sys_init": 1, "sys_safety": 2}.get(cid[0], 3)
    return (0 if o.block == "spec" else 1, sec, cid)


def find_core(
    game: Game, options: SynthOptions | None = None, assumptions: bool = True, cells: bool = False
) -> Core | None:
    """A minimal core of ``game``, or None if the game is realizable. The world's clauses (the
    robot's moves on the map) are background unless ``cells``: then they are minimised too,
    cell by cell (one realizability check per cell of the region the robot is confined to)."""
    c0 = time.process_time()
    sub = Subgames(game, options)
    orig = origins(game)
    env = clause_ids(game, ASSUMPTIONS)
    gs = clause_ids(game, GUARANTEES)
    kept_roles = {DEFINITION} if cells else {DEFINITION, WORLD}
    background = [c for c in gs if orig[c].role in kept_roles]
    cand = sorted((c for c in gs if c not in set(background)), key=lambda c: _rank(c, orig[c]))
    oracle = _Oracle(sub, env + background)
    if not oracle.unrealizable(cand):
        return None
    # the background alone may lose: then its world clauses, and last its definitions, become
    # candidates too
    for roles in ({DEFINITION}, set()):
        if not oracle.unrealizable([]):
            break
        background = [c for c in gs if orig[c].role in roles]
        cand = sorted((c for c in gs if c not in set(background)), key=lambda c: _rank(c, orig[c]))
        oracle = _Oracle(sub, env + background)
    stats = {"candidates": len(cand), "background": len(background)}
    R = reachable(sub, env + background + cand)
    drop = set(vacuous_on(sub, R, cand))
    cand = [c for c in cand if c not in drop]
    stats["unreachable"] = len(drop)
    groups: dict = {}
    for c in cand:
        groups.setdefault(_group_key(orig[c]), []).append(c)
    keys = list(groups)

    def flat(ks):
        return [c for k in ks for c in groups[k]]

    core_keys = quickxplain(lambda ks: oracle.unrealizable(flat(ks)), keys)
    core = deletion(oracle.unrealizable, flat(core_keys))
    stats["core_checks"] = sub.solves
    stats["core_seconds"] = round(time.process_time() - c0, 3)
    need = None
    if assumptions:
        need = needed_assumptions(sub, game, orig, core, background)
        stats["assumption_checks"] = sub.solves - stats["core_checks"]
    stats["checks"] = sub.solves
    stats["cache_hits"] = oracle.hits
    stats["seconds"] = round(time.process_time() - c0, 3)
    order = {c: k for k, c in enumerate(clause_ids(game))}
    result = Core(
        game,
        sorted(core, key=order.get),
        background,
        None if need is None else sorted(need, key=order.get),
        orig,
        stats,
    )
    if any(v.name == ROBOT for v in game.variables):
        result.robot_moves = cell_moves(sub, env + background + core, ROBOT)
    oracle.real.clear()
    return result


def cell_moves(sub: Subgames, keep: list, name: str) -> dict:
    """``value -> frozenset of next values`` of variable ``name`` over the transitions out of
    the reachable states of the selection ``keep`` (the robot's moves in a core's game)."""
    R = reachable(sub, keep)
    rel = sub.rel
    mgr, bb = rel.mgr, rel.bb
    v = sub.game.variable(name)
    bits, pbits = set(bb.bits[name]), set(bb.pbits[name])
    others = [b for b in rel.XY + rel.Xp + rel.Yp if b not in bits | pbits]
    pairs = mgr.exist(others, R & rel.env_trans & rel.sys_trans)
    out = {}
    for (x,) in bb.smallest(mgr.exist(list(pbits), pairs), [v], len(v.domain)):
        nxt = mgr.rename(mgr.let(bb.assignment({name: x}), pairs), rel.unprime)
        out[x] = frozenset(y for (y,) in bb.smallest(nxt, [v], len(v.domain)))
    return out


def needed_assumptions(sub: Subgames, game: Game, orig: dict, core: list, background: list):
    """A minimal set of assumption groups that keeps ``core`` minimal (module docstring)."""
    env = clause_ids(game, ASSUMPTIONS)
    groups: dict = {}
    for c in env:
        groups.setdefault(_group_key(orig[c]), []).append(c)
    keys = list(groups)
    cache: dict = {}

    def keeps_minimal(ks) -> bool:
        key = frozenset(ks)
        if key not in cache:
            sel = [c for k in ks for c in groups[k]]
            cache[key] = all(
                sub.realizable(sel + background + [d for d in core if d != g]) for g in core
            )
        return cache[key]

    if keeps_minimal([]):
        return []
    return [c for k in quickxplain(keeps_minimal, keys) for c in groups[k]]
