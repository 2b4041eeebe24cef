"""The GR(1) fixpoint (Piterman, Pnueli, Sa'ar 2006; Bloem et al., JCSS 2012) on BDDs.

Semantics: ``specc.ir.game`` (Mealy: the environment picks x', the system answers y' seeing x').
The system's winning region is

    W = nu Z. AND_j mu Y. OR_i nu X. CPre( (G_j & Z') | Y' | (~A_i & X') )

where ``G_j`` are the system liveness formulas and ``A_i`` the environment's (both may mention
primed variables: they are evaluated on the transition), and the controllable predecessor of a
transition set T(x, y, x', y') is

    CPre(T) = forall x'. ENV_TRANS(x, y, x') -> exists y'. SYS_TRANS(x, y, x', y') & T.

An environment with no legal move makes CPre vacuously true (it loses); a system with no legal
answer makes it false (it loses).

Implementation (``algorithm="recycle"``, the default):

- Partitioned transition relations: the clauses of each side are conjoined in a balanced tree
  into clusters of at most ``cluster_nodes`` BDD nodes (monolithic when everything fits);
  ``exists y'`` (and ``exists x'`` for the universal step, ``forall x'. R -> S == ~exists x'. R
  & ~S``) is applied by a chain of fused relational products (``and_exists``), each quantifying
  the primed variables whose last cluster it is (early quantification).
- State invariants: safety clauses that mention no primed variable (``robx < obsx | ...``)
  constrain the current state only. They stay out of the relational products: with
  SYS = SYS_INV(x, y) & SYS', ``exists y'. SYS & T == SYS_INV & exists y'. SYS' & T``, and the
  universal step of such a value is ``(SYS_INV | no env move) & forall x'. ENV' -> ...``
  (``cpre0``); an environment invariant turns into ``~ENV_INV | ...``. Same sets, smaller
  intermediate BDDs (CPU s, fresh processes, alternating before/after): moving_obstacle_32x32_11
  1.47-1.77 -> 0.77-1.09 (peak nodes 104,693 -> 53,292), 32x32_12 2.1-2.5 -> 1.2-1.5, 24x24_8
  0.74-1.21 -> 0.42-0.47, amba_gr1_5 3.8-4.3 -> 1.78-1.85, amba_gr1_4 1.10-1.13 -> 0.58-1.08;
  amba_gr1_3 0.48-0.52 -> 0.51-0.61 (its order no longer settles under the 5% rule); games
  without invariants (robot_grid, gridgame) are unchanged.
- ``exists y'`` distributes over the disjunction in T: ``E(G_j & Z' | Y')`` is computed once per
  Y iteration and reused by every X iteration; each X step costs one ``E(~A_i & X')`` and one
  universal step.
- Fixpoint iterate recycling (as SLUGS): every nu X iterate is monotone in Z, so the X of
  (goal j, assumption i, Y-iteration r) from the previous Z iteration is a sound starting point
  (an over-approximation of the new greatest fixpoint) instead of TRUE.
- Safety start: Z starts from the system's safety region S = nu S. CPre(S') instead of TRUE,
  and every fresh nu X iterate (first round, or a Y layer the previous round never reached)
  starts from S. Sound because W <= S, and every X fixpoint computed against Z <= S lies in S
  (S | X is a post-fixpoint of CPre), so the X iteration from S is decreasing and reaches the
  same greatest fixpoint: Z, every X, Y and the recorded layers are unchanged, only cheaper to
  reach (robot_grid_gr_1 1,636 -> 777 CPre steps, gr_2 4,412 -> 2,563, gr_3 7,876 -> 5,138).
  The initial condition is checked after every step of it (early exit), and goals that
  always hold count as solved against S (no confirming step: safety games keep their count).
- Skip unchanged goals: a goal whose Z is the one it was last solved against would reproduce
  the same Y (already >= Z) and layers, so it is not recomputed (robot_grid_gr_3 5,138 -> 4,700
  steps, amba_gr1_4 257 -> 245, amba_gr1_5 334 -> 310).
- E reuse: ``E = exists y'. SYS & ~A_i & X'`` depends on X alone, so the E that confirmed a
  recycled X (and the E of the safety region, per assumption) is kept with it and reused by
  the first step that starts from it (robot_grid_gr_2 2,585 -> 2,171 ``esys`` calls, 1.18 ->
  1.10 CPU s; AMBA 3 259 -> 183 calls but the same esys time: the repeats were cache hits).
- Gauss-Seidel outer loop: Z is narrowed after every goal, not once per round (same greatest
  fixpoint, fewer rounds).
- Early exit: Z only shrinks, so once an initial condition fails against Z the game is
  unrealizable (the solver stops there; the counterstrategy comes from the dual fixpoint).
- The mu Y loop stops as soon as Y covers Z (later layers only add states outside Z, which
  neither Z & Y nor the strategy can use); recycling then starts X from TRUE for the layers the
  cut loop never computed.
- A system goal that is TRUE (pure safety games, SLUGS' generated benchmarks) costs one
  ``Z & CPre(Z')`` per round instead of a nested loop; an environment assumption that is TRUE
  makes the X loop a single CPre (waiting on it never helps).
- Reordering (measured on the shared benchmarks, see the engine's benchmark note): ``"auto"``
  (default) keeps the static order with reordering off when at least half of the state bits
  belong to word-level integer/enum variables of 3+ bits (grid games: their blocked order,
  most significant bit first, was 2-4x faster than any sifted order), and otherwise uses CUDD's
  dynamic sifting (AMBA, robot_grid, SLUGS' bit-level benchmarks: 5-15x faster than the
  declared order, and 1.5-6x faster than sifting once and freezing), except SLUGS' bit-level
  games where at least half of the bits belong to bit groups (``x@0.0.23``, ``x@1``, ...) that
  ``specc.bitblast.order`` interleaves with a compared partner: those keep that interleaved
  order with reordering off (moving_obstacle: 1.6-2.4x faster than sifting). ``"dynamic"``,
  ``"sift-once-then-freeze"`` (sift after building the relations, then freeze) and ``"off"``
  force one policy. Under dynamic reordering, ``reorder_method="auto"`` picks CUDD's plain
  sifting for games with more output than input bits (AMBA: amba_gr1_3 0.76-1.02 -> 0.60-0.61
  CPU s, amba_gr1_4/5 within noise) and lazy sifting otherwise (robot_grid_gr_2 0.99-1.05 with
  lazy, 1.28-1.48 with plain sifting); numbers in ``solve()``.
- Settling (``reorder_settle``, under dynamic reordering): once a reordering during the fixpoint
  moves the order by less than 5% (normalised Spearman footrule against the order after the
  previous reordering), reordering is turned off; it is turned back on if the live nodes grow
  8x past their number at that moment (``_Settle``). On AMBA the order is settled after a few
  steps and later sifts only cost time: amba_gr1_3 fixpoint with the order frozen after 6
  steps 0.43-0.46 vs 0.59-0.91 CPU s sifting throughout (same run; freezing after 3 steps
  instead: 2.4-3.5 s, which is why the trigger is the order, not a step count); amba_gr1_4
  1.31-1.55 vs 1.86-2.01, amba_gr1_5 4.2-5.1 vs 4.5-6.6, amba_gr1_6 6.4 vs 7.7. robot_grid
  (lazy sifting keeps moving the order) and factory never settle or settle late: the same
  reorderings, times within noise (robot_grid_gr_2 1.08-1.15 vs 1.07-1.35).

Timing on the development VM: CPU seconds of identical work (same steps, same peak nodes,
fixed hash seed) vary by up to 2x between runs (amba_gr1_3: 0.50-1.08 s in six runs) with the
machine otherwise idle and no steal time; compare alternating runs in the same period, min and
median of several.

Measured and not kept (CPU s, same run, on robot_grid, AMBA, moving_obstacle, factory): renaming
by ``Cudd_bddSwapVariables`` or ``Cudd_bddVarMap`` instead of dd's vector compose (within noise:
profiles charged renames with the sifting they triggered); CUDD computed-table sizes 2^16-2^22
(none better, 2^22 up to 40% slower); ``max_growth`` 1.05-1.5, ``max_swaps``, ``max_vars``
(noise); CUDD's window permutation (window2/3/4) instead of sifting (AMBA 3: the same 0.6 s);
polling ``len(bdd)`` after every step (CUDD's count empties its death row of freed nodes: AMBA 3
0.52 -> 0.93 s, hence ``Manager.live_nodes``); the FORCE hypergraph order (Aloul et al. 2003)
over the clauses' supports as a static order (AMBA 3: 18.6 s with reordering off, 0.60 with
sifting from it: no better than the declared order); sifting only between fixpoint steps
(moving_obstacle_32x32_11 4.0 -> 2.8, but robot_grid_gr_1 1.4 -> 2.4-3.0 and AMBA 3 1.1 ->
1.2-1.9); turning sifting off after the first 3-15 steps (mixed, 0.6-1.3x); building the
relations with sifting off (factory_assembly did not finish in 10 minutes); cluster bounds below
1,000 nodes (robot_grid_gr_1 3x slower at 100). Also not kept (fixpoint levers, AMBA 3 unless
named): keeping a layer's X when its ``A = E(G&Z' | Y')`` equals the previous round's (never
equal on robot_grid 1/2 or AMBA 3: no step saved); quantifying the primed variables no cluster
mentions inside the first product instead of a separate ``exist`` (fixpoint 1.37-1.44 vs
0.94-1.30 s); ``~A_i & E(X')`` instead of ``E(~A_i & X')`` when ``A_i`` is unprimed (min 1.25 vs
1.03); restricting the argument of ``E`` to the safety region (7.6-8.6 vs 1.1-1.2); clusters of
700 or 300 nodes (AMBA 3 0.88 -> 1.32 / 1.15, AMBA 4 1.86 -> 2.53 / 2.80); raising CUDD's
next-reordering threshold after the build (50k nodes: 1.2-1.5 vs 0.78-1.04; 200k: 6.3-7.0;
lowering it to 4,000: 1.4).

``algorithm="plain"`` is the benchmark baseline: monolithic relations, one fused product per
CPre, no iterate reuse, Jacobi outer loop, dynamic sifting on.
"""

