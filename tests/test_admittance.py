"""The task-space admittance: closed-form step response, one gain path, limits, bad configs."""

from __future__ import annotations

import math

import numpy as np
import pytest

from multipih.control.admittance import (
    MAX_VEL_LIN_M_S,
    MAX_VEL_ROT_RAD_S,
    AdmittanceConfig,
    AdmittanceController,
)
from multipih.exceptions import ConfigError, SensorError
from multipih.sim.types import PoseIncrement

# seed 004's gains
M4 = (3.0, 3.0, 3.0, 0.04, 0.04, 0.04)
K4 = (1000.0, 1000.0, 1000.0, 20.0, 20.0, 20.0)
# the largest velocity limits accepted: far above what these tests reach
VMAX = (MAX_VEL_LIN_M_S,) * 3 + (MAX_VEL_ROT_RAD_S,) * 3


def _second_order_step(m: float, d: float, k: float, e0: float, t: np.ndarray) -> np.ndarray:
    """x(t) of m x'' + d x' + k x = e0 from rest (analytic, any damping ratio)."""
    wn = math.sqrt(k / m)
    zeta = d / (2.0 * math.sqrt(m * k))
    xs = e0 / k
    if abs(zeta - 1.0) < 1e-9:
        return xs * (1.0 - (1.0 + wn * t) * np.exp(-wn * t))
    if zeta > 1.0:
        r = math.sqrt(zeta * zeta - 1.0)
        l1, l2 = -wn * (zeta - r), -wn * (zeta + r)
        return xs * (1.0 - (l2 * np.exp(l1 * t) - l1 * np.exp(l2 * t)) / (l2 - l1))
    wd = wn * math.sqrt(1.0 - zeta * zeta)
    return xs * (
        1.0
        - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta**2) * np.sin(wd * t))
    )


def _run(ctl: AdmittanceController, wrench: np.ndarray, n: int) -> np.ndarray:
    xs = np.empty((n, 6))
    for i in range(n):
        ctl.velocity(wrench)
        xs[i] = ctl.x
    return xs


@pytest.mark.parametrize("zeta", [2.8, 1.0, 0.3])
def test_step_response_matches_the_configured_mass_damping_stiffness(zeta: float) -> None:
    """A constant wrench error moves every axis like the analytic 2nd-order solution."""
    cfg = AdmittanceConfig(
        mass=M4, stiffness=K4, damping_ratio=zeta, max_vel=VMAX, max_wrench_error=1e3
    )
    ctl = AdmittanceController(cfg)
    e = np.array([5.0, -2.0, 1.0, 0.1, -0.05, 0.02])  # [N, N·m]
    n = 1500  # 3 s
    xs = _run(ctl, e, n)
    t = cfg.dt_s * np.arange(1, n + 1)
    D = np.asarray(cfg.damping)
    for i in range(6):
        ref = _second_order_step(M4[i], D[i], K4[i], e[i], t)
        scale = abs(e[i]) / K4[i]
        # semi-implicit Euler is first order: the error stays a small fraction of the step
        assert np.max(np.abs(xs[:, i] - ref)) < 0.03 * scale, f"axis {i}"
        assert xs[-1, i] == pytest.approx(e[i] / K4[i], rel=0.02 if zeta > 0.5 else 0.05)


def test_damping_ratio_sets_d_equal_2_zeta_sqrt_mk() -> None:
    cfg = AdmittanceConfig(mass=M4, stiffness=K4, damping_ratio=2.8)
    np.testing.assert_allclose(cfg.damping, 2 * 2.8 * np.sqrt(np.array(M4) * np.array(K4)))
    np.testing.assert_allclose(cfg.effective_damping_ratio(), 2.8)
    np.testing.assert_allclose(cfg.natural_frequency(), np.sqrt(np.array(K4) / np.array(M4)))


def test_pure_force_tracking_settles_at_e_over_d() -> None:
    """K = 0: the velocity settles at e / D (first order with time constant M / D)."""
    cfg = AdmittanceConfig(mass=3.0, stiffness=0.0, damping=1500.0, max_vel=1.0)
    ctl = AdmittanceController(cfg)
    e = np.full(6, 3.0)
    for _ in range(200):
        v = ctl.velocity(e)
    np.testing.assert_allclose(v, 3.0 / 1500.0, rtol=1e-6)


