"""The GR(1) fixpoint on BDDs: the system's winning region and the data its strategy needs.

Game and semantics: ``specc.ir.game`` (Mealy: the environment picks x', the system answers y'
seeing x'). The algorithm is the GR(1) fixpoint of Piterman, Pnueli and Sa'ar (VMCAI 2006) as
presented by Bloem, Jobstmann, Piterman, Pnueli and Sa'ar, "Synthesis of Reactive(1) designs"
(JCSS 78(3), 2012), with SLUGS' fixed-point recycling (Ehlers and Raman, "Slugs: extensible
GR(1) synthesis", CAV 2016). The winning region is

    W = nu Z. AND_j mu Y. OR_i nu X. CPre( (G_j & Z') | Y' | (~A_i & X') )

with ``G_j`` the system's liveness goals and ``A_i`` the environment's (both may mention primed
variables: they are evaluated on the transition), and the controllable predecessor of a
transition set T(x, y, x', y')

    CPre(T) = forall x'. ENV_TRANS(x, y, x') -> exists y'. SYS_TRANS(x, y, x', y') & T.

An environment with no legal move makes CPre vacuously true (it loses); a system with no legal
answer makes it false (it loses). The environment's winning region, for counterstrategies, is
the dual fixpoint (``env_fixpoint``).

Relations (``Relations``)
  The clauses of each side are conjoined in a balanced tree into clusters of at most
  ``CLUSTER_NODES`` BDD nodes under dynamic reordering (monolithic with a static order).
  ``exists y'`` and ``forall x'. R -> S == ~exists x'. R & ~S`` are chains of fused relational
  products (``and_exists``), each quantifying the primed variables whose last cluster it is
  (early quantification). Safety clauses without primed variables are state invariants: they
  stay out of the products (``exists y'. SYS_INV & SYS' & T == SYS_INV & exists y'. SYS' & T``;
  the universal step becomes ``(SYS_INV | no env move) & forall x'. ENV' -> ...``, ``cpre0``).
  Same sets, smaller intermediate BDDs.

The fixpoint (``gr1_fixpoint``), and why each step is sound
  - Safety start: Z starts from the safety region S = nu S. CPre(S'), and so does every fresh
    nu X iterate. W <= S, and every X fixpoint computed against Z <= S lies in S (S | X is a
    post-fixpoint of CPre), so the X iteration from S decreases to the same greatest fixpoint.
  - Recycling: the greatest fixpoint X of (goal j, assumption i) is monotone in Z and in the Y
    it is computed with, so an X of goal j's previous Z iteration computed with a Y that
    contains the current one over-approximates the new greatest fixpoint and is a sound start
    instead of S (checked, ``Y <= Y_k``: with the under-approximated layers below, layer r of
    one round need not lie below layer r of the last). Its ``E = exists y'. SYS & ~A_i & X'``
    depends on X alone and is kept with it for the first step that starts from it.
  - Under-approximated layers (realizability only, not when the layers are recorded for a
    strategy): a layer with no recycled start would descend from S, as many steps as the
    environment needs to force ``A_i``. Instead its X is one step up from the previous layer's
    X: P_r = g_r(P_{r-1}) with g_r the layer's X step. Y grows with r, so g_{r-1} <= g_r, and
    by induction each P_r is a post-fixpoint of g_r (P <= g(P)), hence below the greatest
    fixpoint: every Y stays below the least fixpoint (chaotic iteration). When Y stops growing
    on approximations, the layer is computed exactly; Y is the least fixpoint once an exact
    layer reproduces it. Only exact X values are recycled. Applied while Z is still the safety
    region (once Z has shrunk, another round follows, which recycles only exact layers), and to
    an assumption whose last X from S took ``APPROX_MIN_STEPS`` steps or more (short descents
    gain nothing).
  - ``exists y'`` distributes over the disjunction: ``E(G_j & Z' | Y')`` is computed once per Y
    layer and reused by every X step of that layer.
  - Gauss-Seidel: Z is narrowed after every goal, not once per round (same greatest fixpoint).
    A goal whose Z has not changed since it was last solved would reproduce its Y and layers,
    and is skipped.
  - The mu Y loop stops once Y covers Z: later layers only add states outside Z, which neither
    Z & Y nor the strategy (played inside Z) can use. A layer the cut loop never reached
    starts from a recycled X only if that X's Y contains its own (else from S).
  - An assumption ``A_i`` over the current state only factors out of the X step: ``exists y'``
    and ``forall x'`` leave a current-state case split alone, so the step is
    ``ite(~A_i, CPre0(A | E(X')), CPre0(A))`` with ``A = E(G_j & Z' | Y')`` and ``CPre0(A)``
    computed once per Y layer: the universal step never sees ``~A_i``.
  - A goal that is TRUE costs one ``Z & CPre(Z')`` per round; an assumption that is TRUE makes
    the X loop one CPre (waiting on it never helps).
  - Early exit: Z only shrinks, so once an initial condition fails against Z the game is
    unrealizable; ``SynthResult`` completes the fixpoint lazily if asked for the region.

Invariants the strategy relies on (``specc.synth.strategy``): when the fixpoint returns complete,
``layers[j]`` holds the (r, i, X, Y) of the last round of goal j, computed against the final Z,
in iteration order; Z, every X and Y and the layers are exactly those of the textbook fixpoint,
the optimisations above only reach them with fewer steps (the under-approximated layers are
never recorded: Z is the textbook's, the layers of a realizability check are not kept).

Variable order (``specc.synth.options.resolve_auto``): word-level games keep a static order with
reordering off, other games get CUDD's dynamic reordering with a heuristic chosen by the game's
shape (``reorder_method``), and ``Settle`` freezes the order once a reordering no longer moves
it. The measurements behind these choices, and the levers measured and not kept, are in
``bench/NOTES.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from specc.bdd import Manager
from specc.bdd.protocol import Node
from specc.bitblast import BitBlaster
from specc.ir import SECTIONS, Game, InitMode
from specc.synth.limits import Limits
from specc.synth.options import SynthOptions


class Relations:
    """The bit-blasted game: initial conditions, partitioned transition relations, liveness."""

    def __init__(self, game: Game, mgr: Manager, opts: SynthOptions, keep_clauses: bool = False):
        """``keep_clauses``: keep each clause's BDD (``self.clauses``, per section) for
        ``set_clauses`` (sub-games); the engine itself lets them go once conjoined."""
        self.game = game
        self.mgr = mgr
        formulas = (
            [c.expr for c in game.env_safety + game.sys_safety]
            if opts.order in ("interleave", "words")
            else ()
        )
        bb = self.bb = BitBlaster(mgr, game.variables, opts.order, formulas)
        if opts.order != "split":  # sift each bit together with its primed copy
            for v in game.variables:
                for a, b in zip(bb.bits[v.name], bb.pbits[v.name]):
                    mgr.group([a, b])
        ins, outs = game.inputs, game.outputs
        self.inputs, self.outputs = ins, outs
        self.X = bb.bit_names(ins, False)
        self.Y = bb.bit_names(outs, False)
        self.Xp = bb.bit_names(ins, True)
        self.Yp = bb.bit_names(outs, True)
        self.XY = self.X + self.Y
        self.prime = bb.prime_map
        self.unprime = bb.unprime_map

        self.dom_x = mgr.conj(bb.domain(v, False) for v in ins)
        self.dom_y = mgr.conj(bb.domain(v, False) for v in outs)
        self.dom_xp = mgr.conj(bb.domain(v, True) for v in ins)
        self.dom_yp = mgr.conj(bb.domain(v, True) for v in outs)
        self._primed = set(self.Xp) | set(self.Yp)
        self.limit = cluster_limit(opts)
        # the safety clauses in one walk: the same formula list as the order's
        # (specc.bitblast.dag keeps its node list)
        safety = [c.expr for c in game.env_safety + game.sys_safety]
        both = bb.lower_many(safety, what="safety clause")
        n_env = len(game.env_safety)
        lowered = {"env_safety": both[:n_env], "sys_safety": both[n_env:]}
        for s in SECTIONS:
            if s not in lowered:
                lowered[s] = bb.lower_many(
                    [c.expr for c in getattr(game, s)], what=s.replace("_", " ")
                )
        self.clauses = lowered if keep_clauses else None
        self.set_clauses(**lowered)

    def set_clauses(
        self, env_init, sys_init, env_safety, sys_safety, env_liveness, sys_liveness
    ) -> None:
        """The relations of these clause BDDs (one list per section): the initial conditions
        with the ranges, the safety split into state invariants and clustered moves, the
        liveness (TRUE when a section is empty). Sub-games of one game reuse its BDDs this
        way (``specc.analysis.subgame``)."""
        mgr = self.mgr
        self.env_init = mgr.conj(list(env_init) + [self.dom_x])
        self.sys_init = mgr.conj(list(sys_init) + [self.dom_y])
        env_parts = [p for p in list(env_safety) + [self.dom_xp] if p != mgr.true]
        sys_parts = [p for p in list(sys_safety) + [self.dom_yp] if p != mgr.true]
        # state invariants: safety clauses with no primed variable (``robx < obsx | ...``)
        # constrain the current state only and are applied outside the relational products
        # (module doc)
        self.env_inv, self.env_parts = self._split(env_parts)
        self.sys_inv, self.sys_parts = self._split(sys_parts)
        self.env_live = list(env_liveness) or [mgr.true]
        self.sys_live = list(sys_liveness) or [mgr.true]
        self.cluster(self.limit)

    def _split(self, parts):
        mgr = self.mgr
        moves = mgr.depends_on(parts, self._primed)
        inv = [p for p, m in zip(parts, moves) if not m]
        return mgr.conj(inv), [p for p, m in zip(parts, moves) if m]

    def cluster(self, limit: int) -> None:
        mgr = self.mgr
        self.env_clusters = _clusters(mgr, self.env_parts, limit)
        self.sys_clusters = _clusters(mgr, self.sys_parts, limit)
        self.env_sched = _schedule(mgr, self.env_clusters, set(self.Xp))
        self.sys_sched = _schedule(mgr, self.sys_clusters, set(self.Yp))
        # forall x'. ENV -> SYS_INV & s == (SYS_INV | no env move) & forall x'. ENV -> s
        self.guard = self.sys_inv | ~_chain(mgr, mgr.true, self.env_sched)
        self._env_trans = None
        self._sys_trans = None

    @property
    def env_trans(self):
        if self._env_trans is None:
            self._env_trans = self.mgr.conj(self.env_clusters + [self.env_inv])
        return self._env_trans

    @property
    def sys_trans(self):
        if self._sys_trans is None:
            self._sys_trans = self.mgr.conj(self.sys_clusters + [self.sys_inv])
        return self._sys_trans

    def relation_nodes(self) -> tuple[int, int]:
        return (
            self.mgr.shared_size(self.env_clusters + [self.env_inv]),
            self.mgr.shared_size(self.sys_clusters + [self.sys_inv]),
        )

    # ---- the predecessor operators ------------------------------------------------------
    def esys0(self, t):
        """exists y'. SYS_TRANS & t, without the system's state invariant (``cpre0``)."""
        return _chain(self.mgr, t, self.sys_sched)

    def esys(self, t):
        """exists y'. SYS_TRANS & t."""
        return self.sys_inv & self.esys0(t)

    def forall_env(self, s):
        """forall x'. ENV_TRANS -> s   ( = ~exists x'. ENV_TRANS & ~s )."""
        return ~self.env_inv | ~_chain(self.mgr, ~s, self.env_sched)

    def cpre0(self, s0):
        """``forall_env(SYS_INV & s0)``: the universal step on an ``esys0`` value."""
        return ~self.env_inv | (self.guard & ~_chain(self.mgr, ~s0, self.env_sched))

    def cpre(self, t):
        return self.cpre0(self.esys0(t))

    def epre(self, w):
        """exists x'. ENV_TRANS & forall y'. SYS_TRANS -> w (the environment's predecessor)."""
        inner = ~self.esys(~w)
        return self.env_inv & _chain(self.mgr, inner, self.env_sched)

    def primed(self, u):
        return self.mgr.rename(u, self.prime)


