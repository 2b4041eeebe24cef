"""What a spec means, beyond "realizable or not": unrealizable cores in the spec's terms,
readable counterplays, well-separation and vacuity.

- ``core``: minimal unrealizable cores and the assumptions they need (``find_core``);
- ``subgame``: realizability of sub-games, every clause lowered once;
- ``provenance`` / ``sourcemap``: the domain item behind each generated clause, and its span;
- ``explain``: a core in the terms of the map;
- ``report``: cores as diagnostics and JSON;
- ``plays`` / ``names``: example plays and states in source names;
- ``separation``: can the system force the environment to break its assumptions?
- ``vacuity``: specs that are realizable for the wrong reason.

Their E16xx/W16xx codes are ``specc.diagnostics.analysis_codes``.
"""