def test_scalar_and_six_vector_gains_go_through_one_path() -> None:
    a = AdmittanceConfig(mass=2.0, stiffness=100.0, damping=30.0, wrench_des=1.0, max_vel=0.5)
    b = AdmittanceConfig(
        mass=(2.0,) * 6,
        stiffness=[100.0] * 6,
        damping=np.full(6, 30.0),
        wrench_des=(1.0,) * 6,
        max_vel=(0.5,) * 6,
    )
    for name in ("mass", "stiffness", "damping", "wrench_des", "max_vel"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    ca, cb = AdmittanceController(a), AdmittanceController(b)
    rng = np.random.default_rng(4)
    for _ in range(50):
        w = rng.normal(0.0, 2.0, 6)
        np.testing.assert_array_equal(ca.velocity(w), cb.velocity(w))


def test_gains_are_read_only() -> None:
    cfg = AdmittanceConfig()
    with pytest.raises(ValueError):
        np.asarray(cfg.mass)[0] = 1.0


def test_velocity_and_wrench_error_limits_hold() -> None:
    cfg = AdmittanceConfig(
        mass=1.0,
        stiffness=0.0,
        damping=10.0,
        max_vel=(0.01, 0.02, 0.03, 0.1, 0.2, 0.3),
        max_wrench_error=(1.0, 1.0, 1.0, 0.1, 0.1, 0.1),
    )
    ctl = AdmittanceController(cfg)
    for _ in range(2000):
        v = ctl.velocity(np.full(6, 1e3))
    np.testing.assert_allclose(v, [0.01, 0.02, 0.03, 0.01, 0.01, 0.01])  # clip, then e / D


def test_set_wrench_des_moves_along_the_error_and_step_returns_v_dt() -> None:
    cfg = AdmittanceConfig(mass=3.0, stiffness=0.0, damping=1500.0)
    ctl = AdmittanceController(cfg)
    ctl.set_wrench_des([0.0, 0.0, 5.0, 0.0, 0.0, 0.0])  # want to read 5 N up: push down
    v = ctl.velocity(np.zeros(6))
    assert v[2] < 0.0 and np.all(v[[0, 1, 3, 4, 5]] == 0.0)
    ctl.reset()
    assert np.all(ctl.x == 0.0) and np.all(ctl.v == 0.0)
    assert ctl.wrench_des[2] == 5.0  # reset keeps the wanted reading


def test_exact_stability_bound_is_enforced() -> None:
    dt = 0.002
    # (D/M)·dt = 1.7 is inside the margin; 1.9 is outside
    AdmittanceController(AdmittanceConfig(mass=1.0, stiffness=0.0, damping=850.0, dt_s=dt))
    with pytest.raises(ConfigError, match=r"\(D/M\)·dt"):
        AdmittanceController(AdmittanceConfig(mass=1.0, stiffness=0.0, damping=950.0, dt_s=dt))
    # undamped: (K/M)·dt² must stay below 4·margin
    with pytest.raises(ConfigError, match="axes"):
        AdmittanceController(AdmittanceConfig(mass=1.0, stiffness=1e6, damping=0.0, dt_s=dt))


def test_a_config_just_inside_the_bound_stays_bounded() -> None:
    dt = 0.002
    m, d = 1.0, 800.0  # (D/M)·dt = 1.6
    k = 0.85 * (4 - 2 * 1.6) / dt**2 * m  # 85 % of the exact bound on K
    ctl = AdmittanceController(AdmittanceConfig(mass=m, stiffness=k, damping=d, max_vel=VMAX))
    xs = _run(ctl, np.ones(6), 5000)
    assert np.all(np.isfinite(xs)) and np.max(np.abs(xs)) < 10.0 / k


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"mass": -1.0}, r"mass: expected values > 0"),
        ({"mass": (1.0, 2.0)}, r"mass: expected shape \(6,\) or a scalar, got shape \(2,\)"),
        ({"stiffness": -5.0}, r"stiffness: expected values >= 0"),
        ({"stiffness": 0.0}, r"damping: expected explicit values where stiffness is 0"),
        ({"damping": -1.0}, r"damping: expected values >= 0"),
        ({"damping_ratio": 0.0}, r"damping_ratio: expected a value > 0"),
        ({"max_vel": 0.0}, r"max_vel: expected values > 0"),
        ({"max_wrench_error": -1.0}, r"max_wrench_error: expected values > 0"),
        ({"dt_s": 0.0}, r"dt_s: expected a value > 0"),
        ({"wrench_des": (0.0, float("nan"), 0, 0, 0, 0)}, r"wrench_des: expected finite"),
        ({"mass": "heavy"}, r"mass: expected a number or a sequence of 6 numbers"),
    ],
)
def test_bad_config_names_the_field_and_the_value(kwargs: dict, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        AdmittanceConfig(**kwargs)


def test_bad_readings_are_refused() -> None:
    ctl = AdmittanceController()
    with pytest.raises(SensorError, match=r"wrench: expected shape \(6,\)"):
        ctl.velocity(np.zeros(3))
    with pytest.raises(SensorError, match="wrench: expected finite"):
        ctl.velocity(np.array([0, 0, np.nan, 0, 0, 0]))
    with pytest.raises(ConfigError, match="config: expected AdmittanceConfig"):
        AdmittanceController({"mass": 1.0})  # type: ignore[arg-type]


def test_step_command_is_the_velocity_times_dt() -> None:
    from multipih.sim.types import Observation

    ctl = AdmittanceController(AdmittanceConfig(mass=3.0, stiffness=0.0, damping=1500.0))
    obs = Observation(
        t_s=0.0,
        wrench_pbar=np.array([1.5, 0, 0, 0, 0, 0]),
        T_world_flange=np.eye(4),
        T_world_pbar=np.eye(4),
        q=np.zeros(6),
        qd=np.zeros(6),
    )
    cmd = ctl.step(obs)
    assert isinstance(cmd, PoseIncrement)
    np.testing.assert_allclose(cmd.delta_pbar, ctl.v * 0.002)


def test_the_float_update_is_the_numpy_update_bit_for_bit():
    # velocity() runs per axis in floats; the reference is the array update it replaced
    rng = np.random.default_rng(7)
    cfg = AdmittanceConfig(
        mass=(3.0, 3.0, 3.0, 0.04, 0.04, 0.04),
        stiffness=(0.0, 10.0, 0.0, 20.0, 20.0, 20.0),
        damping=(250.0, 1000.0, 500.0, 5.0, 5.0, 5.0),
        max_vel=(0.005, 0.002, 0.005, 0.02, 0.05, 0.02),
        max_wrench_error=(20.0, 20.0, 20.0, 1.0, 1.0, 1.0),
        wrench_des=(0.0, 0.0, 5.0, 0.0, 0.0, 0.0),
    )
    ctrl = AdmittanceController(cfg)
    M, D, K = (np.asarray(a, float) for a in (cfg.mass, cfg.damping, cfg.stiffness))
    vmax, emax = np.asarray(cfg.max_vel, float), np.asarray(cfg.max_wrench_error, float)
    v, x = np.zeros(6), np.zeros(6)
    for i in range(3000):
        w = rng.normal(0.0, (8.0, 8.0, 8.0, 0.6, 0.6, 0.6)) * (30.0 if i % 97 == 0 else 1.0)
        if i % 11 == 0:
            w[rng.integers(0, 6)] = -0.0
        if i == 1500:
            ctrl.set_rest(rng.normal(0.0, 1e-3, 6))
        e = np.clip(w - ctrl.wrench_des, -emax, emax)
        a = (e - D * v - K * (x - ctrl.x_rest)) / M
        v = np.clip(v + cfg.dt_s * a, -vmax, vmax)
        x = x + cfg.dt_s * v
        got = ctrl.velocity(w)
        assert got.tobytes() == v.tobytes(), i
        assert ctrl.x.tobytes() == x.tobytes(), i
