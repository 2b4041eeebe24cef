"""SLUGS interoperability: read ``.slugsin`` / ``.structuredslugs`` into the game IR, write them
back, and print explicit strategies in SLUGS' ``--explicitStrategy --jsonOutput`` JSON.

```python
read_slugsin(path) -> Game; read_structuredslugs(path) -> Game     # SpeccError on bad input
write_slugsin(game) -> str; write_structuredslugs(game) -> str       # SpeccError if not expressible
strategy_to_slugs_json(strategy, game) -> str
```
"""
from specc.slugs.slugsin import parse_slugsin, read_slugsin
from specc.slugs.structured import parse_structuredslugs, read_structuredslugs

__all__ = [
    "parse_slugsin", "read_slugsin", "parse_structuredslugs", "read_structuredslugs",
    "write_slugsin", "write_structuredslugs", "strategy_to_slugs_json", "slugs_bit_names",
]


def __getattr__(name):  # writers are loaded lazily (keeps `specc check` start-up cheap)
    if name in ("write_slugsin", "slugs_bit_names"):
        from specc.slugs import writer_slugsin
        return getattr(writer_slugsin, name)
    if name == "write_structuredslugs":
        from specc.slugs.writer_structured import write_structuredslugs
        return write_structuredslugs
    if name == "strategy_to_slugs_json":
        from specc.slugs.jsonout import strategy_to_slugs_json
        return strategy_to_slugs_json
    raise AttributeError(name)