# Cluster bound under dynamic reordering (bench/NOTES.md: factory_assembly's relations are built
# while sifting, and clusters of this size keep that cheap without slowing AMBA). Static orders
# keep monolithic relations.
CLUSTER_NODES = 5_000


def cluster_limit(opts: SynthOptions) -> int:
    return CLUSTER_NODES if opts.reorder == "dynamic" else 0


def _clusters(mgr: Manager, parts: list, limit: int) -> list:
    """Conjoin ``parts`` in a balanced tree (as ``Manager.conj``), except that a product above
    ``limit`` nodes is not formed: its two operands stay separate clusters. When every product
    fits, this is exactly the monolithic balanced conjunction."""
    if not parts:
        return []
    if limit <= 0:
        return [mgr.conj(parts)]
    xs, full = list(parts), [False] * len(parts)
    merged = True
    while merged and len(xs) > 1:
        merged = False
        nxt, nfull = [], []
        k = 0
        while k < len(xs):
            if k + 1 < len(xs) and not full[k] and not full[k + 1]:
                u = xs[k] & xs[k + 1]
                if u.dag_size <= limit:
                    nxt.append(u)
                    nfull.append(False)
                    merged = True
                else:
                    nxt += [xs[k], xs[k + 1]]
                    nfull += [True, True]
                k += 2
            else:
                nxt.append(xs[k])
                nfull.append(full[k])
                k += 1
        xs, full = nxt, nfull
    return xs


