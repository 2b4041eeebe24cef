"""The ``dd.autoref`` backend: pure Python, for cross-checking and for machines without CUDD.

The shared operations as they are: quantification after conjunction instead of fused products,
no reordering counters, explicit garbage collection."""

from __future__ import annotations

import dd.autoref as _dd

from specc.bdd.common import DDManager


class AutorefManager(DDManager):
    backend = "autoref"

    def __init__(self, memory: int | None = None):
        super().__init__(_dd.BDD())

    def garbage_collect(self) -> None:
        self._bdd.collect_garbage()
