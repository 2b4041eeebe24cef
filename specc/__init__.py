"""specc: a compiler for formal robot-task specifications (maps, belief, locomotion) to GR(1)
games, BDD synthesis, strategy tables and C runtime code.

Stages, one package each: ``lang`` (the .spec front end), ``slugs`` (SLUGS formats), ``ir`` (the
game IR), ``bdd`` (BDD backends), ``synth`` (GR(1) solving), ``domain`` (maps, visibility, belief:
navigation games), ``rom`` (reduced-order-model safety theorems, shared with the runtime),
``locomotion`` (the action-planner game), ``emit`` (artifacts), ``verify`` (stale checks and
semantic diff), ``cli``.
"""

__version__ = "0.1.0"