def _schedule(mgr: Manager, clusters: list, qvars: set):
    """Early quantification: (vars quantified before the chain, [(cluster, vars), ...])."""
    supports = [mgr.support(c) & qvars for c in clusters]
    last = {}
    for k, s in enumerate(supports):
        for v in s:
            last[v] = k
    pre = qvars - set(last)
    steps = [(c, {v for v, k2 in last.items() if k2 == k}) for k, c in enumerate(clusters)]
    return (pre, steps)


def _chain(mgr: Manager, t, sched):
    pre, steps = sched
    if pre:
        t = mgr.exist(pre, t)
    for c, q in steps:
        t = mgr.and_exists(t, c, q)
    return t


@dataclass
class Fixpoint:
    """What the solver keeps: the winning region and, per goal j, the strategy data."""

    Z: Node
    # per goal j: list of (r, i, X_{r,i}, Y_{r-1}) for the final Z, in iteration order
    layers: list = field(default_factory=list)
    iterations: int = 0
    cpre_steps: int = 0
    realizable: bool = False
    complete: bool = True  # False if stopped early (unrealizable detected)
    approx_steps: int = 0  # CPre steps that under-approximated a layer's X (module note)
    stalls: int = 0  # layers redone exactly after the approximations stopped growing


def init_ok(rel: Relations, Z, mode: InitMode) -> bool:
    mgr = rel.mgr
    if mode is InitMode.SLUGS:
        # forall x. env_init -> exists y. sys_init & Z
        good = mgr.and_exists(rel.sys_init, Z, rel.Y)
        return (rel.env_init & ~good) == mgr.false
    # every (x, y) in both inits is winning
    return (rel.env_init & rel.sys_init & ~Z) == mgr.false