from __future__ import annotations

import os
import sys
import time
from dataclasses import dataclass, field

from specc.bdd import Manager
from specc.bitblast import BitBlaster
from specc.diagnostics import Diagnostic, SpeccError
from specc.ir import Game, InitMode


@dataclass
class SynthOptions:
    init: InitMode = InitMode.SLUGS
    strategy: str = "explicit"  # "none" | "symbolic" | "explicit"
    bias_for_action: bool = False
    backend: str = "cudd"  # "cudd" | "autoref"
    timeout: float | None = None
    node_limit: int | None = None
    progress: bool | None = None
    reorder: str = "auto"  # | "dynamic" | "sift-once-then-freeze" | "off"  (see module doc)
    algorithm: str = "recycle"  # | "plain" (benchmark baseline)
    order: str = "blocked"  # static variable order, see specc.bitblast.ORDERS
    # 0: monolithic relations; >0: cluster size bound; None: CLUSTER_NODES under dynamic
    # reordering, else monolithic (see CLUSTER_NODES)
    cluster_nodes: int | None = None
    reorder_method: str = "auto"  # CUDD's heuristic for dynamic reordering, see solve()
    # under dynamic reordering, freeze the order once a reordering moves it by less than this
    # (normalised footrule distance to the previous one; 0: never freeze), and thaw it when the
    # live nodes grow beyond reorder_regrow x their number at freezing (module doc)
    reorder_settle: float = 0.05
    reorder_regrow: float = 8.0
    reorder_growth: float = 2.0  # "managed": sift when live nodes exceed growth x last size
    reorder_min_nodes: int = 20_000  # ... and this many nodes
    group_primes: bool = True  # sift each bit together with its primed copy (CUDD groups)
    distribute: bool = True  # exists y' over the disjunction: reuse E(G&Z' | Y') per Y step
    counterstrategy: bool = True  # compute the counterstrategy when unrealizable
    reuse_e: bool = True  # reuse exists y'. SYS & ~A_i & X' of a recycled X (module doc)
    skip_unchanged: bool = True  # skip a goal whose Z did not change since it was last solved
    safety_start: bool = True  # start Z and fresh X iterates from nu S. CPre(S') (module doc)
    max_explicit_nodes: int | None = 5_000_000


