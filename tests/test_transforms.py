"""Rigid-transform helpers against scipy's rotations."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from multipih.geometry.transforms import (
    inv_T,
    make_T,
    matrix_from_quat,
    quat_from_matrix,
    so3_exp,
    so3_log,
    transform_wrench,
)


@pytest.mark.parametrize("scale", [0.0, 1e-13, 1e-6, 1e-4, 1e-3, 0.5, 3.0])
def test_so3_exp_and_log_match_scipy(scale: float) -> None:
    rng = np.random.default_rng(1)
    for _ in range(20):
        w = rng.normal(size=3)
        w *= scale / np.linalg.norm(w)
        R = so3_exp(w)
        np.testing.assert_allclose(R, Rotation.from_rotvec(w).as_matrix(), atol=1e-13)
        np.testing.assert_allclose(so3_log(R), w, atol=1e-9)


def test_quaternions_round_trip_in_mujoco_order() -> None:
    rng = np.random.default_rng(2)
    for _ in range(50):
        R = Rotation.from_rotvec(rng.normal(size=3)).as_matrix()
        q = quat_from_matrix(R)
        assert q[0] >= 0 and np.linalg.norm(q) == pytest.approx(1.0)
        np.testing.assert_allclose(matrix_from_quat(q), R, atol=1e-12)
        xyzw = Rotation.from_matrix(R).as_quat()
        np.testing.assert_allclose(abs(np.dot(q, [xyzw[3], *xyzw[:3]])), 1.0, atol=1e-12)


def test_wrench_transform_conserves_power() -> None:
    rng = np.random.default_rng(3)
    R = Rotation.from_rotvec(rng.normal(size=3)).as_matrix()
    p = rng.normal(size=3)
    w_a = rng.normal(size=6)
    w_b = transform_wrench(w_a, R, p)
    # a twist given in b maps to a; the power must be the same in both frames
    v_b, om_b = rng.normal(size=3), rng.normal(size=3)
    om_a = R.T @ om_b
    v_a = R.T @ (v_b + np.cross(om_b, p))
    assert w_b[:3] @ v_b + w_b[3:] @ om_b == pytest.approx(w_a[:3] @ v_a + w_a[3:] @ om_a)
    T = make_T(R, p)
    np.testing.assert_allclose(inv_T(T) @ T, np.eye(4), atol=1e-12)
