"""``diff_games`` against an explicit oracle on random pairs of small games.

The old and new versions are independent random games whose variables partly share names (with
possibly different types), with random value labels, so every way of relating two versions is
exercised: same encoding (the old region copied straight), values related by label, by integer,
variables only in one version, values with no counterpart. The oracle enumerates the brute-force
winning sets (tests/oracles/bruteforce.py) and maps old states value by value, as
``specc.verify.diff`` documents, in plain Python.
"""

import itertools
import random
import sys
from pathlib import Path

import pytest

from specc.ir import Clause, Game, InitMode, Variable
from specc.ir.transform import rename_vars
from specc.ir.types import IntType
from specc.verify.diff import diff_games

sys.path.append(str(Path(__file__).resolve().parents[2]))
from oracles.bruteforce import BruteForce  # noqa: E402
from oracles.randgames import random_game  # noqa: E402

ALPHABET = "pqrstuvw"


def _relabel(game: Game, rng: random.Random, names: dict[str, str]) -> Game:
    """``game`` with variables renamed by ``names`` and random labels on some int variables."""

    def ren(cs):
        return tuple(Clause(rename_vars(c.expr, names), c.span, c.label) for c in cs)

    variables = tuple(Variable(names.get(v.name, v.name), v.type, v.owner) for v in game.variables)
    labels = {}
    for v in variables:
        if isinstance(v.type, IntType) and rng.random() < 0.6:
            labels[v.name] = rng.sample(ALPHABET, len(v.domain))
    return Game(
        game.name,
        variables,
        ren(game.env_init),
        ren(game.sys_init),
        ren(game.env_safety),
        ren(game.sys_safety),
        ren(game.env_liveness),
        ren(game.sys_liveness),
        {"value_labels": labels} if labels else {},
    )


def _pair(seed: int) -> tuple[Game, Game]:
    rng = random.Random(seed)
    old = random_game(seed)
    if rng.random() < 0.25:  # same game, new labels only
        new_src = old
    else:
        new_src = random_game(seed + 100_000)
    # new variables take old names where the owner matches, in order (types may differ)
    names = {}
    for owner in ("env", "sys"):
        ov = [v.name for v in old.variables if v.owner.value == owner]
        nv = [v.name for v in new_src.variables if v.owner.value == owner]
        for a, b in zip(nv, ov):
            if rng.random() < 0.8:
                names[a] = b
        for a in nv:
            names.setdefault(a, a + "_new")
    old = _relabel(old, rng, {})
    new = _relabel(new_src, rng, names)
    if rng.random() < 0.3:  # sometimes the old labels where they fit: the identity path
        size = {v.name: len(v.domain) for v in new.variables}
        labels = {
            n: ls for n, ls in old.meta.get("value_labels", {}).items() if size.get(n) == len(ls)
        }
        new = Game(
            new.name,
            new.variables,
            new.env_init,
            new.sys_init,
            new.env_safety,
            new.sys_safety,
            new.env_liveness,
            new.sys_liveness,
            {"value_labels": labels} if labels else {},
        )
    return old, new


def _label_of(game: Game, v: Variable, x: int):
    labs = game.meta.get("value_labels", {}).get(v.name)
    return None if labs is None else labs[x - v.domain.start]


def _oracle(old: Game, new: Game, init: InitMode) -> dict:
    bo, bn = BruteForce(old, init), BruteForce(new, init)
    oldvars = list(old.inputs) + list(old.outputs)
    newvars = list(new.inputs) + list(new.outputs)
    nidx = {v.name: k for k, v in enumerate(newvars)}
    W_new = {x + y for x, y in bn.winning_states()}
    init_new = {bn.states[k][0] + bn.states[k][1] for k in bn.init_sys}

    def image(v_new: Variable, v_old: Variable, x: int):
        lo = _label_of(old, v_old, x)
        if lo is not None and new.meta.get("value_labels", {}).get(v_new.name) is not None:
            for y in v_new.domain:
                if _label_of(new, v_new, y) == lo:
                    return y
            return None
        return x if x in v_new.domain else None

    constraints = []  # per old winning state: {new var index: value}
    removed = 0
    for x, y in bo.winning_states():
        s = dict(zip([v.name for v in oldvars], x + y))
        c = {}
        for v in oldvars:
            if v.name in nidx:
                img = image(newvars[nidx[v.name]], v, s[v.name])
                if img is None:
                    break
                c[nidx[v.name]] = img
        else:
            constraints.append(c)
            continue
        removed += 1
    space = itertools.product(*[tuple(v.domain) for v in newvars])
    old_mapped = {
        t for t in space if any(all(t[i] == val for i, val in c.items()) for c in constraints)
    }
    lost = old_mapped - W_new
    return {
        "old": len(old_mapped),
        "new": len(W_new),
        "gained": len(W_new - old_mapped),
        "lost": len(lost),
        "removed": removed,
        "initial_lost": len(lost & init_new),
    }


@pytest.mark.parametrize("init", [InitMode.SLUGS, InitMode.ROBOTICS])
def test_diff_counts_agree_with_explicit_mapping(init):
    seen_identity = seen_general = 0
    for seed in range(60):
        old, new = _pair(seed)
        d = diff_games(old, new, init=init, check_strategy=False)
        got = {
            "old": d.winning[0],
            "new": d.winning[1],
            "gained": d.gained,
            "lost": d.lost,
            "removed": d.removed_states,
            "initial_lost": d.lost_initial,
        }
        assert got == _oracle(old, new, init), f"seed {seed}"
        if {v.name: (v.type, v.owner) for v in old.variables} == {
            v.name: (v.type, v.owner) for v in new.variables
        } and old.meta == new.meta:
            seen_identity += 1
        else:
            seen_general += 1
    assert seen_identity >= 3 and seen_general >= 30
