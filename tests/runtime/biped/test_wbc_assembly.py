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


def test_a_redundant_chain_row_changes_nothing():
    """The simple model with its left tarsus coupling written twice: the QP keeps one copy
    (the rows' rank) and gives the same matrices as the model without the copy."""
    import mujoco

    from runtime.biped.pose import standing_pose
    from runtime.biped.robot import SIMPLE_MAP, load
    from runtime.biped.wbc import Tasks

    xml = SIMPLE_MODEL.read_text()
    line = next(x for x in xml.splitlines() if 'name="left_tarsus_coupling"' in x)
    twice = xml.replace(line, line + "\n" + line.replace("left_tarsus_coupling", "copy"))
    qps, state = [], None
    for text in (xml, twice):  # the same state in both (the standing pose of the first)
        r = load(xml=text, joint_map=SIMPLE_MAP)
        if state is None:
            standing_pose(r)
            r.d.qvel[:] = np.random.default_rng(1).normal(0, 0.2, r.m.nv)
            state = r.d.qpos.copy(), r.d.qvel.copy()
        r.d.qpos[:], r.d.qvel[:] = state
        mujoco.mj_forward(r.m, r.d)
        w = WBC(r, fast=False)
        tasks = Tasks.of(r.m.nv, [(r.com_jac(), np.zeros(3), np.array([0.3, 0.0, 0.5]), 10.0)])
        post = (np.sort(r.act_dof), np.zeros(r.nu), np.full(r.nu, 1e-2))
        w.solve("double", tasks, post)
        qps.append((w, w.qps["double"]))
    (w1, a), (w2, b) = qps
    assert w2.r.eq.rows == w1.r.eq.rows + 1 and w2.ne == w1.ne
    for x, y in ((a.P, b.P), (a.q, b.q), (a.A, b.A), (a.b, b.b)):
        assert _rel(x, y) < 1e-9
