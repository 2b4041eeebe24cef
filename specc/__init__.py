"""specc: a compiler for formal robot-task specifications (maps, belief, locomotion) to GR(1)
games, BDD synthesis, strategy tables and C runtime code.

``pipeline`` runs the stages from source to games. Stages, one package each: ``lang`` (the .spec
language: parse, check, lower plain GR(1)), ``slugs`` (SLUGS formats), ``ir`` (the game IR),
``bdd`` (BDD backends), ``bitblast`` (IR to BDDs), ``synth`` (GR(1) solving), ``domain`` (maps,
visibility, belief: navigation games), ``rom`` (reduced-order-model safety theorems, shared with
the runtime), ``locomotion`` (the action-planner games), ``emit`` (artifacts), ``verify``
(semantic diff), ``diagnostics``, ``cli``. Benchmarks live outside, in the repository's
``bench/``.
"""

__version__ = "0.1.0"
