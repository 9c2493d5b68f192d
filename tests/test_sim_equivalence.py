"""The simulator's trajectory is bit-identical to the recorded reference (tests/sim_reference.py).

The reference was recorded before ``Sim.step`` and ``EpisodeRecorder.record`` were made lean
(commit d58228b); every array — the episode file's, the observations', MuJoCo's state, the
ground truth and its contact lists — must come out exactly equal (``np.array_equal``, no
tolerance). The committed results under ``results/`` depend on it.

The whole demo episode (both drives, through stages 2 and 3, ~21k steps) is checked against
SHA-256 digests when ``MULTIPIH_FULL_EQUIVALENCE=1`` (about a minute).
"""

from __future__ import annotations

import json
import math
import os

import numpy as np
import pytest

from tests.sim_reference import (
    REFERENCE_FULL_JSON,
    REFERENCE_NPZ,
    SHORT,
    digest,
    run_reference,
)


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    """Exactly equal: dtype, shape and every value (NaN where the reference has NaN)."""
    nan_ok = a.dtype.kind in "fc"
    return a.dtype == b.dtype and a.shape == b.shape and np.array_equal(a, b, equal_nan=nan_ok)


def _first_difference(a: np.ndarray, b: np.ndarray) -> str:
    if a.dtype != b.dtype or a.shape != b.shape:
        return f"{a.dtype} {a.shape} != reference {b.dtype} {b.shape}"
    if a.ndim == 0:
        return f"{a!r} != reference {b!r}"
    same = (a == b) | (np.isnan(a) & np.isnan(b)) if a.dtype.kind in "fc" else a == b
    bad = np.flatnonzero(~np.all(same.reshape(len(a), -1), axis=1))
    i = int(bad[0])
    return f"{bad.size} rows differ, first row {i}: {a[i]!r} vs reference {b[i]!r}"


@pytest.mark.parametrize(("drive", "t_end_s"), SHORT, ids=[d for d, _ in SHORT])
def test_the_demo_episode_start_is_bit_identical_to_the_reference(
    drive: str, t_end_s: float
) -> None:
    with np.load(REFERENCE_NPZ) as z:
        ref = {k.split("/", 1)[1]: z[k] for k in z.files if k.startswith(f"{drive}/")}
    alias = json.loads(str(ref.pop("_aliases")))
    new = run_reference(drive, t_end_s)
    assert set(new) == set(ref) | set(alias)
    for k, same_as in alias.items():
        assert _same(new[k], new[same_as]), f"{k} no longer equals {same_as}"
    wrong = {k: _first_difference(new[k], ref[k]) for k in ref if not _same(new[k], ref[k])}
    assert not wrong, "\n".join(f"{k}: {v}" for k, v in wrong.items())


@pytest.mark.skipif(
    os.environ.get("MULTIPIH_FULL_EQUIVALENCE") != "1",
    reason="the whole demo episodes take about a minute: set MULTIPIH_FULL_EQUIVALENCE=1",
)
@pytest.mark.parametrize("drive", ["ur5e", "wrist"])
def test_the_whole_demo_episode_is_bit_identical_to_the_reference(drive: str) -> None:
    ref = json.loads(REFERENCE_FULL_JSON.read_text())[drive]
    new = run_reference(drive, None)
    assert str(new["outcome"]) == ref["_outcome"]
    wrong = [k for k in sorted(new) if digest(new[k]) != ref[k]]
    assert not wrong, f"arrays that differ from the reference: {wrong}"


def _rotations(n: int, seed: int = 0) -> list[np.ndarray]:
    """Random rotations, small, moderate and near π ones included."""
    from multipih.geometry.transforms import so3_exp

    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        axis = rng.standard_normal(3)
        axis /= np.linalg.norm(axis)
        angle = [1e-12, 1e-7, 1e-3, 0.3, 2.0, math.pi - 1e-7][i % 6] * rng.uniform(0.5, 1.0)
        out.append(so3_exp(angle * axis))
    return out


def test_the_float_rotation_helpers_give_the_numpy_originals_numbers_bit_for_bit() -> None:
    from multipih.geometry.transforms import quat_from_matrix, so3_log
    from multipih.sim._floats import quat_from_matrix_f, so3_log_f

    for R in _rotations(3000):
        assert np.array_equal(quat_from_matrix_f(R), quat_from_matrix(R))
        assert np.array_equal(so3_log_f(R), so3_log(R))


def test_the_true_wrench_in_floats_is_numpys_transposed_product_bit_for_bit(
    tiny_ur5e_sim,  # type: ignore[no-untyped-def]
) -> None:
    """Sim._true_wrench_ft sums Rᵀ·v in floats; it must be the numbers of ``R.T @ v``."""

    def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:  # the simulator's former helper
        return np.array(
            [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        )

    sim = tiny_ur5e_sim
    sim.reset(0)
    d = sim.data
    rng = np.random.default_rng(1)
    for R in _rotations(300, seed=2):
        d.site_xmat[sim._sid_ft] = R.ravel()
        d.sensordata[:] = rng.standard_normal(d.sensordata.shape) * 10.0
        d.subtree_com[sim._bid_tool] = d.site_xpos[sim._sid_ft] + rng.standard_normal(3) * 0.05
        raw_f = d.sensordata[sim._fadr : sim._fadr + 3]
        raw_t = d.sensordata[sim._tadr : sim._tadr + 3]
        fg = sim._tool_mass * sim._gravity
        r = d.subtree_com[sim._bid_tool] - d.site_xpos[sim._sid_ft]
        want = np.concatenate([-raw_f - R.T @ fg, -raw_t - R.T @ _cross(r, fg)])
        assert np.array_equal(sim._true_wrench_ft(), want)
    sim.reset(0)


def test_the_increment_transform_is_so3_exp_and_the_offset_bit_for_bit() -> None:
    from multipih.geometry.transforms import so3_exp
    from multipih.sim._floats import increment_T

    rng = np.random.default_rng(3)
    for i in range(3000):
        scale = [0.0, 1e-13, 1e-6, 1e-4, 0.02, 1.0][i % 6]
        delta = np.concatenate([rng.standard_normal(3) * 1e-3, rng.standard_normal(3) * scale])
        want = np.empty((4, 4))
        want[:3, :3] = so3_exp(delta[3:])
        want[:3, 3] = delta[:3]
        want[3] = (0.0, 0.0, 0.0, 1.0)
        assert np.array_equal(increment_T(delta), want)


def test_the_cull_s_stacked_projection_is_the_two_separate_products_bit_for_bit(
    tiny_ur5e_sim,  # type: ignore[no-untyped-def]
) -> None:
    """Sim._cull projects the pegs on the boxes' normals and tangents in one product."""
    sim = tiny_ur5e_sim
    n, t = sim._box_n_hb, sim._box_t_hb
    rng = np.random.default_rng(4)
    for _ in range(2000):
        x = rng.standard_normal((sim.peg_set.n_pegs, 3)) * rng.choice([1e-3, 1e-2, 0.1])
        both = x @ sim._box_nt_hb.T
        assert np.array_equal(both[:, : len(n)], x @ n.T)
        assert np.array_equal(both[:, len(n) :], x @ t.T)
