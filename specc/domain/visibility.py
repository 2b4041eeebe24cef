"""Visibility on a grid map: which cells the robot's sensor sees from a cell.

The rule (exact; integer arithmetic only, no floating point):

- A cell ``q`` is *in range* of ``p`` if ``metric(p, q) <= range``, with ``chebyshev``
  ``max(|dr|, |dc|)``, ``manhattan`` ``|dr| + |dc|`` or ``euclidean`` ``dr^2 + dc^2 <= range^2``.
- With ``occlusion``, the *line of sight* is the closed segment between the centres of ``p`` and
  ``q``. It is **blocked** iff

  1. it meets the *open* square (interior) of a static cell, or
  2. it passes through a grid vertex where two static cells meet diagonally on opposite sides of
     the segment (a zero-width "crack" between two diagonal static cells does not leak light).

  Merely touching a static cell's edge or corner does not block (a segment that grazes one
  corner sees past it).
- ``q`` is visible from ``p`` iff it is in range and (no occlusion or its line of sight is not
  blocked). Every cell sees itself, and a free cell always sees its free 4-neighbours when
  ``range >= 1`` (the segment lies inside the two cells); the navigation game relies on both.
- Dynamic obstacles never occlude; only static cells do.

``visible_set`` implements the rule with a grid traversal (the cells and vertices the segment
crosses, in order); ``tests/specc/domain/test_visibility.py`` checks it against an independent
brute force (exact segment/open-square intersection for every static cell, every lattice point of
the segment) on random maps.
"""

from __future__ import annotations

from math import gcd

from specc.domain.model import Cell, GridMap, Sensor

METRICS = ("chebyshev", "manhattan", "euclidean")


def in_range(p: Cell, q: Cell, rng: int, metric: str) -> bool:
    dr, dc = abs(p[0] - q[0]), abs(p[1] - q[1])
    if metric == "chebyshev":
        return max(dr, dc) <= rng
    if metric == "manhattan":
        return dr + dc <= rng
    if metric == "euclidean":
        return dr * dr + dc * dc <= rng * rng
    raise ValueError(f"unknown metric {metric!r}")


def line_of_sight(p: Cell, q: Cell, static) -> bool:
    """True iff the segment between the centres of ``p`` and ``q`` is not blocked by ``static``
    (the rule in the module docstring), by walking the cells and vertices it crosses.

    Coordinates are doubled so centres are odd integers: cell (r, c) spans [2r, 2r+2] x [2c, 2c+2]
    and its centre is (2r+1, 2c+1). A point of the segment is P(t) = A + t (B - A), t in [0, 1].
    The segment crosses the grid line x = 2k at t = (2k - ax) / dx; crossings of both a row and a
    column line at the same t are vertices.
    """
    if p == q:
        return True
    ar, ac = 2 * p[0] + 1, 2 * p[1] + 1
    br, bc = 2 * q[0] + 1, 2 * q[1] + 1
    dr, dc = br - ar, bc - ac
    # Parameters (as fractions num/den with den = |dr|*|dc| or so) of grid-line crossings.
    # Use a common denominator D so every t is an integer n / D.
    D = (abs(dr) or 1) * (abs(dc) or 1)
    events: dict[int, list[str]] = {}
    if dr:
        step = 1 if dr > 0 else -1
        k = ar + step  # first even line after ar (ar odd)
        while (k - ar) * step < abs(dr):
            n = (k - ar) * D // dr  # exact: D is a multiple of |dr|
            events.setdefault(n, []).append("r")
            k += 2 * step
    if dc:
        step = 1 if dc > 0 else -1
        k = ac + step
        while (k - ac) * step < abs(dc):
            n = (k - ac) * D // dc
            events.setdefault(n, []).append("c")
            k += 2 * step
    cr, cc = p  # current cell
    sr = 1 if dr > 0 else -1
    sc = 1 if dc > 0 else -1
    for n in sorted(events):
        kinds = events[n]
        if len(kinds) == 2:
            # Vertex: the two side cells are (cr + sr, cc) and (cr, cc + sc).
            if (cr + sr, cc) in static and (cr, cc + sc) in static:
                return False
            cr, cc = cr + sr, cc + sc
        elif kinds[0] == "r":
            cr += sr
        else:
            cc += sc
        if (cr, cc) in static and (cr, cc) != q:
            return False
    return True


