"""Keyframe decision maker (Algorithm 1): the next apex velocity for lateral waypoint tracking.

For every sample ``v_apex,n`` in ``[v_min, v_max]`` by ``v_inc`` the closed-form sagittal PSP
gives ``t_FHWS, t_SHWS`` and the closed-form lateral plan (which replaces the paper's
Newton-Raphson search) gives the next lateral foot placement, ``dy1_n`` and ``dy2_n``; the cost

    c1 |dy1_d - dy1_n| + c2 |dy2_d - dy2_n| + c3 |T_d - (t_FHWS + t_SHWS)| + c4 |W_d - width|

is minimised. Samples that violate the safety bounds (switch outside the step: Theorem IV.1 or
Corollary IV.3/IV.4; ``v_switch > v_max``; the directional Theorem IV.2; the lateral velocity at
the switch pointing at the stance foot) get an infinite cost: the decision maker only returns
safe keyframes, or ``None`` when there is none.

With ``track`` set (the TAMP loop's parameters, ``params_from_robot``), Algorithm 1 looks for
an apex velocity that also gives viable waypoint tracking (Proposition V.1, as Sec. V asks of
it): a sample whose next keyframe leaves ``R_dy1`` (``dy1 + dy2 <= b_safety``), ``R_dy2`` for the
largest heading change the robot may make next, or the waypoint's side of the foot, pays
``TRACK_PENALTY`` per metre of violation, so a viable sample always wins over one that is not,
and among non-viable ones the least violating; a step wider than ``2 b_safety`` (no waypoint
line has both feet within ``b_safety``) is not safe at all. The paper's plain cost is
``track = None``.

Lateral conventions (step frame, origin at the current stance foot, see ``specc.rom``): stance
``s`` (+1 left); CoM at ``y = -s dy2_c``; waypoint line at ``y_w = -s (dy1_c + dy2_c)`` (rotated
with the frame in a turn, the next waypoint lies on the new heading line through the current
one); at the next apex ``dy1_n = -s (y_apex,n - y_w)``, ``dy2_n = -s (y_foot,n - y_apex,n)``.

``decide`` is the vectorised implementation, ``decide_loop`` the scalar reference (one Python
iteration per sample, as Algorithm 1 is written); both return identical decisions.
"""

from __future__ import annotations

import functools
import math
import struct
from dataclasses import dataclass, fields, replace

import numpy as np

from runtime.psp import csweep, sweep
from specc.rom import omega_from_h


@dataclass(frozen=True)
class DecisionParams:  # frozen and hashable: decide() caches its samples per parameter set
    """Parameters of Algorithm 1 (defaults: Table III, straight walking)."""

    v_min: float = 0.2
    v_max: float = 0.7
    v_inc: float = 0.01
    v_switch_max: float = 1.0
    dy1_d: float = 0.10
    dy2_d: float = 0.14
    T_d: float = 0.45
    W_d: float = 0.45
    c1: float = 1.0
    c2: float = 1.0
    c3: float = 0.0
    c4: float = 0.0
    h_apex: float = 0.985
    g: float = 9.81
    # Proposition V.1 preference: (b_safety, dy2_lo, dy2_hi) or None (the paper's plain cost)
    track: tuple | None = None
    # turn-ready apex velocities (lo, hi): samples outside pay c_band per m/s (None: off)
    v_band: tuple | None = None
    c_band: float = 0.0

    @functools.cached_property
    def omega(self) -> float:  # cached: a frozen dataclass keeps it in its __dict__
        return float(omega_from_h(self.h_apex, self.g))

    def __hash__(self) -> int:  # cached: every decision looks its parameters up a few times
        h = self.__dict__.get("_hash")
        if h is None:
            h = hash(tuple(getattr(self, f.name) for f in fields(self)))
            object.__setattr__(self, "_hash", h)
        return h

    def samples(self) -> np.ndarray:
        n = int(math.floor((self.v_max - self.v_min) / self.v_inc + 1e-9)) + 1
        return self.v_min + self.v_inc * np.arange(n)


TRACK_PENALTY = 1000.0  # cost per metre of Proposition V.1 violation (cost terms are O(1))

TABLE_III = DecisionParams()
TABLE_III_STEERING = DecisionParams(dy1_d=0.0, c1=7.0, c2=4.0)
HARDWARE = DecisionParams(T_d=0.45, W_d=0.45, c1=4.0, c2=4.0, c3=6.0, c4=2.0)  # footnote 17


def params_for(dtheta_deg: float, base: DecisionParams = TABLE_III) -> DecisionParams:
    """Table III switches dy1_d, c1, c2 for steering steps."""
    if dtheta_deg != 0 and base == TABLE_III:
        return TABLE_III_STEERING
    return base


