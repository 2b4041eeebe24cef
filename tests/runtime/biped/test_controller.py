"""The controller's closed-form pieces against their matrix definitions."""

import numpy as np
from scipy.spatial.transform import Rotation

from runtime.biped.controller import yaw_err


def test_yaw_error_is_the_small_angle_rotation_vector_of_the_matrices():
    """yaw_err(R, yaw) = 0.5 vee(Rd R' - R Rd') with Rd = Rz(yaw), on random rotations."""
    rng = np.random.default_rng(3)
    for R in Rotation.random(200, random_state=4).as_matrix():
        yaw = rng.uniform(-4.0, 4.0)
        c, s = np.cos(yaw), np.sin(yaw)
        Rd = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        A = Rd @ R.T - R @ Rd.T
        want = 0.5 * np.array([A[2, 1], A[0, 2], A[1, 0]])
        assert np.abs(np.array(yaw_err(R.ravel().tolist(), yaw)) - want).max() < 1e-14
    # on target: no error; a small yaw offset gives the offset about z
    Rz = Rotation.from_euler("z", 0.3).as_matrix()
    assert np.abs(yaw_err(Rz.ravel().tolist(), 0.3)).max() < 1e-15
    assert abs(yaw_err(Rz.ravel().tolist(), 0.31)[2] - np.sin(0.01)) < 1e-15
