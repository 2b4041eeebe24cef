"""The GR(1) game IR: typed variables, expressions, games and explicit strategies.

This is the one contract between the front ends (``specc.lang``, ``specc.slugs``,
``specc.domain``) and the engine (``specc.synth``), and between the engine and the emitters
(``specc.emit``).
"""

from specc.ir.expr import (
    FALSE,
    TRUE,
    And,
    Arith,
    Cmp,
    Const,
    Expr,
    Iff,
    Implies,
    Ite,
    Not,
    Or,
    Var,
    Xor,
    conj,
    disj,
    postorder,
    variables,
)
from specc.ir.game import SECTIONS, Clause, Game, InitMode, semantics_text
from specc.ir.origin import DEFINITION, REQUIREMENT, WORLD, Origin
from specc.ir.strategy import ExplicitStrategy, Node
from specc.ir.types import BoolType, EnumType, IntType, Owner, Type, Variable

__all__ = [
    "And",
    "Arith",
    "Cmp",
    "Const",
    "Expr",
    "FALSE",
    "Iff",
    "Implies",
    "Ite",
    "Not",
    "Or",
    "TRUE",
    "Var",
    "Xor",
    "conj",
    "disj",
    "postorder",
    "variables",
    "Clause",
    "DEFINITION",
    "Origin",
    "REQUIREMENT",
    "WORLD",
    "Game",
    "InitMode",
    "SECTIONS",
    "semantics_text",
    "ExplicitStrategy",
    "Node",
    "BoolType",
    "EnumType",
    "IntType",
    "Owner",
    "Type",
    "Variable",
]
