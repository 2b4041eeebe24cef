"""Random small GR(1) games for property tests (independent of the solver).

A few Boolean/integer variables per side (product of domain sizes per side at most
``max_side``), random formulas over current and, where the section allows, next values:
Boolean connectives, comparisons, ``+ - *const``, integer if-then-else, constants outside the
range; transition goals in liveness; random safety produces dead ends for either player.
"""

from __future__ import annotations

import random

from specc.ir import (
    And,
    Arith,
    Clause,
    Cmp,
    Const,
    Game,
    Iff,
    Implies,
    Ite,
    Not,
    Or,
    Var,
    Variable,
    Xor,
)
from specc.ir.types import BoolType, IntType, Owner

INT_RANGES = [(0, 1), (0, 2), (-1, 1), (1, 3), (0, 3), (-2, 0), (2, 2)]


def _vars(rng, owner, prefix, max_side):
    out = []
    size = 1
    for k in range(rng.randint(1, 3)):
        if rng.random() < 0.5:
            t, n = BoolType(), 2
        else:
            lo, hi = rng.choice(INT_RANGES)
            t, n = IntType(lo, hi), hi - lo + 1
        if size * n > max_side:
            break
        size *= n
        out.append(Variable(f"{prefix}{k}", t, owner))
    if not out:
        out.append(Variable(f"{prefix}0", BoolType(), owner))
    return out


class _Gen:
    def __init__(self, rng, variables, allowed):
        self.rng = rng
        self.bools = [
            (v.name, p)
            for v in variables
            for p in (False, True)
            if isinstance(v.type, BoolType) and (v.owner, p) in allowed
        ]
        self.ints = [
            (v, p)
            for v in variables
            for p in (False, True)
            if isinstance(v.type, IntType) and (v.owner, p) in allowed
        ]

    def int_expr(self, depth):
        r = self.rng
        if depth <= 0 or r.random() < 0.45:
            if self.ints and r.random() < 0.75:
                v, p = r.choice(self.ints)
                return Var(v.name, p)
            return Const(r.randint(-2, 4))
        k = r.random()
        if k < 0.45:
            return Arith("+", self.int_expr(depth - 1), self.int_expr(depth - 1))
        if k < 0.75:
            return Arith("-", self.int_expr(depth - 1), self.int_expr(depth - 1))
        if k < 0.87:
            return Arith("*", Const(r.choice([-1, 2, 3])), self.int_expr(depth - 1))
        return Ite(self.bool_expr(depth - 1), self.int_expr(depth - 1), self.int_expr(depth - 1))

    def bool_expr(self, depth):
        r = self.rng
        if depth <= 0 or r.random() < 0.3:
            k = r.random()
            if self.bools and k < 0.55:
                n, p = r.choice(self.bools)
                return Var(n, p)
            if self.ints and k < 0.95:
                return Cmp(
                    r.choice(["==", "!=", "<", "<=", ">", ">="]), self.int_expr(1), self.int_expr(1)
                )
            return Const(r.random() < 0.7)
        k = r.random()
        a = self.bool_expr(depth - 1)
        if k < 0.15:
            return Not(a)
        b = self.bool_expr(depth - 1)
        if k < 0.4:
            return And((a, b))
        if k < 0.6:
            return Or((a, b))
        if k < 0.75:
            return Implies(a, b)
        if k < 0.85:
            return Iff(a, b)
        if k < 0.93:
            return Xor(a, b)
        return Ite(a, b, self.bool_expr(depth - 1))


E, S = Owner.ENV, Owner.SYS
ALLOWED = {
    "env_init": {(E, False)},
    "sys_init": {(E, False), (S, False)},
    "env_safety": {(E, False), (S, False), (E, True)},
    "sys_safety": {(E, False), (S, False), (E, True), (S, True)},
    "env_liveness": {(E, False), (S, False), (E, True)},
    "sys_liveness": {(E, False), (S, False), (E, True), (S, True)},
}
COUNTS = {
    "env_init": (0, 1),
    "sys_init": (0, 2),
    "env_safety": (0, 2),
    "sys_safety": (0, 3),
    "env_liveness": (0, 2),
    "sys_liveness": (0, 2),
}


def random_game(seed: int, max_side: int = 8, depth: int = 3) -> Game:
    rng = random.Random(seed)
    variables = _vars(rng, E, "x", max_side) + _vars(rng, S, "y", max_side)
    sections = {}
    for sec, (lo, hi) in COUNTS.items():
        g = _Gen(rng, variables, ALLOWED[sec])
        n = rng.randint(lo, hi)
        cl = []
        for _ in range(n):
            e = g.bool_expr(rng.randint(0, depth))
            if sec == "env_safety" and rng.random() < 0.5:
                e = Or((e, g.bool_expr(1)))  # keep the environment fairly free
            cl.append(Clause(e))
        sections[sec] = tuple(cl)
    return Game(name=f"random_{seed}", variables=tuple(variables), **sections)
