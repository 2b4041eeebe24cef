"""Explicit strategies and counterstrategies: the contract between the engine and the emitters.

A strategy is a Mealy machine over source-level values (integers: bool 0/1, int itself, enum
index). Node ``n`` holds the current state (inputs, outputs) and the memory ``goal`` (index of the
system liveness being pursued). From node n, for every environment move x' allowed by the
assumptions, exactly one successor has ``inputs == x'``; its outputs are the system's answer.

A counterstrategy (``kind == "counterstrategy"``) is the environment's: from node n the
environment's chosen x' is the same for all successors, and there is one successor per system
answer y' allowed by the guarantees; ``goal`` then holds the environment's memory (the index of
the system liveness it blocks), ``rank`` the distance measure if the engine records one.

Initial nodes: for a strategy, one per initial environment state (SLUGS init reading) or per
allowed initial state (robotics reading); for a counterstrategy, the environment's initial
choices.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from specc.ir.types import Variable


@dataclass(frozen=True)
class Node:
    id: int
    goal: int
    inputs: tuple[int, ...]
    outputs: tuple[int, ...]
    successors: tuple[int, ...]
    rank: int = 0


@dataclass
class ExplicitStrategy:
    kind: str  # "strategy" | "counterstrategy"
    inputs: tuple[Variable, ...]
    outputs: tuple[Variable, ...]
    nodes: list[Node]
    initial: tuple[int, ...]
    meta: dict = field(default_factory=dict)

    def __post_init__(self):
        if self.kind not in ("strategy", "counterstrategy"):
            raise ValueError(f"unknown strategy kind {self.kind!r}")

    def __len__(self) -> int:
        return len(self.nodes)
