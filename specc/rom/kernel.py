"""The lateral viability kernel: apex states from which the phase-space planner can execute,
forever, every keyframe the action games may command.

Whether Algorithm 1 has a safe next apex velocity for a keyframe ``(d, dtheta, stance)`` depends
on the apex state ``(v, dy2)`` (:mod:`specc.rom.classes`), and the chosen ``v_apex,n`` fixes the
next ``dy2`` too: the lateral plan is a function of the sagittal one. A turn moves ``dy2`` a lot
(one towards the stance foot widens it, one away from it narrows it), a straight step keeps the
ratio ``dy2 / v`` roughly, so speed bands over ``dy2``'s Definition V.2 band alone
(:mod:`specc.rom.band`) are not closed: after a turn ``dy2`` leaves the band and the next turn
may have no safe sample (measured on the shipped robots: two away turns in a row, or a towards
turn one straight step after another, have none from any state).

The games know the stance foot and the last executed keyframe, so the kernel is indexed by the
*label* of the last keyframe (``band.target``: ``slow`` after a turn towards the stance foot,
``fast`` after a straight step or an away turn) and the stance foot of the next one. For a
*library* ``Lib(label, stance)`` of keyframes the games may command there, the kernel is the
greatest set ``K`` of grid states ``(v, dy2, label, stance)`` such that from every state of K
every keyframe of its library has a grid velocity ``v_n`` that is a safe plan (Algorithm 1's
full safety mask, ``classes.safe_plans``) whose next state ``(v_n, dy2_n, target label, other
stance)`` is in K (``dy2_n`` between grid points: both neighbours in K). A planner that picks
only such ``v_n`` never meets a keyframe it cannot execute while the games keep to the library.

Library rule (from the robot block alone): the base library is the paper's turning sequence
(eqs. (8)-(9)): after a straight step or an away turn, every straight step and the shortest
towards turn; after a towards turn, the shortest away turn (a towards turn is always paired with
an away turn). Its kernel ``K_B`` must hold the start state (``dy2_d`` at some grid velocity).
The library is then every keyframe executable from every state of ``K_B`` with its label and
stance (K_B stays closed under it, so the pair is sound); None when ``K_B`` misses the start.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from specc.rom.band import FAST, SLOW, kind, target
from specc.rom.classes import safe_plans
from specc.rom.limits import velocity_grid
from specc.rom.pendulum import (
    G,
    half_step_times,
    lateral_step,
    omega_from_h,
    switch_state,
    turn_frame,
)

Y_INC = 0.005  # dy2 grid (m)
LABELS = (SLOW, FAST)
STANCES = (1, -1)


@dataclass(frozen=True, eq=False)
class Kernel:
    """The kernel and its library (module docstring)."""

    v_min: float
    v_inc: float
    n_v: int
    y_inc: float
    n_y: int
    sets: dict = field(repr=False)  # (label, stance) -> bool array [n_v, n_y]
    library: frozenset  # {(d, dtheta_deg, stance, label)}
    v_start: float
    dy2_start: float

    def lengths(self, dtheta_deg: float, stance: int, label: str) -> tuple:
        """Step lengths of the library for a heading change on a stance foot after a keyframe
        of ``label``, ascending."""
        return tuple(
            sorted(
                d
                for d, h, s, x in self.library
                if h == float(dtheta_deg) and s == stance and x == label
            )
        )

    def contains(self, label: str, stance: int, v: float, dy2: float) -> bool:
        """Is the apex state in the kernel (``dy2`` between grid points: both neighbours)?"""
        i = int(round((v - self.v_min) / self.v_inc))
        if not 0 <= i < self.n_v or abs(self.v_min + i * self.v_inc - v) > 1e-6:
            return False
        y = dy2 / self.y_inc
        lo, hi = math.floor(y + 1e-9), math.ceil(y - 1e-9)
        if lo < 0 or hi >= self.n_y:
            return False
        k = self.sets[(label, stance)]
        return bool(k[i, lo] and k[i, hi])

    def v_range(self, label: str) -> tuple | None:
        """(lowest, highest) grid velocity of some kernel state of ``label``."""
        rows = np.nonzero(self.sets[(label, 1)].any(axis=1))[0]
        if len(rows) == 0:
            return None
        return (
            round(self.v_min + self.v_inc * rows[0], 9),
            round(self.v_min + self.v_inc * rows[-1], 9),
        )

    def as_dict(self) -> dict:
        """JSON-ready: the grids, and per (label, stance) and grid velocity the dy2 index runs
        ``[first, last]`` of the kernel."""
        sets = {}
        for (x, s), k in sorted(self.sets.items()):
            runs = []
            for row in k:
                r, j = [], 0
                while j < len(row):
                    if row[j]:
                        e = j
                        while e + 1 < len(row) and row[e + 1]:
                            e += 1
                        r.append([j, e])
                        j = e + 1
                    else:
                        j += 1
                runs.append(r)
            sets[f"{x}{'+' if s == 1 else '-'}"] = runs
        return {
            "v": [round(self.v_min, 9), round(self.v_inc, 9), self.n_v],
            "dy2": [0.0, self.y_inc, self.n_y],
            "v_start": self.v_start,
            "dy2_start": self.dy2_start,
            "sets": sets,
            "library": [
                {"d": d, "dtheta_deg": h, "stance": "left" if s == 1 else "right", "after": x}
                for d, h, s, x in sorted(self.library)
            ],
        }


def from_dict(doc: dict) -> Kernel:
    """The :class:`Kernel` of :meth:`Kernel.as_dict` (the runtime reads it from world.json)."""
    v_min, v_inc, n_v = float(doc["v"][0]), float(doc["v"][1]), int(doc["v"][2])
    _, y_inc, n_y = float(doc["dy2"][0]), float(doc["dy2"][1]), int(doc["dy2"][2])
    sets = {}
    for key, runs in doc["sets"].items():
        k = np.zeros((n_v, n_y), bool)
        if len(runs) != n_v:
            raise ValueError(f"kernel set {key}: {len(runs)} rows for {n_v} velocities")
        for i, r in enumerate(runs):
            for a, b in r:
                k[i, int(a) : int(b) + 1] = True
        sets[(key[:-1], 1 if key[-1] == "+" else -1)] = k
    lib = frozenset(
        (float(e["d"]), float(e["dtheta_deg"]), 1 if e["stance"] == "left" else -1, e["after"])
        for e in doc["library"]
    )
    return Kernel(
        v_min, v_inc, n_v, y_inc, n_y, sets, lib, float(doc["v_start"]), float(doc["dy2_start"])
    )


def _keyframes(model) -> list:
    hs = sorted({float(x) for x in model.heading_changes} | {0.0})
    return [(float(d), h) for d in sorted(model.step_lengths) for h in hs]


def _successors(model, d, h, st, grid, ys, w):
    """``(ok, lo, hi)`` over ``[v, dy2, v_n]``: the plan is safe and its next dy2 lies on the
    grid between indices lo and hi."""
    s = float(st)
    v_c, dy2_c, v_n = grid[:, None, None], ys[None, :, None], grid[None, None, :]
    ok = safe_plans(d, v_c, dy2_c, v_n, w, model.v_max, model.b_safety, h, st)
    if h != 0.0:
        x0, xd0, y0, yd0 = turn_frame(v_c, dy2_c, math.radians(h), s)
    else:
        x0, xd0, y0, yd0 = 0.0 * v_c, v_c + 0.0 * dy2_c, -s * dy2_c + 0.0 * v_c, 0.0 * v_c
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        xs, vs = switch_state(x0, xd0, x0 + d, v_n, w)
        t1, t2 = half_step_times(x0, xd0, xs, vs, x0 + d, v_n, w)
        lat = lateral_step(y0, yd0, t1, t2, w)
        y = -s * (lat["y_foot_n"] - lat["y_apex_n"]) / Y_INC
        lo, hi = np.floor(y + 1e-9), np.ceil(y - 1e-9)
    ok = ok & np.isfinite(y) & (lo >= 0) & (hi <= len(ys) - 1)
    return ok, np.where(ok, lo, 0).astype(np.intp), np.where(ok, hi, 0).astype(np.intp)


def _executable(succ, T) -> np.ndarray:
    """Over ``[v, dy2]``: some grid velocity ``v_n`` is a safe plan whose next state (both
    ``dy2`` neighbours) is in ``T``; ``succ`` is ``_successors``' ``(ok, lo, hi)``."""
    ok, lo, hi = succ
    vn = np.arange(ok.shape[2])[None, None, :]
    return (ok & T[vn, lo] & T[vn, hi]).any(axis=2)


