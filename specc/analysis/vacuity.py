"""Specs that are realizable for the wrong reason: vacuity warnings.

Checked on the game's BDDs (``specc.analysis.subgame``), each with a code (``codes``):

- W1602: no guarantees at all (nothing for the system to do);
- W1630: no environment initial state satisfies the initial assumptions;
- W1631: from an initial state the environment has no move its safety assumptions allow (a
  player with no legal move loses: the system wins without doing anything);
- W1632: from an initial state no play meets the assumptions, whatever both players do (the
  cooperative region of ``specc.synth.nonblocking`` misses it);
- W1634: a guarantee the user wrote never constrains the system: it holds on every transition
  the environment's safety and the variables' ranges allow (safety), in every state allowed by
  the ranges (liveness), or in every initial state (initial condition);
- W1633: a guarantee the user wrote is implied by the other guarantees (with the environment's
  safety and the ranges as context), with the smallest set of them found by deletion.

Only guarantees the user wrote are judged by W1633/W1634: the navigation stage's own clauses
overlap by construction. A guarantee that never constrains is not also reported as implied.
"""

from __future__ import annotations

from dataclasses import dataclass

from specc.analysis.names import state_text
from specc.analysis.subgame import Subgames, clause_ids
from specc.diagnostics import Diagnostic, Severity, Span
from specc.ir import Game


@dataclass
class Finding:
    code: str
    message: str
    clause: tuple | None  # ClauseId the finding is about, if any
    others: tuple = ()  # ClauseIds it names besides


def _about(code: str, message: str, ids: list) -> Finding:
    """A finding about the clauses ``ids``: shown at the first, the others named."""
    return Finding(code, message, ids[0] if ids else None, tuple(ids[1:]))


def _pick_state(sub, u, variables) -> dict | None:
    vals = sub.rel.bb.smallest(u, variables, 1)
    return {v.name: x for v, x in zip(variables, vals[0])} if vals else None


def check(game: Game, options=None, sub: Subgames | None = None) -> list[Finding]:
    out: list[Finding] = []
    if not (game.sys_init or game.sys_safety or game.sys_liveness):
        out.append(
            Finding(
                "W1602",
                "the spec has no guarantees: the system may do anything, so it is trivially "
                "realizable",
                None,
            )
        )
    sub = sub or Subgames(game, options)
    rel = sub.assemble(clause_ids(game))
    mgr = rel.mgr
    if rel.env_init == mgr.false:
        ids = [("env_init", i) for i in range(len(game.env_init))]
        out.append(
            _about(
                "W1630",
                "no initial state of the environment satisfies the initial assumptions",
                ids,
            )
        )
        return out
    init = rel.env_init & rel.sys_init
    dead = init & ~mgr.exist(rel.Xp, rel.env_trans)
    if dead != mgr.false:
        s = _pick_state(sub, dead, game.variables)
        culprits = _unsat_at(sub, game, s)
        msg = (
            f"from the initial state {state_text(game, s)} the environment has no move its "
            "assumptions allow, so the system wins without doing anything"
        )
        out.append(_about("W1631", msg, culprits))
    from specc.synth.nonblocking import cooperative_region

    coop = cooperative_region(rel)
    lost = init & ~coop & ~dead
    if lost != mgr.false:
        s = _pick_state(sub, lost, game.variables)
        live = [("env_liveness", i) for i in range(len(game.env_liveness))]
        msg = (
            f"from the initial state {state_text(game, s)} no play meets the assumptions, "
            "whatever both players do: the system wins every play from there"
        )
        out.append(_about("W1632", msg, live))
    out.extend(_guarantees(sub, game))
    return out


def _unsat_at(sub, game, state) -> list:
    """A minimal set of environment safety clauses that leave no move from ``state``."""
    rel, mgr = sub.rel, sub.mgr
    at = rel.bb.assignment(state)
    parts = {("env_safety", i): mgr.let(at, u) for i, u in enumerate(sub.bdd["env_safety"])}

    def dead(ids):
        u = mgr.conj([parts[k] for k in ids] + [sub.rel.dom_xp])
        return mgr.exist(rel.Xp, u) == mgr.false

    keep = list(parts)
    for k in list(keep):
        rest = [x for x in keep if x != k]
        if dead(rest):
            keep = rest
    return keep


