"""Equivalence of games on random assignments (test oracle, explicit evaluator only).

``equivalent(g1, g2, rng, n, to2=None)``: for ``n`` random in-domain assignments of every
variable and its next value, each section's conjunction (and each liveness goal, in order) has
the same truth value in both games. ``to2`` maps an assignment of g1's variables to g2's (e.g.
integers to SLUGS' offset-binary bits); SLUGS' domain-limit lines are true there, as the values
are in range.
"""

from __future__ import annotations

from oracles.evaluate import compile_conj, compile_expr

SAFETY = ("env_init", "sys_init", "env_safety", "sys_safety")


def random_assignment(game, rng):
    v = {}
    for var in game.variables:
        dom = var.domain
        v[var.name] = rng.choice(dom)
        v[var.name + "'"] = rng.choice(dom)
    return v


def slugs_bits(game):
    """A map from assignments of ``game`` (integers) to SLUGS' bit names x@0.lo.hi, x@i."""
    from specc.ir.types import BoolType, EnumType

    plan = []
    for var in game.variables:
        t = var.type
        if isinstance(t, BoolType):
            plan.append((var.name, None, 0, [var.name]))
            continue
        lo, hi = (0, len(t.values) - 1) if isinstance(t, EnumType) else (t.lo, t.hi)
        nb = 0
        while (1 << nb) <= hi - lo:
            nb += 1
        names = [f"{var.name}@{i}" + (f".{lo}.{hi}" if i == 0 else "") for i in range(nb)]
        plan.append((var.name, lo, nb, names))

    def to2(v):
        out = {}
        for name, lo, _nb, names in plan:
            for p in ("", "'"):
                val = v[name + p]
                if lo is None:
                    out[name + p] = int(bool(val))
                else:
                    for i, bn in enumerate(names):
                        out[bn + p] = ((val - lo) >> i) & 1
        return out

    return to2


def compare(g1, g2, rng, n=200, to2=None, sections=None):
    """A list of differences (empty: equivalent on the samples)."""
    problems = []
    sections = sections or SAFETY + ("env_liveness", "sys_liveness")
    f1, f2 = {}, {}
    for s in sections:
        if s in SAFETY:
            f1[s] = [compile_conj(getattr(g1, s))]
            f2[s] = [compile_conj(getattr(g2, s))]
        else:
            f1[s] = [compile_expr(c.expr) for c in getattr(g1, s)]
            f2[s] = [compile_expr(c.expr) for c in getattr(g2, s)]
            if len(f1[s]) != len(f2[s]):
                problems.append(f"{s}: {len(f1[s])} vs {len(f2[s])} goals")
                return problems
    for _ in range(n):
        v = random_assignment(g1, rng)
        w = to2(v) if to2 else v
        for s in sections:
            for k, (a, b) in enumerate(zip(f1[s], f2[s])):
                if bool(a(v)) != bool(b(w)):
                    problems.append(f"{s}[{k}] differs at {v}")
                    if len(problems) > 5:
                        return problems
    return problems
