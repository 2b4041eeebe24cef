"""Closed-loop simulation of a navigation strategy against *true* obstacles.

The simulator is deliberately independent of the game's construction: it reads the map, the
obstacles and the sensor from the ``DomainSpec``, the cell numbering and the "not visible" code
from ``Game.meta`` (the provenance the game carries), moves the true obstacles itself (random or
greedy towards the robot, within the assumptions of Sec. VI-A), derives the observations with the
visibility function, and feeds them to the strategy (anything with the ``SymbolicStrategy``
interface: ``initial(inputs)`` and ``step(memory, inputs, outputs, next_inputs)``).

Checked at every step (``PlayResult.violations``): the strategy accepts the observation (the true
behaviour is allowed by the game's assumptions), the robot moves as its committed action says, onto
a free allowed cell, never into an obstacle nor swapping with one, and every hidden obstacle's
true cell lies in a region of its belief.
"""

from __future__ import annotations

import random
from collections import deque
from dataclasses import dataclass, field

from specc.domain.model import DELTAS, DIRECTIONS, DomainSpec
from specc.domain.visibility import visible


@dataclass
class PlayResult:
    steps: int = 0
    violations: list = field(default_factory=list)
    goal_visits: int = 0  # times the goal memory advanced
    moves: int = 0


def _reach(domain, ob, cell, allowed):
    if ob.neighbourhood == 4:
        steps = list(DELTAS.values())
    else:
        steps = [(a, b) for a in (-1, 0, 1) for b in (-1, 0, 1) if (a, b) != (0, 0)]
    seen = {cell}
    q = deque([(cell, 0)])
    while q:
        x, d = q.popleft()
        if d == ob.speed:
            continue
        for dr, dc in steps:
            y = (x[0] + dr, x[1] + dc)
            if y in allowed and y not in seen:
                seen.add(y)
                q.append((y, d + 1))
    return seen


class Simulator:
    def __init__(self, domain: DomainSpec, game, strategy):
        self.domain = domain
        self.game = game
        self.strategy = strategy
        meta = game.meta
        self.cells = [tuple(c) for c in meta["cells"]]
        # each obstacle's own numbering of its cells, and its "not visible" value
        self.codes = [{tuple(c): k for k, c in enumerate(ob["cells"])} for ob in meta["obstacles"]]
        self.nvs = [ob["not_visible"] for ob in meta["obstacles"]]
        self.obs_vars = [ob["variable"] for ob in meta["obstacles"]]
        self.belief = meta["belief"]
        g = domain.map
        self.free = set(g.free_cells())
        self.allowed = [self.free - set(ob.forbidden) for ob in domain.obstacles]
        self.robot_ok = self.free - set(g.forbidden)
        self.stairs = dict(g.stairs)
        self.in_names = [v.name for v in game.inputs]
        self.out_names = [v.name for v in game.outputs]
        self.region_of = {}
        if domain.regions is not None:
            for name, cs in zip(domain.regions.names, domain.regions.cells):
                for c in cs:
                    self.region_of[c] = name
        self._cache: dict = {}

    def vis(self, p, q) -> bool:
        return visible(p, q, self.domain.map, self.domain.sensor)

    def observe(self, robot, obst) -> list:
        """Per obstacle (domain order), the value its variable takes seen from ``robot``."""
        return [self.codes[i][o] if self.vis(robot, o) else self.nvs[i] for i, o in enumerate(obst)]

    def inputs_of(self, seen: list) -> tuple:
        """The strategy's input tuple (``game.inputs`` order, which need not be the domain's)."""
        by_name = dict(zip(self.obs_vars, seen))
        return tuple(by_name[n] for n in self.in_names)

    def _step(self, mem, inputs, outputs, nxt):
        key = (mem, inputs, outputs, nxt)
        r = self._cache.get(key)
        if r is None:
            r = self.strategy.step(mem, inputs, outputs, nxt)
            if len(self._cache) < 2_000_000:
                self._cache[key] = r
        return r

    def _belief_bits(self, out: dict, i: int):
        if self.belief == "none":
            return None
        # a region without a bit is one the obstacle(s) can never enter: never believed
        regs = self.domain.regions.names
        if self.belief == "joint":
            return {r for r in regs if out.get(f"belief_{r}")}
        name = self.domain.obstacles[i].name
        return {r for r in regs if out.get(f"belief_{name}_{r}")}

    def play(
        self, rng: random.Random, steps: int, policy: str = "random", starts=None
    ) -> PlayResult:
        d = self.domain
        res = PlayResult()
        obst = []
        for i, ob in enumerate(d.obstacles):
            if starts is not None:
                obst.append(starts[i])
            elif ob.start is not None:
                obst.append(ob.start)
            else:
                obst.append(rng.choice(sorted(self.allowed[i])))
        robot = d.map.start
        inputs = self.inputs_of(self.observe(robot, obst))
        init = self.strategy.initial(inputs)
        if init is None:
            res.violations.append(("initial state refused", robot, tuple(obst)))
            return res
        outputs, mem = init
        out = dict(zip(self.out_names, outputs))
        if self.cells[out["robot"]] != robot:
            res.violations.append(("robot start differs", out["robot"], robot))
            return res
        for t in range(steps):
            res.steps = t + 1
            a = out["action"]
            if a == 4:
                target = robot
            else:
                dr, dc = DELTAS[DIRECTIONS[a]]
                target = (robot[0] + dr, robot[1] + dc)
            if target not in self.robot_ok:
                res.violations.append(("robot commits into a bad cell", t, robot, target))
                return res
            # true obstacle moves
            new = []
            for i, ob in enumerate(d.obstacles):
                cand = sorted(_reach(d, ob, obst[i], self.allowed[i]))
                if a == 4:
                    cand = [c for c in cand if c != robot]
                if policy == "greedy" or (policy == "mixed" and rng.random() < 0.5):
                    best = min(abs(c[0] - target[0]) + abs(c[1] - target[1]) for c in cand)
                    cand = [
                        c for c in cand if abs(c[0] - target[0]) + abs(c[1] - target[1]) == best
                    ]
                new.append(rng.choice(cand))
            seen = self.observe(target, new)
            nxt = self.inputs_of(seen)
            r = self._step(mem, inputs, outputs, nxt)
            if r is None:
                res.violations.append(
                    ("strategy refused a legal obstacle move", t, robot, tuple(obst), a, tuple(new))
                )
                return res
            outputs2, mem2 = r
            out2 = dict(zip(self.out_names, outputs2))
            if self.cells[out2["robot"]] != target:
                res.violations.append(("robot did not follow its action", t))
                return res
            for i in range(len(new)):
                if new[i] == target:
                    res.violations.append(("collision", t, target, i))
                if new[i] == robot and obst[i] == target and target != robot:
                    res.violations.append(("swap", t, robot, target, i))
                if seen[i] == self.nvs[i]:
                    bits = self._belief_bits(out2, i)
                    if bits is not None and self.region_of.get(new[i]) not in bits:
                        res.violations.append(("obstacle outside belief", t, i, new[i], bits))
            if res.violations:
                return res
            if "next_goal" in out2 and out2["next_goal"] != out["next_goal"]:
                res.goal_visits += 1
            if target != robot:
                res.moves += 1
            robot, obst, inputs, outputs, out, mem = target, new, nxt, outputs2, out2, mem2
        return res
