"""Tests for the GMM fit cache (multipih.learning.cache)."""

from __future__ import annotations

import numpy as np
import pytest

from multipih.exceptions import ConfigError
from multipih.learning import fit_gmm
from multipih.learning.cache import FitCache, default_cache_dir


def _samples(seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.concatenate([rng.normal(0.0, 1.0, (150, 3)), rng.normal(4.0, 0.5, (150, 3))])


def _same(a, b) -> None:
    for name in ("weights", "means", "covariances"):
        assert np.array_equal(getattr(a.model, name), getattr(b.model, name)), name
    assert np.array_equal(a.k_values, b.k_values)
    assert np.array_equal(a.bic, b.bic)
    assert np.array_equal(a.converged, b.converged)
    assert a.n_samples == b.n_samples


def test_a_cached_fit_is_the_fresh_fit_and_the_second_call_is_a_hit(tmp_path):
    cache = FitCache(tmp_path)
    x = _samples()
    fresh = fit_gmm(x, k_range=range(1, 4), rng=3, n_init=2)
    first, hit1 = cache.fit(x, rng=3, k_range=range(1, 4), n_init=2)
    second, hit2 = cache.fit(x, rng=3, k_range=range(1, 4), n_init=2)
    assert (hit1, hit2) == (False, True)
    _same(first, fresh)
    _same(second, fresh)
    assert len(list((tmp_path / "gmm").glob("*.npz"))) == 1


def test_other_samples_seed_or_settings_miss_the_cache(tmp_path):
    cache = FitCache(tmp_path)
    x = _samples()
    cache.fit(x, rng=3, k_range=range(1, 4), n_init=2)
    y = x.copy()
    y[0, 0] += 1e-12  # one sample, one ulp-ish: another key
    assert not cache.fit(y, rng=3, k_range=range(1, 4), n_init=2)[1]
    assert not cache.fit(x, rng=4, k_range=range(1, 4), n_init=2)[1]
    assert not cache.fit(x, rng=3, k_range=range(1, 5), n_init=2)[1]
    assert not cache.fit(x, rng=3, k_range=range(1, 4), n_init=1)[1]
    assert len(list((tmp_path / "gmm").glob("*.npz"))) == 5


def test_a_damaged_entry_is_refitted_with_a_warning(tmp_path):
    cache = FitCache(tmp_path)
    x = _samples()
    fit, _ = cache.fit(x, rng=3, k_range=range(1, 3), n_init=1)
    (entry,) = (tmp_path / "gmm").glob("*.npz")
    entry.write_bytes(b"not an npz")
    with pytest.warns(UserWarning, match="fitting again"):
        again, hit = cache.fit(x, rng=3, k_range=range(1, 3), n_init=1)
    assert not hit
    _same(again, fit)
    assert cache.fit(x, rng=3, k_range=range(1, 3), n_init=1)[1]  # replaced: a hit again


def test_a_generator_seed_is_refused(tmp_path):
    with pytest.raises(ConfigError, match="rng: expected an int seed"):
        FitCache(tmp_path).fit(_samples(), rng=np.random.default_rng(0), k_range=range(1, 3))


def test_the_cache_folder_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("MULTIPIH_CACHE_DIR", str(tmp_path / "a"))
    assert default_cache_dir() == tmp_path / "a"
    monkeypatch.delenv("MULTIPIH_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "x"))
    assert default_cache_dir() == tmp_path / "x" / "multipih"
