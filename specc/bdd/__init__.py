"""One small BDD interface with interchangeable backends, one module each (as ``dd`` does).

- ``protocol``: the interface (``Manager``) the engine is written against; ``VarSet``.
- ``common``: the operations every ``dd`` backend spells alike (``DDManager``).
- ``cudd``: ``dd.cudd`` (CUDD, the default and the fast one); ``cudd_capi``: CUDD's C API
  through ctypes (counters, reordering heuristic).
- ``autoref``: ``dd.autoref`` (pure Python, for cross-checking and machines without CUDD).
- ``exported``: a BDD graph as flat arrays (``Exported``).
- ``backends``: ``new_manager(backend)``, ``BACKENDS``.
"""

from specc.bdd.backends import BACKENDS, new_manager
from specc.bdd.cudd_capi import REORDER_METHODS
from specc.bdd.exported import Exported
from specc.bdd.protocol import Manager, VarSet

__all__ = ["BACKENDS", "Exported", "Manager", "REORDER_METHODS", "VarSet", "new_manager"]
