"""Semantic diff of two versions of a spec (issue 8).

For each game present in both versions it reports: realizability before and after; assumptions
and guarantees added or removed (by their printed text); winning states gained and lost (counted,
with a few examples in source-level names); initial states that stopped being winning; and
whether the old strategy still satisfies the new spec.

How states of two versions are compared. A state is an assignment to the new version's
variables. An old state maps to the new state with the same values, variable by variable:

- by *label* when the game says what its values mean (``Game.meta["value_labels"][var]``, e.g. the
  navigation game's cell numbering, so adding an obstacle cell that renumbers the free cells still
  compares the robot at (2, 3) with the robot at (2, 3)); enum values by name;
- by integer value otherwise (so an int range may grow or shrink).

Variables only in the old version are projected out (existentially); variables only in the new
one are unconstrained. An old winning state with no counterpart (its value has no label in the
new version, e.g. the robot on a cell that became an obstacle) is counted as *removed*, not lost.

The winning regions are computed by the engine (``specc.synth``) in two managers and the old one
is copied into the new one's manager. When both versions have the same variables with the same
types and labels, it lands directly on the new bits. Otherwise the old region is re-encoded in
its own manager first: old-only variables are projected out, and each shared variable's bits are
replaced (one simultaneous vector compose) by functions of the new encoding's bits of the same
variable, so the result copies onto the new bits by name. Re-encoding in the old manager keeps
each old bit next to the bits it is a function of; a bridge relation between renamed copies
would put the renamed bits below the new ones, far from the bits they are compared with.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from specc.bitblast import bits_cube
from specc.diagnostics import Diagnostic, SpeccError
from specc.ir import Clause, Game, InitMode
from specc.ir.printer import to_text
from specc.verify.strategy_check import check_strategy_against
from specc.verify.values import render_value, value_labels, value_map

EXAMPLES = 3

# What "got worse" means; --fail-on picks a subset (DEFAULT_FAIL_ON by default).
CRITERIA = {
    "realizability": "the spec stopped being realizable",
    "initial": "initial states stopped being winning",
    "winning": "states that exist in both versions stopped being winning",
    "removed": "winning states no longer exist in the new version",
    "strategy": "the old strategy does not satisfy the new spec",
    "clauses": "assumptions or guarantees were added or removed",
}
# The old strategy failing the new spec is reported but not "worse" by default: any change to
# what the environment reports (a wider sensor, a renamed cell) invalidates an old table while
# the spec itself got better; the stale-artifact check already asks for recompiling.
DEFAULT_FAIL_ON = ("realizability", "initial", "winning")


@dataclass
class GameDiff:
    name: str
    realizable: tuple[bool, bool]
    added: list[dict] = field(default_factory=list)  # clauses: section, text, label, where
    removed: list[dict] = field(default_factory=list)
    changed: list[dict] = field(default_factory=list)  # labelled clauses whose text changed
    variables: dict = field(default_factory=dict)  # added / removed / changed
    winning: tuple[int, int] = (0, 0)  # counts in the new state space (old mapped)
    gained: int = 0
    lost: int = 0
    removed_states: int = 0
    lost_initial: int = 0
    examples: dict = field(default_factory=dict)  # gained / lost / lost_initial / removed
    strategy: dict = field(default_factory=dict)  # checked, ok, reason
    seconds: dict = field(default_factory=dict)

    def worse(self, fail_on=DEFAULT_FAIL_ON) -> list[str]:
        got = []
        if "realizability" in fail_on and self.realizable[0] and not self.realizable[1]:
            got.append("realizability")
        if "initial" in fail_on and self.lost_initial:
            got.append("initial")
        if "winning" in fail_on and self.lost:
            got.append("winning")
        if "removed" in fail_on and self.removed_states:
            got.append("removed")
        if "strategy" in fail_on and self.strategy.get("checked") and not self.strategy.get("ok"):
            got.append("strategy")
        if "clauses" in fail_on and (self.added or self.removed or self.changed):
            got.append("clauses")
        return got

    def to_json(self, fail_on=DEFAULT_FAIL_ON) -> dict:
        return {
            "game": self.name,
            "realizable": {"old": self.realizable[0], "new": self.realizable[1]},
            "clauses": {"added": self.added, "removed": self.removed, "changed": self.changed},
            "variables": self.variables,
            "winning_states": {
                "old": self.winning[0],
                "new": self.winning[1],
                "gained": self.gained,
                "lost": self.lost,
                "removed": self.removed_states,
                "initial_lost": self.lost_initial,
            },
            "examples": self.examples,
            "old_strategy": self.strategy,
            "worse": self.worse(fail_on),
        }


# ---- clauses ---------------------------------------------------------------------------------
def _clause_set(game: Game) -> dict[tuple[str, str], Clause]:
    out = {}
    for section, clauses in game.sections():
        for c in clauses:
            out.setdefault((section, to_text(c.expr, limit=600)), c)
    return out


def _clause_row(section: str, text: str, c: Clause) -> dict:
    return {
        "section": section,
        "text": text,
        "label": c.label,
        "where": str(c.span) if c.span else "",
    }


def _examples(bb, u, variables, game: Game, k=EXAMPLES) -> list[dict]:
    return [
        {v.name: render_value(game, v, x) for v, x in zip(variables, vals)}
        for vals in bb.smallest(u, variables, k)
    ]


# ---- the diff --------------------------------------------------------------------------------
def diff_games(
    old: Game,
    new: Game,
    init: InitMode = InitMode.SLUGS,
    backend: str = "cudd",
    check_strategy: bool = True,
    max_strategy_nodes: int = 200_000,
) -> GameDiff:
    from specc.synth import SynthOptions, solve

    t0 = time.process_time()
    # Same variables with the same meaning: the old region copies straight onto the new bits
    # (same names, the new manager's order), no renaming and no bridge relation.
    identity = _same_encoding(old, new)
    want = "explicit" if check_strategy else "none"
    res_old = solve(
        old,
        SynthOptions(
            init=init,
            strategy=want,
            backend=backend,
            progress=False,
            max_explicit_nodes=max_strategy_nodes,
        ),
    )
    t1 = time.process_time()
    res_new = solve(new, SynthOptions(init=init, strategy="none", backend=backend, progress=False))
    t2 = time.process_time()

    d = GameDiff(new.name, (res_old.realizable, res_new.realizable))
    a, b = _clause_set(old), _clause_set(new)
    d.added = [_clause_row(s, t, b[(s, t)]) for (s, t) in sorted(set(b) - set(a))]
    d.removed = [_clause_row(s, t, a[(s, t)]) for (s, t) in sorted(set(a) - set(b))]
    # a labelled clause whose text changed (e.g. a generated clause after cell renumbering) is
    # one change, not an addition and a removal
    old_labels = {(r["section"], r["label"]) for r in d.removed if r["label"]}
    new_labels = {(r["section"], r["label"]) for r in d.added if r["label"]}
    both = old_labels & new_labels
    d.changed = [{"section": s_, "label": l_} for s_, l_ in sorted(both)]
    d.added = [r for r in d.added if (r["section"], r["label"]) not in both]
    d.removed = [r for r in d.removed if (r["section"], r["label"]) not in both]
    ov = {v.name: v for v in old.variables}
    nv = {v.name: v for v in new.variables}
    d.variables = {
        "added": sorted(set(nv) - set(ov)),
        "removed": sorted(set(ov) - set(nv)),
        "changed": [
            {
                "name": n,
                "old": f"{ov[n].owner.value} {ov[n].type}",
                "new": f"{nv[n].owner.value} {nv[n].type}",
            }
            for n in sorted(set(ov) & set(nv))
            if (ov[n].type, ov[n].owner) != (nv[n].type, nv[n].owner)
        ],
    }

    rel_n = res_new._rel
    mgr = rel_n.mgr
    rel_o = res_old._rel
    W_new = res_new._winning()
    W_old_src = res_old._winning()
    if identity:
        W_old = rel_o.mgr.copy_to(W_old_src, mgr)
        W_old_mapped = W_old & rel_n.dom_x & rel_n.dom_y
    else:
        W_old_mapped = _map_old_region(d, res_new, res_old, old, new, W_old_src)
    _compare(d, mgr, rel_n, W_new, W_old_mapped, new)
    t3 = time.process_time()
    _strategy_part(d, check_strategy, res_old, old, res_new, init)
    t4 = time.process_time()
    d.seconds = {
        "solve_old": round(t1 - t0, 3),
        "solve_new": round(t2 - t1, 3),
        "compare": round(t3 - t2, 3),
        "strategy_check": round(t4 - t3, 3),
    }
    return d


def _same_encoding(old: Game, new: Game) -> bool:
    ov = {v.name: v for v in old.variables}
    if set(ov) != {v.name for v in new.variables}:
        return False
    return all(
        ov[v.name].type == v.type
        and ov[v.name].owner is v.owner
        and value_labels(old, ov[v.name]) == value_labels(new, v)
        for v in new.variables
    )


def _map_old_region(d, res_new, res_old, old: Game, new: Game, W_old):
    """The old winning region over the new encoding, in the new manager; the old winning states
    with no counterpart (``removed``) are counted, with examples, in the old manager."""
    rel_o, rel_n = res_old._rel, res_new._rel
    om, ob, nb = rel_o.mgr, rel_o.bb, rel_n.bb
    om.set_reordering(False)  # a handful of operations: sifting would cost more than it saves
    new_names = {v.name for v in new.variables}
    old_names = {v.name for v in old.variables}
    shared = [v for v in new.variables if v.name in old_names]
    old_only = [v for v in old.variables if v.name not in new_names]
    maps = {v.name: value_map(old, new, v.name) for v in shared}
    # old states whose every shared value has a counterpart
    has_image = om.conj(
        om.disj(ob.value_cube(old.variable(n), a) for a in m) for n, m in maps.items()
    )
    removed = W_old & ~has_image & rel_o.dom_x & rel_o.dom_y
    d.removed_states = om.count(removed, ob.all_bits(False))
    if d.removed_states:
        d.examples["removed"] = _examples(ob, removed, old.variables, old)
    W = om.exist(ob.bit_names(old_only, False), W_old & has_image)
    # re-encode: old bit i of x := bit i of (g(x_new) - lo_old), g = the inverse value map
    om.declare(*[b for v in shared for b in nb.bits[v.name]])
    subst, in_image = {}, []
    for v in shared:
        inverse = {b: a for a, b in maps[v.name].items()}
        if len(inverse) != len(maps[v.name]):
            raise AssertionError(f"value map of {v.name} is not injective")
        cubes = {b: bits_cube(om, nb.bits[v.name], b - nb.lo[v.name]) for b in inverse}
        in_image.append(om.disj(cubes.values()))
        lo = ob.lo[v.name]
        for i, name in enumerate(ob.bits[v.name]):
            subst[name] = om.disj(c for b, c in cubes.items() if ((inverse[b] - lo) >> i) & 1)
    mapped = om.let(subst, W) & om.conj(in_image)
    return om.copy_to(mapped, rel_n.mgr) & rel_n.dom_x & rel_n.dom_y


def _compare(d, mgr, rel_n, W_new, W_old_mapped, new):
    init_new = rel_n.env_init & rel_n.sys_init
    gained = W_new & ~W_old_mapped
    lost = W_old_mapped & ~W_new
    lost_init = lost & init_new
    XY = rel_n.XY
    d.winning = (mgr.count(W_old_mapped, XY), mgr.count(W_new, XY))
    d.gained, d.lost = mgr.count(gained, XY), mgr.count(lost, XY)
    d.lost_initial = mgr.count(lost_init, XY)
    nvars = new.variables
    d.examples.update(
        {
            "gained": _examples(rel_n.bb, gained, nvars, new),
            "lost": _examples(rel_n.bb, lost, nvars, new),
            "initial_lost": _examples(rel_n.bb, lost_init, nvars, new),
        }
    )


def _strategy_part(d, check_strategy, res_old, old, res_new, init):
    if not check_strategy:
        d.strategy = {"checked": False, "reason": "not requested"}
    elif res_old.strategy is None or res_old.strategy.kind != "strategy":
        d.strategy = {"checked": False, "reason": "the old spec has no winning strategy"}
    else:
        ok, reason = check_strategy_against(res_old.strategy, old, res_new, init)
        d.strategy = {"checked": True, "ok": ok, "reason": reason, "nodes": len(res_old.strategy)}


@dataclass
class SpecDiff:
    old: str
    new: str
    games: list[GameDiff]
    only_old: list[str]
    only_new: list[str]

    def worse(self, fail_on=DEFAULT_FAIL_ON) -> list[str]:
        out = []
        for g in self.games:
            out += [f"{g.name}: {w}" for w in g.worse(fail_on)]
        if "realizability" in fail_on:
            out += [f"{n}: game removed" for n in self.only_old]
        return out


def diff_files(
    old_path: str,
    new_path: str,
    init: InitMode = InitMode.SLUGS,
    backend: str = "cudd",
    check_strategy: bool = True,
) -> SpecDiff:
    from specc.pipeline import load_games

    old_games = {g.name: g for g in load_games(old_path)}
    new_games = {g.name: g for g in load_games(new_path)}
    if len(old_games) == 1 and len(new_games) == 1:
        # one game each: compare them whatever their names (a renamed spec)
        (og,), (ng,) = old_games.values(), new_games.values()
        pairs = [(og, ng)]
        only_old, only_new = [], []
    else:
        pairs = [(old_games[n], new_games[n]) for n in sorted(set(old_games) & set(new_games))]
        only_old = sorted(set(old_games) - set(new_games))
        only_new = sorted(set(new_games) - set(old_games))
    games = [diff_games(o, n, init, backend, check_strategy) for o, n in pairs]
    return SpecDiff(old_path, new_path, games, only_old, only_new)


def parse_fail_on(text: str) -> tuple[str, ...]:
    items = tuple(x.strip() for x in text.split(",") if x.strip())
    if items == ("none",):
        return ()
    bad = [x for x in items if x not in CRITERIA]
    if bad or not items:
        raise SpeccError(
            Diagnostic(
                "E0804",
                f"unknown --fail-on criterion {', '.join(bad) or '(empty)'}",
                help="use a comma-separated subset of: " + ", ".join(CRITERIA) + ", or 'none'",
            )
        )
    return items
