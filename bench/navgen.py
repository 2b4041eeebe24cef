"""Navigation games written the way scripts write SLUGS input by hand (issue 16's benchmarks).

Published robot-navigation specs of this field are not compiled from a high-level language: a
script walks the map and writes one ``.slugsin`` clause per (robot cell, obstacle state) pair,
listing the obstacle's possible next states. This module writes such games, so that the engine
is measured on their shape: thousands of flat clauses, integers as SLUGS-style bit groups
(``robot@0.0.N robot@1 ...``), 1-10 MB of text, no ``$`` sharing.

The game (a W x H grid; ``#`` walls, ``o`` pillars; both block movement and sight):

- System: ``robot``, an integer over the free cells, and its ``heading`` (N, E, S, W): each
  step it moves one cell ahead, turns by 90 degrees or stays (``--no-heading``: it moves to any
  4-neighbour or stays, and has no heading).
- Environment: per obstacle ``k``, ``obs_k``, one integer over its zone's cells (obstacle seen
  there) and the nonempty subsets of its belief regions (obstacle unseen; the set of regions it
  may be in). The zone is a room; its regions are bands of rows.
- ENV_TRANS, one clause per (robot cell r, obstacle state s): the obstacle moves by at most one
  cell within its zone and never onto the robot's cell; every reachable cell that r sees
  (Chebyshev range ``sense``, line of sight not through walls or pillars) is a successor of its
  own, and the unseen reachable cells collapse into one successor: the set of their regions.
- SYS_TRANS: one movement clause per robot cell; one collision clause per zone cell (never step
  onto a seen obstacle). The ``--collide-belief`` variant adds one collision clause per (cell,
  belief set) pair, the cell in one of the set's regions: the robot never enters a cell where
  an unseen obstacle may be. When a goal lies in a region the robot cannot see whole, the
  environment keeps the obstacle unseen there and the game is unrealizable (checked against
  SLUGS by tests/bench/test_navgen.py).
- Liveness: the system visits goal A (top left) and goal B (bottom right, inside obstacle 1's
  room) infinitely often; each obstacle is infinitely often unseen. (A weaker fairness, "at
  home or unseen", lets an obstacle guard a band of its room for ever while at home: with two
  obstacles every route between the goals is guarded and the game is unrealizable.)

    python bench/navgen.py 10 12 --obstacles 2 -o nav_10x12_2.slugsin
    python bench/navgen.py 5 5 --collide-belief              # to stdout

Deterministic: the same arguments give byte-identical files.
"""

from __future__ import annotations

import argparse
import itertools
import sys
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Params:
    rows: int
    cols: int
    obstacles: int = 1
    regions: int = 3  # belief regions per obstacle zone
    sense: int = 2  # sensor range (Chebyshev), occluded by walls and pillars
    collide_belief: bool = False
    heading: bool = True  # the robot has a heading: it moves forward, turns, or stays

    @property
    def name(self) -> str:
        tail = ("_belief" if self.collide_belief else "") + ("" if self.heading else "_noheading")
        return f"navgen_{self.rows}x{self.cols}_{self.obstacles}obs_r{self.regions}{tail}"


