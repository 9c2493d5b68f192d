"""The belief and the truth apart: the start and the first commands depend on the belief only."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from multipih.exceptions import ConfigError
from multipih.geometry import load_set
from multipih.model import SceneConfig
from multipih.scenario import (
    SEED004_SCENARIOS,
    CellBelief,
    TruthSpread,
    draw_scenario,
    nominal_tilt_deg,
    seed004_spread,
    start_position_h_m,
)
from multipih.sim import SensorConfig, Sim, SimConfig


def test_the_nominal_tilt_is_the_middle_of_the_supported_range() -> None:
    assert nominal_tilt_deg(load_set("Q1")) == 40.0
    assert nominal_tilt_deg(load_set("Q2")) == 37.0
    assert nominal_tilt_deg(load_set("Q3")) == 40.0


def test_truths_are_drawn_around_the_belief_within_the_spread() -> None:
    peg_set = load_set("Q3")
    spread = TruthSpread(tilt_deg=10.0, offset_mm=2.0, yaw_deg=3.0)
    rng = np.random.default_rng(0)
    th = []
    for _ in range(300):
        scn = draw_scenario(peg_set, rng, spread)
        t = scn.truth
        th.append(scn.theta_true_deg)
        assert abs(t.hole_offset_h_m[0]) <= 2e-3 and abs(t.hole_offset_h_m[1]) <= 2e-3
        assert abs(math.degrees(t.hole_rot_h_rad[2])) <= 3.0
        assert abs(math.degrees(t.grasp_rot_x_rad)) <= 2.0
    th_arr = np.array(th)
    assert th_arr.min() >= 30.0 and th_arr.max() <= 50.0
    # the spread is used, not a narrow part of it
    assert th_arr.min() < 31.0 and th_arr.max() > 49.0


def test_the_start_is_a_function_of_the_belief_alone() -> None:
    peg_set = load_set("Q1")
    a = draw_scenario(peg_set, np.random.default_rng(1))
    b = draw_scenario(peg_set, np.random.default_rng(2))
    assert a.truth.grasp_tilt_rad != b.truth.grasp_tilt_rad
    assert a.truth.start_h_m == b.truth.start_h_m
    assert a.truth.start_h_m == start_position_h_m(peg_set, a.belief)
    # a different belief moves the start
    other = replace(a.belief, grasp_tilt_deg=30.0)
    assert start_position_h_m(peg_set, other) != a.truth.start_h_m


def test_the_start_clears_the_top_face_for_every_grasp_in_the_tolerance() -> None:
    from multipih.geometry.transforms import rotx, roty, rotz
    from multipih.scenario import _lowest_rim_z_m

    peg_set = load_set("Q1")
    belief = CellBelief.for_set(peg_set)
    z0 = start_position_h_m(peg_set, belief)[2]
    for th in (30.0, 40.0, 50.0):
        for e in (-2.0, 2.0):
            R = roty(math.radians(th)) @ rotx(math.radians(e)) @ rotz(math.radians(-e))
            assert z0 + _lowest_rim_z_m(peg_set, R) >= belief.start_gap_mm * 1e-3 - 1e-9


def test_the_start_aims_inward_by_the_most_the_tolerances_put_the_tips_outward() -> None:
    peg_set = load_set("Q3")
    narrow = CellBelief(
        grasp_tilt_deg=40.0,
        tilt_tol_deg=0.0,
        position_tol_mm=0.0,
        yaw_tol_deg=0.0,
        out_of_plane_tol_deg=0.0,
    )
    wide = replace(narrow, tilt_tol_deg=10.0)
    l = peg_set.peg_length_m
    assert narrow.inward_aim_m(peg_set) == pytest.approx(0.0)
    expected = l * (math.sin(math.radians(40.0)) - math.sin(math.radians(30.0)))
    assert wide.inward_aim_m(peg_set) == pytest.approx(expected)
    dx = start_position_h_m(peg_set, narrow)[0] - start_position_h_m(peg_set, wide)[0]
    assert dx == pytest.approx(expected)


def test_seed004_scenarios_are_the_papers_seven() -> None:
    assert list(SEED004_SCENARIOS) == [
        "none",
        "pos2",
        "pos5",
        "rot3",
        "rot7",
        "pos2rot3",
        "pos5rot7",
    ]
    s = seed004_spread("pos5rot7", tilt_deg=10.0)
    assert (s.offset_mm, s.yaw_deg, s.tilt_deg) == (5.0, 7.0, 10.0)
    with pytest.raises(ConfigError, match="scenario"):
        seed004_spread("pos9")
    with pytest.raises(ConfigError, match="tilt_tol_deg"):
        CellBelief(grasp_tilt_deg=10.0, tilt_tol_deg=10.0)


def test_two_truths_one_belief_give_identical_commands_until_first_contact() -> None:
    """The acceptance test of honest priors: the commanded pose at the start is the same whatever
    the truth is, and so is every command the strategy sends before the first contact (to the
    encoders' reading of the differently loaded arm)."""
    from multipih.experiment.pipeline import make_strategy

    peg_set = load_set("Q1")
    sim = Sim(peg_set, SceneConfig(drive="wrist"), SimConfig(time_limit_s=30.0), SensorConfig())
    belief = CellBelief.for_set(peg_set)
    scn_a = draw_scenario(peg_set, np.random.default_rng(11), belief=belief)
    # a truth far from the first one: the other end of the tilt range, the hole moved
    truth_b = replace(
        scn_a.truth,
        grasp_tilt_rad=math.radians(belief.grasp_tilt_deg + 9.0),
        hole_offset_h_m=(-1.5e-3, 1.8e-3, 0.0),
        hole_rot_h_rad=(0.0, 0.0, math.radians(2.5)),
    )
    runs = []
    for truth in (scn_a.truth, truth_b):
        st = make_strategy(sim, seed=3, belief=belief)
        obs = sim.reset(3, truth)
        st.reset(obs)
        T0 = sim.T_world_pbar_cmd
        cmds = []
        while not sim.done and st.substate == "approach" and len(cmds) < 20000:
            cmd = st.step(obs)
            cmds.append(np.array(cmd.delta_pbar))
            obs = sim.step(cmd)
        runs.append((T0, cmds))
    (T_a, c_a), (T_b, c_b) = runs
    np.testing.assert_array_equal(T_a, T_b)
    # the last command of the run that touched first already answers its contact
    n = min(len(c_a), len(c_b)) - 1
    assert n > 100  # a real approach, not an immediate contact
    # the approach follows the nominal hole axis in the *measured* flange frame: a payload tilted
    # another way loads the arm's joints differently, so the encoders differ by ~1e-11 m — a
    # measurement, not the truth. Anything the truth fed in would show at the mm / mrad level.
    np.testing.assert_allclose(np.array(c_a[:n]), np.array(c_b[:n]), rtol=0, atol=1e-9)
