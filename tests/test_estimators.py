"""Tests of the friction (Eq. 7) and tilt (Eq. 8–9) estimators on synthetic windows."""

from __future__ import annotations

import math

import numpy as np
import pytest

from multipih.estimation import (
    CalibrationSamples,
    PegHoleGeometry,
    estimate_friction,
    estimate_tilt,
    predict_moment_y_pbar,
    wrench_pbar_from_p,
)
from multipih.exceptions import EstimationError

Q1 = PegHoleGeometry.from_diameters(13.95e-3, 14.01e-3, 0.040)
SIGMA_F_N = 0.05
SIGMA_M_NM = 0.0025
BOUNDS = (math.radians(15.0), math.radians(70.0))


def _window(
    rng: np.random.Generator,
    theta_rad: float,
    mu: float,
    n: int = 100,
    bias_nm: float = 0.0,
    press_p: tuple[float, float] = (-5.0, 5.0),
) -> np.ndarray:
    """n noisy contact wrenches in {p̄}; the robot presses 5 N outward and 5 N down in {p}."""
    f = wrench_pbar_from_p(press_p[0], press_p[1], theta_rad)
    w = np.zeros((n, 6))
    w[:, 0], w[:, 2] = f[0], f[1]
    w[:, 4] = predict_moment_y_pbar(f[0], f[1], theta_rad, mu, Q1) + bias_nm
    w[:, :3] += rng.normal(0.0, SIGMA_F_N, (n, 3))
    w[:, 3:] += rng.normal(0.0, SIGMA_M_NM, (n, 3))
    return w


def _calibration(rng: np.random.Generator, mu: float, n: int = 20) -> CalibrationSamples:
    """n calibration samples, each the mean of a steady 25-sample hold (noise σ/5)."""
    sf, sm = SIGMA_F_N / 5.0, SIGMA_M_NM / 5.0
    th = np.radians(np.linspace(20.0, 60.0, n))
    f = wrench_pbar_from_p(-10.0, 10.0, th)  # robot: 10 N outward, 10 N down the axis, in {p}
    m = predict_moment_y_pbar(f[:, 0], f[:, 1], th, mu, Q1)
    return CalibrationSamples(
        f[:, 0] + rng.normal(0, sf, n),
        f[:, 1] + rng.normal(0, sf, n),
        m + rng.normal(0, sm, n),
        th,
    )


@pytest.mark.parametrize("loss", ["l1", "l2", "soft_l1"])
@pytest.mark.parametrize("mu_true", [0.25, 0.39, 0.55])
def test_friction_fit_recovers_mu_within_0_02(loss: str, mu_true: float) -> None:
    rng = np.random.default_rng(7)
    est = estimate_friction(_calibration(rng, mu_true), Q1, loss=loss)
    assert est.success, est.message
    assert est.value == pytest.approx(mu_true, abs=0.02)
    assert est.n_samples == 20
    assert est.residual_rms_nm < SIGMA_M_NM


def test_friction_fit_on_a_bound_is_a_failed_estimate() -> None:
    rng = np.random.default_rng(3)
    est = estimate_friction(_calibration(rng, 0.8), Q1, mu_bounds=(0.0, 0.5))
    assert not est.success
    assert "bound" in est.message


def test_tilt_recovers_theta_with_sensor_noise() -> None:
    rng = np.random.default_rng(11)
    errors, z = [], []
    for deg in rng.uniform(20.0, 60.0, 40):
        est = estimate_tilt(_window(rng, math.radians(deg), 0.4), 0.4, Q1, theta_bounds_rad=BOUNDS)
        assert est.success, est.message
        errors.append(math.degrees(est.theta_rad) - deg)
        z.append((est.theta_rad - math.radians(deg)) / est.theta_std_rad)
        assert est.delta_d_m == pytest.approx(
            Q1.hole_radius_m - Q1.peg_radius_m * math.cos(est.theta_rad)
        )
    assert np.mean(np.abs(errors)) < 0.3
    assert np.max(np.abs(errors)) < 1.0
    assert 0.5 < np.std(z) < 2.0  # the reported σ_θ is about right


