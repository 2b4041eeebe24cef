"""The generated point-bias kernel against MuJoCo's mj_jacDot, point by point.

Random states (positions and velocities) of both shipped models (free and ball joints, rods,
springs) and random body-fixed points and frames on every body; the combined rows against the
same combination of mj_jacDot's products, the poses against xpos + xmat @ offset."""

import mujoco
import numpy as np
import pytest

from runtime.biped.bias import PointBias
from runtime.biped.robot import FIDELITY_MODEL, SIMPLE_MODEL, load


@pytest.mark.parametrize("model", [SIMPLE_MODEL, FIDELITY_MODEL], ids=["simple", "fidelity"])
def test_kernel_equals_mj_jacdot(model):
    r = load(model)
    m, d = r.m, r.d
    rng = np.random.default_rng(7)
    bodies = list(range(m.nbody))  # the world body too: a point that never moves
    offsets = rng.normal(0.0, 0.1, (len(bodies), 3))
    combine = rng.integers(-1, 2, (4, 3 * len(bodies))).astype(float)
    frames = [np.linalg.qr(rng.normal(size=(3, 3)))[0] for _ in bodies]
    pb = PointBias(m, bodies, offsets, combine, frames)
    assert pb.compiled  # casadi and a C compiler are installed where the tests run
    jp, jr = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    vel = np.zeros((len(bodies), 6))
    for trial in range(6):
        d.qpos[:] = r.d.qpos
        mujoco.mj_integratePos(m, d.qpos, rng.normal(0.0, 0.3, m.nv), 1.0)
        d.qvel[:] = rng.normal(0.0, 1.0, m.nv)
        mujoco.mj_forward(m, d)
        stepped = trial == 5  # after a full step qvel is ahead of cvel and cdof_dot: J qd still
        if stepped:  # is mj_jac's (Jdot qd is defined on consistent states only)
            mujoco.mj_step(m, d)
        out, rows = (x.copy() for x in pb(d))
        want, pose = np.zeros((len(bodies), 6)), np.zeros((len(bodies), 12))
        for k, b in enumerate(bodies):
            p = d.xpos[b] + d.xmat[b].reshape(3, 3) @ offsets[k]
            mujoco.mj_jac(m, d, jp, jr, p, b)
            vel[k] = np.concatenate([jp @ d.qvel, jr @ d.qvel])
            mujoco.mj_jacDot(m, d, jp, jr, p, b)
            want[k] = np.concatenate([jp @ d.qvel, jr @ d.qvel])
            pose[k] = np.concatenate([p, (d.xmat[b].reshape(3, 3) @ frames[k]).ravel()])
        assert np.abs(pb.pose - pose).max() < 1e-12
        assert np.abs(pb.vel - vel).max() < 1e-12 * (1 + np.abs(vel).max())
        assert np.abs(pb.rows_vel - combine @ vel[:, :3].reshape(-1)).max() < 1e-11
        if stepped:
            continue
        scale = 1.0 + np.abs(want).max()
        assert np.abs(out - want).max() < 1e-12 * scale
        assert np.abs(rows - combine @ want[:, :3].reshape(-1)).max() < 1e-12 * scale
        assert np.abs(want[0]).max() == 0.0 and np.abs(want[1:]).max() > 0.1
