"""Seed 004's conventional baselines: settings, paths, and closed-loop behaviour on THT4."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from multipih.control.admittance import AdmittanceConfig
from multipih.control.baseline import (
    BaselineConfig,
    BaselineController,
    BaselinePrior,
    BaselineStatus,
    seed004_admittance,
)
from multipih.control.search import RandomPath, SpiralPath
from multipih.exceptions import ConfigError
from multipih.experiment.baselines import (
    START_GAP_M,
    baseline_sim,
    make_baseline,
    run_baseline,
    run_baseline_episode,
)
from multipih.experiment.validate import tilt_checks, validate
from multipih.geometry import load_set
from multipih.sim import InitialDeviation, Observation, Sim


@pytest.fixture(scope="session")
def tht_sim() -> Sim:
    """THT4 on the fast wrist drive (the baselines' logic does not depend on the drive)."""
    return baseline_sim("THT4", "wrist")


def _start(sim: Sim, offset_m: tuple[float, float] = (0.0, 0.0)) -> InitialDeviation:
    return InitialDeviation(
        hole_offset_h_m=(offset_m[0], offset_m[1], 0.0),
        start_h_m=(0.0, 0.0, sim.peg_set.peg_length_m + START_GAP_M),
    )


# -- settings ---------------------------------------------------------------------------------


def test_the_admittance_is_seed_004s() -> None:
    a = seed004_admittance()
    np.testing.assert_array_equal(a.stiffness, [1000, 1000, 1000, 20, 20, 20])
    np.testing.assert_array_equal(a.mass, [3, 3, 3, 0.04, 0.04, 0.04])
    np.testing.assert_allclose(a.effective_damping_ratio(), 2.8)
    np.testing.assert_array_equal(a.max_vel, [0.1, 0.1, 0.1, 1.0, 1.0, 1.0])
    np.testing.assert_array_equal(a.max_wrench_error, [5, 5, 5, 1, 1, 1])
    c = BaselineConfig()
    assert (c.filter_cutoff_hz, c.contact_limit_n, c.press_n) == (25.0, 2.0, 2.0)
    a.check_stable()


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (lambda: BaselineConfig(method="zigzag"), r"method: expected one of \['straight_down'"),
        (lambda: BaselineConfig(press_n=6.0, force_limit_n=5.0), r"press_n: expected a value <"),
        (lambda: BaselineConfig(filter_cutoff_hz=0.0), r"filter_cutoff_hz: expected a value in"),
        (lambda: BaselineConfig(filter_cutoff_hz=400.0), r"filter_cutoff_hz: expected a value in"),
        (lambda: BaselineConfig(contact_limit_n=-2.0), r"contact_limit_n: expected a value > 0"),
        (lambda: BaselineConfig(pitch_fraction=1.5), r"pitch_fraction: expected a value in"),
        (lambda: BaselineConfig(seed=-1), r"seed: expected an int >= 0"),
        (lambda: BaselineConfig(admittance="stiff"), r"admittance: expected AdmittanceConfig"),
        (
            lambda: BaselineConfig(admittance=replace(seed004_admittance(), dt_s=0.05)),
            r"admittance: expected \(D/M\)·dt",
        ),
        (
            lambda: BaselineConfig(
                admittance=AdmittanceConfig(
                    stiffness=(1000, 1000, 0, 20, 20, 20), damping=(300.0,) * 3 + (5.0,) * 3
                )
            ),
            r"admittance: expected stiffness > 0 along z",
        ),
        (lambda: AdmittanceConfig(damping_ratio=-2.8), r"damping_ratio: expected a value > 0"),
        (lambda: AdmittanceConfig(max_vel=(0.1,) * 3 + (20.0,) * 3), r"max_vel: expected"),
        (lambda: BaselinePrior(np.eye(3), 1e-4), r"T_world_h: expected a finite 4x4 pose"),
        (lambda: BaselinePrior(np.eye(4), 0.0), r"radial_clearance_m: expected a value in"),
    ],
)
def test_bad_settings_are_refused_naming_the_field(make, match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        make()


# -- the paths (shared with stage 1's search) -----------------------------------------------


def test_the_spiral_passes_within_half_a_pitch_of_every_point_it_sweeps() -> None:
    pitch = 1e-4
    sp = SpiralPath(pitch)
    pts = np.array([sp.advance(2e-6) for _ in range(40000)])
    assert sp.radius_m == pytest.approx(np.linalg.norm(pts[-1]))
    rng = np.random.default_rng(1)
    r = 0.8 * sp.radius_m * np.sqrt(rng.uniform(0, 1, 300))
    a = rng.uniform(0, 2 * math.pi, 300)
    q = np.column_stack([r * np.cos(a), r * np.sin(a)])
    d = np.min(np.linalg.norm(q[:, None] - pts[None, ::4], axis=-1), axis=1)
    assert d.max() <= 0.5 * pitch * 1.05


def test_the_random_path_is_seeded_and_stays_in_its_square() -> None:
    def walk(seed: int) -> np.ndarray:
        p = RandomPath(0.002, np.random.default_rng(seed))
        return np.array([p.advance(1e-5) for _ in range(3000)])

    a, b, c = walk(3), walk(3), walk(4)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    assert np.abs(a).max() <= 0.002
    steps = np.linalg.norm(np.diff(a, axis=0), axis=1)
    assert steps.max() <= 1e-5 + 1e-12  # walked by arc length


def test_the_random_search_is_reproducible_from_its_seed(tht_sim: Sim) -> None:
    """Two controllers with one seed command the same motion from the same readings; another
    seed moves elsewhere."""

    def commands(seed: int) -> np.ndarray:
        ctrl = make_baseline(tht_sim, "random", position_tol_mm=2.0, seed=seed)
        T = tht_sim.info.T_world_h.copy()  # the lead tips on the nominal top face
        T[:3, 3] += T[:3, 2] * tht_sim.peg_set.peg_length_m
        out = []
        for k in range(400):
            obs = Observation(
                t_s=k * 0.002,
                wrench_pbar=np.array([0.0, 0.0, 2.0, 0.0, 0.0, 0.0]),  # pressed on the board
                T_world_flange=np.eye(4),
                T_world_pbar=T,
                q=np.zeros(6),
                qd=np.zeros(6),
            )
            if k == 0:
                ctrl.reset(obs)
            out.append(ctrl.step(obs).delta_pbar[:2])
        assert ctrl.status is BaselineStatus.SEARCH
        return np.array(out)

    a, b, c = commands(7), commands(7), commands(8)
    np.testing.assert_array_equal(a, b)
    assert np.abs(a).sum() > 0.0
    assert not np.allclose(a, c)


# -- closed loop on THT4 ---------------------------------------------------------------------


def test_straight_down_inserts_an_aligned_tht_part(tht_sim: Sim) -> None:
    row = run_baseline_episode("THT4", "straight_down", "none", 0, sim=tht_sim)
    assert row["success"] and row["outcome"] == "success", row["failure_reason"]
    # 2 mm gap + 3.5 mm leads at 5 mm/s (the rest's lag included)
    assert 1.0 < row["assembly_time_s"] < 2.0
    assert row["max_force_filtered_n"] < 1.0  # through the holes without touching


def test_the_contact_limit_stops_straight_down_5_mm_beside_the_holes(tht_sim: Sim) -> None:
    ctrl = make_baseline(tht_sim, "straight_down", position_tol_mm=0.0)
    row = run_baseline(tht_sim, ctrl, _start(tht_sim, (0.005, 0.0)), 0)
    assert not row["success"] and row["status"] == "contact_limit"
    assert row["outcome"] == "aborted" and "contact limit" in row["failure_reason"]
    assert 2.0 < row["max_force_filtered_n"] < 5.0
    assert row["time_s"] < 1.0  # at the board, not after
    gt = tht_sim.ground_truth()
    assert gt.peg_depth_m.max() < 1e-4  # on the board's top face, no lead in a hole


def test_the_spiral_finds_a_hole_1_mm_off_within_its_budget(tht_sim: Sim) -> None:
    ctrl = make_baseline(tht_sim, "spiral", position_tol_mm=2.0)
    row = run_baseline(tht_sim, ctrl, _start(tht_sim, (0.0009, -0.0006)), 0)
    assert row["success"], row["failure_reason"]
    assert row["status"] == "inserting"  # it dropped, then pressed the leads through
    assert 0.5 < row["search_time_s"] < 10.0
    assert row["time_s"] < ctrl.config.budget_s
    # the same part straight down fails there: the search is what found the holes
    sd = make_baseline(tht_sim, "straight_down", position_tol_mm=2.0)
    assert not run_baseline(tht_sim, sd, _start(tht_sim, (0.0009, -0.0006)), 0)["success"]


def test_a_baseline_sees_only_the_belief(tht_sim: Sim) -> None:
    """The truth is drawn around the nominal hole pose by seed 004's hole-pose spread; the
    controller is built from CAD alone: two seeds, two truths, the same controller."""
    a = run_baseline_episode("THT4", "straight_down", "pos5", 1, sim=tht_sim)
    b = run_baseline_episode("THT4", "straight_down", "pos5", 2, sim=tht_sim)
    assert (a["offset_x_mm"], a["offset_y_mm"]) != (b["offset_x_mm"], b["offset_y_mm"])
    assert max(abs(a["offset_x_mm"]), abs(a["offset_y_mm"])) <= 5.0
    assert a["yaw_deg"] == 0.0
    assert {**a["config"], "seed": 0} == {**b["config"], "seed": 0}  # the seed: random's only
    assert not a["success"] and a["failure_reason"]  # recorded, never silent
    # the random search's waypoints and the truth come from one seed, not from one stream (the
    # first waypoint was once the drawn hole offset, and random search found ±5 mm in 1 s)
    r = make_baseline(tht_sim, "random", position_tol_mm=5.0, seed=1)
    r.reset(tht_sim.reset(1, _start(tht_sim)))
    assert isinstance(r._path, RandomPath)
    first = r._path._goal  # the first waypoint
    assert np.linalg.norm(first * 1e3 - [a["offset_x_mm"], a["offset_y_mm"]]) > 0.5
    c1 = make_baseline(tht_sim, "spiral", position_tol_mm=5.0)
    assert isinstance(c1, BaselineController)
    np.testing.assert_array_equal(c1.prior.T_world_h, tht_sim.info.T_world_h)


# -- validate-sim on THT4 --------------------------------------------------------------------


def test_validate_sim_passes_on_tht4_with_a_thin_boards_tilt_checks() -> None:
    tht = load_set("THT4")
    checks = tilt_checks(tht)
    assert [(c.deg, c.passes) for c in checks] == [(3.0, True), (32.0, False)]
    rep = validate(tht, drive="wrist")
    assert rep.passed, rep.table()
    f = rep.figures
    assert f["tilt3_depth_mm"] > 1.6  # through the board
    assert f["tilt32_depth_mm"] < 1.6  # wedged in it
    assert f["max_penetration_um"] <= f["clearance_um"] / 3
    assert abs(f["apparent_mu"] - 0.3) <= 0.015
    assert tilt_checks(load_set("Q1")) == [
        replace(checks[1], deg=3.0, limit_m=0.005),
        replace(checks[1], deg=10.0, limit_m=0.005),
    ]


def test_the_search_budget_follows_the_tolerance() -> None:
    from multipih.experiment.baselines import (
        SEARCH_MAX_S,
        SEARCH_MIN_S,
        default_budget_s,
        search_budget_s,
    )

    tht = load_set("THT4")
    b = [search_budget_s(tht, BaselineConfig(search_half_range_m=a)) for a in (1e-3, 2e-3, 5e-3)]
    assert b[0] == SEARCH_MIN_S and b[0] < b[1] < b[2] <= SEARCH_MAX_S
    # ±2 mm: 1.2 × the spiral's time over the square (radius 2√2 mm, pitch 0.18 mm, 5 mm/s)
    assert b[1] == pytest.approx(1.2 * math.pi * 8.0 / 0.18 / 5.0)
    # from the belief only: the nominal clearance sets the pitch, the tolerance the range
    q1 = load_set("Q1")
    assert search_budget_s(q1, BaselineConfig(search_half_range_m=5e-3)) == SEARCH_MAX_S
    cfg = BaselineConfig(method="spiral", search_half_range_m=5e-3)
    assert default_budget_s(q1, cfg) < 120.0  # inside the simulator's backstop