def test_moment_bias_is_fitted_from_two_press_levels() -> None:
    rng = np.random.default_rng(5)
    th = math.radians(40.0)
    w = np.vstack(
        [
            _window(rng, th, 0.4, 50, bias_nm=0.02, press_p=(-5.0, 5.0)),
            _window(rng, th, 0.4, 50, bias_nm=0.02, press_p=(-10.0, 10.0)),
        ]
    )
    plain = estimate_tilt(w, 0.4, Q1, theta_bounds_rad=BOUNDS)
    fitted = estimate_tilt(w, 0.4, Q1, theta_bounds_rad=BOUNDS, fit_moment_bias=True, loss="l2")
    assert fitted.success, fitted.message
    assert abs(math.degrees(fitted.theta_rad) - 40.0) < 1.5
    assert fitted.moment_bias_nm == pytest.approx(0.02, abs=0.003)
    assert abs(math.degrees(plain.theta_rad) - 40.0) > abs(math.degrees(fitted.theta_rad) - 40.0)


def test_bias_fit_needs_a_varying_press() -> None:
    w = _window(np.random.default_rng(0), math.radians(30.0), 0.4)
    with pytest.raises(EstimationError, match="fit_moment_bias: the press does not vary"):
        estimate_tilt(w, 0.4, Q1, fit_moment_bias=True)


def test_tilt_on_a_bound_fails_with_a_message() -> None:
    w = _window(np.random.default_rng(0), math.radians(50.0), 0.4)
    est = estimate_tilt(w, 0.4, Q1, theta_bounds_rad=(math.radians(15.0), math.radians(25.0)))
    assert not est.success
    assert "bound" in est.message


def test_tilt_refuses_bad_windows() -> None:
    rng = np.random.default_rng(0)
    good = _window(rng, math.radians(30.0), 0.4)
    with pytest.raises(EstimationError, match=r"expected shape \(n, 6\).*got shape \(100, 3\)"):
        estimate_tilt(good[:, :3], 0.4, Q1)
    with pytest.raises(EstimationError, match="expected at least 5 samples, got 3"):
        estimate_tilt(good[:3], 0.4, Q1)
    bad = good.copy()
    bad[17, 4] = np.nan
    with pytest.raises(EstimationError, match=r"NaN/inf in 1 of 100 samples \(first at row 17"):
        estimate_tilt(bad, 0.4, Q1)
    air = good.copy()
    air[:10, :3] = 0.01
    with pytest.raises(EstimationError, match=r"10 of 100 samples .* not in contact"):
        estimate_tilt(air, 0.4, Q1)
    with pytest.raises(EstimationError, match="theta_bounds_rad: the model covers"):
        estimate_tilt(good, 0.4, Q1, theta_bounds_rad=(0.1, 2.0))
    with pytest.raises(EstimationError, match="mu: expected a friction coefficient >= 0"):
        estimate_tilt(good, float("nan"), Q1)
    with pytest.raises(EstimationError, match="loss: expected one of"):
        estimate_tilt(good, 0.4, Q1, loss="huber")  # type: ignore[arg-type]


