"""The fine-level abstraction of one coarse cell (Sec. VI-B, VI-C): grid, headings, motion tables,
safety geometry. Pure Python + numpy; the GR(1) game (``specc.locomotion.game``) and the explicit
model (``specc.locomotion.explicit``) are both generated from the tables built here, so they agree
by construction, and the tests check them against each other and against plain geometry.

Frame ("canonical frame"). Every action game is built for a robot that entered the coarse cell C
through its *south* side. The fine grid has ``N = fine_cells`` cells per side; a fine cell is
``(fx, fy)`` with ``fx`` the column (east +) and ``fy`` the row (south +), as the coarse map
(row 0 on top). C covers ``0 <= fx, fy < N``; the variable domains extend ``margin`` cells past
every edge so that one step out of C is representable. The centre of fine cell (fx, fy) is at
``((fx + 0.5) c, (fy + 0.5) c)`` metres from C's north-west corner, ``c = cell_size / N``.
Runtime moves from other entry sides are rotations of this frame by multiples of 90 degrees
(exact on a square grid; headings rotate by ``H / 4``), see ``specc.locomotion.compose``.

Headings. ``H = 360 / g`` headings, ``g`` the granularity of the spec's heading changes (the gcd
of the non-zero ``|heading_changes|``: 22.5 deg -> 16 headings, 18 deg -> 20). Heading ``k`` is
the compass angle ``k g`` (0 = north, clockwise), so east is ``H/4``.

Motion per step. A step of length ``d`` along heading ``k`` moves the waypoint by
``(round(d sin(k g) / c), -round(d cos(k g) / c))`` fine cells (round half away from zero),
computed once per (heading, step length) into a lookup table. The step is taken along the heading
*after* the step's heading change (footnote 4: during steering the step reaches the next waypoint
in the new local frame). The GR(1) game never does trigonometry: each distinct table entry
becomes one clause ``(selector) -> fx' = fx + a``. Rounding error per step is at most half a fine
cell per axis; the drift it hides is what the lateral nondeterministic transition (below) and the
PSP's online waypoint correction (Fig. 15) absorb.

Nondeterminism (environment choices, Fig. 9 and Fig. 12c). ``tnd`` in {nominal, forward,
backward}: the foot lands one fine cell further / shorter along the new heading (unit vector
``(round(sin), -round(cos))``). ``lat`` in {none, left, right}: the waypoint is shifted one fine
cell perpendicular to the new heading; allowed only on the first straight step after a turn
("the waypoint transitions nondeterministically following the turn", Fig. 9; Table II: waypoint
corrections occur in the last step of a turning sequence).

Safety (b_safety). A fine cell is *safe* when its centre is at least ``b_safety`` (Euclidean)
from every neighbouring coarse cell that may hold an obstacle. In the canonical frame those are
all eight neighbours except the entry cell (the robot just came from it and never re-enters it
within this game) and the exit cell (the navigation game guarantees it is free when it requests
the move). The waypoint must stay in safe cells of C, or cross into the exit cell; it never
crosses into any other neighbour.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

from specc.diagnostics import Diagnostic, SpeccError

# neighbour offsets (drow, dcol) in the canonical frame
SIDES = {"N": (-1, 0), "E": (0, 1), "S": (1, 0), "W": (0, -1)}
ENTRY = "S"
# exit side of the canonical frame for each relative move
TURNS = {"straight": "N", "right": "E", "left": "W", "back": "S"}
TND = ("nominal", "forward", "backward")
LAT = ("none", "left", "right")
TND_SIGN = {"nominal": 0, "forward": 1, "backward": -1}
LAT_SIGN = {"none": 0, "left": -1, "right": 1}
EPS = 1e-9


def rhalf(x: float) -> int:
    """Round half away from zero (symmetric, so mirrored headings get mirrored tables)."""
    return int(math.copysign(math.floor(abs(x) + 0.5 + 1e-12), x))


def _frac(x: float) -> Fraction:
    return Fraction(x).limit_denominator(1000)


def heading_granularity(changes) -> Fraction:
    """The gcd (degrees, as a Fraction) of the non-zero heading changes."""
    nz = [abs(_frac(c)) for c in changes if abs(c) > EPS]
    if not nz:
        return Fraction(90)
    g = nz[0]
    for v in nz[1:]:
        # gcd of fractions a/b, c/d = gcd(ad, cb) / bd
        num = math.gcd(g.numerator * v.denominator, v.numerator * g.denominator)
        g = Fraction(num, g.denominator * v.denominator)
    return g


def _err(code, msg, span=None, help=""):
    return SpeccError(Diagnostic(code, msg, span, help=help), exit_code=1)


@dataclass
class FineModel:
    """Everything the action games are made of. Build with :func:`build_model`."""

    N: int  # fine cells per coarse side
    cell_size: float  # coarse cell side (m)
    c: float  # fine cell side (m)
    H: int  # number of headings
    g_deg: float  # heading granularity (deg)
    step_lengths: tuple  # allowed step lengths (m), in spec order (after ROM filtering)
    step_names: tuple  # enum names of step lengths
    turn_units: tuple  # allowed heading changes in units of g (after ROM filtering), sorted
    heights: tuple  # step heights (m), spec order
    height_names: tuple
    b_safety: float
    margin: int  # cells beyond each edge in the variable domains
    nominal: dict  # (k, di) -> (dx, dy) nominal displacement along heading k
    unit: dict  # k -> (ux, uy) one fine cell along heading k
    viable: dict  # di -> frozenset of dj allowed next (ROM step-length transitions)
    turn_rules: list  # list of TurnRule from the ROM turning-sequence library
    steps_per_90: int
    max_turn_deg: float
    cross_units: int  # heading tolerance (units of g) when crossing into the exit cell
    rom_info: dict = field(default_factory=dict)
    ruled_out: list = field(default_factory=list)  # (action, reason) from the ROM
    # the composition contract: canonical (fx, fy, h) where every game may start; None: all of
    # entry_cells() x entry_headings() (see specc.locomotion.compose.entry_contract)
    entry_set: frozenset | None = None
    # the apex-speed bands (``specc.rom.SpeedBands``) the keyframe library is made for
    band: object = None
    # with the bands: {stance index: last turns} after which the robot is in the band every
    # game starts in (a straight step's); the waypoint crosses into the exit cell only there
    entry_turns: dict | None = None

    @property
    def lo(self) -> int:
        return -self.margin

    @property
    def hi(self) -> int:
        return self.N - 1 + self.margin

    # ---- motion -------------------------------------------------------------------------
    def displacement(self, k: int, di: int, tnd: str = "nominal", lat: str = "none"):
        """Fine-cell displacement of a step of length index ``di`` along (new) heading ``k``."""
        dx, dy = self.nominal[(k % self.H, di)]
        s = TND_SIGN[tnd]
        ux, uy = self.unit[k % self.H]
        dx, dy = dx + s * ux, dy + s * uy
        ls = LAT_SIGN[lat]
        if ls:
            px, py = self.unit[(k + ls * self.H // 4) % self.H]
            dx, dy = dx + px, dy + py
        return dx, dy

    def outcomes(self, after_turn: bool):
        """The environment's (tnd, lat) choices; lateral shifts only when ``after_turn`` (the
        executed step is straight and the one before it turned)."""
        lats = LAT if after_turn else ("none",)
        return [(t, l) for t in TND for l in lats]

    # ---- geometry -----------------------------------------------------------------------
    def centre(self, fx: int, fy: int):
        """(x east, y south) of the cell centre, metres from C's north-west corner."""
        return ((fx + 0.5) * self.c, (fy + 0.5) * self.c)

    def region(self, fx: int, fy: int):
        """The coarse cell offset (drow, dcol) in {-1,0,1}^2 that contains the fine cell."""
        return (
            fy // self.N if fy >= 0 else -1 if fy >= -self.N else -2,
            fx // self.N if fx >= 0 else -1 if fx >= -self.N else -2,
        )

    def dist_to_cell(self, fx: int, fy: int, off) -> float:
        """Euclidean distance (m) from the centre of (fx, fy) to the coarse cell at ``off``."""
        x, y = self.centre(fx, fy)
        L = self.cell_size
        r0, c0 = off[0] * L, off[1] * L
        ddx = max(c0 - x, 0.0, x - (c0 + L))
        ddy = max(r0 - y, 0.0, y - (r0 + L))
        return math.hypot(ddx, ddy)

    def obstacle_cells(self, exit_side: str):
        """Neighbour offsets that may hold obstacles for a game with this exit side."""
        keep = {SIDES[ENTRY], SIDES[exit_side]}
        return [
            (dr, dc)
            for dr in (-1, 0, 1)
            for dc in (-1, 0, 1)
            if (dr, dc) != (0, 0) and (dr, dc) not in keep
        ]

    def safe(self, fx: int, fy: int, exit_side: str) -> bool:
        key = (fx, fy, exit_side)
        cache = self.__dict__.setdefault("_safe_cache", {})
        if key not in cache:
            cache[key] = all(
                self.dist_to_cell(fx, fy, o) >= self.b_safety - EPS
                for o in self.obstacle_cells(exit_side)
            )
        return cache[key]

    def in_goal_region(self, fx: int, fy: int, exit_side: str) -> bool:
        """Beyond the exit edge (inside the exit cell) and safe."""
        return self.region(fx, fy) == SIDES[exit_side] and self.safe(fx, fy, exit_side)

    def allowed(self, fx: int, fy: int, exit_side: str) -> bool:
        """Where the waypoint may be: safe cells of C, or the goal region."""
        if self.region(fx, fy) == (0, 0):
            return self.safe(fx, fy, exit_side)
        return self.in_goal_region(fx, fy, exit_side)

    def exit_heading(self, exit_side: str) -> int:
        return {"N": 0, "E": self.H // 4, "S": self.H // 2, "W": 3 * self.H // 4}[exit_side]

    def heading_ok(self, k: int, exit_side: str) -> bool:
        """Heading within ``cross_units`` of the exit direction (required when crossing)."""
        off = (k - self.exit_heading(exit_side)) % self.H
        return min(off, self.H - off) <= self.cross_units

    def entry_cells(self):
        """Fine cells of C where a game starts: the image of any game's goal region under the
        frame change to the next cell (rows within ``margin`` of the south edge), safe for
        every exit (the entry set must not depend on the next request)."""
        out = []
        for fy in range(self.N - self.margin, self.N):
            for fx in range(self.N):
                if all(self.safe(fx, fy, e) for e in TURNS.values()):
                    out.append((fx, fy))
        return out

    def entry_states(self) -> frozenset:
        if self.entry_set is None:
            self.entry_set = frozenset(
                (x, y, k) for x, y in self.entry_cells() for k in self.entry_headings()
            )
        return self.entry_set

    def hand_over(self, exit_side: str, fx: int, fy: int, h: int):
        """Canonical (fx, fy, h) of the next game once the waypoint is at (fx, fy) with heading
        h in the exit cell: shift into the exit cell, rotate its entry side to the south."""
        dr, dc = SIDES[exit_side]
        fx, fy = fx - dc * self.N, fy - dr * self.N
        entry = {"N": "S", "S": "N", "E": "W", "W": "E"}[exit_side]
        q = (2 - "NESW".index(entry)) % 4
        for _ in range(q):
            fx, fy = self.N - 1 - fy, fx
        return fx, fy, (h + q * self.H // 4) % self.H

    def crossing_ok(self, fx: int, fy: int, h: int, exit_side: str) -> bool:
        """The waypoint may enter the exit cell at (fx, fy) with heading h: the next game can
        start there (its image is in the entry set)."""
        return (
            self.in_goal_region(fx, fy, exit_side)
            and self.heading_ok(h, exit_side)
            and self.hand_over(exit_side, fx, fy, h) in self.entry_states()
        )

    def entry_headings(self):
        return [k for k in range(self.H) if self.heading_ok(k, "N")]

    def rows_allowed(self, exit_side: str, pred=None):
        """{fy: sorted list of fx} with ``pred(fx, fy)`` (default: allowed)."""
        pred = pred or (lambda fx, fy: self.allowed(fx, fy, exit_side))
        out = {}
        for fy in range(self.lo, self.hi + 1):
            xs = [fx for fx in range(self.lo, self.hi + 1) if pred(fx, fy)]
            if xs:
                out[fy] = xs
        return out


@dataclass(frozen=True)
class TurnRule:
    """One entry of the keyframe library, as the game uses it: when the robot, with stance foot
    ``stance`` (or any if None), after a turn in ``last_turns`` (or any if None), commands heading
    change ``turn`` (units; sign: + right), the step length of the same keyframe must be one of
    ``steps`` (indices). ``reason`` says
    which theorem decides it (for ``explain``)."""

    stance: str | None
    turn: int
    steps: frozenset
    reason: str
    last_turns: frozenset | None = None  # only after these executed turns (None: any)


def step_name(d: float) -> str:
    return "d" + str(int(round(d * 100))).zfill(2)


def height_name(z: float) -> str:
    cm = int(round(z * 100))
    return "flat" if cm == 0 else ("up" if cm > 0 else "down") + str(abs(cm))


def _intervals(xs):
    """Sorted ints -> list of (lo, hi) runs."""
    runs = []
    for x in xs:
        if runs and x == runs[-1][1] + 1:
            runs[-1][1] = x
        else:
            runs.append([x, x])
    return [tuple(r) for r in runs]


intervals = _intervals
