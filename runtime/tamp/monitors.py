"""Safety monitors of the loop, fed at every control tick, keyframe and navigation turn.

They measure the run against the world, independently of the strategies' own bookkeeping:

* obstacles: clearance between the robot's bodies (a disc of ``robot_radius`` around the CoM,
  the feet as points) and each obstacle's disc; a collision is a clearance below zero;
* static cells: the CoM or a foot inside a static or forbidden cell, or off the map;
* falls: what the physics reports (the ROM cannot fall; the hook is the same);
* belief: at every navigation turn, every hidden obstacle's true cell is among the cells the
  strategy's belief allows (``belief_sound``), and the strategy's belief bits equal those an
  independent tracker computes (``belief_consistent``);
* clearance: at every keyframe, the waypoint's fine cell keeps ``b_safety`` (metres) from every
  neighbouring coarse cell that may hold an obstacle (all eight but the entry and exit cells of
  the coarse move, as the action games assume), and no foot is inside such a cell;
* terrain: each foot lands at the height of the terrain under it (within ``MISSTEP_M``).

A count goes up once per episode of contact (entering the bad condition), not per tick.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from runtime.tamp.world import DELTAS, World

EPS = 1e-9
MISSTEP_M = 0.02  # m between a landed sole and the terrain (a stair rises 0.1 m)


@dataclass
class Counter:
    count: int = 0
    active: bool = False
    first: dict | None = None

    def update(self, bad: bool, what: dict | None = None) -> None:
        if bad and not self.active:
            self.count += 1
            if self.first is None:
                self.first = what
        self.active = bad


@dataclass
class Monitors:
    world: World
    robot_radius: float = 0.25
    obstacle_radius: float = 0.3
    collisions: Counter = field(default_factory=Counter)
    static: Counter = field(default_factory=Counter)
    neighbour: Counter = field(default_factory=Counter)
    falls: int = 0
    missteps: int = 0
    min_clearance: float = math.inf
    min_centre_distance: float = math.inf
    min_waypoint_clearance: float = math.inf
    clearance_violations: int = 0
    belief_checks: int = 0
    belief_violations: list = field(default_factory=list)
    belief_mismatches: int = 0
    contract_violations: int = 0

    # ---- every tick -----------------------------------------------------------------------
    def tick(self, t: float, com, feet: dict, obstacles: list, move) -> None:
        """``obstacles``: (x, y) per obstacle; ``move``: (cell, entry cell, exit cell) of the
        coarse move in progress, or None when standing."""
        w = self.world
        pts = [(com[0], com[1])] + [(f[0], f[1]) for f in feet.values()]
        worst = math.inf
        for ox, oy in obstacles:
            dc = math.hypot(com[0] - ox, com[1] - oy)
            self.min_centre_distance = min(self.min_centre_distance, dc)
            c = dc - self.robot_radius - self.obstacle_radius
            for f in feet.values():
                c = min(c, math.hypot(f[0] - ox, f[1] - oy) - self.obstacle_radius)
            worst = min(worst, c)
        if obstacles:
            self.min_clearance = min(self.min_clearance, worst)
            self.collisions.update(worst < 0.0, {"t": round(t, 4), "clearance_m": round(worst, 4)})
        bad = None
        for x, y in pts:
            cell = w.cell_of(x, y)
            if not w.in_map(cell) or cell in w.static or cell in w.forbidden:
                bad = {"t": round(t, 4), "cell": list(cell)}
                break
        self.static.update(bad is not None, bad)
        if move is not None:
            hit = None
            for side, f in feet.items():
                for nb, (x0, x1, y0, y1) in self._boxes(move):
                    if x0 <= f[0] <= x1 and y0 <= f[1] <= y1:
                        hit = {"t": round(t, 4), "foot": side, "cell": list(nb)}
            self.neighbour.update(hit is not None, hit)

    def _boxes(self, move):
        """The squares of the guarded neighbours of a move that may hold an obstacle."""
        cache = self.__dict__.setdefault("_box_cache", {})
        if move not in cache:
            w = self.world
            cell, entry, exit_ = move
            out = []
            for nb in _guarded(cell, entry, exit_):
                if _holds_obstacle(w, nb):
                    x0, y1 = w.corner(nb)
                    out.append((nb, (x0, x0 + w.L, y1 - w.L, y1)))
            cache[move] = out
        return cache[move]

    # ---- every keyframe ------------------------------------------------------------------
    def keyframe(self, point, move) -> float:
        """Clearance (m) of the waypoint's fine cell centre from the neighbours the action game
        keeps it from; counts a violation below b_safety."""
        cell, entry, exit_ = move
        w = self.world
        gap = min(w.dist_to_cell(point[0], point[1], nb) for nb in _guarded(cell, entry, exit_))
        self.min_waypoint_clearance = min(self.min_waypoint_clearance, gap)
        if gap < w.fine.b_safety - 1e-6:
            self.clearance_violations += 1
        return gap

    def landing(self, foot) -> None:
        """A foot that lands off the terrain's height under it (on a stair's edge, a step
        planned for the wrong level) is a misstep; physics lands within millimetres."""
        if abs(foot[2] - self.world.terrain(foot[0], foot[1])) > MISSTEP_M:
            self.missteps += 1

    # ---- every navigation turn -------------------------------------------------------------
    def belief(self, turn: int, true_cells: list, allowed: list, names: list) -> None:
        """``allowed[i]``: the cells the strategy's belief allows hidden obstacle i (None when
        it is visible)."""
        self.belief_checks += 1
        for i, cells in enumerate(allowed):
            if cells is not None and true_cells[i] not in cells:
                self.belief_violations.append(
                    {
                        "turn": turn,
                        "obstacle": names[i],
                        "cell": list(self.world.cells[true_cells[i]]),
                    }
                )


def _guarded(cell, entry, exit_):
    """The eight neighbours of ``cell`` but the entry and exit cells."""
    skip = {entry, exit_}
    return [
        (cell[0] + dr, cell[1] + dc)
        for dr in (-1, 0, 1)
        for dc in (-1, 0, 1)
        if (dr, dc) != (0, 0) and (cell[0] + dr, cell[1] + dc) not in skip
    ]


def _holds_obstacle(w: World, nb) -> bool:
    """A neighbour a foot must not enter: static, off the map, or one a dynamic obstacle may
    occupy (every free cell some obstacle is allowed in)."""
    if not w.in_map(nb) or nb in w.static:
        return True
    j = w.index.get(nb)
    return any(j in ob.allowed for ob in w.obstacles)


def entry_exit_cells(cell, entry: str, exit_: str):
    de, dx = DELTAS[entry], DELTAS[exit_]
    return (cell[0] + de[0], cell[1] + de[1]), (cell[0] + dx[0], cell[1] + dx[1])
