"""Controllable regions of one walking step by backward reachability (Sec. IV-B, VII).

A ROCS-style partition method written with numpy. The sagittal state ``(x, xdot)`` is
partitioned into a uniform grid of cells (granularity ``(0.002 m, 0.004 m/s)``, Sec. VII). The
control is the pendulum slope ``omega in [2.8, 3.5] rad/s`` by 0.02, held for a sampling time
``tau``. For a cell ``B`` and a control ``w`` the post ``Post(B, w)`` (states after ``tau`` from
any state of ``B`` under any disturbance) is over-approximated by an interval box:

* the flow of eq. (2) is linear, ``(u, v)(tau) = M(w, tau) (u, v)(0)`` with ``u = x - x_foot``,
  so the image of the box is contained in ``M c +- |M| r`` (``c`` centre, ``r`` half-widths);
* the disturbance of Definitions IV.1-IV.2 enters as ``Phi(xi + xi~, u)``, i.e. an additive input
  ``(v~, w^2 x~)`` with ``|x~| <= 0.01 m``, ``|v~| <= 0.02 m/s``; its effect after ``tau`` is
  bounded by ``int_0^tau |M(s)| ds (|v~|, w^2 |x~|)`` (closed form, sound because the entries of
  ``|M(s)|`` are increasing in ``s``).

Backward reachability: ``C_0 = T``, ``C_{k+1} = C_k U {B : exists w, every cell meeting the box
of Post(B, w) is in C_k}``; the control law stores, for each cell, the admissible ``w`` closest to
the nominal ``omega_0`` at the iteration it was added (so each step strictly descends the
layers and reaches ``T`` in at most ``layer`` samples). Containment of a box in ``C_k`` is
tested in O(1) with a summed-area table.

Composition (Sec. IV-B): ``C_SHWS`` is computed first from ``T_OWS`` (the desired next apex
states) with the foot at ``x = d``; ``T_switch`` is the set of cells of ``C_SHWS`` inside the
tangent manifolds of the first half step (the band between the nominal orbits through
``(0, v_apex,min)`` and ``(0, v_apex,max)`` about the current foot); ``C_FHWS`` is then computed
from ``T_switch`` with the foot at 0. Theorem IV.5: the step is composable iff
``T_switch != {}``.

The synthesis domain of each half step is a band of cells around the relevant orbits (necessary
conditions on the orbital energy, with a margin), which keeps one synthesis well under 0.5 s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from specc.rom import omega_from_h


@dataclass(frozen=True)
class RegionParams:
    """Synthesis parameters (defaults: Sec. VII)."""

    hx: float = 0.002
    hv: float = 0.004
    omega_min: float = 2.8
    omega_max: float = 3.5
    omega_step: float = 0.02
    dist_x: float = 0.01
    dist_v: float = 0.02
    tau: float = 0.05
    h_apex: float = 0.985
    g: float = 9.81
    v_apex_min: float = 0.2  # tangent manifolds of the first half step (Table III)
    v_apex_max: float = 0.7
    v_top: float = 1.3  # grid ceiling on velocity
    x_margin: float = 0.03
    energy_margin: float = 0.06  # m^2/s^2, band pruning margin (same regions as 0.12)
    substeps: int = 5  # the target is also checked at tau/substeps instants (event switch)
    max_iter: int = 400
    sweep: bool = True  # False: plain fixpoint rounds only (the benchmark baseline)

    @property
    def omega0(self):
        return float(omega_from_h(self.h_apex, self.g))

    def omegas(self):
        n = int(round((self.omega_max - self.omega_min) / self.omega_step)) + 1
        return self.omega_min + self.omega_step * np.arange(n)


@dataclass(frozen=True)
class Grid:
    x_lo: float
    hx: float
    nx: int
    v_lo: float
    hv: float
    nv: int

    def xc(self):
        return self.x_lo + (np.arange(self.nx) + 0.5) * self.hx

    def vc(self):
        return self.v_lo + (np.arange(self.nv) + 0.5) * self.hv

    def cell(self, x, v):
        """``(i, j)`` of the cell containing the point, ``(-1, -1)`` outside the grid."""
        i = int(math.floor((x - self.x_lo) / self.hx))
        j = int(math.floor((v - self.v_lo) / self.hv))
        if 0 <= i < self.nx and 0 <= j < self.nv:
            return i, j
        return -1, -1

    def box_mask(self, x0, x1, v0, v1):
        """Cells entirely inside ``[x0, x1] x [v0, v1]``."""
        xl = self.x_lo + np.arange(self.nx) * self.hx
        vl = self.v_lo + np.arange(self.nv) * self.hv
        mx = (xl >= x0 - 1e-12) & (xl + self.hx <= x1 + 1e-12)
        mv = (vl >= v0 - 1e-12) & (vl + self.hv <= v1 + 1e-12)
        return mx[:, None] & mv[None, :]


@dataclass
class HalfStepRegion:
    """Controllable region of one half step: cells, layers and the omega control law."""

    grid: Grid
    x_foot: float
    target: np.ndarray  # (nx, nv) bool
    region: np.ndarray  # (nx, nv) bool: controllable, target included
    layer: np.ndarray  # (nx, nv) int32: admission rank (0 target, 1 sub-sample arrival, -1 out)
    control: np.ndarray  # (nx, nv) int16: index into omegas (-1 where undefined)
    omegas: np.ndarray
    iterations: int

    def omega_at(self, x, v):
        """The control law: ``omega`` for the state, ``None`` outside the region (or in the
        target, where this half step is over)."""
        i, j = self.grid.cell(x, v)
        if i < 0 or not self.region[i, j] or self.target[i, j]:
            return None
        return float(self.omegas[self.control[i, j]])

    def contains(self, x, v) -> bool:
        i, j = self.grid.cell(x, v)
        return i >= 0 and bool(self.region[i, j])

    def in_target(self, x, v) -> bool:
        i, j = self.grid.cell(x, v)
        return i >= 0 and bool(self.target[i, j])


def disturbance_radius(omega, tau, dist_x, dist_v):
    """Bound on the state deviation after ``tau`` caused by the bounded disturbance."""
    c, s = math.cosh(omega * tau), math.sinh(omega * tau)
    return (s / omega * dist_v + (c - 1.0) * dist_x, (c - 1.0) * dist_v + s * omega * dist_x)


def _window_count(sat, W, i0, i1, j0, j1):
    return (
        sat[(i1 + 1) * W + (j1 + 1)]
        - sat[i0 * W + (j1 + 1)]
        - sat[(i1 + 1) * W + j0]
        + sat[i0 * W + j0]
    )


def _sat(mask):
    """Summed-area table, flattened, shape ``(nx + 1) * (nv + 1)``."""
    nx, nv = mask.shape
    S = np.zeros((nx + 1, nv + 1), np.int32)
    np.cumsum(mask, axis=0, dtype=np.int32, out=S[1:, 1:])
    np.cumsum(S[1:, 1:], axis=1, out=S[1:, 1:])
    return S.ravel()


def _hulls(grid, x_foot, uc, vc, omegas, t, p):
    """Index boxes ``(ok, i0, i1, j0, j1)``, shape ``(len(omegas), n)``, of the posts after ``t``
    of the cells with centres ``(x_foot + uc, vc)`` (interval hull of the linear flow plus the
    disturbance bound); ``ok`` is False where the box leaves the grid (indices are clipped)."""
    w = np.asarray(omegas, dtype=float)[:, None]
    ch, sh = np.cosh(w * t), np.sinh(w * t)
    m01, m10 = sh / w, w * sh
    dx = m01 * p.dist_v + (ch - 1.0) * p.dist_x
    dv = (ch - 1.0) * p.dist_v + sh * w * p.dist_x
    ihx, ihv = 1.0 / grid.hx, 1.0 / grid.hv
    rxs = (ch * (0.5 * grid.hx) + m01 * (0.5 * grid.hv) + dx) * ihx  # half-widths in cells
    rvs = (m10 * (0.5 * grid.hx) + ch * (0.5 * grid.hv) + dv) * ihv
    # box centre in cell units: (x_foot + m00 u + m01 v - x_lo) / hx, (m10 u + m00 v - v_lo) / hv
    tx = np.multiply(ch * ihx, uc)
    tx += (m01 * ihx) * vc
    tx += (x_foot - grid.x_lo) * ihx
    tv = np.multiply(m10 * ihv, uc)
    tv += (ch * ihv) * vc
    tv -= grid.v_lo * ihv
    i0 = np.floor(tx - rxs).astype(np.int32)
    i1 = np.floor(tx + rxs, out=tx).astype(np.int32)
    j0 = np.floor(tv - rvs).astype(np.int32)
    j1 = np.floor(tv + rvs, out=tv).astype(np.int32)
    ok = (i0 >= 0) & (i1 < grid.nx) & (j0 >= 0) & (j1 < grid.nv)
    np.clip(i0, 0, grid.nx - 1, out=i0)
    np.clip(i1, 0, grid.nx - 1, out=i1)
    np.clip(j0, 0, grid.nv - 1, out=j0)
    np.clip(j1, 0, grid.nv - 1, out=j1)
    return ok, i0, i1, j0, j1


def synthesize_half(grid: Grid, x_foot, target, candidates, p: RegionParams) -> HalfStepRegion:
    """Backward reachability of one half step (foot at ``x_foot``) to ``target``.

    Computes the same set as the fixpoint ``C_{k+1} = C_k U Pre(C_k)``, faster: posts move
    forward in ``x`` (velocities are positive on the grid), so cells are processed in blocks of
    columns from the front (large ``x``) to the back with a suffix summed-area table that is
    final for the columns ahead; pairs (cell, omega) whose post starts inside their own block
    are left to ordinary fixpoint rounds at the end. Every admitted cell's post lies in cells
    admitted earlier, so the admission order (``layer``) ranks the cells and the control law
    reaches the target in finitely many samples. Cells whose flow enters the target at one of
    the ``substeps`` instants within ``tau`` are admitted first (the runtime checks the target
    at those instants: an event-triggered foot switch or arrival).
    """
    nx, nv = grid.nx, grid.nv
    W = nv + 1
    omegas = p.omegas()
    order = np.argsort(np.abs(omegas - p.omega0), kind="stable")  # nominal-closest first
    oms = omegas[order]
    K = len(order)
    cand = np.flatnonzero((candidates & ~target).ravel())
    ci, cj = np.divmod(cand, nv)
    uc = grid.x_lo + (ci + 0.5) * grid.hx - x_foot
    vc = grid.v_lo + (cj + 0.5) * grid.hv
    static = _sat(candidates | target)
    tsat = _sat(target)
    region = target.copy()
    layer = np.full((nx, nv), -1, np.int32)
    layer[target] = 0
    control = np.full((nx, nv), -1, np.int16)
    fr, fl, fc = region.ravel(), layer.ravel(), control.ravel()

    # 1. sub-sample arrivals (layer 1). Pre-filter: the box spanned by the cell and its posts
    # under the extreme omegas, with a 3-cell margin, must meet the target.
    if target.any() and cand.size:
        _, i0, i1, j0, j1 = _hulls(grid, x_foot, uc, vc, [p.omega_min, p.omega_max], p.tau, p)
        lo_i = np.maximum(np.minimum(ci, i0.min(0)) - 3, 0)
        hi_i = np.minimum(np.maximum(ci, i1.max(0)) + 3, nx - 1)
        lo_j = np.maximum(np.minimum(cj, j0.min(0)) - 3, 0)
        hi_j = np.minimum(np.maximum(cj, j1.max(0)) + 3, nv - 1)
        nidx = np.flatnonzero(_window_count(tsat, W, lo_i, hi_i, lo_j, hi_j) > 0)
        hit = np.zeros((K, nidx.size), bool)
        for m in range(1, p.substeps + 1):
            ok, i0, i1, j0, j1 = _hulls(
                grid, x_foot, uc[nidx], vc[nidx], oms, p.tau * m / p.substeps, p
            )
            hit |= ok & (_window_count(tsat, W, i0, i1, j0, j1) == (i1 - i0 + 1) * (j1 - j0 + 1))
        anyh = hit.any(0)
        cells = cand[nidx[anyh]]
        fr[cells] = True
        fl[cells] = 1
        fc[cells] = order[hit.argmax(0)[anyh]]
        rest = np.flatnonzero(~fr[cand])
    else:
        rest = np.arange(cand.size)

    # 2. post boxes after tau for the other cells, sorted by column (front first)
    rest = rest[np.argsort(-ci[rest], kind="stable")]
    ok, I0, I1, J0, J1 = _hulls(grid, x_foot, uc[rest], vc[rest], oms, p.tau, p)
    AREA = (I1 - I0 + 1) * (J1 - J0 + 1)
    if not p.sweep:  # prune pairs whose box meets a non-domain cell (they are re-checked in
        #              every fixpoint round; the sweep checks each pair once, so it skips this)
        ok &= _window_count(static, W, I0, I1, J0, J1) == AREA
    live = ok.any(0)
    rest = rest[live]
    ok, I0, I1, J0, J1, AREA = (
        ok[:, live],
        I0[:, live],
        I1[:, live],
        J0[:, live],
        J1[:, live],
        AREA[:, live],
    )
    AREA = np.where(ok, AREA, -1)
    col = ci[rest]
    rank = 2

    def admit(okm, sl):
        nonlocal rank
        anyok = okm.any(axis=0)
        if anyok.any():
            cells = cand[rest[sl][anyok]]
            fr[cells] = True
            fl[cells] = rank
            fc[cells] = order[okm.argmax(axis=0)[anyok]]
            rank += 1
        return anyok

    # 3. sweep: suffix SAT over x (rows >= i), final for the rows ahead of the block
    Sx = np.zeros((nx + 2, nv + 1), np.int32)
    rowcum = np.cumsum(region, axis=1, dtype=np.int32)
    Sx[:nx, 1:] = np.cumsum(rowcum[::-1], axis=0)[::-1]
    Sxf = Sx.ravel()
    P = I0 * W + (J1 + 1)
    Q = I0 * W + J0
    R = (I1 + 1) * W + (J1 + 1)
    T = (I1 + 1) * W + J0
    done = np.zeros(rest.size, bool)
    blk = 4
    if rest.size and p.sweep:
        keys = col // blk
        cuts = np.flatnonzero(np.diff(keys)) + 1
        starts = np.r_[0, cuts]
        ends = np.r_[cuts, rest.size]
        for a0, a1 in zip(starts, ends):
            sl = slice(a0, a1)
            cmax, cmin = int(col[a0]), int(col[a1 - 1])
            fwd = I0[:, sl] > cmax
            cnt = Sxf[P[:, sl]] - Sxf[Q[:, sl]] - Sxf[R[:, sl]] + Sxf[T[:, sl]]
            done[sl] = admit(fwd & (cnt == AREA[:, sl]), sl)
            # refresh the suffix rows of this block (rows cmin..cmax)
            for r in range(cmax, cmin - 1, -1):
                Sx[r, 1:] = Sx[r + 1, 1:] + np.cumsum(region[r], dtype=np.int32)
    # 4. ordinary fixpoint rounds for the deferred pairs
    for _ in range(p.max_iter):
        idx = np.flatnonzero(~done)
        if not idx.size:
            break
        S = _sat(region)
        A_ = (I1[:, idx] + 1) * W + (J1[:, idx] + 1)
        B_ = I0[:, idx] * W + (J1[:, idx] + 1)
        C_ = (I1[:, idx] + 1) * W + J0[:, idx]
        D_ = I0[:, idx] * W + J0[:, idx]
        okm = (S[A_] - S[B_] - S[C_] + S[D_]) == AREA[:, idx]
        a = admit(okm, idx)
        if not a.any():
            break
        done[idx[a]] = True
    return HalfStepRegion(grid, float(x_foot), target, region, layer, control, omegas, rank)


@dataclass
class StepRegions:
    """Composition of the two half steps of one keyframe transition."""

    d: float
    v_target: tuple  # (lo, hi) of the next apex velocity (T_OWS)
    x_target: tuple  # (lo, hi) of the next apex position window (T_OWS)
    shws: HalfStepRegion
    fhws: HalfStepRegion
    t_switch: np.ndarray  # cells of C_SHWS inside the tangent manifolds
    params: RegionParams
    seconds: float = 0.0
    stats: dict = field(default_factory=dict)

    @property
    def composable(self) -> bool:
        """Theorem IV.5: ``C_FHWS n C_SHWS = T_switch != {}``."""
        return bool(self.t_switch.any())

    def coverage(self, x_range, v_range) -> float:
        """Fraction of the cells of ``x_range x v_range`` inside ``C_FHWS`` (e.g. Xi_c)."""
        m = self.fhws.grid.box_mask(x_range[0], x_range[1], v_range[0], v_range[1])
        return float((self.fhws.region & m).sum() / max(m.sum(), 1))


def _band_energy(grid, x_foot, omega):
    """Min and max of ``v^2 - omega^2 (x - x_foot)^2`` over each cell."""
    xl = grid.x_lo + np.arange(grid.nx) * grid.hx - x_foot
    xh = xl + grid.hx
    x2max = np.maximum(xl * xl, xh * xh)
    x2min = np.where((xl <= 0) & (xh >= 0), 0.0, np.minimum(xl * xl, xh * xh))
    vl = grid.v_lo + np.arange(grid.nv) * grid.hv
    vh = vl + grid.hv
    vl2 = np.where(vl > 0, vl * vl, 0.0)
    w2 = omega * omega
    emin = vl2[None, :] - w2 * x2max[:, None]
    emax = (vh * vh)[None, :] - w2 * x2min[:, None]
    return emin, emax


def synthesize_step(
    d, v_target, p: RegionParams = RegionParams(), x_window=None, x_start=None
) -> StepRegions:
    """Controllable regions of one keyframe transition ``T_OWS = (d, v_target)`` (Table I).

    ``x_window``: half-width of the target position window around ``d`` (default
    ``max(0.01, (v_hi tau / substeps + 4 hx) / 2)``, so that a state crossing the window cannot
    jump over it between two event checks). ``x_start``: lower end of the grid (default ``-x_margin``).
    """
    import time

    t0 = time.perf_counter()
    v_lo, v_hi = v_target
    ex = (
        x_window
        if x_window is not None
        else max(0.01, 0.5 * (v_hi * p.tau / p.substeps + 4 * p.hx))
    )
    x_lo = -p.x_margin if x_start is None else x_start
    x_hi = d + max(ex, p.x_margin)
    nx = int(math.ceil((x_hi - x_lo) / p.hx))
    v_lo_g = 0.04
    nv = int(math.ceil((p.v_top - v_lo_g) / p.hv))
    grid = Grid(x_lo, p.hx, nx, v_lo_g, p.hv, nv)
    m = p.energy_margin
    # second half: foot at d; omega in [wmin, wmax] makes E_wmax non-decreasing and E_wmin
    # non-increasing behind the foot, so reaching v in [v_lo, v_hi] at the apex needs
    # E_wmax <= v_hi^2 and E_wmin >= v_lo^2 (with a margin for disturbance and cell size)
    target2 = grid.box_mask(d - ex, d + ex, v_lo, v_hi)
    emin_hi, _ = _band_energy(grid, d, p.omega_max)
    _, emax_lo = _band_energy(grid, d, p.omega_min)
    xl = grid.x_lo + np.arange(nx) * p.hx
    cand2 = (emin_hi <= v_hi**2 + m) & (emax_lo >= v_lo**2 - m) & (xl[:, None] <= d + ex)
    shws = synthesize_half(grid, d, target2, cand2 | target2, p)
    # tangent manifolds of the first half step about the current foot (x = 0)
    emin0, emax0 = _band_energy(grid, 0.0, p.omega0)
    band = (emin0 >= p.v_apex_min**2) & (emax0 <= p.v_apex_max**2)
    t_switch = shws.region & band
    cand1 = (emax0 >= p.v_apex_min**2 - m) & (emin0 <= p.v_apex_max**2 + m)
    fhws = synthesize_half(grid, 0.0, t_switch, cand1 | t_switch, p)
    sec = time.perf_counter() - t0
    return StepRegions(
        d,
        (v_lo, v_hi),
        (d - ex, d + ex),
        shws,
        fhws,
        t_switch,
        p,
        sec,
        {
            "cells": nx * nv,
            "shws_cells": int(shws.region.sum()),
            "fhws_cells": int(fhws.region.sum()),
            "t_switch_cells": int(t_switch.sum()),
            "shws_rounds": shws.iterations,
            "fhws_rounds": fhws.iterations,
        },
    )


def composition_gaps(step_c: StepRegions, step_n: StepRegions) -> list:
    """Corollary IV.6 (i): the cells of ``T_OWS,c`` (shifted into the next step's frame,
    ``x -> x - d_c``) whose centre is not in ``C_FHWS,n``, as ``(x, v)`` centres."""
    g = step_c.shws.grid
    ii, jj = np.nonzero(step_c.shws.target)
    gaps = []
    for i, j in zip(ii, jj):
        x = g.x_lo + (i + 0.5) * g.hx - step_c.d
        v = g.v_lo + (j + 0.5) * g.hv
        if not step_n.fhws.contains(x, v):
            gaps.append((float(x), float(v)))
    return gaps


def composition_fraction(step_c: StepRegions, step_n: StepRegions) -> float:
    n = int(step_c.shws.target.sum())
    return 1.0 - len(composition_gaps(step_c, step_n)) / max(n, 1)


def composes(step_c: StepRegions, step_n: StepRegions) -> bool:
    """Corollary IV.6 (i): ``T_OWS,c subset C_FHWS,n`` (checked at cell centres; the grids are
    aligned when ``d_c`` is a multiple of ``hx``)."""
    return not composition_gaps(step_c, step_n)
