"""The domain model: what a `.spec` file's domain blocks mean, independent of syntax.

The language front end (``specc.lang``) parses ``map``, ``regions``, ``obstacle``, ``sensor``,
``task`` and ``locomotion`` blocks into these types; the domain lowering (``specc.domain`` for the
navigation game, ``specc.locomotion`` for the action-planner game) consumes them. Nothing here
depends on lark or on BDDs.

Conventions: a cell is ``(row, col)``, row 0 is the top line of the ASCII map, col 0 its left
character; north is row - 1, east col + 1. Lengths in metres, angles in degrees in the model
(radians only inside numerical code), velocities in m/s.

Changes to this file are additive (new optional fields with defaults): several stages read it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from specc.diagnostics.span import Span

Cell = tuple[int, int]
# The side of a map cell (m) when the spec does not give one, and the cell the locomotion stage
# assumes without a map: the paper's 2.7 m cells (Sec. IX-A, a 10 x 5 grid).
CELL_SIZE = 2.7
DIRECTIONS = ("N", "E", "S", "W")
DELTAS = {"N": (-1, 0), "E": (0, 1), "S": (1, 0), "W": (0, -1)}


@dataclass(frozen=True)
class GridMap:
    """A workspace grid. ``static`` cells are static obstacles; every other in-bounds cell is free
    (possibly with terrain height or stairs)."""

    name: str
    rows: int
    cols: int
    cell_size: float = CELL_SIZE
    static: frozenset = frozenset()  # of Cell
    goals: tuple = ()  # ((goal name, frozenset of Cell), ...) in declaration order
    heights: tuple = ()  # ((Cell, height in m), ...) for cells whose height is not 0
    stairs: tuple = ()  # ((Cell, direction in DIRECTIONS), ...): a stair cell is entered and
    #                      left only moving in its direction (up) or the opposite (down)
    forbidden: frozenset = frozenset()  # cells the robot may not enter (but obstacles may)
    start: Cell | None = None  # robot start cell, if the map marks one
    span: Span | None = None

    def in_bounds(self, c: Cell) -> bool:
        return 0 <= c[0] < self.rows and 0 <= c[1] < self.cols

    def free_cells(self) -> list[Cell]:
        """Cells that are not static obstacles, row-major (the canonical cell numbering)."""
        return [
            (r, c) for r in range(self.rows) for c in range(self.cols) if (r, c) not in self.static
        ]

    def goal(self, name: str) -> frozenset:
        for n, cells in self.goals:
            if n == name:
                return cells
        raise KeyError(name)

    def height(self, c: Cell) -> float:
        return dict(self.heights).get(c, 0.0)


@dataclass(frozen=True)
class Regions:
    """A partition of the free cells into named belief regions (Sec. VI-E)."""

    names: tuple  # region names, in declaration order
    cells: tuple  # frozenset of Cell per region, parallel to ``names``
    span: Span | None = None


@dataclass(frozen=True)
class Obstacle:
    """A dynamic obstacle (Sec. VI-A): moves at most ``speed`` cells per turn in the given
    neighbourhood, never onto the robot when the robot stands still, never into static or
    ``forbidden`` cells, and eventually gets out of the way (fairness)."""

    name: str
    start: Cell | None = None  # None: anywhere allowed initially
    speed: int = 1
    neighbourhood: int = 4  # 4 or 8
    forbidden: frozenset = frozenset()
    span: Span | None = None


@dataclass(frozen=True)
class Sensor:
    """The robot's sensor: a cell is visible if within ``range`` (``metric``) and, if
    ``occlusion``, the line of sight between cell centres is not blocked by a static obstacle."""

    range: int
    metric: str = "chebyshev"  # chebyshev | manhattan | euclidean
    occlusion: bool = True
    span: Span | None = None


@dataclass(frozen=True)
class Task:
    """What the robot must do: visit ``goals`` in order, infinitely often (GT1/GT2 scheme), with
    a belief abstraction of the chosen kind for obstacles out of sight."""

    goals: tuple = ()  # goal names, in visiting order
    belief: str = "individual"  # individual | joint | none
    span: Span | None = None


@dataclass(frozen=True)
class Locomotion:
    """The robot's reduced-order locomotion model (Sec. III-IV, Table III)."""

    h_apex: float = 0.985
    g: float = 9.81
    v_apex_min: float = 0.2
    v_apex_max: float = 0.7
    v_max: float = 1.0  # switching-velocity limit
    dy1_d: float = 0.10
    dy2_d: float = 0.14
    step_lengths: tuple = (0.21, 0.28, 0.31, 0.38, 0.42, 0.43, 0.47, 0.52)
    heading_changes: tuple = (-22.5, 0.0, 22.5)  # degrees
    step_heights: tuple = (-0.2, -0.1, 0.0, 0.1, 0.2)
    b_safety: float = 0.52
    fine_cells: int = 26  # fine grid cells per coarse cell side
    span: Span | None = None


@dataclass(frozen=True)
class DomainSpec:
    """Everything a spec says about the world and the robot; any part may be absent."""

    map: GridMap | None = None
    regions: Regions | None = None
    obstacles: tuple = ()  # of Obstacle
    sensor: Sensor | None = None
    task: Task | None = None
    locomotion: Locomotion | None = None
    extra: dict = field(default_factory=dict)