def visible(p: Cell, q: Cell, grid: GridMap, sensor: Sensor) -> bool:
    if not in_range(p, q, sensor.range, sensor.metric):
        return False
    if not sensor.occlusion:
        return True
    return line_of_sight(p, q, grid.static)


def visible_set(p: Cell, grid: GridMap, sensor: Sensor) -> frozenset:
    """The free cells visible from free cell ``p`` (``p`` included)."""
    return frozenset(q for q in grid.free_cells() if visible(p, q, grid, sensor))


def visibility_table(grid: GridMap, sensor: Sensor) -> dict:
    """``{p: visible_set(p)}`` for every free cell ``p``."""
    return {p: visible_set(p, grid, sensor) for p in grid.free_cells()}


# --- brute force (independent oracle, used by the tests) -------------------------------------


def _segment_meets_open_square(a, b, lo_r, lo_c, size) -> bool:
    """Exact: does the closed segment a-b meet the open square (lo_r, lo_r+size) x (lo_c, ...)?
    Liang-Barsky clipping with strict inequalities, in rationals (integer cross-multiplication).
    """
    from fractions import Fraction

    t0, t1 = Fraction(0), Fraction(1)
    for a_, d_, lo, hi in (
        (a[0], b[0] - a[0], lo_r, lo_r + size),
        (a[1], b[1] - a[1], lo_c, lo_c + size),
    ):
        if d_ == 0:
            if not (lo < a_ < hi):
                return False
            continue
        ta = Fraction(lo - a_, d_)
        tb = Fraction(hi - a_, d_)
        if ta > tb:
            ta, tb = tb, ta
        t0 = max(t0, ta)
        t1 = min(t1, tb)
    # The open slab intersection is (t0, t1) intersected with [0, 1]; non-empty iff t0 < t1.
    return t0 < t1


def line_of_sight_brute(p: Cell, q: Cell, static) -> bool:
    """The same rule by brute force: every static cell's interior, every lattice vertex."""
    if p == q:
        return True
    a = (2 * p[0] + 1, 2 * p[1] + 1)
    b = (2 * q[0] + 1, 2 * q[1] + 1)
    for r, c in static:
        if (r, c) in (p, q):
            continue
        if _segment_meets_open_square(a, b, 2 * r, 2 * c, 2):
            return False
    # Lattice points of the segment at even coordinates (grid vertices).
    dr, dc = b[0] - a[0], b[1] - a[1]
    g = gcd(abs(dr), abs(dc))
    ur, uc = dr // g, dc // g
    for i in range(1, g):
        vr, vc = a[0] + i * ur, a[1] + i * uc
        if vr % 2 or vc % 2:
            continue
        if dr == 0 or dc == 0:
            continue  # axis-parallel segments never pass through vertices (centres are odd)
        # The four cells around vertex (vr, vc) in doubled coordinates.
        around = [((vr - 2) // 2 + i_, (vc - 2) // 2 + j_) for i_ in (0, 1) for j_ in (0, 1)]
        # Side cells: those not on the segment's own path through the vertex.
        sr = 1 if dr > 0 else -1
        sc = 1 if dc > 0 else -1
        before = ((vr - sr) // 2, (vc - sc) // 2)
        after = ((vr + sr) // 2, (vc + sc) // 2)
        sides = [cell for cell in around if cell not in (before, after)]
        if all(cell in static for cell in sides):
            return False
    return True
