"""Rotation helpers in float arithmetic for the per-step paths (simulator, episode recorder).

Each gives bit for bit the numbers of its numpy original in :mod:`multipih.geometry.transforms`
(the same operations in the same order; ``tests/test_sim_equivalence.py`` checks them on random
rotations), at a fraction of the cost: a handful of numpy calls on 3- and 4-vectors cost more than
the arithmetic.
"""

from __future__ import annotations

import math

import numpy as np

from multipih.geometry.transforms import rodrigues_ab, so3_log


def quat_from_matrix_f(R: np.ndarray) -> np.ndarray:
    """``transforms.quat_from_matrix``: unit quaternion (w, x, y, z), w >= 0."""
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = R.tolist()
    tr = m00 + m11 + m22
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        a, b, c, d = 0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s
    elif m00 > m11 and m00 > m22:
        s = math.sqrt(1.0 + m00 - m11 - m22) * 2
        a, b, c, d = (m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s
    elif m11 > m22:
        s = math.sqrt(1.0 + m11 - m00 - m22) * 2
        a, b, c, d = (m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s
    else:
        s = math.sqrt(1.0 + m22 - m00 - m11) * 2
        a, b, c, d = (m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s
    n = math.sqrt(a * a + b * b + c * c + d * d)  # = np.linalg.norm of the 4-vector
    q = np.array([a / n, b / n, c / n, d / n])
    return q if q[0] >= 0 else -q


def so3_log_f(R: np.ndarray) -> np.ndarray:
    """``transforms.so3_log``: the rotation vector of a rotation matrix."""
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = R.tolist()
    c = max(-1.0, min(1.0, ((m00 + m11 + m22) - 1.0) / 2.0))  # np.trace sums in this order
    th = math.acos(c)
    if th < 1e-9:
        return np.array([0.5 * (m21 - m12), 0.5 * (m02 - m20), 0.5 * (m10 - m01)])
    if math.pi - th < 1e-6:
        return so3_log(R)  # near π: the original's symmetric-part branch
    k = th / (2.0 * math.sin(th))
    return np.array([k * (m21 - m12), k * (m02 - m20), k * (m10 - m01)])


def increment_T(delta: np.ndarray) -> np.ndarray:
    """The 4x4 of a pose increment (Δp, rotation vector), the rotation by
    ``transforms.so3_exp``'s arithmetic (it is scalar already; here without its 3x3 array)."""
    dx, dy, dz, x, y, z = delta.tolist()
    th2 = x * x + y * y + z * z
    if th2 < 1e-24:
        return np.array(
            [[1.0, -z, y, dx], [z, 1.0, -x, dy], [-y, x, 1.0, dz], [0.0, 0.0, 0.0, 1.0]]
        )
    a, b = rodrigues_ab(th2)  # so3_exp's coefficients
    return np.array(
        [
            [1.0 - b * (y * y + z * z), b * x * y - a * z, b * x * z + a * y, dx],
            [b * x * y + a * z, 1.0 - b * (x * x + z * z), b * y * z - a * x, dy],
            [b * x * z - a * y, b * y * z + a * x, 1.0 - b * (x * x + y * y), dz],
            [0.0, 0.0, 0.0, 1.0],
        ]
    )
