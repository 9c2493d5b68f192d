"""Seed 001's GMM-HMM segmentation, on phase-structured signals with known boundaries."""

from __future__ import annotations

import numpy as np
import pytest
from sklearn.metrics import adjusted_rand_score

from multipih.exceptions import ConfigError
from multipih.learning.segmentation import GMMHMMSegmenter, boundaries, boundary_errors_s


def _demo(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Four phases of random lengths (0.6–1.2 s at 100 Hz), each a different level of a 6-D
    'wrench' with noise, as an insertion's approach, contact, slide and seat."""
    levels = np.array(
        [[0, 0, 0, 0, 0, 0], [2, 0, 5, 0, 0.2, 0], [0.5, 1, 8, 0.1, 0, 0], [0, 0, 15, 0, 0, 0.3]]
    )
    X, y = [], []
    for s, lev in enumerate(levels):
        n = int(rng.integers(60, 120))
        X.append(lev + 0.3 * rng.normal(size=(n, 6)))
        y.append(np.full(n, s))
    return np.concatenate(X), np.concatenate(y)


def test_segments_phases_and_finds_their_boundaries() -> None:
    rng = np.random.default_rng(0)
    train = [_demo(rng) for _ in range(8)]
    test = [_demo(rng) for _ in range(4)]
    # unfiltered: BIC picks the four phases and the decoding is exact
    seg = GMMHMMSegmenter(range(2, 7), rate_hz=100.0, cutoff_hz=None, seed=0)
    seg.fit([x for x, _ in train])
    assert seg.n_states == 4
    assert seg.bic_.shape == seg.k_values_.shape and np.argmin(seg.bic_) == 2
    for (_x, y), path in zip(test, seg.predict([x for x, _ in test]), strict=True):
        assert adjusted_rand_score(y, path) > 0.99
        assert np.all(boundary_errors_s(path, y, 100.0) <= 0.01)
    # the default 10 Hz low-pass rounds the steps: a state or two may go to the ramps, but the
    # phases and their boundaries stay (within 50 ms)
    seg = GMMHMMSegmenter(range(2, 7), rate_hz=100.0, seed=0).fit([x for x, _ in train])
    assert 4 <= seg.n_states <= 6
    for (_x, y), path in zip(test, seg.predict([x for x, _ in test]), strict=True):
        assert adjusted_rand_score(y, path) > 0.9
        err = boundary_errors_s(path, y, 100.0)
        assert err.shape == (3,) and np.all(err <= 0.05)


def test_boundary_helpers() -> None:
    assert boundaries(np.array([0, 0, 1, 1, 1, 2])).tolist() == [2, 5]
    e = boundary_errors_s(np.array([0, 0, 0, 1, 1, 1]), np.array([0, 0, 1, 1, 1, 1]), 100.0)
    assert e.tolist() == [0.01]
    assert np.isinf(boundary_errors_s(np.zeros(5), np.array([0, 0, 1, 1, 1]), 100.0)).all()


def test_bad_input_is_a_clear_error() -> None:
    with pytest.raises(ConfigError, match="not fitted"):
        GMMHMMSegmenter().predict([np.zeros((10, 6))])
    with pytest.raises(ConfigError, match="demos: expected a non-empty list"):
        GMMHMMSegmenter().fit([])
    with pytest.raises(ConfigError, match=r"demos\[1\]: expected 6 signals"):
        GMMHMMSegmenter().fit([np.zeros((10, 6)), np.zeros((10, 5))])
    bad = np.zeros((10, 6))
    bad[3, 2] = np.nan
    with pytest.raises(ConfigError, match=r"demos\[0\]: expected finite"):
        GMMHMMSegmenter().fit([bad])
    with pytest.raises(ConfigError, match="cutoff_hz"):
        GMMHMMSegmenter(rate_hz=10.0, cutoff_hz=6.0)


def test_true_modes_of_a_demonstration() -> None:

    from multipih.experiment.segmentation import _composition, true_modes

    depth = np.array([-1e-3, 1e-3, 5e-3, 0.0395, 0.03995])
    tilt = np.radians([8.0, 5.0, 0.5, 0.2, 0.1])
    assert true_modes(depth, tilt, 0.04).tolist() == [0, 1, 2, 2, 3]
    comp = _composition(np.array([4, 4, 1, 1, 1, 7, 7, 7, 7, 7]), np.array([0] * 5 + [2] * 5))
    assert comp == {"above": [4, 1], "aligned": [7]}
