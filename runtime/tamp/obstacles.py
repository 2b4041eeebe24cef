"""The dynamic obstacles: where they go each navigation turn, and how they get there.

Policies pick each obstacle's next cell among the moves the spec allows it (its ``reach`` in
``world.json``: speed, neighbourhood and allowed cells; never onto the robot's cell when the
robot stands still, the spec's assumption 1):

* ``random``: uniformly among them;
* ``greedy``: towards the robot (the cell it is walking into), ties broken at random; to keep the
  spec's fairness assumption (obstacles eventually get out of the way) an obstacle that has been
  able to reach the robot's neighbourhood for ``patience`` turns in a row backs away from it for
  the next ``patience`` turns;
* ``script``: cells read from a JSON file (``load_script``), checked against the spec's
  assumptions before the run (RT0304).

Between cells an obstacle moves continuously through cell centres, as the fraction ``s`` of its
move goes from 0 to 1 (``Motion.at``); the loop drives ``s`` by the robot's progress towards its
exit cell, so an obstacle arrives when the robot enters the next cell, the instant the
navigation game reasons about. A diagonal move (8-neighbourhood, or speed above 1) goes round
the robot: through a 4-connected path of its allowed cells that avoids the cells the robot
occupies in the turn, when there is one (a straight diagonal would sweep the shared corner of
the robot's cell, which the coarse game never reasons about); else straight.
"""

from __future__ import annotations

import json
import math
import random
from collections import deque
from pathlib import Path

from runtime.errors import RuntimeFault
from runtime.tamp.world import World

POLICIES = ("random", "greedy", "script")
SCRIPT_FORMAT = "tamp-obstacle-script"


def _manhattan(world: World, a: int, b: int) -> int:
    (r1, c1), (r2, c2) = world.cells[a], world.cells[b]
    return abs(r1 - r2) + abs(c1 - c2)


def allowed_moves(world: World, i: int, cell: int, robot: int, standing: bool) -> list:
    """The cells obstacle ``i`` may be in after one turn (sorted)."""
    out = sorted(world.obstacles[i].reach[cell])
    if standing:
        out = [c for c in out if c != robot]
    return out


def in_the_way(world: World, i: int, cell: int, robot: int) -> bool:
    """The obstacle can reach, in its next move, the robot's cell or a cell the robot could
    move to (the negation of the spec's 'out of the way')."""
    nbhd = set(world.moves[robot].values())
    return bool(world.obstacles[i].reach[cell] & nbhd)


class Policy:
    name = ""

    def start(self, world: World) -> list:
        """Initial cells (indices)."""
        raise NotImplementedError

    def next(self, t: int, cells: list, robot: int, target: int, standing: bool) -> list:
        """Cells after turn ``t`` (1-based) given the cells now, the robot's cell, the cell it
        walks into (``target``, = robot when standing)."""
        raise NotImplementedError


class _Seeded(Policy):
    def __init__(self, world: World, seed: int):
        self.world = world
        self.rng = random.Random(seed)

    def start(self, world: World) -> list:
        out = []
        for ob in world.obstacles:
            if ob.start is not None:
                out.append(world.index[tuple(ob.start)])
            else:  # the spec lets it start anywhere it may be: not on the robot
                cand = sorted(ob.allowed - {world.index[tuple(world.start)]})
                out.append(self.rng.choice(cand))
        return out


class RandomPolicy(_Seeded):
    name = "random"

    def next(self, t, cells, robot, target, standing):
        return [
            self.rng.choice(allowed_moves(self.world, i, c, robot, standing))
            for i, c in enumerate(cells)
        ]


class GreedyPolicy(_Seeded):
    name = "greedy"

    def __init__(self, world: World, seed: int, patience: int = 4):
        super().__init__(world, seed)
        self.patience = patience
        self.blocking = [0] * len(world.obstacles)
        self.retreat = [0] * len(world.obstacles)

    def next(self, t, cells, robot, target, standing):
        w = self.world
        out = []
        for i, c in enumerate(cells):
            cand = allowed_moves(w, i, c, robot, standing)
            if self.retreat[i]:
                self.retreat[i] -= 1
                sign = -1
            else:
                self.blocking[i] = self.blocking[i] + 1 if in_the_way(w, i, c, target) else 0
                sign = 1
                if self.blocking[i] >= self.patience:
                    self.blocking[i], self.retreat[i], sign = 0, self.patience - 1, -1
            best = min(sign * _manhattan(w, x, target) for x in cand)
            out.append(
                self.rng.choice([x for x in cand if sign * _manhattan(w, x, target) == best])
            )
        return out


class ScriptPolicy(Policy):
    name = "script"

    def __init__(self, world: World, script: list):
        self.world = world
        self.script = script  # per obstacle: list of cell indices (turn 0 = start)

    def start(self, world: World) -> list:
        return [s[0] for s in self.script]

    def next(self, t, cells, robot, target, standing):
        out = []
        for i, s in enumerate(self.script):
            nxt = s[t] if t < len(s) else s[-1]
            if standing and nxt == robot:
                ob = self.world.obstacles[i]
                raise ScriptViolation(
                    f"the obstacle script moves {ob.name} onto the standing robot at "
                    f"{self.world.cells[robot]} in turn {t} (the spec assumes obstacles never "
                    "run into a robot that stands still)"
                )
            out.append(nxt)
        return out


class ScriptViolation(Exception):
    """A scripted move the spec's assumptions rule out, found during the run."""