def _fixpoint(lib: dict, succ: dict, shape) -> dict:
    """The greatest K closed under ``lib`` ({(label, stance): [(d, h)]})."""
    K = {(x, s): np.ones(shape, bool) for x in LABELS for s in STANCES}
    changed = True
    while changed:
        changed = False
        for (x, s), ks in lib.items():
            k = K[(x, s)]
            for d, h in ks:
                new = k & _executable(succ[(d, h, s)], K[(target(h, s), -s)])
                if not np.array_equal(new, k):
                    changed, k = True, new
            K[(x, s)] = k
    return K


def _base_library(model) -> dict:
    """The paper's turning sequence as a library (module docstring)."""
    dmin = float(min(model.step_lengths))
    turns = sorted({float(h) for h in model.heading_changes if float(h) != 0.0})
    lib = {}
    for s in STANCES:
        straight = [(float(d), 0.0) for d in sorted(model.step_lengths)]
        lib[(FAST, s)] = straight + [(dmin, h) for h in turns if kind(h, s) == "towards"]
        lib[(SLOW, s)] = [(dmin, h) for h in turns if kind(h, s) == "away"]
    return lib


def lateral_kernel(model, y_max: float | None = None) -> Kernel | None:
    """The kernel and library of the module docstring for a locomotion model
    (``specc.domain.model.Locomotion``), or None when the base library's kernel misses the
    start state. ``y_max``: the dy2 grid's end (default ``2 b_safety``: the feet stay within
    it)."""
    w = omega_from_h(model.h_apex, getattr(model, "g", G))
    v_inc = getattr(model, "v_inc", 0.01)
    grid = velocity_grid(model.v_apex_min, model.v_apex_max, v_inc)
    y_max = 2.0 * model.b_safety if y_max is None else y_max
    ys = Y_INC * np.arange(int(math.floor(y_max / Y_INC + 1e-9)) + 1)
    succ = {
        (d, h, s): _successors(model, d, h, s, grid, ys, w)
        for d, h in _keyframes(model)
        for s in STANCES
    }
    K = _fixpoint(_base_library(model), succ, (len(grid), len(ys)))
    j0 = float(model.dy2_d) / Y_INC
    lo, hi = math.floor(j0 + 1e-9), math.ceil(j0 - 1e-9)
    if hi >= len(ys):
        return None
    starts = [
        i
        for i in range(len(grid))
        if all(K[(FAST, s)][i, lo] and K[(FAST, s)][i, hi] for s in STANCES)
    ]
    if not starts:
        return None
    library = set()
    for x in LABELS:
        for s in STANCES:
            k = K[(x, s)]
            if not k.any():
                continue
            for d, h in _keyframes(model):
                if _executable(succ[(d, h, s)], K[(target(h, s), -s)])[k].all():
                    library.add((d, h, s, x))
    v_start = round(float(grid[starts[len(starts) // 2]]), 9)
    return Kernel(
        round(float(grid[0]), 9),
        float(v_inc),
        len(grid),
        Y_INC,
        len(ys),
        K,
        frozenset(library),
        v_start,
        round(float(model.dy2_d), 9),
    )
