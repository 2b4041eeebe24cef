"""The production QP assembly (accelerations and every constraint force eliminated through
MuJoCo's sparse factor of M) against a second, independent computation of the same QP: the
reduced-coordinate assembly (chains eliminated as ``qd = G u`` by LU of the chain rows, then
a dense Cholesky of ``G' M G``, then the contact wrench). Same states, same tasks: the QP's
matrices, its solution and its predicted accelerations and wrenches must agree."""

import numpy as np
import pytest

from runtime.biped import plan as P
from runtime.biped.robot import FIDELITY_MODEL, SIMPLE_MODEL
from runtime.biped.walker import Walker
from runtime.biped.wbc import WBC
from runtime.biped.wbc_reduced import ReducedWBC


def _rel(a, b):
    return np.abs(a - b).max() / max(np.abs(b).max(), 1e-12)


@pytest.mark.parametrize("model", [SIMPLE_MODEL, FIDELITY_MODEL], ids=["simple", "fidelity"])
def test_assembly_equals_the_reduced_coordinate_assembly(model):
    w = Walker(model)
    for st in P.straight(4, 0.3, w.robot.params.step_width, 0.4).steps:
        w.append(st)
    r = w.robot
    new, ref = WBC(r, fast=False), ReducedWBC(r, fast=False)
    solve = w.ctl.wbc.solve
    seen, n = set(), [0]

    def compare(mode, tasks, post):
        out = solve(mode, tasks, post)
        n[0] += 1
        if n[0] % 37:
            return out
        _, a = new.solve(mode, tasks, post)
        _, b = ref.solve(mode, tasks, post)
        qa, qb = new.qps[mode], ref.qps[mode]
        assert _rel(qa.P, qb.P) < 1e-9 and _rel(qa.q, qb.q) < 1e-9, mode
        assert _rel(qa.A, qb.A) < 1e-9 and _rel(qa.b, qb.b) < 1e-9, mode
        assert _rel(a, b) < 1e-6, mode
        for x, y in zip(new.predicted(a), ref.predicted(a), strict=True):
            assert _rel(x, y) < 1e-8, mode
        seen.add(mode)
        return out

    w.ctl.wbc.solve = compare
    while w.data.time < 2.2:
        w.tick()
    assert not w.fallen
    assert seen == {"double", "left", "right"}
