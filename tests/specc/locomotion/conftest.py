"""Shared fixtures: the paper's model (26 x 26) and a small one (16 x 16, two step lengths) for
fast tests."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))  # loco_oracles

from specc.domain.model import Locomotion

SMALL = Locomotion(step_lengths=(0.21, 0.42))


@pytest.fixture(scope="session")
def small_model():
    """The reduced Table III robot of ``specs/tamp_small.spec`` (step lengths 0.21 and 0.42 m on
    Table III's 26 x 26 fine cells, b_safety 0.52 m): the same ROM, faster games. (13 x 13
    cells keep no entry contract once the keyframe library keeps the phase-space planner in its
    lateral kernel.)"""
    from specc.locomotion.compose import entry_contract
    from specc.locomotion.model import build_model

    m = build_model(SMALL)
    entry_contract(m)
    return m


@pytest.fixture(scope="session")
def paper_model_raw():
    """Table III, 26 x 26, without the entry contract (cheap)."""
    from specc.locomotion.model import build_model

    return build_model(Locomotion())