def load_script(path, world: World) -> list:
    """Per obstacle (world order), its cells turn by turn; ``RuntimeFault`` RT0303 (unreadable)
    or RT0304 (a move the spec rules out). Format::

        {"format": "tamp-obstacle-script", "obstacles": {"<name>": [[r, c], ...], ...}}

    entry 0 is the obstacle's start (the spec's, if it has one), entry t its cell after turn t;
    after the last entry it stays where it is."""
    path = Path(path)
    hint = f'write {{"format": "{SCRIPT_FORMAT}", "obstacles": {{"<name>": [[row, col], ...]}}}}'
    rules = (
        "each entry a cell the obstacle may occupy, one turn of its speed and neighbourhood "
        "from the one before, entry 0 its start"
    )
    try:
        doc = json.loads(path.read_text("utf-8"))
    except (OSError, ValueError) as e:
        raise RuntimeFault("RT0303", f"{path}: cannot be read ({e})", hint) from None
    if not isinstance(doc, dict) or doc.get("format") != SCRIPT_FORMAT:
        raise RuntimeFault("RT0303", f"{path}: not a {SCRIPT_FORMAT} file", hint)
    obs = doc.get("obstacles")
    names = [o.name for o in world.obstacles]
    if not isinstance(obs, dict) or sorted(obs) != sorted(names):
        got = sorted(obs) if isinstance(obs, dict) else obs
        raise RuntimeFault(
            "RT0304", f"{path}: scripts obstacles {got}, the spec has {sorted(names)}", hint
        )
    out = []
    for ob in world.obstacles:
        cells = obs[ob.name]
        if not isinstance(cells, list) or not cells:
            raise RuntimeFault("RT0303", f"{path}: {ob.name}: expected a list of [row, col]", hint)
        idx = []
        for t, c in enumerate(cells):
            if (
                not isinstance(c, list)
                or len(c) != 2
                or not all(isinstance(v, int) and not isinstance(v, bool) for v in c)
            ):
                raise RuntimeFault(
                    "RT0303", f"{path}: {ob.name}[{t}] = {c!r} is not [row, col]", hint
                )
            j = world.index.get(tuple(c))
            if j is None or j not in ob.allowed:
                raise RuntimeFault(
                    "RT0304",
                    f"{path}: {ob.name} at {tuple(c)} in turn {t}: not a cell it may occupy "
                    "(static, forbidden to it, or outside the map)",
                    rules,
                )
            if t and j not in ob.reach[idx[-1]]:
                raise RuntimeFault(
                    "RT0304",
                    f"{path}: {ob.name} moves from {world.cells[idx[-1]]} to {tuple(c)} in turn "
                    f"{t}: beyond its speed {ob.speed} in its {ob.moves}-neighbourhood",
                    rules,
                )
            idx.append(j)
        if ob.start is not None and idx[0] != world.index[tuple(ob.start)]:
            raise RuntimeFault(
                "RT0304",
                f"{path}: {ob.name} starts on {world.cells[idx[0]]}, the spec says "
                f"{tuple(ob.start)}",
                rules,
            )
        if world.start is not None and idx[0] == world.index[tuple(world.start)]:
            raise RuntimeFault(
                "RT0304", f"{path}: {ob.name} starts on the robot's start cell", rules
            )
        out.append(idx)
    return out


def make_policy(name: str, world: World, seed: int, script=None) -> Policy:
    if name == "random":
        return RandomPolicy(world, seed)
    if name == "greedy":
        return GreedyPolicy(world, seed)
    if name == "script":
        return ScriptPolicy(world, script)
    raise RuntimeFault("RT0302", f"unknown obstacle policy {name!r}", f"use one of {POLICIES}")


class Motion:
    """One obstacle's continuous move from cell ``a`` to cell ``b`` within one turn, keeping
    out of the cells in ``avoid`` (the robot's) where it can."""

    def __init__(self, world: World, i: int, a: int, b: int, avoid=frozenset()):
        self.points = [world.centre(world.cells[x]) for x in _path(world, i, a, b, avoid)]
        segs = [math.dist(p, q) for p, q in zip(self.points, self.points[1:])]
        self.lengths = segs
        self.total = sum(segs)

    def at(self, s: float):
        """World (x, y) after the fraction ``s`` of the move."""
        if self.total == 0.0 or s <= 0.0:
            return self.points[0]
        d = min(s, 1.0) * self.total
        for (p, q), ln in zip(zip(self.points, self.points[1:]), self.lengths):
            if d <= ln:
                f = d / ln if ln else 1.0
                return (p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]))
            d -= ln
        return self.points[-1]


def _path(world: World, i: int, a: int, b: int, avoid=frozenset()) -> list:
    """Cell indices from ``a`` to ``b``: a shortest 4-connected path through the obstacle's
    allowed cells outside ``avoid`` when its length is the Manhattan distance, else the
    direct step."""
    if a == b:
        return [a]
    ob = world.obstacles[i]
    (r0, c0), (r1, c1) = world.cells[a], world.cells[b]
    if abs(r0 - r1) + abs(c0 - c1) == 1:
        return [a, b]
    prev = {a: None}
    q = deque([a])
    while q:
        x = q.popleft()
        if x == b:
            break
        r, c = world.cells[x]
        for dr, dc in ((-1, 0), (0, 1), (1, 0), (0, -1)):
            nr, nc = r + dr, c + dc
            # stay inside the bounding box of the move: minimal paths only
            if not (min(r0, r1) <= nr <= max(r0, r1) and min(c0, c1) <= nc <= max(c0, c1)):
                continue
            y = world.index.get((nr, nc))
            if y is None or y in prev or y not in ob.allowed or (y in avoid and y != b):
                continue
            prev[y] = x
            q.append(y)
    if b not in prev:
        return [a, b]
    out = [b]
    while prev[out[-1]] is not None:
        out.append(prev[out[-1]])
    return out[::-1]