def test_friction_refuses_bad_samples() -> None:
    rng = np.random.default_rng(0)
    s = _calibration(rng, 0.4)
    with pytest.raises(EstimationError, match="expected at least 3 samples, got 2"):
        estimate_friction(
            CalibrationSamples(s.f_x_pbar_N[:2], s.f_z_pbar_N[:2], s.m_y_Nm[:2], s.theta_rad[:2]),
            Q1,
        )
    with pytest.raises(EstimationError, match="m_y_Nm: expected 20 samples like f_x_pbar_N"):
        CalibrationSamples(s.f_x_pbar_N, s.f_z_pbar_N, s.m_y_Nm[:19], s.theta_rad)
    with pytest.raises(EstimationError, match="theta_rad: expected finite values"):
        CalibrationSamples(s.f_x_pbar_N, s.f_z_pbar_N, s.m_y_Nm, np.full(20, np.inf))
    with pytest.raises(EstimationError, match="theta_rad: the two-point contact model needs"):
        estimate_friction(
            CalibrationSamples(s.f_x_pbar_N, s.f_z_pbar_N, s.m_y_Nm, np.full(20, 1.7)), Q1
        )
    with pytest.raises(EstimationError, match="not in contact"):
        estimate_friction(
            CalibrationSamples(0 * s.f_x_pbar_N, 0 * s.f_z_pbar_N, s.m_y_Nm, s.theta_rad), Q1
        )
    with pytest.raises(EstimationError, match=r"mu0: expected a value in \[0.0, 1.5\]"):
        estimate_friction(s, Q1, mu0=2.0)


def test_samples_are_read_only_copies() -> None:
    fx = np.ones(5)
    s = CalibrationSamples(fx, fx, fx, np.full(5, 0.5))
    fx[0] = 99.0
    assert s.f_x_pbar_N[0] == 1.0
    with pytest.raises(ValueError):
        s.f_x_pbar_N[0] = 3.0


def test_declared_moment_bias_widens_the_reported_uncertainty() -> None:
    rng = np.random.default_rng(7)
    th = math.radians(40.0)
    w = _window(rng, th, 0.4)
    plain = estimate_tilt(w, 0.4, Q1, theta_bounds_rad=BOUNDS)
    wide = estimate_tilt(w, 0.4, Q1, theta_bounds_rad=BOUNDS, moment_bias_std_nm=0.002)
    assert wide.theta_rad == plain.theta_rad
    assert wide.theta_std_rad > plain.theta_std_rad
    # a 2 mN·m bias shifts θ̂ by about the added σ
    biased = estimate_tilt(_window(rng, th, 0.4, bias_nm=0.002), 0.4, Q1, theta_bounds_rad=BOUNDS)
    shift = abs(biased.theta_rad - plain.theta_rad)
    added = math.sqrt(wide.theta_std_rad**2 - plain.theta_std_rad**2)
    assert 0.5 * added < shift < 2.0 * added
    with pytest.raises(EstimationError, match="moment_bias_std_nm"):
        estimate_tilt(w, 0.4, Q1, moment_bias_std_nm=-1.0)


def test_declared_geometry_tolerance_widens_the_reported_uncertainty() -> None:
    rng = np.random.default_rng(8)
    th = math.radians(30.0)
    w = _window(rng, th, 0.4)
    plain = estimate_tilt(w, 0.4, Q1, theta_bounds_rad=BOUNDS)
    wide = estimate_tilt(w, 0.4, Q1, theta_bounds_rad=BOUNDS, diameter_tolerance_m=1e-5)
    assert wide.theta_rad == plain.theta_rad
    assert wide.theta_std_rad > plain.theta_std_rad
    # a hole 0.01 mm wider than nominal moves θ̂ by a few of the added σ at most
    wider = PegHoleGeometry.from_diameters(13.95e-3, 14.02e-3, 0.040)
    f = wrench_pbar_from_p(-5.0, 5.0, th)
    w2 = np.zeros((100, 6))
    w2[:, 0], w2[:, 2] = f[0], f[1]
    w2[:, 4] = predict_moment_y_pbar(f[0], f[1], th, 0.4, wider)
    shift = abs(estimate_tilt(w2, 0.4, Q1, theta_bounds_rad=BOUNDS).theta_rad - th)
    added = math.sqrt(wide.theta_std_rad**2 - plain.theta_std_rad**2)
    assert 0.3 * added < shift < 4.0 * added
    with pytest.raises(EstimationError, match="diameter_tolerance_m"):
        estimate_tilt(w, 0.4, Q1, diameter_tolerance_m=float("nan"))