# the under-approximated layers of the realizability fixpoint (module note); a switch for A/B
APPROX_LAYERS = True
# a layer's X is under-approximated only for an assumption whose last X from top took at least
# this many CPre steps. Measured (CPre steps, exact / threshold 3 / threshold 6): AMBA 3 220 /
# 256 / 220 and AMBA 4 245 / 279 / 245 (short descents, approximations that stall), navgen
# 8x10 two obstacles 593 / 323 / 400, robot_grid_gr_1 777 / 729 / 755, gr_2 2377 / 2285 / 2437
APPROX_MIN_STEPS = 6


def gr1_fixpoint(
    rel: Relations, opts: SynthOptions, lim: Limits, record: bool, early_exit: bool
) -> Fixpoint:
    """The system's winning region Z (module note), with the layers of the last round."""
    mgr = rel.mgr
    n_goals, n_asm = len(rel.sys_live), len(rel.env_live)
    # safety start: Z and every fresh nu X iterate start from S = nu S. CPre(S')
    Z = mgr.true
    steps = 0
    while True:
        lim.check("fixpoint: safety region")
        Zn = Z & rel.cpre(rel.primed(Z))
        steps += 1
        if Zn == Z:
            break
        Z = Zn
        if early_exit and not init_ok(rel, Z, opts.init):
            return Fixpoint(Z, [None] * n_goals, 0, steps, False, complete=False)
    top = Z
    # per (goal, assumption), per Y layer of its last round: (X, E, Y) with the layer's greatest
    # fixpoint X, E = exists y'. SYS & ~A_i & X' (or None) and the Y it was computed with; None
    # for an under-approximated X (not a sound start)
    recycled: dict = {}
    E_top: dict = {}  # per assumption: exists y'. SYS & ~A_i & top'
    layers = [None] * n_goals
    # per goal, the Z it was last computed against: a goal whose Z has not changed since
    # would reproduce the same Y (already >= Z) and the same layers, so it is skipped
    last_Z: list = [None] * n_goals
    # Z = S is a fixpoint of Z & CPre(Z'): a goal that always holds is solved already
    for j, g in enumerate(rel.sys_live):
        if g == mgr.true:
            last_Z[j] = Z
            layers[j] = [] if record else None
    # an assumption over the current state only (no primed variable) factors out of the X step:
    # exists y' and forall x' do not touch it (module note)
    primed_bits = set(rel.Xp) | set(rel.Yp)
    factored = [not (mgr.support(a) & primed_bits) for a in rel.env_live]
    # layers without a recycled start are under-approximated unless the layers are recorded
    # for a strategy (module note)
    approx = APPROX_LAYERS and not record
    top_steps: dict = {}  # per (goal, assumption): CPre steps of its last X from top
    n_approx = 0  # X values under-approximated (one step up instead of a greatest fixpoint)
    n_stalls = 0  # layers redone exactly after the approximations stopped growing
    it = 0
    round_steps = []
    while True:
        it += 1
        round_steps.append(steps)
        Z_old = Z
        for j in range(n_goals):
            if last_Z[j] is not None and last_Z[j] == Z:
                continue
            last_Z[j] = Zc = Z
            Zp = rel.primed(Zc)
            if rel.sys_live[j] == mgr.true:
                # a goal that always holds: the system only has to stay in Z (safety);
                # Z & CPre(Z') narrows Z soundly and has the same greatest fixpoint
                lim.check(f"fixpoint round {it}, goal {j + 1}/{n_goals} (safety)")
                Z = Z & rel.cpre(Zp)
                steps += 1
                layers[j] = [] if record else None
                if early_exit and not init_ok(rel, Z, opts.init):
                    return Fixpoint(Z, layers, it, steps, False, complete=False)
                continue
            GZ = rel.sys_live[j] & Zp
            Y = mgr.false
            r = 0
            rec = [] if record else None
            last: list = [None] * n_asm  # per assumption: (X, E) of the previous layer
            exact = True  # layer 0, and a layer after a stall, are computed exactly
            A_of = None  # the Y that A was computed with (a stalled layer is redone with it)
            while True:
                if A_of is not Y:
                    A_of = Y
                    # exists y' distributes over the disjunction
                    A = rel.esys0(GZ | rel.primed(Y))
                    CA = None  # cpre0(A): the step where the assumption holds (factored)
                layer = []  # per assumption: (X, E, whether X is the greatest fixpoint)
                for i in range(n_asm):
                    key = (j, i)
                    prev = recycled.get(key, ())
                    nA = ~rel.env_live[i]
                    fac = factored[i]
                    if nA != mgr.false and fac and CA is None:
                        CA = rel.cpre0(A)
                    # a layer computed with a Y above this one (and a larger Z) has the larger
                    # greatest fixpoint: a sound start (module note); the same layer of the
                    # last round first, a later one only when this layer is not approximated
                    # (a start far above costs as many steps as S)
                    X, E = None, None
                    cut = (
                        approx
                        and not exact
                        and Zc == top
                        and top_steps.get(key, 0) >= APPROX_MIN_STEPS
                    )
                    for k in range(max(0, min(r, len(prev) - 1)), len(prev)):
                        if prev[k] is not None and (Y & ~prev[k][2]) == mgr.false:
                            X, E, _ = prev[k]
                            break
                        if cut:
                            break
                    if X is None:
                        X, E = top, E_top.get(i)
                    if X is top and cut:
                        # no over-approximation to start from: one step up from the
                        # previous layer's X, a post-fixpoint below the greatest (module note)
                        X, E = last[i]
                        lim.check(f"fixpoint round {it}, goal {j + 1}/{n_goals}, Y step {r + 1}")
                        if E is None:
                            E = rel.esys0(rel.primed(X) if fac else nA & rel.primed(X))
                        X = mgr.ite(nA, rel.cpre0(A | E), CA) if fac else rel.cpre0(A | E)
                        steps += 1
                        n_approx += 1
                        layer.append((X, None, False))
                        continue
                    if nA == mgr.false:
                        # an assumption that always holds: waiting never helps, one step
                        lim.check(f"fixpoint round {it}, goal {j + 1}/{n_goals}, Y step {r + 1}")
                        X = CA = rel.cpre0(A) if CA is None else CA
                        E = None
                        steps += 1
                    else:
                        from_top, steps0 = X is top, steps
                        while True:
                            lim.check(
                                f"fixpoint round {it}, goal {j + 1}/{n_goals}, "
                                f"Y step {r + 1}, assumption {i + 1}/{n_asm}"
                            )
                            # E = exists y'. SYS & ~A_i & X' (factored: of X' alone)
                            # depends on X alone: the first step from a recycled X (or from
                            # top) reuses the E computed with it
                            if E is None:
                                E = rel.esys0(rel.primed(X) if fac else nA & rel.primed(X))
                                if X is top:
                                    E_top[i] = E
                            if fac:
                                Xn = mgr.ite(nA, rel.cpre0(A | E), CA)
                            else:
                                Xn = rel.cpre0(A | E)
                            steps += 1
                            if Xn == X:
                                break
                            X = Xn
                            E = None
                        if from_top:
                            top_steps[key] = steps - steps0
                    layer.append((X, E, True))
                Ynew = mgr.disj([X for X, _, _ in layer])
                if Ynew == Y and not all(ok for _, _, ok in layer):
                    # the under-approximations stalled: the exact layer decides
                    exact = True
                    n_stalls += 1
                    continue
                for i, (X, E, ok) in enumerate(layer):
                    # only greatest fixpoints are sound starts for the next round
                    recycled.setdefault(("new", j, i), []).append((X, E, Y) if ok else None)
                    last[i] = (X, E)
                    if record:
                        rec.append((r, i, X, Y))
                exact = False
                if Ynew == Y:
                    break
                Y = Ynew
                r += 1
                if (Zc & ~Y) == mgr.false:
                    # Y already covers Z: further layers only add states outside Z, which
                    # neither the update Z & Y nor the strategy (played inside Z) can use
                    break
            for i in range(n_asm):
                recycled[(j, i)] = recycled.pop(("new", j, i))
            layers[j] = rec
            Z = Z & Y  # Gauss-Seidel: narrowed after every goal
            if early_exit and not init_ok(rel, Z, opts.init):
                return Fixpoint(Z, layers, it, steps, False, complete=False)
        if Z == Z_old:
            break
    fp = Fixpoint(Z, layers, it, steps, init_ok(rel, Z, opts.init))
    fp.approx_steps = n_approx
    fp.stalls = n_stalls
    fp.round_steps = [b - a for a, b in zip(round_steps, round_steps[1:] + [steps])]
    return fp


