"""Variable types and owners of the GR(1) game IR.

Every value in the IR is an integer: a Boolean is 0/1, a bounded integer is itself, an enum value
is its index in the enum's declaration order. Artifacts and the C ABI use the same encoding.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass

from specc.diagnostics.span import Span


class Owner(enum.Enum):
    """Who picks a variable's next value: the environment (inputs) or the system (outputs)."""

    ENV = "env"
    SYS = "sys"


@dataclass(frozen=True)
class BoolType:
    def domain(self) -> range:
        return range(0, 2)

    def __str__(self) -> str:
        return "bool"


@dataclass(frozen=True)
class IntType:
    """A bounded integer lo..hi, both inclusive; lo may be negative."""

    lo: int
    hi: int

    def __post_init__(self):
        if self.lo > self.hi:
            raise ValueError(f"empty integer range {self.lo}..{self.hi}")

    def domain(self) -> range:
        return range(self.lo, self.hi + 1)

    def __str__(self) -> str:
        return f"int {self.lo}..{self.hi}"


@dataclass(frozen=True)
class EnumType:
    """An enumeration; values are encoded by their index in ``values``."""

    values: tuple[str, ...]

    def __post_init__(self):
        if not self.values:
            raise ValueError("empty enum")
        if len(set(self.values)) != len(self.values):
            raise ValueError("duplicate enum value")

    def domain(self) -> range:
        return range(0, len(self.values))

    def index(self, name: str) -> int:
        return self.values.index(name)

    def __str__(self) -> str:
        return "{" + ", ".join(self.values) + "}"


Type = BoolType | IntType | EnumType


@dataclass(frozen=True)
class Variable:
    """A state variable of the game. ``name`` is the source-level name (unique in a game)."""

    name: str
    type: Type
    owner: Owner
    span: Span | None = None

    @property
    def domain(self) -> range:
        return self.type.domain()

    def to_json(self) -> dict:
        """The artifact form of a variable (integers, not bits)."""
        d: dict = {"name": self.name, "owner": self.owner.value}
        t = self.type
        if isinstance(t, BoolType):
            d["type"] = "bool"
        elif isinstance(t, IntType):
            d.update(type="int", lo=t.lo, hi=t.hi)
        else:
            d.update(type="enum", values=list(t.values))
        return d