# ---- the map -------------------------------------------------------------------------------
def grid(p: Params) -> list[str]:
    """Two rooms split by a wall with two doors; pillars in each room; one obstacle's room is
    the right one, the second obstacle's the left one."""
    if p.rows < 4 or p.cols < 5:
        raise ValueError("the map needs at least 4 rows and 5 columns")
    g = [["." for _ in range(p.cols)] for _ in range(p.rows)]
    wall = p.cols // 2
    door_rows = {r for r, _ in doors(p)}
    for r in range(p.rows):
        if r not in door_rows:
            g[r][wall] = "#"
    # pillars: one per room and per four rows, away from doors and the goal corners
    for r in range(2, p.rows - 2, 4):
        for c in ((wall - 1) // 2, wall + (p.cols - wall) // 2):
            if 0 < c < p.cols - 1 and g[r][c] == ".":
                g[r][c] = "o"
    return ["".join(row) for row in g]


def free_cells(g: list[str]) -> list[tuple[int, int]]:
    return [(r, c) for r, row in enumerate(g) for c, ch in enumerate(row) if ch == "."]


DIRS = ((-1, 0), (0, 1), (1, 0), (0, -1))  # headings N, E, S, W


def neighbours(g: list[str], cell, allowed) -> list[tuple[int, int]]:
    r, c = cell
    out = [cell]
    for dr, dc in DIRS:
        q = (r + dr, c + dc)
        if q in allowed:
            out.append(q)
    return out


def sees(g: list[str], a, b, sense: int) -> bool:
    """Whether a robot in cell ``a`` sees cell ``b``: within Chebyshev range, and the segment
    between the cells' centres crosses no wall or pillar (sampled 8 times per cell)."""
    (r0, c0), (r1, c1) = a, b
    if max(abs(r0 - r1), abs(c0 - c1)) > sense:
        return False
    n = 8 * max(abs(r0 - r1), abs(c0 - c1), 1)
    for k in range(1, n):
        # centre of the cell containing the point k/n of the way (exact integer arithmetic)
        rr = (2 * r0 * n + 2 * k * (r1 - r0) + n) // (2 * n)
        cc = (2 * c0 * n + 2 * k * (c1 - c0) + n) // (2 * n)
        if (rr, cc) not in (a, b) and g[rr][cc] != ".":
            return False
    return True


@dataclass
class Obstacle:
    name: str
    zone: list  # its cells
    regions: list  # per region: set of cells
    sets: list  # belief sets: tuples of region indices, each nonempty

    @property
    def size(self) -> int:
        return len(self.zone) + len(self.sets)

    def region_of(self, cell) -> int:
        for k, reg in enumerate(self.regions):
            if cell in reg:
                return k
        raise KeyError(cell)


def doors(p: Params) -> list[tuple[int, int]]:
    wall = p.cols // 2
    return [(1, wall), (p.rows - 2, wall)]


def goals(p: Params, g: list[str]) -> tuple:
    """Goal A: the top left cell; goal B: the bottom right one (in obstacle 1's room)."""
    cells = free_cells(g)
    return cells[0], cells[-1]


def obstacles(p: Params, g: list[str]) -> list[Obstacle]:
    """Obstacle 1 in the right room, obstacle 2 in the left one; belief regions are bands of
    rows of the room."""
    wall = p.cols // 2
    rooms = [
        [q for q in free_cells(g) if q[1] > wall],
        [q for q in free_cells(g) if q[1] < wall],
    ]
    out = []
    for k in range(p.obstacles):
        zone = rooms[k]
        rows = sorted({r for r, _ in zone})
        nreg = max(1, min(p.regions, len(rows)))
        bands = [rows[i * len(rows) // nreg : (i + 1) * len(rows) // nreg] for i in range(nreg)]
        regions = [{q for q in zone if q[0] in set(b)} for b in bands]
        sets = [s for n in range(1, nreg + 1) for s in itertools.combinations(range(nreg), n)]
        out.append(Obstacle(f"obs{k + 1}", zone, regions, sets))
    return out


# ---- formulas in prefix notation -----------------------------------------------------------
class Word:
    """An integer as SLUGS' structured compiler names its bits: ``x@0.0.N x@1 ...`` (LSB
    first, offset binary from 0)."""

    def __init__(self, name: str, size: int):
        self.name, self.size = name, size
        k = max(1, (size - 1).bit_length())
        self.bits = [f"{name}@0.0.{size - 1}"] + [f"{name}@{i}" for i in range(1, k)]
        self._cache: dict = {}

    def eq(self, value: int, primed: bool = False) -> str:
        key = (value, primed)
        s = self._cache.get(key)
        if s is None:
            q = "'" if primed else ""
            lits = [
                (b + q) if (value >> i) & 1 else f"! {b}{q}"
                for i, b in reversed(list(enumerate(self.bits)))
            ]
            s = self._cache[key] = conj(lits)
        return s


def conj(xs: list[str]) -> str:
    if not xs:
        return "1"
    return "& " * (len(xs) - 1) + " ".join(xs)


def disj(xs: list[str]) -> str:
    if not xs:
        return "0"
    return "| " * (len(xs) - 1) + " ".join(xs)


def implies(a: str, b: str) -> str:
    return f"| ! {a} {b}"


HEADING = Word("heading", 4)


# ---- the game -------------------------------------------------------------------------------
def successors(ob: Obstacle, g: list[str], state: int, robot, sense: int) -> list[int]:
    """The obstacle's next states from ``state`` (a cell index, or len(zone) + a set index)
    when the robot stands in cell ``robot``, as sorted state indices."""
    zone_set = set(ob.zone)
    if state < len(ob.zone):
        here = {ob.zone[state]}
    else:
        here = set().union(*(ob.regions[k] for k in ob.sets[state - len(ob.zone)]))
    reach = set()
    for q in here:
        reach.update(neighbours(g, q, zone_set))
    reach.discard(robot)
    index = {q: i for i, q in enumerate(ob.zone)}
    seen = sorted(index[q] for q in reach if sees(g, robot, q, sense))
    unseen = tuple(sorted({ob.region_of(q) for q in reach if not sees(g, robot, q, sense)}))
    out = seen
    if unseen:
        out = out + [len(ob.zone) + ob.sets.index(unseen)]
    return out


def write(p: Params, out) -> None:
    g = grid(p)
    cells = free_cells(g)
    cell_set = set(cells)
    index = {q: i for i, q in enumerate(cells)}
    obs = obstacles(p, g)
    robot = Word("robot", len(cells))
    words = [Word(ob.name, ob.size) for ob in obs]
    goal_a, goal_b = goals(p, g)
    start = min(cells, key=lambda q: (q[1], -q[0]))  # bottom left

    w = out.write
    w(f"# {p.name}: a navigation game written clause by clause (bench/navgen.py)\n")
    for row in g:
        w(f"#   {row}\n")
    w("\n[INPUT]\n")
    for wd in words:
        w("\n".join(wd.bits) + "\n")
    w("\n[OUTPUT]\n" + "\n".join(robot.bits) + "\n")
    if p.heading:
        w("\n".join(HEADING.bits) + "\n")

    w("\n[ENV_INIT]\n")
    for ob, wd in zip(obs, words):
        w(wd.eq(ob.size - 1) + "\n")  # unseen, in any of its regions (the last set: all)
    w("\n[SYS_INIT]\n" + robot.eq(index[start]) + "\n")
    if p.heading:
        w(HEADING.eq(0) + "\n")

    w("\n[ENV_TRANS]\n")
    for ob, wd in zip(obs, words):
        for q in cells:
            rq = robot.eq(index[q])
            for s in range(ob.size):
                nxt = successors(ob, g, s, q, p.sense)
                body = disj([wd.eq(t, True) for t in nxt])
                w(implies(f"& {rq} {wd.eq(s)}", body) + "\n")

    w("\n[SYS_TRANS]\n")
    for q in cells:
        if not p.heading:
            nxt = neighbours(g, q, cell_set)
            w(implies(robot.eq(index[q]), disj([robot.eq(index[t], True) for t in nxt])) + "\n")
            continue
        for h in range(4):
            moves = [(q, h), (q, (h + 1) % 4), (q, (h + 3) % 4)]  # stay, turn right, left
            ahead = (q[0] + DIRS[h][0], q[1] + DIRS[h][1])
            if ahead in cell_set:
                moves.append((ahead, h))
            body = disj([f"& {robot.eq(index[t], True)} {HEADING.eq(k, True)}" for t, k in moves])
            w(implies(f"& {robot.eq(index[q])} {HEADING.eq(h)}", body) + "\n")
    for ob, wd in zip(obs, words):
        for i, q in enumerate(ob.zone):
            w(f"! & {robot.eq(index[q], True)} {wd.eq(i, True)}\n")
        if p.collide_belief:
            for si, regs in enumerate(ob.sets):
                for q in sorted(set().union(*(ob.regions[k] for k in regs))):
                    w(f"! & {robot.eq(index[q], True)} {wd.eq(len(ob.zone) + si, True)}\n")

    w("\n[ENV_LIVENESS]\n")
    for ob, wd in zip(obs, words):
        w(disj([wd.eq(v) for v in range(len(ob.zone), ob.size)]) + "\n")
    w("\n[SYS_LIVENESS]\n")
    w(robot.eq(index[goal_a]) + "\n")
    w(robot.eq(index[goal_b]) + "\n")


def describe(p: Params) -> dict:
    """Sizes of the game (for tables): cells, obstacle states, state bits, clauses."""
    g = grid(p)
    cells = free_cells(g)
    obs = obstacles(p, g)
    bits = Word("robot", len(cells)).bits
    nbits = len(bits) + sum(len(Word(o.name, o.size).bits) for o in obs)
    nbits += len(HEADING.bits) if p.heading else 0
    env = sum(len(cells) * o.size for o in obs)
    sys_ = len(cells) * (4 if p.heading else 1) + sum(len(o.zone) for o in obs)
    if p.collide_belief:
        sys_ += sum(len(set().union(*(o.regions[k] for k in regs))) for o in obs for regs in o.sets)
    return {
        "cells": len(cells),
        "obstacle_states": [o.size for o in obs],
        "state_bits": nbits,
        "bdd_vars": 2 * nbits,
        "env_clauses": env,
        "sys_clauses": sys_,
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("rows", type=int)
    ap.add_argument("cols", type=int)
    ap.add_argument("--obstacles", type=int, default=1, choices=(1, 2))
    ap.add_argument("--regions", type=int, default=3, help="belief regions per obstacle")
    ap.add_argument("--sense", type=int, default=2, help="sensor range (cells, Chebyshev)")
    ap.add_argument(
        "--collide-belief",
        action="store_true",
        help="never enter a cell where an unseen obstacle may be (unrealizable variant)",
    )
    ap.add_argument("--no-heading", action="store_true", help="a robot without heading")
    ap.add_argument("-o", "--output", help="file to write (default: stdout)")
    a = ap.parse_args(argv)
    p = Params(a.rows, a.cols, a.obstacles, a.regions, a.sense, a.collide_belief, not a.no_heading)
    try:
        grid(p)
    except ValueError as e:
        ap.error(str(e))
    if a.output:
        path = Path(a.output)
        tmp = path.with_name(path.name + ".tmp")
        with open(tmp, "w") as f:
            write(p, f)
        tmp.replace(path)
    else:
        write(p, sys.stdout)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
