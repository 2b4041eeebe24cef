"""Explicit-state GR(1) solver for small games (test oracle; shares no code with specc.synth,
specc.bdd or specc.bitblast: only the IR and the explicit evaluator).

Every state (x, y) of the (valid-domain) product is enumerated, every environment move x' with
ENV_TRANS(x, y, x') and every system answer y' with SYS_TRANS(x, y, x', y'). Liveness formulas
are evaluated on transitions (x, y, x', y'), so transition goals and plain state goals (which hold
on every transition leaving a state that satisfies them) are treated alike, as SLUGS does.

The winning region is the textbook nested fixpoint (Piterman, Pnueli, Sa'ar 2006; Bloem et al.,
JCSS 2012, with goals on transitions):

    Z = nu Z. AND_j mu Y. OR_i nu X. cpre( (J_j & Z') | Y' | (!Je_i & X') )

over explicit Python sets, where cpre(T) = { s : every env move x' from s has a system answer y'
with (s, x', y') in T }. A state without env moves is winning; a state where some env move has no
system answer is not (dead ends, as in ``specc.ir.game``). An empty liveness list means TRUE.

``strategy()`` extracts an explicit winning strategy (goal counter as memory; rank/X-index
priority), used to test the checker itself.
"""

from __future__ import annotations

import itertools
from collections import deque

from oracles.evaluate import compile_conj, compile_expr

from specc.ir import ExplicitStrategy, InitMode, Node