class _Limits:
    def __init__(self, opts: SynthOptions, mgr: Manager, t0: float):
        self.opts = opts
        self.mgr = mgr
        self.t0 = t0
        self.deadline = None if opts.timeout is None else t0 + opts.timeout
        prog = opts.progress
        if prog is None:
            prog = sys.stderr.isatty() and not os.environ.get("SPECC_NO_PROGRESS")
        self.progress = bool(prog)
        self._last = 0.0
        self.peak = 0
        self._counter = 0

    managed = False  # sift between fixpoint steps when the live nodes grow (reorder="managed")
    reorder_base = 0
    reorders = 0

    settle = None  # a _Settle while dynamic reordering may freeze (SynthOptions.reorder_settle)

    def start_managed(self) -> None:
        self.managed = True
        self.reorder_base = self.mgr.node_count()

    def check(self, what: str) -> None:
        self._counter += 1
        if self.settle is not None:
            self.settle.poll()
        if self.managed:
            n = self.mgr.live_nodes()
            if n > self.opts.reorder_growth * max(self.reorder_base, self.opts.reorder_min_nodes):
                self.mgr.reorder()
                self.reorders += 1
                self.reorder_base = self.mgr.node_count()
        now = time.perf_counter()
        if self.deadline is not None and now > self.deadline:
            self._clear()
            raise SpeccError(
                Diagnostic(
                    "E0901",
                    f"synthesis timed out after {self.opts.timeout:g} s ({what})",
                    help="raise --timeout, or simplify the specification",
                )
            )
        if self.opts.node_limit is not None or self.progress or self._counter % 64 == 0:
            n = self.mgr.live_nodes()
            if n > self.peak:
                self.peak = n
            if self.opts.node_limit is not None and n > self.opts.node_limit:
                self._clear()
                raise SpeccError(
                    Diagnostic(
                        "E0902",
                        f"BDD node limit of {self.opts.node_limit} exceeded ({n} nodes, {what})",
                        help="raise --node-limit, or simplify the specification",
                    )
                )
            if self.progress and now - self._last > 0.25:
                self._last = now
                sys.stderr.write(f"\r\x1b[Kspecc: {what}  nodes {n}  {now - self.t0:.1f} s")
                sys.stderr.flush()

    def _clear(self):
        if self.progress:
            sys.stderr.write("\r\x1b[K")
            sys.stderr.flush()

    def done(self):
        self._clear()