def params_from_robot(robot: dict, b_safety: float | None = None):
    """(straight, steering) parameters for a spec's robot block (``world.json`` ``robot``):
    its apex velocity range, switching-velocity limit, lateral offsets and apex height, with
    Table III's cost weights and its steering switch (dy1_d = 0, c1 = 7, c2 = 4). With
    ``b_safety`` Algorithm 1 prefers samples that keep Proposition V.1 (``track``), ``R_dy2``
    taken for the largest heading change of the robot block."""
    track = None
    if b_safety is not None:
        turns = [abs(float(h)) for h in robot["heading_changes"] if float(h) != 0.0]
        lo, hi = 0.0, math.inf
        if turns:
            t = math.tan(math.radians(max(turns)))
            w = float(omega_from_h(float(robot["h_apex"]), float(robot["g"])))
            lo = float(robot["v_apex"][1]) * t / w
            hi = float(robot["v_apex"][0]) / (w * t)
        track = (float(b_safety), lo, hi)
    base = DecisionParams(
        v_min=float(robot["v_apex"][0]),
        v_max=float(robot["v_apex"][1]),
        v_switch_max=float(robot["v_max"]),
        dy1_d=float(robot["dy1"]),
        dy2_d=float(robot["dy2"]),
        h_apex=float(robot["h_apex"]),
        g=float(robot["g"]),
        track=track,
    )
    return base, replace(
        base, dy1_d=TABLE_III_STEERING.dy1_d, c1=TABLE_III_STEERING.c1, c2=TABLE_III_STEERING.c2
    )


@dataclass(frozen=True)
class Decision:
    v_apex_n: float
    cost: float
    index: int  # sample index
    x_switch: float
    v_switch: float
    t_fhws: float
    t_shws: float
    y_foot_n: float  # relative to the current foot, step frame
    dy1_n: float
    dy2_n: float
    step_width: float
    n_viable: int  # number of safe samples
    y_switch: float = math.nan  # lateral CoM at the switch, step frame
    ydot_switch: float = math.nan
    violation: float = 0.0  # metres outside Proposition V.1's ranges (with ``track`` only)


def positional(cls):
    """A constructor of the frozen dataclass ``cls`` from all its fields in order that skips the
    generated ``__init__`` (one ``object.__setattr__`` per field: most of what building a
    decision or a plan costs); the object is the same (equality, repr, hash)."""
    names = tuple(f.name for f in fields(cls))
    new = object.__new__

    def make(*values):
        if len(values) != len(names):
            raise TypeError(f"{cls.__name__}: {len(names)} fields, {len(values)} values")
        o = new(cls)
        o.__dict__.update(zip(names, values))
        return o

    return make


new_decision = positional(Decision)


def initial_state(v_c, dy1_c, dy2_c, dtheta, stance):
    """The CoM at the start of a step in its step frame, ``(x0, xdot0, y0, ydot0)``, and the
    lateral position of the waypoint line ``y_w`` (``dtheta`` in radians)."""
    s = float(stance)
    if dtheta != 0.0:
        sn, cs = math.sin(dtheta), math.cos(dtheta)
        r = -s * dy2_c
        x0, xd0, y0, yd0 = r * sn, v_c * cs, r * cs, -v_c * sn
        yw = -s * (dy1_c + dy2_c) * cs
    else:
        x0, xd0, y0, yd0 = 0.0, v_c, -s * dy2_c, 0.0
        yw = -s * (dy1_c + dy2_c)
    return x0, xd0, y0, yd0, yw


def _scalar_gate(x0, xd0, w, dtheta, dy2_c, v_c, stance):
    """Sample-independent part of the safety check (directional Theorem IV.2)."""
    if dtheta == 0.0:
        return True
    t = math.tan(abs(dtheta))
    if stance * dtheta > 0:  # towards the stance foot: CoM behind it, must climb over
        return v_c >= dy2_c * w * t
    return v_c <= dy2_c * w / t


def _samples(p: DecisionParams) -> tuple:
    """The ``v_apex,n`` samples, their reciprocals and their values as floats (kept on the
    parameter set: a dictionary keyed by equal parameter sets would compare every field)."""
    c = p.__dict__.get("_samples")
    if c is None:
        vn = p.samples()
        c = (vn, 1.0 / vn, vn.tolist())
        object.__setattr__(p, "_samples", c)
    return c


def prepare(*params: DecisionParams) -> None:
    """Build the generated sweeps these parameter sets use now (the first build compiles C),
    not in the first decision."""
    c = csweep.kernel()
    for p in params:
        if c is not None and p.c3 == 0.0:
            c.prepare(p, *_samples(p)[:2], TRACK_PENALTY)


_ROW = struct.Struct("12d")