@dataclass
class EnvFixpoint:
    """The environment's winning region by the dual fixpoint, with its strategy data.

    stages[k] = (Zbar_{k-1}, [per goal j: (Ybar_{k,j}, [per assumption i: [Xbar layers]])])
    """

    W: Node
    stages: list


def env_fixpoint(rel: Relations, lim: Limits) -> EnvFixpoint:
    """Wbar = mu Zb. OR_j nu Yb. AND_i mu Xb. EPre( (~G_j | Zb') & Yb' & (A_i | Xb') )."""
    mgr = rel.mgr
    n_goals, n_asm = len(rel.sys_live), len(rel.env_live)
    Zb = mgr.false
    stages = []
    k = 0
    while True:
        k += 1
        Zbp = rel.primed(Zb)
        per_goal = []
        Znew = Zb
        for j in range(n_goals):
            V = ~rel.sys_live[j] | Zbp
            Yb = mgr.true
            while True:
                Ybp = rel.primed(Yb)
                VY = V & Ybp
                Ynew = mgr.true
                lays_i = []
                for i in range(n_asm):
                    Xb = mgr.false
                    lays = []
                    while True:
                        lim.check(f"counterstrategy stage {k}, goal {j + 1}/{n_goals}")
                        Xn = rel.epre(VY & (rel.env_live[i] | rel.primed(Xb)))
                        if Xn == Xb:
                            break
                        lays.append(Xn)
                        Xb = Xn
                    lays_i.append(lays)
                    Ynew = Ynew & Xb
                if Ynew == Yb:
                    break
                Yb = Ynew
            per_goal.append((Yb, lays_i))
            Znew = Znew | Yb
        stages.append((Zb, per_goal))
        if Znew == Zb:
            stages.pop()
            break
        Zb = Znew
    return EnvFixpoint(Zb, stages)