class _Settle:
    """Dynamic reordering that freezes once the order has settled, and thaws on growth.

    Polled after every fixpoint step: when CUDD has reordered since the last poll, the new
    order of ``names`` is compared with the order after the previous reordering (Spearman's
    footrule, normalised by its maximum n^2/2); below ``threshold`` the order is frozen. While
    frozen, live nodes above ``regrow`` x their number at freezing turn reordering back on."""

    def __init__(self, mgr: Manager, names: list, method: str, threshold: float, regrow: float):
        self.mgr, self.names, self.method = mgr, names, method
        self.threshold, self.regrow = threshold, regrow
        self.count = mgr.reorderings()
        self.prev = self._levels()
        self.frozen_nodes = None
        self.freezes = 0
        self.thaws = 0

    def _levels(self) -> list:
        order = sorted(self.names, key=self.mgr.level_of)
        pos = {n: k for k, n in enumerate(order)}
        return [pos[n] for n in self.names]

    def poll(self) -> None:
        mgr = self.mgr
        if self.frozen_nodes is not None:
            if mgr.live_nodes() > self.regrow * self.frozen_nodes:
                mgr.set_reordering(True, self.method)
                self.frozen_nodes = None
                self.thaws += 1
                self.count = mgr.reorderings()
            return
        n = mgr.reorderings()
        if n == self.count:
            return
        self.count = n
        cur = self._levels()
        k = len(cur)
        moved = sum(abs(a - b) for a, b in zip(cur, self.prev)) / max(1.0, k * k / 2)
        self.prev = cur
        if moved < self.threshold:
            mgr.set_reordering(False)
            self.frozen_nodes = max(1, mgr.live_nodes())
            self.freezes += 1


