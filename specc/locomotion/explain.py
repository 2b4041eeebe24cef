"""``specc rom explain FILE``: every action the ROM constraints rule out, and why."""
from __future__ import annotations


def explain(path: str) -> str:
    raise NotImplementedError
