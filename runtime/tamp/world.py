"""The world a spec was compiled for, read from ``world.json`` (format ``specc-world`` v1).

Everything the loop knows about the map, the obstacles, the sensor, the robot and the action
games' fine model comes from this file (written by ``specc compile`` next to the strategies);
nothing is assumed about the paper's numbers. Coordinates:

* coarse cell ``(r, c)``: row 0 is the top line of the map, north is ``r - 1``;
* world metres: ``x`` east from the map's west edge, ``y`` north from its south edge, so cell
  ``(r, c)`` covers ``x in [c L, (c+1) L]``, ``y in [(rows-1-r) L, (rows-r) L]``;
* fine cell ``(fx, fy)`` of a coarse cell: ``fx`` east, ``fy`` south from its north-west
  corner, side ``c = L / N``;
* heading ``k`` (fine units): compass ``k * g`` degrees, clockwise from north; the phase-space
  planner's heading is the mathematical angle ``90 deg - k g`` (counter-clockwise from east).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from runtime.errors import RuntimeFault

FORMAT = "specc-world"
VERSION = 1
DIRECTIONS = ("N", "E", "S", "W")
DELTAS = {"N": (-1, 0), "E": (0, 1), "S": (1, 0), "W": (0, -1)}
OPPOSITE = {"N": "S", "S": "N", "E": "W", "W": "E"}


@dataclass(frozen=True)
class ObstacleInfo:
    name: str
    speed: int
    moves: int
    start: tuple | None
    allowed: frozenset  # cell indices
    reach: dict  # cell index -> frozenset of cell indices (one turn)


@dataclass(frozen=True)
class Fine:
    """The action games' fine model (one coarse cell)."""

    N: int
    c: float  # fine cell side (m)
    H: int  # headings
    g_deg: float  # heading unit
    margin: int
    cross_units: int
    turn_units: tuple
    step_lengths: tuple
    step_names: tuple
    heights: tuple
    height_names: tuple
    b_safety: float
    nominal: tuple  # [k][i] -> (dx, dy)
    unit: tuple  # [k] -> (ux, uy)
    entry_states: frozenset  # canonical (fx, fy, h)
    # the lateral viability kernel the keyframe library is made for (specc.rom.Kernel), or
    # None (an artifact without one)
    kernel: object = None


@dataclass(frozen=True)
class ActionGameInfo:
    game: str
    artifact: str
    turn: str
    exit: str
    dz_exit: float


@dataclass
class World:
    source: str
    source_sha256: str
    rows: int
    cols: int
    L: float
    static: frozenset
    forbidden: frozenset
    heights: tuple  # [r][c]
    stairs: dict  # (r, c) -> direction
    goals: dict  # name -> frozenset of cells
    start: tuple | None
    cells: list  # index -> (r, c)
    index: dict  # (r, c) -> index
    visible: list  # index -> frozenset of indices
    sensor: dict | None
    obstacles: list  # ObstacleInfo
    regions: dict  # name -> frozenset of indices
    region_names: tuple
    robot: dict
    fine: Fine
    visit: tuple
    belief: str
    nav_game: str
    nav_artifact: str
    moves: list  # index -> {action index: target index}
    actions: tuple
    robot_cells: frozenset
    action_games: list  # ActionGameInfo
    values: dict  # game -> value table

    # ---- geometry -------------------------------------------------------------------------
    def height(self, cell) -> float:
        return self.heights[cell[0]][cell[1]]

    def in_map(self, cell) -> bool:
        return 0 <= cell[0] < self.rows and 0 <= cell[1] < self.cols

    def corner(self, cell):
        """World (x, y) of the north-west corner of a coarse cell."""
        return (cell[1] * self.L, (self.rows - cell[0]) * self.L)

    def centre(self, cell):
        x, y = self.corner(cell)
        return (x + 0.5 * self.L, y - 0.5 * self.L)

    def cell_of(self, x: float, y: float):
        """The coarse cell containing a world point (may be outside the map)."""
        return (self.rows - 1 - math.floor(y / self.L), math.floor(x / self.L))

    def fine_centre(self, cell, fx: int, fy: int):
        """World (x, y) of the centre of absolute fine cell (fx, fy) of ``cell``."""
        x, y = self.corner(cell)
        return (x + (fx + 0.5) * self.fine.c, y - (fy + 0.5) * self.fine.c)

    def terrain(self, x: float, y: float) -> float:
        cell = self.cell_of(x, y)
        return self.height(cell) if self.in_map(cell) else 0.0

    def dist_to_cell(self, x: float, y: float, cell) -> float:
        """Euclidean distance (m) from a point to a coarse cell's square (0 inside)."""
        x0, y1 = self.corner(cell)
        x1, y0 = x0 + self.L, y1 - self.L
        return math.hypot(max(x0 - x, 0.0, x - x1), max(y0 - y, 0.0, y - y1))

    def target(self, p: int, action: int) -> int | None:
        return self.moves[p].get(action)

    def direction(self, a: int) -> str | None:
        name = self.actions[a]
        return name if name in DELTAS else None

    def action_index(self, name: str) -> int:
        return self.actions.index(name)

    def heading_rad(self, k: float) -> float:
        """Mathematical angle (counter-clockwise from east) of fine heading ``k``."""
        return math.radians(90.0 - k * self.fine.g_deg)


