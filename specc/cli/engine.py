"""The expert engine options ``specc synth`` and ``specc bench`` share: ``--reorder`` and
``--order``, and their translation into ``SynthOptions`` fields."""

from __future__ import annotations

from specc.bitblast import ORDERS

# specc.synth.REORDER, spelled out here so that building the parser does not import the engine
# (numpy, CUDD); tests/specc/synth/test_cli_synth.py checks that the two agree
REORDER = ("auto", "sift-once-then-freeze", "dynamic", "off")


def add_engine_arguments(parser) -> None:
    parser.add_argument(
        "--reorder", choices=REORDER, default=None, help="BDD variable reordering policy (expert)"
    )
    parser.add_argument(
        "--order",
        choices=ORDERS,
        default=None,
        help="initial BDD variable order (expert; interleave: bits of related "
        "integers interleaved, see specc.bitblast.order)",
    )


def engine_options(args) -> dict:
    """The ``SynthOptions`` keywords the user set (none: the engine's defaults)."""
    kw = {}
    if args.reorder:
        kw["reorder"] = args.reorder
    if args.order:
        kw["order"] = args.order
    return kw
