"""Choosing a backend by name: ``new_manager("cudd")`` or ``new_manager("autoref")``."""

from __future__ import annotations

from specc.bdd.protocol import Manager

BACKENDS = ("cudd", "autoref")


def new_manager(backend: str = "cudd", memory: int | None = None) -> Manager:
    """A fresh manager of ``backend``; the backend's ``dd`` module is imported only here, so
    that importing ``specc.bdd`` costs nothing (``dd.cudd`` pulls in networkx)."""
    if backend == "cudd":
        from specc.bdd.cudd import CuddManager

        return CuddManager(memory)
    if backend == "autoref":
        from specc.bdd.autoref import AutorefManager

        return AutorefManager(memory)
    raise ValueError(f"unknown BDD backend {backend!r} (use one of {', '.join(BACKENDS)})")
