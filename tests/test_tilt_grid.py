"""A precomputed tilt grid (``tilt_grid``) and the estimate in chunks (``estimate_tilt_steps``)
change nothing in ``estimate_tilt`` but its cost and how it is spread over time."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from multipih.estimation import PegHoleGeometry, estimate_tilt, estimate_tilt_steps, tilt_grid
from multipih.estimation.statics import _kernel, predict_moment_y_pbar
from multipih.exceptions import EstimationError

GEOMETRY = PegHoleGeometry.from_diameters(0.00998, 0.01004, 0.04)
BOUNDS = (np.radians(5.0), np.radians(70.0))


def _window(rng: np.random.Generator, theta: float, sense: int, wedge: bool) -> np.ndarray:
    n = 151
    fx, fz = rng.uniform(1.0, 6.0, n), -rng.uniform(2.0, 8.0, n)
    my = predict_moment_y_pbar(fx, fz, theta, 0.4, GEOMETRY, sense=sense, wedge=wedge)
    w = np.zeros((n, 6))
    w[:, 0], w[:, 2], w[:, 4] = fx, fz, my + rng.normal(0.0, 0.003, n)
    return w


def test_the_model_is_evaluated_elementwise_so_a_batch_gives_each_theta_its_own_numbers() -> None:
    rng = np.random.default_rng(0)
    theta = rng.uniform(BOUNDS[0], BOUNDS[1], 500)
    batch = _kernel(theta, 0.4, GEOMETRY, 1.0, True)
    for i in rng.integers(0, theta.size, 40):
        alone = _kernel(theta[i : i + 1], 0.4, GEOMETRY, 1.0, True)
        assert all(b[i] == a[0] for b, a in zip(batch, alone, strict=True))


@pytest.mark.parametrize("sense", [1, -1])
@pytest.mark.parametrize("wedge", [True, False])
@pytest.mark.parametrize("fit_moment_bias", [False, True])
def test_an_estimate_on_a_precomputed_grid_is_the_same_estimate(
    sense: int, wedge: bool, fit_moment_bias: bool
) -> None:
    rng = np.random.default_rng(1)
    grid = tilt_grid(0.4, GEOMETRY, theta_bounds_rad=BOUNDS, sense=sense, wedge=wedge)
    kw = {"theta_bounds_rad": BOUNDS, "sense": sense, "wedge": wedge}
    for theta in rng.uniform(0.15, 1.1, 6):
        w = _window(rng, float(theta), sense, wedge)
        if fit_moment_bias:
            w[75:, 2] *= 1.6  # two press levels
            w[75:, 4] = predict_moment_y_pbar(
                w[75:, 0], w[75:, 2], theta, 0.4, GEOMETRY, sense=sense, wedge=wedge
            )
        plain = estimate_tilt(w, 0.4, GEOMETRY, fit_moment_bias=fit_moment_bias, **kw)
        fast = estimate_tilt(w, 0.4, GEOMETRY, fit_moment_bias=fit_moment_bias, grid=grid, **kw)
        assert dataclasses.asdict(fast) == dataclasses.asdict(plain)


def test_a_grid_for_other_settings_is_refused_with_both_named() -> None:
    grid = tilt_grid(0.4, GEOMETRY, theta_bounds_rad=BOUNDS)
    w = _window(np.random.default_rng(2), 0.5, 1, True)
    with pytest.raises(EstimationError, match=r"grid: computed for mu=0\.4.*asks for mu=0\.3"):
        estimate_tilt(w, 0.3, GEOMETRY, theta_bounds_rad=BOUNDS, grid=grid)
    with pytest.raises(EstimationError, match="sense -1"):
        estimate_tilt(w, 0.4, GEOMETRY, theta_bounds_rad=BOUNDS, sense=-1, grid=grid)


@pytest.mark.parametrize("use_grid", [False, True])
def test_the_estimate_in_chunks_is_five_chunks_and_the_same_estimate(use_grid: bool) -> None:
    rng = np.random.default_rng(3)
    grid = tilt_grid(0.4, GEOMETRY, theta_bounds_rad=BOUNDS) if use_grid else None
    for theta in (0.4, 0.7, 1.0):
        w = _window(rng, theta, 1, True)
        steps = estimate_tilt_steps(w, 0.4, GEOMETRY, theta_bounds_rad=BOUNDS, grid=grid)
        chunks = 0
        while True:
            chunks += 1
            try:
                next(steps)
            except StopIteration as done:
                chunked = done.value
                break
        whole = estimate_tilt(w, 0.4, GEOMETRY, theta_bounds_rad=BOUNDS, grid=grid)
        assert chunks == 5
        assert dataclasses.asdict(chunked) == dataclasses.asdict(whole)
        assert abs(chunked.theta_rad - theta) < np.radians(1.0)  # an estimate, not noise


def test_the_estimate_in_chunks_raises_the_arguments_error_in_its_first_chunk() -> None:
    w = _window(np.random.default_rng(4), 0.5, 1, True)
    steps = estimate_tilt_steps(w, -0.1, GEOMETRY, theta_bounds_rad=BOUNDS)  # no work yet
    with pytest.raises(EstimationError, match="mu: expected a friction coefficient"):
        next(steps)
