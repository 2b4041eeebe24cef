"""The .spec language: parse, check and lower plain GR(1). Syntax: ``specc/lang/REFERENCE.md``.

- ``spec.lark``, ``parser``, ``ast``: the grammar, the parser (diagnostics with spans), the AST.
- ``files``: a root file and its imports, each read and parsed once, inlined in order.
- ``declarations``: the declarations pass (constants, variables, definitions).
- ``checker`` (with ``values``): the expression checker, which lowers to the IR.
- ``clauses``: the clauses pass, into the six GR(1) sections.
- ``domain``: the domain blocks (map, regions, obstacles, sensor, task, robot) to a checked
  ``specc.domain.model.DomainSpec``.
- ``unit``: ``Unit``, one root file through those passes.

The language calls no domain stage; ``specc.pipeline`` runs the stages and offers
``load_games``, ``check_files`` and ``parse_domain``.
"""

from specc.lang.parser import parse_text
from specc.lang.unit import Unit

__all__ = ["Unit", "parse_text"]