def _fault(path, what) -> RuntimeFault:
    return RuntimeFault(
        "RT0204",
        f"{path}: {what}",
        "recompile the spec with `specc compile SPEC -o DIR`; the runtime reads "
        f"{FORMAT} version {VERSION}",
    )


def _cells(xs):
    return [tuple(int(v) for v in c) for c in xs]


def load_world(path) -> World:
    """Read and check ``world.json``; ``RuntimeFault`` RT0201/RT0204 on bad input."""
    path = Path(path)
    try:
        doc = json.loads(path.read_text("utf-8"))
    except FileNotFoundError:
        raise RuntimeFault(
            "RT0201",
            f"{path}: no such file",
            "the artifact folder of a spec with a map and a robot block has a world.json; "
            "compile one with `specc compile SPEC -o DIR`",
        ) from None
    except (OSError, ValueError) as e:
        raise _fault(path, f"cannot be read ({e})") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise _fault(path, f"not a {FORMAT} file")
    if doc.get("version") != VERSION:
        raise _fault(path, f"format version {doc.get('version')!r}")
    try:
        return _build(doc)
    except RuntimeFault:
        raise
    except (KeyError, TypeError, ValueError, IndexError) as e:
        raise _fault(path, f"malformed ({type(e).__name__}: {e})") from None


def _kernel(doc):
    if doc is None:
        return None
    from specc.rom.kernel import from_dict

    return from_dict(doc)


def _build(doc) -> World:
    mp, ob, fn = doc["map"], doc["observation"], doc["fine"]
    cells = _cells(ob["cells"])
    index = {c: i for i, c in enumerate(cells)}
    n = len(cells)
    visible = [frozenset(int(q) for q in vs) for vs in ob["visible"]]
    if len(visible) != n or any(q >= n or q < 0 for vs in visible for q in vs):
        raise ValueError("observation.visible does not match observation.cells")
    obstacles = []
    for o in doc["obstacles"]:
        allowed = frozenset(int(x) for x in o["allowed"])
        reach = {int(k): frozenset(int(q) for q in v) for k, v in o["reach"].items()}
        if set(reach) != set(allowed):
            raise ValueError(f"obstacle {o['name']}: reach does not cover its cells")
        obstacles.append(
            ObstacleInfo(
                o["name"],
                int(o["speed"]),
                int(o["moves"]),
                tuple(o["start"]) if o["start"] is not None else None,
                allowed,
                reach,
            )
        )
    regions = {
        nm: frozenset(index[tuple(c)] for c in cs) for nm, cs in doc["regions"]["cells"].items()
    }
    H = int(fn["headings"])
    fine = Fine(
        N=int(fn["N"]),
        c=float(fn["cell_m"]),
        H=H,
        g_deg=float(fn["heading_unit_deg"]),
        margin=int(fn["margin"]),
        cross_units=int(fn["cross_units"]),
        turn_units=tuple(int(u) for u in fn["turn_units"]),
        step_lengths=tuple(float(d) for d in fn["step_lengths"]),
        step_names=tuple(fn["step_names"]),
        heights=tuple(float(z) for z in fn["heights"]),
        height_names=tuple(fn["height_names"]),
        b_safety=float(fn["b_safety"]),
        nominal=tuple(tuple(tuple(int(a) for a in dxy) for dxy in row) for row in fn["nominal"]),
        unit=tuple(tuple(int(a) for a in u) for u in fn["unit"]),
        entry_states=frozenset(tuple(int(a) for a in s) for s in fn["entry_states"]),
        kernel=_kernel(fn.get("lateral_kernel")),
    )
    if len(fine.nominal) != H or len(fine.unit) != H:
        raise ValueError("fine.nominal/unit do not have one row per heading")
    nav = doc["navigation"]
    L = float(mp["cell_size"])
    if abs(fine.c * fine.N - L) > 1e-6:
        raise ValueError(f"fine cells ({fine.N} x {fine.c} m) do not tile the {L} m cells")
    return World(
        source=doc["source"],
        source_sha256=doc["source_sha256"],
        rows=int(mp["rows"]),
        cols=int(mp["cols"]),
        L=L,
        static=frozenset(_cells(mp["static"])),
        forbidden=frozenset(_cells(mp["forbidden"])),
        heights=tuple(tuple(float(h) for h in row) for row in mp["heights"]),
        stairs={(int(r), int(c)): d for r, c, d in mp["stairs"]},
        goals={k: frozenset(_cells(v)) for k, v in mp["goals"].items()},
        start=tuple(mp["start"]) if mp["start"] is not None else None,
        cells=cells,
        index=index,
        visible=visible,
        sensor=ob["sensor"],
        obstacles=obstacles,
        regions=regions,
        region_names=tuple(doc["regions"]["names"]),
        robot=dict(doc["robot"]),
        fine=fine,
        visit=tuple(doc["task"]["visit"]),
        belief=doc["task"]["belief"],
        nav_game=nav["game"],
        nav_artifact=nav["artifact"],
        moves=[{int(a): int(q) for a, q in m.items()} for m in nav["moves"]],
        actions=tuple(nav["actions"]),
        robot_cells=frozenset(int(x) for x in nav["robot_cells"]),
        action_games=[
            ActionGameInfo(g["game"], g["artifact"], g["turn"], g["exit"], float(g["dz_exit"]))
            for g in doc["action_games"]
        ],
        values=doc["values"],
    )