class Relations:
    """The bit-blasted game: initial conditions, partitioned transition relations, liveness."""

    def __init__(self, game: Game, mgr: Manager, opts: SynthOptions):
        self.game = game
        self.mgr = mgr
        formulas = (
            [c.expr for c in game.env_safety + game.sys_safety]
            if opts.order == "interleave"
            else ()
        )
        bb = self.bb = BitBlaster(mgr, game.variables, opts.order, formulas)
        if opts.group_primes and opts.order != "split":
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

        def lower(section):
            clauses = getattr(game, section)
            return bb.lower_many([c.expr for c in clauses], what=section.replace("_", " "))

        dom_x = mgr.conj(bb.domain(v, False) for v in ins)
        dom_y = mgr.conj(bb.domain(v, False) for v in outs)
        dom_xp = mgr.conj(bb.domain(v, True) for v in ins)
        dom_yp = mgr.conj(bb.domain(v, True) for v in outs)
        self.dom_x, self.dom_y = dom_x, dom_y
        self.env_init = mgr.conj(lower("env_init") + [dom_x])
        self.sys_init = mgr.conj(lower("sys_init") + [dom_y])
        env_parts = [p for p in lower("env_safety") + [dom_xp] if p != mgr.true]
        sys_parts = [p for p in lower("sys_safety") + [dom_yp] if p != mgr.true]
        # state invariants: safety clauses with no primed variable (``robx < obsx | ...``)
        # constrain the current state only and are applied outside the relational products
        # (module doc); the plain baseline keeps them inside
        primed = set(self.Xp) | set(self.Yp)

        def split(parts):
            if opts.algorithm == "plain":
                return mgr.true, parts
            moves = [bool(mgr.support(p) & primed) for p in parts]
            inv = [p for p, m in zip(parts, moves) if not m]
            return mgr.conj(inv), [p for p, m in zip(parts, moves) if m]

        self.env_inv, self.env_parts = split(env_parts)
        self.sys_inv, self.sys_parts = split(sys_parts)
        self.env_live = lower("env_liveness") or [mgr.true]
        self.sys_live = lower("sys_liveness") or [mgr.true]
        self.cluster(cluster_limit(opts))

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


# Cluster bound under dynamic reordering, measured (CPU s, same run): factory_assembly_5x5_2_0
# 1.26 monolithic (16k-node relation, most of it sifting while conjoining) -> 0.54, its 7x5
# sibling 14.9 -> 1.8; AMBA 4/5 and robot_grid unchanged or within noise (their relations are
# smaller). 2,000 was faster still on factory (0.41, 1.0) but slowed AMBA 5 from 5.4 to 11.1 s;
# 10,000: 0.94 and 3.0. Static orders (grid games) keep monolithic relations: gridgame was
# measured that way and clustering did not help it.
CLUSTER_NODES = 5_000


def cluster_limit(opts: SynthOptions) -> int:
    if opts.cluster_nodes is not None:
        return opts.cluster_nodes
    if opts.algorithm == "plain" or opts.reorder != "dynamic":
        return 0
    return CLUSTER_NODES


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

    Z: object
    # per goal j: list of (r, i, X_{r,i}, Y_{r-1}) for the final Z, in iteration order
    layers: list = field(default_factory=list)
    iterations: int = 0
    cpre_steps: int = 0
    realizable: bool = False
    complete: bool = True  # False if stopped early (unrealizable detected)


def init_ok(rel: Relations, Z, mode: InitMode) -> bool:
    mgr = rel.mgr
    if mode is InitMode.SLUGS:
        # forall x. env_init -> exists y. sys_init & Z
        good = mgr.and_exists(rel.sys_init, Z, rel.Y)
        return (rel.env_init & ~good) == mgr.false
    # every (x, y) in both inits is winning
    return (rel.env_init & rel.sys_init & ~Z) == mgr.false