def _user(game, cid) -> bool:
    c = getattr(game, cid[0])[cid[1]]
    return c.span is not None


def _guarantees(sub, game) -> list[Finding]:
    rel, mgr = sub.rel, sub.mgr
    out = []
    dom = rel.dom_x & rel.dom_y
    trans_ctx = rel.env_trans & dom & sub.rel.dom_yp
    user = {
        s: [i for i in range(len(getattr(game, s))) if _user(game, (s, i))]
        for s in ("sys_init", "sys_safety", "sys_liveness")
    }
    # context of each section: where a guarantee of it is judged
    ctx = {"sys_init": rel.env_init & dom, "sys_safety": trans_ctx, "sys_liveness": trans_ctx}
    never = set()
    for s, ids in user.items():
        for i in ids:
            u = sub.bdd[s][i]
            if (ctx[s] & ~u) == mgr.false:
                never.add((s, i))
                out.append(
                    Finding(
                        "W1634",
                        f"{getattr(game, s)[i].label} never constrains the system: it holds "
                        + {
                            "sys_init": "in every initial state",
                            "sys_safety": "on every move the ranges and the assumptions allow",
                            "sys_liveness": "on every move the ranges and the assumptions allow",
                        }[s],
                        (s, i),
                    )
                )
    # implied by the others: safety by the other safety guarantees, initial conditions by the
    # other initial ones, a goal by another goal or by the safety guarantees
    for s in ("sys_init", "sys_safety", "sys_liveness"):
        for i in user[s]:
            if (s, i) in never:
                continue
            u = sub.bdd[s][i]
            if s == "sys_liveness":
                pool = [("sys_liveness", j) for j in range(len(game.sys_liveness)) if j != i]
                base = trans_ctx
                # a goal every transition the safety allows meets
                if (rel.sys_trans & trans_ctx & ~u) == mgr.false:
                    out.append(
                        Finding(
                            "W1633",
                            f"{game.sys_liveness[i].label} is implied by the safety "
                            "guarantees: every move they allow meets it",
                            (s, i),
                        )
                    )
                    continue
                for k in pool:
                    if (base & sub.bdd[k[0]][k[1]] & ~u) == mgr.false:
                        out.append(
                            Finding(
                                "W1633",
                                f"{game.sys_liveness[i].label} is implied by "
                                f"{game.sys_liveness[k[1]].label}: meeting that goal meets this one",
                                (s, i),
                                (k,),
                            )
                        )
                        break
                continue
            pool = [(s, j) for j in range(len(getattr(game, s))) if j != i]
            base = ctx[s]

            def implied(ids, base=base, u=u):
                return (base & mgr.conj([sub.bdd[k[0]][k[1]] for k in ids]) & ~u) == mgr.false

            if not implied(pool):
                continue
            keep = pool
            for k in list(pool):
                rest = [x for x in keep if x != k]
                if implied(rest):
                    keep = rest
            names = [getattr(game, k[0])[k[1]].label for k in keep if _user(game, k)]
            gen = len(keep) - len(names)
            by = ", ".join(names) + (
                (" and " if names else "")
                + f"{gen} guarantee{'s' if gen != 1 else ''} the map adds"
                if gen
                else ""
            )
            out.append(
                Finding(
                    "W1633",
                    f"{getattr(game, s)[i].label} is implied by {by or 'the ranges and the assumptions'}",
                    (s, i),
                    tuple(k for k in keep if _user(game, k)),
                )
            )
    return out


def diagnostics(
    game: Game, findings: list[Finding], fallback: Span | None = None
) -> list[Diagnostic]:
    """The findings as warnings at the clause they are about (or at ``fallback``)."""
    out = []
    for f in findings:
        sp = fallback
        if f.clause is not None:
            c = getattr(game, f.clause[0])[f.clause[1]]
            sp = c.span or fallback
        extra = [getattr(game, k[0])[k[1]] for k in f.others]
        where = [f"{c.label} ({c.span})" if c.span else c.label for c in extra]
        help_ = ("also: " + "; ".join(where)) if where else ""
        out.append(Diagnostic(f.code, f.message, sp, help=help_, severity=Severity.WARNING))
    return out
