"""Observation and belief from the emitted observation model (no compiler code).

``Observer.observe(robot, true_cells)`` gives each obstacle's input value to the navigation
strategy: its cell code (its own numbering, ``values`` of its variable) when the sensor sees
that cell from the robot's cell, else the "not visible" value. ``BeliefTracker`` is an
independent implementation of the belief bookkeeping the navigation game encodes (Sec. VI-E,
the four transition classes), used to check the strategy's belief bits and to draw the
belief cells; ``believed_cells`` turns belief bits into cells.
"""

from __future__ import annotations

from dataclasses import dataclass

from runtime.tamp.world import World


@dataclass(frozen=True)
class ObsVar:
    """How one obstacle appears among the navigation strategy's inputs."""

    obstacle: int  # index into world.obstacles
    variable: str
    code: dict  # cell index -> value
    cell_of: dict  # value -> cell index
    not_visible: int


class Observer:
    def __init__(self, world: World):
        self.world = world
        nav = world.values[world.nav_game]["variables"]
        by_name = {ob.name: i for i, ob in enumerate(world.obstacles)}
        self.vars: list[ObsVar] = []
        self.bits: dict = {}  # belief variable -> (obstacle index or None, region)
        for e in nav:
            if e["meaning"] == "obstacle_cell":
                i = by_name[e["obstacle"]]
                code = {
                    world.index[tuple(c)]: e["lo"] + k
                    for k, c in enumerate(e["values"])
                    if c is not None
                }
                self.vars.append(
                    ObsVar(i, e["name"], code, {v: c for c, v in code.items()}, e["not_visible"])
                )
            elif e["meaning"] == "belief":
                ob = e["obstacle"]
                self.bits[e["name"]] = (by_name[ob] if ob is not None else None, e["region"])
        self.vars.sort(key=lambda v: v.obstacle)

    def sees(self, robot: int, cell: int) -> bool:
        return cell in self.world.visible[robot]

    def observe(self, robot: int, true_cells) -> dict:
        """Input values by variable name, seen from ``robot`` (a cell index)."""
        out = {}
        for v in self.vars:
            c = true_cells[v.obstacle]
            out[v.variable] = v.code[c] if self.sees(robot, c) else v.not_visible
        return out

    def hidden_cells(self, robot: int, i: int) -> frozenset:
        """Cells obstacle ``i`` may occupy that the robot does not see."""
        return self.world.obstacles[i].allowed - self.world.visible[robot]

    def believed_cells(self, robot: int, outputs: dict, observed: dict) -> list:
        """Per obstacle, the cells the strategy's belief allows for it when hidden (None when
        visible): the hidden cells of the believed regions (mode none: every hidden cell)."""
        w = self.world
        out = []
        for v in self.vars:
            i = v.obstacle
            if observed[v.variable] != v.not_visible:
                out.append(None)
                continue
            hid = self.hidden_cells(robot, i)
            if w.belief == "none":
                out.append(hid)
                continue
            regions = [
                r for name, (ob, r) in self.bits.items() if outputs.get(name) and ob in (i, None)
            ]
            cells = frozenset().union(*(w.regions[r] for r in regions)) if regions else frozenset()
            out.append(cells & hid)
        return out


class BeliefTracker:
    """The region belief the navigation game books (per obstacle, or joint), recomputed from the
    world: after the robot commits to move from ``p`` into ``c``,

    - a visible obstacle has no belief;
    - visible -> hidden: the regions holding a hidden cell (seen from ``c``) it can reach;
    - hidden -> hidden: the regions holding a hidden cell reachable from the hidden cells (seen
      from ``p``) of the believed regions;
    - joint: the union over the hidden obstacles.
    """

    def __init__(self, world: World):
        self.world = world
        self.names = world.region_names

    def _cells(self, bits, i: int, p: int) -> frozenset:
        w = self.world
        ob = w.obstacles[i]
        out = set()
        for r, b in zip(self.names, bits):
            if b:
                out |= w.regions[r] & ob.allowed
        return frozenset(out) - w.visible[p]

    def _reach(self, i: int, cells) -> frozenset:
        ob = self.world.obstacles[i]
        out = set()
        for x in cells:
            out |= ob.reach[x]
        return frozenset(out)

    def initial(self, robot: int, hidden: list) -> tuple:
        """Belief bits per obstacle (tuple of region bits; joint: one tuple) at the start: the
        regions holding a possible start cell of each hidden obstacle."""
        w = self.world
        per = []
        for i, ob in enumerate(w.obstacles):
            if not hidden[i]:
                per.append(tuple(False for _ in self.names))
                continue
            starts = {w.index[tuple(ob.start)]} if ob.start is not None else set(ob.allowed)
            hid = starts - w.visible[robot]
            per.append(tuple(bool(w.regions[r] & hid) for r in self.names))
        return self._combine(per, hidden)

    def step(self, p: int, c: int, hidden_now: list, cells_now: list, bits, hidden_next: list):
        """Bits after a turn: robot committed ``p -> c``; ``cells_now[i]`` is obstacle i's cell
        if visible now (else None), ``bits`` the current belief (per obstacle or joint)."""
        w = self.world
        per = []
        for i in range(len(w.obstacles)):
            if not hidden_next[i]:
                per.append(tuple(False for _ in self.names))
                continue
            if not hidden_now[i]:
                src = w.obstacles[i].reach[cells_now[i]]
            else:
                b = bits if w.belief == "joint" else bits[i]
                src = self._reach(i, self._cells(b, i, p))
            hid_c = w.obstacles[i].allowed - w.visible[c]
            per.append(tuple(bool(src & w.regions[r] & hid_c) for r in self.names))
        return self._combine(per, hidden_next)

    def _combine(self, per, hidden):
        if self.world.belief == "joint":
            return tuple(any(b[k] for b in per) for k in range(len(self.names)))
        return tuple(per)
