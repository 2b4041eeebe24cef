"""Shared fixtures: the paper's model (26 x 26) and a small one (13 x 13) for fast tests."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))  # loco_oracles

from specc.domain.model import Locomotion


@pytest.fixture(scope="session")
def small_model():
    """Table III with 13 x 13 fine cells (0.208 m) per 2.7 m cell: same ROM, fast games."""
    from specc.locomotion.compose import entry_contract
    from specc.locomotion.model import build_model

    m = build_model(Locomotion(fine_cells=13))
    entry_contract(m)
    return m


@pytest.fixture(scope="session")
def paper_model_raw():
    """Table III, 26 x 26, without the entry contract (cheap)."""
    from specc.locomotion.model import build_model

    return build_model(Locomotion())
