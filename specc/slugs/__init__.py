"""SLUGS interoperability: read ``.slugsin`` / ``.structuredslugs`` into the game IR, write them
back, and print explicit strategies in SLUGS' ``--explicitStrategy --jsonOutput`` JSON.

```python
read_slugsin(path) -> Game; read_structuredslugs(path) -> Game     # SpeccError on bad input
write_slugsin(game) -> str; write_structuredslugs(game) -> str       # SpeccError if not expressible
strategy_to_slugs_json(strategy, game) -> str
```

Supported: every construct of SLUGS' plain GR(1) input: the eight sections, prefix
``! & | ^ 1 0``, ``$ N``/``? i`` buffers (read as a shared DAG), primes, ``#`` comments;
structured integers ``x:lo...hi`` (also negative), infix ``! ~ & | ^ -> <-> ( ) [ ]`` with
SLUGS' precedence and left-associativity, ``TRUE FALSE X next ()``, comparisons and ``+`` with
SLUGS' exact-integer semantics, prefix lines inside structured files, SLUGS' bit names
``x@0.lo.hi``; specc extensions: ``-``, unary minus, ``*`` by a constant, negative ranges,
trailing ``# ...`` comments, the ``.structureslugs`` spelling of SLUGS' examples.

Not supported (E0104/E0110 with the reason): ``[OUTPUT_S] [OUTPUT_F]`` (``--IROSfastslow``),
``[OUTPUT_A] [OUTPUT_B]`` (``--interleave``), ``[OBSERVABLE_INPUT] [UNOBSERVABLE_INPUT]
[CONTROLLABLE_INPUT]`` (incomplete-information synthesis), ``F G U W [] <>``, nested ``next``,
``LEASTSIGNIFICANTBITOVERWRITES``, ``.cost`` files (``--twoDimensionalCost`` only shapes SLUGS'
strategy; its verdict is plain GR(1), which specc computes).
"""

from specc.slugs.jsonout import strategy_to_slugs_json
from specc.slugs.slugsin import parse_slugsin, read_slugsin
from specc.slugs.structured import parse_structuredslugs, read_structuredslugs
from specc.slugs.writer_slugsin import slugs_bit_names, write_slugsin
from specc.slugs.writer_structured import write_structuredslugs

__all__ = [
    "parse_slugsin",
    "read_slugsin",
    "parse_structuredslugs",
    "read_structuredslugs",
    "write_slugsin",
    "write_structuredslugs",
    "strategy_to_slugs_json",
    "slugs_bit_names",
]
