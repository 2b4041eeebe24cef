"""Independent geometric oracles for the action-game tests (no specc.locomotion imports)."""

from __future__ import annotations

import math

SIDE = {"N": (-1, 0), "E": (0, 1), "S": (1, 0), "W": (0, -1)}
EXIT = {"straight": "N", "right": "E", "left": "W", "back": "S"}


def dist_rect(x, y, r0, c0, L):
    ddx = max(c0 - x, 0.0, x - (c0 + L))
    ddy = max(r0 - y, 0.0, y - (r0 + L))
    return math.hypot(ddx, ddy)


def clearance(fx, fy, N, L, exit_side):
    """Smallest distance (m) from the centre of fine cell (fx, fy) (canonical frame, entered
    from the south) to any neighbouring coarse cell other than the entry (S) and exit cells."""
    c = L / N
    x, y = (fx + 0.5) * c, (fy + 0.5) * c
    out = math.inf
    for dr in (-1, 0, 1):
        for dc in (-1, 0, 1):
            if (dr, dc) in ((0, 0), SIDE["S"], SIDE[exit_side]):
                continue
            out = min(out, dist_rect(x, y, dr * L, dc * L, L))
    return out


def coarse_of(fx, fy, N):
    return (math.floor(fy / N), math.floor(fx / N))


def _round_half_away(x):
    return int(math.copysign(math.floor(abs(x) + 0.5 + 1e-12), x))


def step_cells(d, heading_deg, c, tnd="nominal", lat="none"):
    """Fine-cell displacement (east, south) of a step of ``d`` metres along the compass heading
    ``heading_deg`` (0 north, clockwise) on fine cells of ``c`` metres, as the game semantics
    states it: the nominal landing rounded per axis, a forward/backward perturbation of one fine
    cell along the heading, a lateral shift of one fine cell to the left/right of it."""
    th = math.radians(heading_deg)
    dx, dy = _round_half_away(d * math.sin(th) / c), -_round_half_away(d * math.cos(th) / c)
    s = {"nominal": 0, "forward": 1, "backward": -1}[tnd]
    dx += s * _round_half_away(math.sin(th))
    dy -= s * _round_half_away(math.cos(th))
    ls = {"none": 0, "left": -1, "right": 1}[lat]
    if ls:
        ph = th + ls * math.pi / 2
        dx += _round_half_away(math.sin(ph))
        dy -= _round_half_away(math.cos(ph))
    return dx, dy