class _Evaluated:
    """One step's samples evaluated: ``rows`` (the bytes of an n x 12 array, one row per
    sample: cost (infinite where unsafe), ok, x_switch, v_switch, e^{w t1}, e^{w t2}, y_foot_n,
    dy1_n, dy2_n, y_switch, ydot_switch, violation (0 without tracking)) and Algorithm 1's
    choice ``first`` (numpy's argmin of the cost row; None if unsafe)."""

    __slots__ = ("rows", "values", "w_inv", "tracked", "first")

    def __init__(self, rows: bytes, i: int, n_ok: int, p: DecisionParams):
        self.rows = rows
        self.values = _samples(p)[2]
        self.w_inv = 1.0 / p.omega
        self.tracked = p.track is not None
        row = _ROW.unpack_from(rows, _ROW.size * i)
        self.first = self.decision(i, row, n_ok) if row[1] else None

    def decision(self, i: int, row, n_ok: int) -> Decision:
        return _from_row(self.values[i], i, row, n_ok, self.w_inv, self.tracked)

    def ranked(self):
        """The safe samples' decisions after ``first``, cheapest first (ties by sample order)."""
        first = self.first
        out = np.frombuffer(self.rows).reshape(-1, 12)
        ok = out[:, 1].tolist()
        for i in np.argsort(out[:, 0], kind="stable").tolist():
            if i != first.index and ok[i]:
                yield self.decision(i, _ROW.unpack_from(self.rows, _ROW.size * i), first.n_viable)


MEMO = 64  # evaluated steps kept: a plan's lookahead steps include the next keyframe's step
_SWEEPS: dict = {}  # (d, v_c, dy1_c, dy2_c, stance, dtheta_deg, p, cross) -> _Evaluated | None


def _evaluated(d, v_c, dy1_c, dy2_c, stance, dtheta_deg, p, cross) -> _Evaluated | None:
    """Every sample of a step, evaluated (None if no sample can be safe), memoised on the exact
    arguments (a lookahead's step is often the next keyframe's; the arrays are never written
    after they are stored). ``cross`` drops the lateral leg-crossing condition."""
    key = (d, v_c, dy1_c, dy2_c, stance, dtheta_deg, p, cross)
    hit = _SWEEPS.get(key, False)
    if hit is not False:
        return hit
    st = _start(d, v_c, dy1_c, dy2_c, stance, dtheta_deg, p.omega)
    out = None if st is None else _Evaluated(*_rows(st, stance, p, cross), p)
    if len(_SWEEPS) >= MEMO:
        del _SWEEPS[next(iter(_SWEEPS))]
    _SWEEPS[key] = out
    return out


def _start(d, v_c, dy1_c, dy2_c, stance, dtheta_deg, w):
    """The sample-independent part of a sweep, ``(x0, xd0, y0, yd0, yw, X, ec)``, or None when
    no sample can be safe (Theorem IV.2, or no switch before the step's end)."""
    dth = math.radians(dtheta_deg) if dtheta_deg else 0.0
    x0, xd0, y0, yd0, yw = initial_state(v_c, dy1_c, dy2_c, dth, stance)
    if not _scalar_gate(x0, xd0, w, dth, dy2_c, v_c, stance):
        return None
    X = x0 + d
    ec = xd0 * xd0 - w * w * x0 * x0
    if x0 < 0.0 and ec <= 0.0:
        return None
    return x0, xd0, y0, yd0, yw, X, ec


def _rows(st, stance, p, cross) -> tuple:
    """``(rows, argmin, n_safe)`` of a step (see ``_Evaluated``): the generated C where it is
    built, else numpy (the same doubles)."""
    if p.c3 == 0.0 and (c := csweep.kernel()) is not None:
        return c.evaluate(st, stance, p, cross, *_samples(p)[:2], TRACK_PENALTY)
    sw = _numpy_sweep(st, stance, p, cross)
    viol = sw[13] if sw[13] is not None else np.zeros_like(sw[0])
    out = np.column_stack(sw[1:12] + (viol,))
    return out.tobytes(), int(sw[1].argmin()), int(np.count_nonzero(sw[2]))


def _numpy_sweep(st, stance, p, cross):
    vn, ivn, _ = _samples(p)
    step = sweep.step_values(st, stance, p.omega)
    v = sweep.variant(p, st[3], cross)
    rows = sweep.formulas(sweep.NUMPY, vn, ivn, step, sweep.par_values(p, TRACK_PENALTY), v)
    cost, ok, xs, vs, e1, e2, yfn, dy1n, dy2n, ys, yds, viol = rows
    return (vn, cost, ok, xs, vs, e1, e2, yfn, dy1n, dy2n, ys, yds, p.omega, viol)


