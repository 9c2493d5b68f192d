"""Tests of the stage-2 quasi-static moment model (multipih.estimation.statics)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from multipih.estimation import (
    PegHoleGeometry,
    contact_geometry,
    moment_coefficients_p,
    moment_small_angle_p,
    predict_moment_y_p,
    predict_moment_y_pbar,
    root_offset_m,
    solve_contact_forces_pbar,
    tip_offset_m,
    wrench_p_from_pbar,
    wrench_pbar_from_p,
)
from multipih.exceptions import ConfigError, EstimationError

Q1 = PegHoleGeometry.from_diameters(13.95e-3, 14.01e-3, 0.040)
Q2 = PegHoleGeometry.from_diameters(11.96e-3, 12.18e-3, 0.025)
EDGE_DEG = np.array([8.0, 20.0, 30.0, 45.0, 60.0, 75.0])


def test_geometry_refuses_bad_sizes_naming_the_field() -> None:
    with pytest.raises(ConfigError, match="hole_radius_m: expected a value > peg_radius_m"):
        PegHoleGeometry(7e-3, 7e-3, 0.04)
    with pytest.raises(ConfigError, match="peg_length_m: expected a value > 0"):
        PegHoleGeometry(7e-3, 7.1e-3, 0.0)
    with pytest.raises(ConfigError, match="peg_radius_m: expected a finite number"):
        PegHoleGeometry(float("nan"), 7.1e-3, 0.04)
    with pytest.raises(ConfigError, match="hole_diameter_m: expected a value > peg_diameter_m"):
        PegHoleGeometry.from_diameters(14e-3, 13e-3, 0.04)


def test_critical_tilt_matches_arccos_d_over_D() -> None:
    assert math.degrees(Q1.critical_tilt_rad) == pytest.approx(5.3046, abs=1e-3)
    assert Q1.min_tilt_rad < Q1.critical_tilt_rad


def test_theta_outside_model_range_is_refused() -> None:
    with pytest.raises(EstimationError, match="theta_rad: the two-point contact model needs"):
        predict_moment_y_pbar(-5.0, 5.0, math.radians(95.0), 0.4, Q1)
    with pytest.raises(EstimationError, match="theta_rad: expected finite values"):
        predict_moment_y_pbar(-5.0, 5.0, float("nan"), 0.4, Q1)
    with pytest.raises(EstimationError, match="mu: expected a friction coefficient >= 0"):
        predict_moment_y_pbar(-5.0, 5.0, 0.5, -0.1, Q1)


def test_edge_contact_lies_on_both_circles_and_normal_points_at_c_o() -> None:
    cg = contact_geometry(np.radians(EDGE_DEG), Q1)
    assert np.all(cg.on_edge)
    r, big_r = Q1.peg_radius_m, Q1.hole_radius_m
    # 3-D N2 point (x, ±y, 0) is on the hole edge circle and on the peg rim circle
    x = cg.n2_h[:, 0]
    y = cg.n2_half_spread_m
    np.testing.assert_allclose(x**2 + y**2, big_r**2, rtol=1e-12)
    on_rim = cg.point_p(cg.n2_h) - cg.point_p(cg.tip_centre_h)
    np.testing.assert_allclose(on_rim[:, 1], 0.0, atol=1e-12)  # on the tip face
    np.testing.assert_allclose(on_rim[:, 0] ** 2 + y**2, r**2, rtol=1e-9)
    to_c = cg.axes_cross_h - cg.n2_h
    np.testing.assert_allclose(
        to_c / np.linalg.norm(to_c, axis=1, keepdims=True), cg.normal2_h, atol=1e-12
    )
    # N1 is r from the peg axis, on the outward side, normal −X_p
    n1_p = cg.point_p(cg.n1_h)
    np.testing.assert_allclose(n1_p[:, 0], r, rtol=1e-9)
    np.testing.assert_allclose(cg.vector_p(cg.normal1_h), [[-1.0, 0.0]] * len(EDGE_DEG), atol=1e-12)


def test_wall_regime_corner_is_on_the_wall_and_regimes_join_continuously() -> None:
    th_c = Q1.critical_tilt_rad
    cg = contact_geometry(np.array([0.5 * th_c, th_c * (1 - 1e-9), th_c * (1 + 1e-9)]), Q1)
    assert list(cg.on_edge) == [False, False, True]
    np.testing.assert_allclose(cg.n2_h[0, 0], -Q1.hole_radius_m)
    wall = contact_geometry(0.5 * th_c, Q1)
    corner_p = wall.point_p(wall.n2_h) - wall.point_p(wall.tip_centre_h)
    np.testing.assert_allclose(corner_p, [-Q1.peg_radius_m, 0.0], atol=1e-12)
    np.testing.assert_allclose(cg.n2_h[1], cg.n2_h[2], atol=1e-7)
    np.testing.assert_allclose(cg.normal2_h[1], cg.normal2_h[2], atol=1e-3)


def test_offsets_eq9_and_root_offset() -> None:
    th = np.radians([3.0, 20.0, 45.0])
    cg = contact_geometry(th, Q1)
    np.testing.assert_allclose(-cg.tip_centre_h[:, 0], tip_offset_m(th, Q1), rtol=1e-12)
    np.testing.assert_allclose(cg.origin_p_h[:, 0], root_offset_m(th, Q1), rtol=1e-12)
    np.testing.assert_allclose(cg.a1_m * np.sin(th), tip_offset_m(th, Q1), rtol=1e-12)


@pytest.mark.parametrize("wedge", [False, True])
@pytest.mark.parametrize("sense", [1, -1])
def test_solved_contact_forces_reproduce_the_wrench(wedge: bool, sense: int) -> None:
    rng = np.random.default_rng(1)
    th = np.radians(rng.uniform(1.0, 80.0, 200))
    f = rng.normal(0.0, 5.0, (200, 2))
    cf = solve_contact_forces_pbar(f[:, 0], f[:, 1], th, 0.4, Q1, sense=sense, wedge=wedge)
    np.testing.assert_allclose(cf.force_n1_pbar_N + cf.force_n2_pbar_N, f, atol=1e-9)
    m = predict_moment_y_pbar(f[:, 0], f[:, 1], th, 0.4, Q1, sense=sense, wedge=wedge)
    np.testing.assert_allclose(cf.moment_y_Nm, m, rtol=1e-9, atol=1e-12)


def test_calibration_press_is_in_regime_across_20_to_60_deg() -> None:
    th = np.radians(np.linspace(20.0, 60.0, 41))
    f = wrench_pbar_from_p(-5.0, 5.0, th)  # robot presses 5 N outward, 5 N down the axis
    for wedge in (False, True):
        cf = solve_contact_forces_pbar(f[:, 0], f[:, 1], th, 0.4, Q1, wedge=wedge)
        assert np.all(cf.in_regime)
        assert np.all(cf.normal_n1_N > 0.0) and np.all(cf.normal_n2_N > 0.0)


def test_friction_is_at_the_cone_edge_and_opposes_the_wedge_rotation() -> None:
    th = np.radians(30.0)
    cg = contact_geometry(th, Q1)
    f = wrench_pbar_from_p(-5.0, 5.0, th)
    cf = solve_contact_forces_pbar(f[0], f[1], th, 0.4, Q1, wedge=False)
    for point, normal, force in (
        (cg.n1_h, cg.normal1_h, cf.force_n1_pbar_N),
        (cg.n2_h, cg.normal2_h, cf.force_n2_pbar_N),
    ):
        n_part = float(force @ normal)
        t_part = force - n_part * normal
        assert np.linalg.norm(t_part) == pytest.approx(0.4 * n_part, rel=1e-9)
        rel = point - cg.instant_centre_h
        v = np.array([rel[1], -rel[0]])  # sense +1: ω about +Y
        assert float(t_part @ v) < 0.0


def test_frame_rotation_round_trip_and_p_version_agree() -> None:
    th = np.radians([10.0, 40.0])
    fp = wrench_p_from_pbar(*wrench_pbar_from_p([-5.0, 3.0], [5.0, 7.0], th).T, th)
    np.testing.assert_allclose(fp, [[-5.0, 5.0], [3.0, 7.0]], atol=1e-12)
    fb = wrench_pbar_from_p(-5.0, 5.0, th)
    np.testing.assert_allclose(
        predict_moment_y_p(-5.0, 5.0, th, 0.4, Q1),
        predict_moment_y_pbar(fb[:, 0], fb[:, 1], th, 0.4, Q1),
        rtol=1e-12,
    )


def test_exact_model_matches_corrected_eq6_where_b2_is_negligible() -> None:
    # Eq. 6 drops b2 = r(1 + cos²θ) − 2R cos θ; it is exact in the limit b2 → 0, which needs a
    # tiny clearance and a small tilt (the error grows ~linearly in θ). 1 nm radial clearance:
    g = PegHoleGeometry(6.975e-3, 6.975e-3 + 1e-9, 0.040)
    th = np.radians(np.linspace(2.0, 8.0, 7))
    for fx, fz in ((-5.0, 5.0), (-15.0, 5.0), (2.0, 5.0)):
        exact = predict_moment_y_p(fx, fz, th, 0.4, g, wedge=False)
        eq6 = moment_small_angle_p(fx, fz, th, 0.4, g)
        scale = float(np.max(np.abs(exact)))
        np.testing.assert_allclose(exact, eq6, rtol=0.0, atol=0.015 * scale)
        np.testing.assert_allclose(exact[0], eq6[0], rtol=0.0, atol=1e-3 * scale)


def test_printed_eq6_disagrees_with_the_force_balance() -> None:
    g = PegHoleGeometry(6.975e-3, 6.975e-3 + 1e-9, 0.040)
    th = np.radians(5.0)
    exact = float(predict_moment_y_p(-5.0, 5.0, th, 0.4, g, wedge=False))
    printed = float(moment_small_angle_p(-5.0, 5.0, th, 0.4, g, printed=True))
    assert abs(printed - exact) > 0.05  # 2μl·T_N2 apart, tens of mN·m
    # without friction the two agree: the damage is in a friction term
    assert float(moment_small_angle_p(-5.0, 5.0, th, 0.0, g, printed=True)) == pytest.approx(
        float(predict_moment_y_p(-5.0, 5.0, th, 0.0, g, wedge=False)), rel=1e-3
    )


def test_frictionless_moment_is_force_through_the_instant_centre() -> None:
    th = np.radians(np.array([3.0, 30.0]))
    cg = contact_geometry(th, Q1)
    a, b = moment_coefficients_p(th, 0.0, Q1)
    # with μ = 0 both normals pass through the instant centre: m = (IC − O_p) × f
    ic_p = cg.point_p(cg.instant_centre_h)
    np.testing.assert_allclose(a, ic_p[:, 1], rtol=1e-9)
    np.testing.assert_allclose(b, -ic_p[:, 0], rtol=1e-6, atol=1e-12)


def test_model_is_linear_and_vectorised() -> None:
    th = np.radians(np.linspace(20.0, 60.0, 5))
    m1 = predict_moment_y_pbar(-5.0, 5.0, th, 0.4, Q2)
    m2 = predict_moment_y_pbar(-10.0, 10.0, th, 0.4, Q2)
    assert m1.shape == (5,)
    np.testing.assert_allclose(m2, 2.0 * m1, rtol=1e-12)
    grid = predict_moment_y_pbar(-5.0, 5.0, th[:, None], np.array([0.2, 0.4])[None, :], Q2)
    assert grid.shape == (5, 2)
