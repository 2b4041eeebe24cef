"""Artifact folders for the TAMP loop's tests: the committed ``generated/tamp_small`` (compiled
here when it is absent), and a compile cache for the big scenes of the slow tests
(``tamp_helpers.cached``)."""

import os
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))  # tamp_helpers
os.environ.setdefault("MUJOCO_GL", "egl")  # headless frames, if MuJoCo is not imported yet

from tamp_helpers import ROOT, SPECS, compile_spec  # noqa: E402


@pytest.fixture(scope="session")
def small_dir(tmp_path_factory) -> Path:
    d = ROOT / "generated" / "tamp_small"
    if (d / "world.json").is_file():
        return d
    return compile_spec(SPECS / "tamp_small.spec", tmp_path_factory.mktemp("gen"))


@pytest.fixture(scope="session")
def build_dir(tmp_path_factory) -> Path:
    """Where the C backend builds its shared libraries in tests."""
    return tmp_path_factory.mktemp("cbuild")