def gr1_fixpoint(
    rel: Relations, opts: SynthOptions, lim: _Limits, record: bool, early_exit: bool
) -> Fixpoint:
    mgr = rel.mgr
    plain = opts.algorithm == "plain"
    n_goals, n_asm = len(rel.sys_live), len(rel.env_live)
    Z = mgr.true
    top = mgr.true  # where a fresh nu X iterate starts
    steps = 0
    if not plain and opts.safety_start:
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
    recycled_E: dict = {}  # per recycled X: exists y'. SYS & ~A_i & X' (None if not computed)
    E_top: dict = {}  # per assumption: exists y'. SYS & ~A_i & top'
    converged: dict = {}
    layers = [None] * n_goals
    # per goal, the Z it was last computed against: a goal whose Z has not changed since
    # would reproduce the same Y (already >= Z) and the same layers, so it is skipped
    last_Z: list = [None] * n_goals
    if not plain and opts.safety_start:
        # Z = S is a fixpoint of Z & CPre(Z'): a goal that always holds is solved already
        for j, g in enumerate(rel.sys_live):
            if g == mgr.true:
                last_Z[j] = Z
                layers[j] = [] if record else None
    recycled: dict = {}
    it = 0
    round_steps = []
    while True:
        it += 1
        round_steps.append(steps)
        Z_old = Z
        Z_round = Z
        new_Z = mgr.true
        for j in range(n_goals):
            Zc = Z_round if plain else Z
            if not plain and opts.skip_unchanged and last_Z[j] is not None and last_Z[j] == Zc:
                continue
            last_Z[j] = Zc
            Zp = rel.primed(Zc)
            if not plain and rel.sys_live[j] == mgr.true:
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
            conv = True
            while True:
                Yp = rel.primed(Y)
                A = rel.esys0(GZ | Yp) if not plain else None
                Ynew = mgr.false
                for i in range(n_asm):
                    key = (j, i)
                    if plain:
                        X, E = mgr.true, None
                    else:
                        prev = recycled.get(key)
                        if prev is None or (r >= len(prev) and not converged.get(j)):
                            X = top
                            E = E_top.get(i) if opts.reuse_e else None
                        else:
                            # the previous Y loop converged: its last X is the fixpoint value
                            k = min(r, len(prev) - 1)
                            X = prev[k]
                            E = recycled_E[key][k] if opts.reuse_e else None
                    nA = ~rel.env_live[i]
                    if not plain and nA == mgr.false:
                        # an assumption that always holds: waiting never helps, one step
                        lim.check(f"fixpoint round {it}, goal {j + 1}/{n_goals}, Y step {r + 1}")
                        X = rel.cpre0(A)
                        E = None
                        steps += 1
                    while not (not plain and nA == mgr.false):
                        lim.check(
                            f"fixpoint round {it}, goal {j + 1}/{n_goals}, "
                            f"Y step {r + 1}, assumption {i + 1}/{n_asm}"
                        )
                        if plain or not opts.distribute:
                            Xn = rel.cpre(GZ | Yp | (nA & rel.primed(X)))
                        else:
                            # E = exists y'. SYS & ~A_i & X' depends on X alone: the first
                            # step from a recycled X (or from top) reuses the E computed with it
                            if E is None:
                                E = rel.esys0(nA & rel.primed(X))
                                if X is top and opts.reuse_e:
                                    E_top[i] = E
                            Xn = rel.cpre0(A | E)
                        steps += 1
                        if Xn == X:
                            break
                        X = Xn
                        E = None
                    if not plain:
                        cur = recycled.setdefault(("new",) + key, [])
                        cur.append(X)
                        recycled_E.setdefault(("new",) + key, []).append(E)
                    if record:
                        rec.append((r, i, X, Y))
                    Ynew = Ynew | X
                if Ynew == Y:
                    break
                Y = Ynew
                r += 1
                if not plain and (Zc & ~Y) == mgr.false:
                    # Y already covers Z: further layers only add states outside Z, which
                    # neither the update Z & Y nor the strategy (played inside Z) can use
                    conv = False
                    break
            if not plain:
                converged[j] = conv
                for i in range(n_asm):
                    recycled[(j, i)] = recycled.pop(("new", j, i))
                    recycled_E[(j, i)] = recycled_E.pop(("new", j, i))
            layers[j] = rec
            if plain:
                new_Z = new_Z & Y
            else:
                Z = Z & Y
                if early_exit and not init_ok(rel, Z, opts.init):
                    return Fixpoint(Z, layers, it, steps, False, complete=False)
        if plain:
            Z = new_Z
            if early_exit and not init_ok(rel, Z, opts.init):
                return Fixpoint(Z, layers, it, steps, False, complete=False)
        if Z == Z_old:
            break
    fp = Fixpoint(Z, layers, it, steps, init_ok(rel, Z, opts.init))
    fp.round_steps = [b - a for a, b in zip(round_steps, round_steps[1:] + [steps])]
    return fp


@dataclass
class EnvFixpoint:
    """The environment's winning region by the dual fixpoint, with its strategy data.

    stages[k] = (Zbar_{k-1}, [per goal j: (Ybar_{k,j}, [per assumption i: [Xbar layers]])])
    """

    W: object
    stages: list


def env_fixpoint(rel: Relations, lim: _Limits) -> EnvFixpoint:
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
