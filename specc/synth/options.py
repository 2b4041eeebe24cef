"""The engine's options (``SynthOptions``), their validation, and what ``"auto"`` resolves to.

The reordering policy and the static order are chosen per game from its shape (how much of the
state is word-level, whether compared words can be interleaved); ``specc.synth.solver``'s note
says why, and ``bench/NOTES.md`` holds the measurements behind each choice.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from specc.bdd import REORDER_METHODS
from specc.bitblast import var_bits
from specc.bitblast.dag import dag_nodes
from specc.bitblast.order import paired_share, word_groups
from specc.diagnostics import Diagnostic, SpeccError
from specc.ir import Game, InitMode

STRATEGIES = ("none", "symbolic", "explicit")
REORDER = ("auto", "sift-once-then-freeze", "dynamic", "off")
# the blocked word order of bit-level games (``"words"``) is kept while the manager holds fewer
# than this many nodes per distinct formula node (and at least the floor), and sifted
# dynamically past it: an order under which the BDDs outgrow the formulas that much is a bad one
# (bench/NOTES.md: navigation games peak at 3-13 nodes per formula node under it, and sifting
# them costs 4-9x; the adders of cinderella_stepmother explode under it)
WORDS_REORDER_PER_NODE = 64
WORDS_REORDER_FLOOR = 1 << 15


@dataclass
class SynthOptions:
    init: InitMode = InitMode.SLUGS
    strategy: str = "explicit"  # "none" | "symbolic" | "explicit"
    bias_for_action: bool = False
    backend: str = "cudd"  # "cudd" | "autoref"
    timeout: float | None = None  # seconds -> SpeccError E0901
    node_limit: int | None = None  # live BDD nodes -> SpeccError E0902
    progress: bool | None = None  # None: on iff stderr is a tty
    reorder: str = "auto"  # | "dynamic" | "sift-once-then-freeze" | "off"
    reorder_method: str = "auto"  # CUDD's heuristic under dynamic reordering (REORDER_METHODS)
    order: str = "blocked"  # initial static order, specc.bitblast.ORDERS
    # under dynamic reordering, freeze the order once a reordering moves it by less than this
    # (normalised footrule distance to the previous order; 0: never freeze), see
    # specc.synth.limits.Settle
    reorder_settle: float = 0.05
    max_explicit_nodes: int | None = 5_000_000  # explicit table limit -> SpeccError E0904
    # accept only strategies that never take from the environment the possibility to meet its
    # assumptions (specc.synth.nonblocking; `--non-blocking`)
    non_blocking: bool = False
    # with reorder="off": switch dynamic reordering on once the manager holds this many nodes
    # (0: never). A static order that fits never pays for sifting; one that explodes is sifted.
    reorder_at: int = 0


def check_options(o: SynthOptions) -> None:
    def bad(what, val, allowed):
        raise SpeccError(
            Diagnostic("E0905", f"unknown {what} {val!r}", help=f"use one of: {', '.join(allowed)}")
        )

    if o.strategy not in STRATEGIES:
        bad("strategy kind", o.strategy, STRATEGIES)
    if o.reorder not in REORDER:
        bad("reordering policy", o.reorder, REORDER)
    if o.backend not in ("cudd", "autoref"):
        bad("BDD backend", o.backend, ("cudd", "autoref"))
    if o.reorder_method != "auto" and o.reorder_method not in REORDER_METHODS:
        bad("reordering method", o.reorder_method, ("auto",) + tuple(REORDER_METHODS))
    if not isinstance(o.init, InitMode):
        bad("init mode", o.init, [m.value for m in InitMode])


def word_level_share(game: Game) -> float:
    """Share of the state bits that belong to integer/enum variables of 3 or more bits."""
    total = wide = 0
    for v in game.variables:
        k = var_bits(v)
        total += k
        if k >= 3:
            wide += k
    return wide / total if total else 0.0


def bit_group_share(game: Game) -> float:
    """Share of the state bits of a bit-level game that belong to SLUGS bit groups (``x@0.0.23``,
    ``x@1``, ...: the integers of a compiled ``.structuredslugs``) of 3 or more bits."""
    groups = word_groups(game.variables)
    total = sum(len(vs) for vs in groups.values())
    wide = sum(len(vs) for w, vs in groups.items() if w.endswith("@") and len(vs) >= 3)
    return wide / total if total else 0.0


def resolve_auto(game: Game, opts: SynthOptions, words: bool = True) -> SynthOptions:
    """``reorder="auto"``: the policy and static order for this game.

    Word-level games (half the state bits or more in words of 3+ bits) keep a static order with
    reordering off: most significant bit first, or interleaved when most bits are words related
    by order comparisons (``robx < obsx + 2``). SLUGS' bit-level games whose bits are mostly in
    bit groups of 3+ bits (``x@0.0.23``, ``x@1``, ...) keep the interleaved order when most
    bits pair with a word of the same player; otherwise they try ``"words"``, the system's words
    first (``specc.bitblast.order.system_first_words``), with dynamic reordering once the
    manager holds ``WORDS_REORDER_PER_NODE`` nodes per formula node. An order that outgrows its
    formulas that much while the relations are built is abandoned (``words=False``, the engine
    rebuilds): then words related by any formulas are interleaved when most bits pair, as
    between the players' words of an adder. Every other game gets dynamic reordering."""
    if opts.reorder != "auto":
        return opts
    formulas = [c.expr for c in game.env_safety + game.sys_safety]
    if word_level_share(game) >= 0.5:
        order = "blocked_msb" if opts.order == "blocked" else opts.order
        if opts.order == "blocked" and paired_share(game.variables, formulas) >= 0.5:
            order = "interleave"
        return dataclasses.replace(opts, reorder="off", order=order)
    if opts.order == "blocked" and bit_group_share(game) >= 0.5:
        if paired_share(game.variables, formulas, same_owner=True) >= 0.5:
            return dataclasses.replace(opts, reorder="off", order="interleave")
        if words and opts.backend == "cudd":  # the fallback needs CUDD's reordering count
            at = max(WORDS_REORDER_FLOOR, WORDS_REORDER_PER_NODE * len(dag_nodes(formulas)))
            return dataclasses.replace(opts, reorder="off", order="words", reorder_at=at)
    if (
        opts.order == "blocked"
        and any(w.endswith("@") for w in word_groups(game.variables))
        and paired_share(game.variables, formulas) >= 0.5
    ):
        return dataclasses.replace(opts, reorder="off", order="interleave")
    return dataclasses.replace(opts, reorder="dynamic")


def reorder_method(game: Game, opts: SynthOptions) -> str:
    """``reorder_method="auto"``: CUDD's plain sifting when the game has more output bits than
    input bits, lazy sifting otherwise."""
    if opts.reorder_method != "auto":
        return opts.reorder_method

    def bits(vs):
        return sum(var_bits(v) for v in vs)

    return "sift" if bits(game.outputs) > bits(game.inputs) else "lazy-sift"
