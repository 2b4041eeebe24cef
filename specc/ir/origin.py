"""Where a generated clause comes from, in the terms of the spec the user wrote.

A clause the user wrote carries its span. A domain stage generates hundreds of clauses from a
handful of items of the spec; it tags each with an ``Origin``: the block and the item that made
it (a map cell, the map's start, a goal of the task, an obstacle's moves, the sensor), what it
says in words, and its role (reports and cores read it, ``specc.analysis``):

- ``requirement``: what the spec asks of the system or assumes of the environment (the task's
  goals, no collision, the start cell, the obstacles' behaviour, the sensor's reports);
- ``world``: how the robot moves on the map (one cell along its committed move, only onto cells
  it may enter, stairs along their axis, standing at the start): no repair drops these;
- ``definition``: bookkeeping the system has no freedom in (the belief update, the initial
  observation, the goal memory of the visiting order, the heading).
"""

from __future__ import annotations

from dataclasses import dataclass

REQUIREMENT, WORLD, DEFINITION = "requirement", "world", "definition"


@dataclass(frozen=True)
class Origin:
    block: str  # "map" | "regions" | "obstacle" | "sensor" | "task" | "spec" (the user's)
    item: str  # what in the block: "cell", "grid", "start", "visit", "moves", "range", ...
    name: str = ""  # obstacle or goal name
    cell: tuple | None = None  # (row, col) of a per-cell item
    role: str = REQUIREMENT
    text: str = ""  # what the clause says, in words
    kind: str = ""  # the rule of the stage that made it ("robot_moves", "visit", ...)
