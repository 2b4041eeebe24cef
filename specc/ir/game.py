"""The GR(1) game: the one contract between front ends (``.spec``, SLUGS formats, domain
lowering) and the synthesis engine.

Semantics (printed with every result by ``semantics_text``, and in the README):

- From state (x, y) the environment picks x' with ENV_TRANS(x, y, x'), then the system picks y'
  with SYS_TRANS(x, y, x', y') (Mealy: the system sees the environment's move).
- The system wins a play if the environment violates its safety first, or if (every env liveness
  holds infinitely often) implies (every sys liveness holds infinitely often). Liveness formulas
  may mention primed variables (transition goals).
- Initial condition, ``InitMode.SLUGS`` (default): for every x with ENV_INIT(x) there is a y with
  SYS_INIT(x, y) from which the system wins. ``InitMode.ROBOTICS``: every (x, y) allowed by
  ENV_INIT and SYS_INIT together is winning.
- Dead ends: an environment with no legal move loses; a system with none loses.
- Out-of-range values of non-power-of-two domains are excluded by the owner's own constraint
  (env: an assumption, sys: a guarantee), added by the bit-blaster, never silently dropped.

Well-formedness (checked by ``Game.validate``): ``env_init`` mentions only env variables, unprimed;
``sys_init`` mentions any variable, unprimed; ``env_safety`` may mention primed env variables but no
primed sys variable; ``sys_safety`` anything.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable
from dataclasses import dataclass, field

from specc.diagnostics.span import Span
from specc.ir.expr import Expr, variables, variables_of
from specc.ir.origin import Origin
from specc.ir.types import Owner, Variable


class InitMode(enum.Enum):
    SLUGS = "slugs"  # forall env init, exists sys init (SLUGS default)
    ROBOTICS = "robotics"  # every state allowed by both inits is winning


@dataclass(frozen=True)
class Clause:
    """One formula of a section, with where it came from (for diagnostics, reports, cores)."""

    expr: Expr
    span: Span | None = None
    label: str = ""  # a source-level name, e.g. "guarantee 'no_collision'"
    origin: Origin | None = None  # the domain item that generated it (None: the user wrote it)


SECTIONS = ("env_init", "sys_init", "env_safety", "sys_safety", "env_liveness", "sys_liveness")


@dataclass
class Game:
    """A GR(1) game. ``variables`` is in declaration order, which is also the default static
    BDD variable order (the engine may reorder, see ``specc.synth``)."""

    name: str
    variables: tuple[Variable, ...]
    env_init: tuple[Clause, ...] = ()
    sys_init: tuple[Clause, ...] = ()
    env_safety: tuple[Clause, ...] = ()
    sys_safety: tuple[Clause, ...] = ()
    env_liveness: tuple[Clause, ...] = ()
    sys_liveness: tuple[Clause, ...] = ()
    # Free-form provenance recorded in artifacts (e.g. {"source": "specs/corridor.spec"}).
    meta: dict = field(default_factory=dict)

    @property
    def inputs(self) -> tuple[Variable, ...]:
        """Environment variables, in order."""
        return tuple(v for v in self.variables if v.owner is Owner.ENV)

    @property
    def outputs(self) -> tuple[Variable, ...]:
        """System variables, in order."""
        return tuple(v for v in self.variables if v.owner is Owner.SYS)

    def variable(self, name: str) -> Variable:
        for v in self.variables:
            if v.name == name:
                return v
        raise KeyError(name)

    def sections(self) -> Iterable[tuple[str, tuple[Clause, ...]]]:
        for s in SECTIONS:
            yield s, getattr(self, s)

    def validate(self) -> list[str]:
        """Return a list of well-formedness problems (empty if the game is well formed)."""
        problems: list[str] = []
        owners = {}
        for v in self.variables:
            if v.name in owners:
                problems.append(f"variable {v.name!r} declared twice")
            owners[v.name] = v.owner
        for section, clauses in self.sections():
            # one walk over the section's shared formula DAG (a file's clauses share their
            # sub-formulas); only a section with a problem is walked clause by clause, to say where
            if any(
                _problems(section, owners, name, primed)
                for name, primed in variables_of([c.expr for c in clauses])
            ):
                for i, c in enumerate(clauses):
                    where = f"{section}[{i}]" + (f" ({c.label})" if c.label else "")
                    for name, primed in variables(c.expr):
                        problems += [
                            f"{where}: {m}" for m in _problems(section, owners, name, primed)
                        ]
        return problems


def _problems(section: str, owners: dict, name: str, primed: bool) -> list[str]:
    if name not in owners:
        return [f"unknown variable {name!r}"]
    out = []
    if primed and section in ("env_init", "sys_init"):
        out.append(f"next-state {name!r} in an initial condition")
    if section == "env_init" and owners[name] is Owner.SYS:
        out.append(f"system variable {name!r} in env_init")
    if section == "env_safety" and primed and owners[name] is Owner.SYS:
        out.append(f"environment safety mentions the system's next state {name!r}")
    return out


def semantics_text(mode: InitMode = InitMode.SLUGS) -> str:
    """A one-paragraph statement of the semantics, printed with results and stored in artifacts."""
    init = (
        "for every initial environment state there is an initial system state that wins"
        if mode is InitMode.SLUGS
        else "every state allowed by both initial conditions wins"
    )
    return (
        "GR(1), Mealy turn order: the environment moves first (x'), then the system (y') seeing x'; "
        "the system wins if the environment violates its safety first, or if all environment "
        "liveness infinitely often implies all system liveness infinitely often; initial: "
        + init
        + "; a player with no legal move loses."
    )