def _from_row(v: float, i: int, row, n_ok: int, w_inv: float, tracked: bool) -> Decision:
    """The Decision of sample ``i`` (value ``v``) from its row of sweep values (cost, ok,
    x_switch, v_switch, e^{w t1}, e^{w t2}, y_foot_n, dy1_n, dy2_n, y_switch, ydot_switch,
    violation)."""
    cost, _, xs, vs, e1, e2, yfn, dy1n, dy2n, ys, yds, viol = row
    return new_decision(
        v,
        cost,
        i,
        xs,
        vs,
        math.log(e1) * w_inv,
        math.log(e2) * w_inv,
        yfn,
        dy1n,
        dy2n,
        abs(yfn),
        n_ok,
        ys,
        yds,
        viol if tracked else 0.0,
    )


def decide(d, v_c, dy1_c, dy2_c, stance=1, dtheta_deg=0.0, p: DecisionParams = TABLE_III):
    """Algorithm 1, vectorised over the ``v_apex,n`` samples. Returns a :class:`Decision` or
    ``None`` if no sample is safe. Terms with a zero weight are not evaluated."""
    e = _evaluated(d, v_c, dy1_c, dy2_c, stance, dtheta_deg, p, False)
    return None if e is None else e.first


def ranked(
    d, v_c, dy1_c, dy2_c, stance=1, dtheta_deg=0.0, p: DecisionParams = TABLE_III, cross=False
):
    """Every safe sample's decision, cheapest first (ties by sample order), lazily: the
    candidates a decision with lookahead walks through; the first is ``decide(...)``.
    ``cross``: samples whose lateral velocity at the switch points at the stance foot count as
    safe too (their next foot crosses the stance leg), for a replay that must go on."""
    e = _evaluated(d, v_c, dy1_c, dy2_c, stance, dtheta_deg, p, cross)
    if e is None or e.first is None:
        return
    yield e.first
    yield from e.ranked()


def decide_loop(d, v_c, dy1_c, dy2_c, stance=1, dtheta_deg=0.0, p: DecisionParams = TABLE_III):
    """Scalar reference implementation of Algorithm 1 (one loop iteration per sample, the same
    closed forms written with ``math``); the benchmark baseline and a test oracle."""
    w = p.omega
    dth = math.radians(dtheta_deg)
    x0, xd0, y0, yd0, yw = initial_state(v_c, dy1_c, dy2_c, dth, stance)
    if not _scalar_gate(x0, xd0, w, dth, dy2_c, v_c, stance):
        return None
    X = x0 + d
    ec = xd0 * xd0 - w * w * x0 * x0
    if x0 < 0.0 and ec <= 0.0:
        return None
    best, lam, n_ok = None, math.inf, 0
    vn = p.v_min
    k = 0
    n = int(math.floor((p.v_max - p.v_min) / p.v_inc + 1e-9)) + 1
    for k in range(n):
        vn = p.v_min + p.v_inc * k
        xs = X / 2 + (vn * vn - ec) / (2 * w * w * X)
        v2 = ec + w * w * xs * xs
        if v2 <= 0:
            continue
        vs = math.sqrt(v2)
        t1 = math.log((w * xs + vs) / (w * x0 + xd0)) / w if xs >= x0 else math.nan
        t2 = math.asinh(w * (X - xs) / vn) / w if xs <= X else math.nan
        if not (xs >= x0 and xs <= X and vs <= p.v_switch_max):
            continue
        ys = y0 * math.cosh(w * t1) + yd0 / w * math.sinh(w * t1)
        yds = y0 * w * math.sinh(w * t1) + yd0 * math.cosh(w * t1)
        if stance * yds >= 0:
            continue
        yfn = ys + yds / (w * math.tanh(w * t2))
        yan = yfn - yds / (w * math.sinh(w * t2))
        dy1n = -stance * (yan - yw)
        dy2n = -stance * (yfn - yan)
        width = abs(yfn)
        if p.track is not None and width > 2.0 * p.track[0]:
            continue
        n_ok += 1
        lam_new = (
            p.c1 * abs(p.dy1_d - dy1n)
            + p.c2 * abs(p.dy2_d - dy2n)
            + p.c3 * abs(p.T_d - (t1 + t2))
            + p.c4 * abs(p.W_d - width)
        )
        if p.v_band is not None:
            lam_new += (max(p.v_band[0] - vn, 0.0) + max(vn - p.v_band[1], 0.0)) * p.c_band
        if p.track is not None:
            b, lo, hi = p.track
            sn = dy1n + dy2n
            viol = max(sn - b, 0.0) + max(lo - dy2n, 0.0) + max(dy2n - hi, 0.0) + max(-sn, 0.0)
            lam_new += viol * TRACK_PENALTY
        else:
            viol = 0.0
        if lam_new < lam:
            lam = lam_new
            best = (vn, lam_new, k, xs, vs, t1, t2, yfn, dy1n, dy2n, width, ys, yds, viol)
    if best is None:
        return None
    return Decision(*best[:11], n_ok, *best[11:])
