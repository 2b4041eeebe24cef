"""Two apex-speed bands: the keyframe successions the phase-space planner can always execute.

The action games do not track the CoM's apex velocity, yet whether Algorithm 1 can execute a
keyframe ``k = (d, dtheta, stance)`` depends on it (:mod:`specc.rom.classes`). A keyframe is
*sound from band X into band Y* when

    for every grid velocity v in X and every dy2 of the band D, some grid velocity v' in Y is
    a safe plan of Algorithm 1 for k from (v, dy2)

(``class_transitions`` with ``C = X, C' = Y``). One band ``X = Y`` is not enough for a robot
that turns towards its stance foot: such a turn (Corollary IV.4, climbing over the foot) needs
a fast apex and always ends slower, while a turn away from the stance foot (Corollary IV.3)
starts slow and may end fast. So there are two bands, *slow* S and *fast* F, and every
keyframe has a *target band* fixed by its kind (no game state beyond the last executed
keyframe, which the games already carry): towards-the-stance turns end in S, straight steps
and away turns in F. The succession ``k1 -> k2`` is *allowed* when k2 is sound from
``target(k1)`` into ``target(k2)``; a decision maker that restricts ``v_apex,n`` of every
keyframe to its target band, starting in the band of a straight step, then executes every
allowed succession for as long as ``dy2`` stays in D. This is the alternation of the paper's
eqs. (8)-(9): a turning sequence alternates a towards turn (a tiny step, F -> S) with an away
turn (a medium step, S -> F).

Choice rule (from the robot block alone, no per-spec tuning): S is the band with the most
keyframes sound from S into S that keeps a straight step and a turn of each direction the
robot has, then the widest (the decision maker's freedom for lateral tracking, Proposition
V.1), then the lowest; F is the band with the most allowed successions given S, then the
widest, then the lowest (F = S when a fast band adds nothing).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from specc.rom.classes import N_DY2, dy2_band, safe_plans
from specc.rom.limits import velocity_grid
from specc.rom.pendulum import G, omega_from_h

SLOW, FAST = "slow", "fast"
KIND_EXAMPLES = {"straight": (0.0, 1), "towards": (1.0, 1), "away": (-1.0, 1)}


def kind(dtheta_deg: float, stance: int) -> str:
    """``straight``, ``towards`` (the turn is towards the stance foot) or ``away``."""
    if dtheta_deg == 0:
        return "straight"
    return "towards" if math.copysign(1.0, dtheta_deg) * stance > 0 else "away"


def target(dtheta_deg: float, stance: int) -> str:
    """The band a keyframe ends in (module docstring)."""
    return SLOW if kind(dtheta_deg, stance) == "towards" else FAST


@dataclass(frozen=True)
class SpeedBands:
    """The two bands and which keyframes are sound between them."""

    slow: tuple  # (v_lo, v_hi), grid velocities
    fast: tuple
    v_inc: float
    dy2: tuple  # the band D of dy2 the soundness check covers
    sound: frozenset  # {(d, dtheta_deg, stance, from_band, to_band)}

    def band(self, name: str) -> tuple:
        return self.slow if name == SLOW else self.fast

    @property
    def v_start(self) -> float:
        """The grid velocity in the middle of a straight step's band (where a run starts)."""
        lo, hi = self.band(target(0.0, 1))
        n = int(round((hi - lo) / self.v_inc))
        return round(lo + self.v_inc * (n // 2), 9)

    def allowed(self, prev: tuple, nxt: tuple) -> bool:
        """May keyframe ``nxt`` = (d, dtheta_deg, stance) follow ``prev``?"""
        d, h, s = nxt
        return (float(d), float(h), s, target(prev[1], prev[2]), target(h, s)) in self.sound

    def lengths(self, dtheta_deg: float, stance: int, from_band: str) -> tuple:
        """Step lengths sound for a heading change on a stance foot from ``from_band`` into the
        keyframe's target band, ascending."""
        to = target(dtheta_deg, stance)
        return tuple(
            sorted(
                d
                for d, h, s, a, b in self.sound
                if h == float(dtheta_deg) and s == stance and a == from_band and b == to
            )
        )

    def as_dict(self) -> dict:
        return {
            "slow": list(self.slow),
            "fast": list(self.fast),
            "v_inc": self.v_inc,
            "v_start": self.v_start,
            "dy2": [round(self.dy2[0], 6), round(self.dy2[1], 6)],
            "target": {k: target(*a) for k, a in KIND_EXAMPLES.items()},
            "sound": [
                {
                    "d": d,
                    "dtheta_deg": h,
                    "stance": "left" if s == 1 else "right",
                    "from": a,
                    "to": b,
                }
                for d, h, s, a, b in sorted(self.sound)
            ],
        }


def _keys(model) -> list:
    hs = sorted({float(x) for x in model.heading_changes} | {0.0})
    return [(float(d), h, st) for d in sorted(model.step_lengths) for h in hs for st in (1, -1)]


def _needs(model, n_dy2=N_DY2) -> tuple:
    """``(grid, {key: need})``: ``need[v, c]`` is the least grid index j such that from grid
    velocity ``v`` every dy2 of D has a safe target in ``grid[c..j]`` (``n``: none)."""
    w = omega_from_h(model.h_apex, getattr(model, "g", G))
    grid = velocity_grid(model.v_apex_min, model.v_apex_max, getattr(model, "v_inc", 0.01))
    n = len(grid)
    lo, hi = dy2_band(model)
    dy2 = np.linspace(lo, hi, n_dy2)[None, :, None]
    out = {}
    for d, h, st in _keys(model):
        ok = safe_plans(
            d, grid[:, None, None], dy2, grid[None, None, :], w, model.v_max, model.b_safety, h, st
        )
        idx = np.where(ok, np.arange(n)[None, None, :], n)
        first = np.minimum.accumulate(idx[:, :, ::-1], axis=2)[:, :, ::-1]  # least safe >= c
        out[(d, h, st)] = first.max(axis=1)
    return grid, out


def _sound_into(need, src: tuple, dst: tuple) -> bool:
    """Sound from grid indices ``src = (a, b)`` into ``dst = (c, e)``."""
    return bool(need[src[0] : src[1] + 1, dst[0]].max() <= dst[1])


def _self_sound(need, n) -> np.ndarray:
    """``E[a, b]``: sound from band [a, b] into itself (``b >= a``)."""
    E = np.zeros((n, n), bool)
    for a in range(n):
        run = np.maximum.accumulate(need[a:, a])  # max over v in [a, b] for b = a..n-1
        E[a, a:] = run <= np.arange(a, n)
    return E


def speed_bands(model, n_dy2=N_DY2) -> SpeedBands | None:
    """The bands of the module docstring's choice rule, or None when no slow band keeps a
    straight step and a turn of each direction."""
    grid, needs = _needs(model, n_dy2)
    n = len(grid)
    dirs = sorted({math.copysign(1.0, h) for h in model.heading_changes if float(h) != 0.0})
    self_ok = {k: _self_sound(need, n) for k, need in needs.items()}
    best = None
    for a in range(n):
        for b in range(a, n):
            ks = [k for k in needs if self_ok[k][a, b]]
            if not any(h == 0 for _, h, _ in ks):
                continue
            if not all(any(h * t > 0 for _, h, _ in ks) for t in dirs):
                continue
            score = (len(ks), b - a, -a)
            if best is None or score > best[0]:
                best = (score, (a, b))
    if best is None:
        return None
    S = best[1]
    keys = list(needs)
    grow = np.arange(n)
    # per keyframe, over candidate fast bands F = [c, e]: sound from X into Y as n x n masks
    masks = {}
    for k, need in needs.items():
        into_f = need[S[0] : S[1] + 1].max(axis=0)[:, None] <= grow[None, :]  # S -> F
        out_f = np.maximum.accumulate(np.triu(np.broadcast_to(need[:, S[0]], (n, n))), axis=1)
        masks[k] = {
            (SLOW, SLOW): np.full((n, n), _sound_into(need, S, S)),
            (SLOW, FAST): into_f,
            (FAST, SLOW): out_f <= S[1],  # max over v in [c, e] of need[v, s_lo]
            (FAST, FAST): self_ok[k],
        }
    # allowed successions k1 -> k2 (stances alternate): the band k1 leaves decides
    count = np.zeros((n, n), int)
    for d, h, s in keys:
        to = target(h, s)
        for x in (SLOW, FAST):
            before = sum(1 for _, h1, s1 in keys if s1 == -s and target(h1, s1) == x)
            count += before * masks[(d, h, s)][(x, to)]
    count = np.where(np.triu(np.ones((n, n), bool)), count, -1)
    width = grow[None, :] - grow[:, None]
    score = (count * (n + 1) + width) * (n + 1) + (n - grow[:, None])  # most, widest, lowest
    c, e = np.unravel_index(int(np.argmax(score)), score.shape)
    snd = frozenset(
        (d, h, s, x, target(h, s))
        for d, h, s in keys
        for x in (SLOW, FAST)
        if masks[(d, h, s)][(x, target(h, s))][c, e]
    )
    v = [round(float(x), 9) for x in grid]
    return SpeedBands(
        (v[S[0]], v[S[1]]),
        (v[c], v[e]),
        getattr(model, "v_inc", 0.01),
        dy2_band(model),
        snd,
    )