class BruteForce:
    def __init__(self, game, init: InitMode = InitMode.SLUGS):
        self.game = game
        self.init = init
        self.inputs = game.inputs
        self.outputs = game.outputs
        self.X = list(itertools.product(*[tuple(v.domain) for v in self.inputs]))
        self.Y = list(itertools.product(*[tuple(v.domain) for v in self.outputs]))
        self.states = [(x, y) for x in self.X for y in self.Y]
        self.index = {s: k for k, s in enumerate(self.states)}
        inames = [v.name for v in self.inputs]
        onames = [v.name for v in self.outputs]
        inames_p = [n + "'" for n in inames]
        onames_p = [n + "'" for n in onames]
        env_init = compile_conj(game.env_init)
        sys_init = compile_conj(game.sys_init)
        env_safe = compile_conj(game.env_safety)
        sys_safe = compile_conj(game.sys_safety)
        env_live = [compile_expr(c.expr) for c in game.env_liveness] or [lambda v: 1]
        sys_live = [compile_expr(c.expr) for c in game.sys_liveness] or [lambda v: 1]
        self.n_env_goals = len(env_live)
        self.n_sys_goals = len(sys_live)

        self.init_env = {}  # x -> bool
        self.init_sys = set()  # state indices allowed by both inits
        for x in self.X:
            v = dict(zip(inames, x))
            self.init_env[x] = bool(env_init(v))
        for k, (x, y) in enumerate(self.states):
            v = dict(zip(inames, x))
            v.update(zip(onames, y))
            if bool(sys_init(v)) and self.init_env[x]:
                self.init_sys.add(k)
        # moves[s] = [(x', [(t, envmask, sysmask, y'), ...]), ...]
        self.moves = []
        for x, y in self.states:
            v = dict(zip(inames, x))
            v.update(zip(onames, y))
            mv = []
            for x2 in self.X:
                v.update(zip(inames_p, x2))
                if not env_safe(v):
                    continue
                answers = []
                for y2 in self.Y:
                    v.update(zip(onames_p, y2))
                    if not sys_safe(v):
                        continue
                    em = 0
                    for i, f in enumerate(env_live):
                        if f(v):
                            em |= 1 << i
                    sm = 0
                    for j, f in enumerate(sys_live):
                        if f(v):
                            sm |= 1 << j
                    answers.append((self.index[(x2, y2)], em, sm, y2))
                for n in onames_p:
                    v.pop(n, None)
                mv.append((x2, answers))
            self.moves.append(mv)
        self.winning = self._solve()

    # -- fixpoint -----------------------------------------------------------------------------
    def _cpre(self, ok):
        """States all of whose env moves have an answer (t, em, sm) with ok(t, em, sm)."""
        res = set()
        for s, mv in enumerate(self.moves):
            if all(any(ok(t, em, sm) for (t, em, sm, _) in ans) for (_, ans) in mv):
                res.add(s)
        return res

    def _goal_layers(self, Z, j, record=False):
        """mu Y for goal j under Z; with record, the Y layers and X sets per layer."""
        Y: set = set()
        layers = []
        bit_j = 1 << j
        while True:
            Xs = []
            union = set()
            for i in range(self.n_env_goals):
                bit_i = 1 << i
                X = set(range(len(self.states)))
                while True:
                    Xn = self._cpre(
                        lambda t, em, sm, X=X, Y=Y, bit_i=bit_i: (
                            ((sm & bit_j) and t in Z) or t in Y or (not (em & bit_i) and t in X)
                        )
                    )
                    if Xn == X:
                        break
                    X = Xn
                Xs.append(X)
                union |= X
            if record:
                layers.append(Xs)
            if union == Y:
                return Y, layers
            Y = union

    def _solve(self):
        Z = set(range(len(self.states)))
        while True:
            Zn = Z
            for j in range(self.n_sys_goals):
                Yj, _ = self._goal_layers(Zn, j)
                Zn = Zn & Yj
            if Zn == Z:
                return Z
            Z = Zn

    # -- queries ------------------------------------------------------------------------------
    def is_winning(self, x, y) -> bool:
        return self.index[(tuple(x), tuple(y))] in self.winning

    def realizable(self) -> bool:
        W = self.winning
        if self.init is InitMode.ROBOTICS:
            return all(s in W for s in self.init_sys)
        for x in self.X:
            if not self.init_env[x]:
                continue
            if not any(
                self.index[(x, y)] in W and self.index[(x, y)] in self.init_sys for y in self.Y
            ):
                return False
        return True

    def winning_states(self):
        return [self.states[s] for s in sorted(self.winning)]

    # -- strategy extraction (to test the checker) ---------------------------------------------
    def strategy(self) -> ExplicitStrategy:
        assert self.realizable()
        Z = self.winning
        rank = []  # per goal: dict s -> (r, i, X set)
        layer_sets = []
        for j in range(self.n_sys_goals):
            _, layers = self._goal_layers(Z, j, record=True)
            info = {}
            for r, Xs in enumerate(layers):
                for i, X in enumerate(Xs):
                    for s in X:
                        if s not in info:
                            info[s] = (r, i)
            rank.append(info)
            layer_sets.append(layers)

        def choose(s, j, ans):
            r, i = rank[j][s]
            layers = layer_sets[j]
            lower = set().union(*layers[r - 1]) if r > 0 else set()
            bj, bi = 1 << j, 1 << i
            for t, _em, sm, y2 in ans:
                if (sm & bj) and t in Z:
                    return y2, t, (j + 1) % self.n_sys_goals
            for t, _em, _sm, y2 in ans:
                if t in lower:
                    return y2, t, j
            Xri = layers[r][i]
            for t, em, _sm, y2 in ans:
                if not (em & bi) and t in Xri:
                    return y2, t, j
            raise AssertionError("no strategy move from a winning state")

        starts = []
        if self.init is InitMode.ROBOTICS:
            starts = sorted(self.init_sys)
        else:
            for x in self.X:
                if self.init_env[x]:
                    for y in self.Y:
                        s = self.index[(x, y)]
                        if s in Z and s in self.init_sys:
                            starts.append(s)
                            break
        ids = {}
        order = []
        queue = deque()
        for s in starts:
            key = (s, 0)
            if key not in ids:
                ids[key] = len(order)
                order.append(key)
                queue.append(key)
        succ = {}
        while queue:
            s, j = key = queue.popleft()
            out = []
            for _x2, ans in self.moves[s]:
                y2, t, j2 = choose(s, j, ans)
                k2 = (t, j2)
                if k2 not in ids:
                    ids[k2] = len(order)
                    order.append(k2)
                    queue.append(k2)
                out.append(ids[k2])
            succ[key] = tuple(out)
        nodes = []
        for n, (s, j) in enumerate(order):
            x, y = self.states[s]
            nodes.append(Node(n, j, tuple(x), tuple(y), succ[(s, j)]))
        return ExplicitStrategy(
            "strategy", self.inputs, self.outputs, nodes, tuple(ids[(s, 0)] for s in starts)
        )
