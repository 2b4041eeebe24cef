"""Explicit strategies in the JSON that SLUGS prints with ``--explicitStrategy --jsonOutput``
(``XExtractExplicitStrategy::computeAndPrintExplicitStateStrategy``), byte for byte in its
layout::

    {"version": 0,
     "slugs": "0.0.1",

     "variables": ["x", "pos@0.0.3", "pos@1"],

     "nodes": {
    "0": {
    \t"rank": 0,
    \t"state": [0, 1, 0],
    \t"trans": [1, 2]
    },

    ...
    }}

``variables`` are the bit-level names of ``write_slugsin`` (inputs, then outputs, each integer's
bits least significant first); ``state`` lists those bits; ``rank`` is the goal counter (SLUGS
prints the index of the liveness guarantee being pursued there); ``trans`` the successors.
Node keys are the node ids (BFS order). SLUGS has no JSON form for counterstrategies; specc writes
them in the same layout, ``rank`` holding the environment's memory (the blocked goal).
"""

from __future__ import annotations

from specc.slugs._common import error
from specc.slugs.writer_slugsin import encode_value, slugs_bit_names


def strategy_to_slugs_json(strategy, game) -> str:
    by_name = {v.name: v for v in game.variables}
    svars = list(strategy.inputs) + list(strategy.outputs)
    gvars = list(game.inputs) + list(game.outputs)
    if [v.name for v in svars] != [v.name for v in gvars]:
        raise error(
            "E0121",
            f"the strategy's variables {[v.name for v in svars]} are not the "
            f"inputs and outputs of game {game.name!r}",
        )
    names = []
    for v in gvars:
        names.extend(slugs_bit_names(by_name[v.name]))
    out = ['{"version": 0,\n "slugs": "0.0.1",\n\n']
    out.append(' "variables": [' + ", ".join('"' + _esc(n) + '"' for n in names) + "],\n\n")
    out.append(' "nodes": {\n')
    n_nodes = len(strategy.nodes)
    for k, node in enumerate(strategy.nodes):
        bits = []
        for v, val in zip(gvars, tuple(node.inputs) + tuple(node.outputs)):
            bits.extend(encode_value(v, val))
        out.append(f'"{node.id}": {{\n\t"rank": {node.goal},\n\t"state": [')
        out.append(", ".join(str(b) for b in bits))
        out.append('],\n\t"trans": [' + ", ".join(str(t) for t in node.successors) + "]\n}")
        if k + 1 < n_nodes:
            out.append(",")
        out.append("\n\n")
    out.append("}}\n")
    return "".join(out)


def _esc(s: str) -> str:
    return s.replace("\\", "\\\\").replace('"', '\\"')
