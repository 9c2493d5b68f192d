"""The simulator core: observations, commands, outcomes, ground truth, culling."""

from __future__ import annotations

import dataclasses
import math
import pickle

import mujoco
import numpy as np
import pytest

from multipih.exceptions import CommandError, MultipihError
from multipih.geometry.transforms import make_T
from multipih.model import SceneConfig
from multipih.sim import (
    GroundTruth,
    InitialDeviation,
    Observation,
    OutcomeKind,
    PoseIncrement,
    PoseTarget,
    SensorConfig,
    Sim,
    SimConfig,
)
from tests.conftest import small_set

DOWN = np.array([0.0, 0.0, -1e-5, 0.0, 0.0, 0.0])  # 5 mm/s at 2 ms


def _press_down(sim: Sim, obs: Observation, f_n: float, steps: int) -> Observation:
    """A plain force loop: move down until the reading's f_z is f_n (no lateral compliance)."""
    for _ in range(steps):
        dz = float(np.clip(-1e-6 * (f_n - obs.wrench_pbar[2]), -5e-6, 5e-6))
        obs = sim.step(np.array([0.0, 0.0, dz, 0.0, 0.0, 0.0]))
        if sim.done:
            break
    return obs


def test_observation_holds_only_what_a_cell_measures(tiny_wrist_sim: Sim) -> None:
    obs = tiny_wrist_sim.reset(0)
    names = {f.name for f in dataclasses.fields(Observation)}
    assert names == {"t_s", "wrench_pbar", "T_world_flange", "T_world_pbar", "q", "qd"}
    # nothing in it refers to the simulator or its truth, even after pickling
    seen = [getattr(obs, n) for n in names]
    for v in seen:
        assert isinstance(v, (float, np.ndarray))
        assert not isinstance(v, (mujoco.MjData, mujoco.MjModel, GroundTruth))
    clone = pickle.loads(pickle.dumps(obs))
    np.testing.assert_array_equal(clone.wrench_pbar, obs.wrench_pbar)
    # arrays are copies: stepping the simulator does not change an old observation
    q_before = obs.q.copy()
    tiny_wrist_sim.step(np.array([1e-4, 0, 0, 0, 0, 0]))
    np.testing.assert_array_equal(obs.q, q_before)


def test_the_grasp_angle_is_not_observable(tiny_set) -> None:
    """Two scenes that differ only in the true grasp angle give identical observations in air."""
    obs = []
    for th in (0.0, math.radians(20)):
        sim = Sim(
            tiny_set, SceneConfig(drive="wrist", n_segments=16), SimConfig(), SensorConfig.ideal()
        )
        o = sim.reset(3, InitialDeviation(grasp_tilt_rad=th, start_h_m=(0.0, 0.0, 0.05)))
        for _ in range(5):
            o = sim.step(PoseIncrement.zero())
        obs.append(o)
    # only the servo's sag under the shifted payload weight differs (sub-µm, as on a real arm)
    np.testing.assert_allclose(obs[0].T_world_pbar, obs[1].T_world_pbar, atol=1e-6)
    np.testing.assert_allclose(obs[0].q, obs[1].q, atol=1e-6)
    # the tared reading is zero in free space either way (the payload identification knows it)
    np.testing.assert_allclose(obs[0].wrench_pbar, 0.0, atol=1e-6)
    np.testing.assert_allclose(obs[1].wrench_pbar, 0.0, atol=1e-6)


@pytest.mark.parametrize(
    ("command", "match"),
    [
        (np.zeros(5), r"delta_pbar: expected shape \(6,\), got \(5,\)"),
        (np.array([0, 0, np.nan, 0, 0, 0]), r"delta_pbar: expected finite values"),
        ("up", r"delta_pbar: expected 6 numbers"),
        (np.array([0.01, 0, 0, 0, 0, 0]), r"PoseIncrement: expected \|Δp\| <= 0.002 m"),
        (np.array([0, 0, 0, 0.1, 0, 0]), r"\|Δr\| <= 0.02 rad"),
    ],
)
def test_bad_commands_are_refused_clearly(tiny_wrist_sim: Sim, command, match: str) -> None:
    tiny_wrist_sim.reset(0)
    with pytest.raises(CommandError, match=match):
        tiny_wrist_sim.step(command)


def test_pose_target_must_be_near_the_current_command(tiny_wrist_sim: Sim) -> None:
    tiny_wrist_sim.reset(0)
    T = tiny_wrist_sim.T_world_pbar_cmd
    tiny_wrist_sim.step(PoseTarget(T @ make_T(None, [0.0, 0.0, 5e-4])))
    with pytest.raises(CommandError, match="plan a trajectory"):
        tiny_wrist_sim.step(PoseTarget(T @ make_T(None, [0.0, 0.0, 0.05])))
    with pytest.raises(CommandError, match=r"T_world_pbar: expected shape \(4, 4\)"):
        PoseTarget(np.eye(3))
    with pytest.raises(CommandError, match="expected a rotation"):
        PoseTarget(np.diag([1.0, 1.0, -1.0, 1.0]))


def test_aligned_pegs_insert_fully(tiny_wrist_sim: Sim, tiny_set) -> None:
    sim = tiny_wrist_sim
    sim.reset(0, InitialDeviation(start_h_m=(0.0, 0.0, tiny_set.peg_length_m + 0.001)))
    while not sim.done:
        sim.step(DOWN)
    assert sim.outcome.kind is OutcomeKind.SUCCESS
    gt = sim.ground_truth()
    assert gt.peg_depth_m.min() >= tiny_set.peg_length_m - 2e-4
    assert gt.peg_lateral_m.max() < 0.05e-3


def test_a_tilted_plate_jams_instead_of_entering(tiny_wrist_sim: Sim, tiny_set) -> None:
    sim = tiny_wrist_sim
    th = math.radians(3.0)
    l = tiny_set.peg_length_m
    obs = sim.reset(
        0, InitialDeviation(grasp_tilt_rad=th, start_h_m=(l * math.sin(th), 0.0, l + 0.0015))
    )
    obs = _press_down(sim, obs, 5.0, 1200)
    gt = sim.ground_truth()
    pair = list(sim.info.pair)
    assert not sim.done
    assert obs.wrench_pbar[2] == pytest.approx(5.0, abs=0.5)
    # geometric wedging depth (D - d cos θ) / sin θ, plus the rim's drop r sin θ: ~1.3 mm
    assert gt.peg_depth_m[pair].max() < 3e-3
    assert gt.max_penetration_m < 10e-6


def test_reading_sign_pressing_down_reads_plus_fz(tiny_wrist_sim: Sim, tiny_set) -> None:
    sim = tiny_wrist_sim
    obs = sim.reset(0, InitialDeviation(start_h_m=(0.002, 0.0, tiny_set.peg_length_m + 0.0005)))
    obs = _press_down(sim, obs, 4.0, 600)  # tips 2 mm off the holes: they land on the plate
    gt = sim.ground_truth(with_contacts=True)
    assert obs.wrench_pbar[2] == pytest.approx(4.0, abs=0.2)
    # the sum of the contact forces on the plate agrees with the reading
    np.testing.assert_allclose(gt.wrench_true_pbar[:3], obs.wrench_pbar[:3], atol=0.05)


def test_force_over_the_limit_ends_the_episode(tiny_set) -> None:
    sim = Sim(
        tiny_set,
        SceneConfig(drive="wrist", n_segments=16),
        SimConfig(force_limit_n=10.0),
        SensorConfig.ideal(),
    )
    sim.reset(0, InitialDeviation(start_h_m=(0.003, 0.0, tiny_set.peg_length_m + 0.0005)))
    n = 0
    while not sim.done and n < 500:
        sim.step(DOWN)
        n += 1
    assert sim.outcome.kind is OutcomeKind.FORCE_LIMIT
    assert "> 10.0 N" in sim.outcome.message
    with pytest.raises(MultipihError, match="the episode has ended"):
        sim.step(DOWN)


def test_sensor_dropout_is_a_recorded_fault_not_a_crash(tiny_set) -> None:
    sim = Sim(
        tiny_set,
        SceneConfig(drive="wrist", n_segments=16),
        SimConfig(),
        dataclasses.replace(SensorConfig(), dropout_prob=0.05),
    )
    sim.reset(1)
    for _ in range(500):
        obs = sim.step(PoseIncrement.zero())
        if sim.done:
            break
    assert sim.outcome.kind is OutcomeKind.SENSOR_FAULT
    assert not np.all(np.isfinite(obs.wrench_pbar))


def test_timeout(tiny_set) -> None:
    sim = Sim(
        tiny_set,
        SceneConfig(drive="wrist", n_segments=16),
        SimConfig(time_limit_s=0.02),
        SensorConfig.ideal(),
    )
    sim.reset(0)
    while not sim.done:
        sim.step(PoseIncrement.zero())
    assert sim.outcome.kind is OutcomeKind.TIMEOUT
    assert sim.outcome.t_s == pytest.approx(0.02)


def test_same_seed_same_episode_with_noise(tiny_set) -> None:
    runs = []
    for _ in range(2):
        sim = Sim(tiny_set, SceneConfig(drive="wrist", n_segments=16), SimConfig(), SensorConfig())
        obs = sim.reset(7)
        ws = []
        for _ in range(50):
            obs = sim.step(PoseIncrement.zero())
            ws.append(obs.wrench_pbar)
        runs.append(np.array(ws))
    np.testing.assert_array_equal(runs[0], runs[1])
    assert runs[0][:, 0].std() > 0.02  # the noise is on


def test_culling_ring_contacts_changes_nothing(tiny_set) -> None:
    """The separating-axis culling is exact: bit-identical trajectories with and without it."""
    th = math.radians(4.0)
    l = tiny_set.peg_length_m
    dev = InitialDeviation(grasp_tilt_rad=th, start_h_m=(l * math.sin(th) + 1e-4, 0.0, l + 0.001))
    out = []
    for cull in (False, True):
        sim = Sim(
            tiny_set,
            SceneConfig(drive="wrist", n_segments=16),
            SimConfig(cull_ring_contacts=cull, force_limit_n=200),
            SensorConfig.ideal(),
        )
        obs = sim.reset(0, dev)
        ws = []
        for k in range(700):
            lateral = 2e-6 * math.sin(k / 40.0)
            dz = float(np.clip(-2e-7 * (6.0 - obs.wrench_pbar[2]), -1e-5, 1e-5))
            obs = sim.step(np.array([lateral, 0.0, dz, 0.0, 2e-5 * math.cos(k / 60.0), 0.0]))
            ws.append(np.concatenate([obs.wrench_pbar, sim.data.qpos]))
        out.append(np.array(ws))
    np.testing.assert_array_equal(out[0], out[1])
    assert np.abs(out[0][:, 2]).max() > 1.0  # there was contact


def test_wrist_drive_kinematics_match_mujoco(tiny_wrist_sim: Sim) -> None:
    from multipih.experiment.validate import kinematics_error

    err, _ = kinematics_error(tiny_wrist_sim)
    assert err < 1e-12


def test_ur5e_drive_inserts_and_matches_pinocchio(tiny_ur5e_sim: Sim, tiny_set) -> None:
    from multipih.experiment.validate import kinematics_error

    sim = tiny_ur5e_sim
    err, jerr = kinematics_error(sim)
    assert err < 1e-9 and jerr < 1e-9
    sim.reset(0, InitialDeviation(start_h_m=(0.0, 0.0, tiny_set.peg_length_m + 0.001)))
    while not sim.done:
        sim.step(DOWN)
    assert sim.outcome.kind is OutcomeKind.SUCCESS


def test_ur5e_unreachable_start_is_refused(tiny_ur5e_sim: Sim) -> None:
    with pytest.raises(MultipihError, match="start pose unreachable"):
        tiny_ur5e_sim.reset(0, InitialDeviation(start_h_m=(2.0, 0.0, 0.05)))


def test_ur5e_joint_limit_is_a_typed_outcome(tiny_ur5e_sim: Sim) -> None:
    sim = tiny_ur5e_sim
    sim.reset(0, InitialDeviation(start_h_m=(0.0, 0.0, 0.2)))
    # keep spinning about the tool axis: wrist_3 runs into its limit
    for _ in range(200000):
        sim.step(np.array([0, 0, 0, 0, 0, 0.01]))
        if sim.done:
            break
    assert sim.outcome.kind is OutcomeKind.JOINT_LIMIT
    assert "wrist_3" in sim.outcome.message


def test_bad_deviation_is_refused() -> None:
    from multipih.exceptions import ConfigError

    with pytest.raises(ConfigError, match="grasp_tilt_rad: expected a finite number"):
        InitialDeviation(grasp_tilt_rad=float("nan"))
    with pytest.raises(ConfigError, match=r"hole_offset_h_m: expected shape \(3,\)"):
        InitialDeviation(hole_offset_h_m=(0.0, 0.0))
    with pytest.raises(ConfigError, match=r"grasp_rot_x_rad: expected \|value\| <= 80°"):
        InitialDeviation(grasp_rot_x_rad=2.0)
    _ = small_set  # imported for other tests


def test_a_tip_through_the_top_face_outside_the_holes_ends_the_episode(tiny_wrist_sim) -> None:
    """The scene models the top face only around the holes (ring boxes): a tip pushed down
    outside them would sink through a plate that is solid in reality — a typed stop, not a
    silent wrong episode."""
    from multipih.sim import InitialDeviation, OutcomeKind, PoseIncrement

    sim = tiny_wrist_sim
    l = sim.peg_set.peg_length_m
    obs = sim.reset(0, InitialDeviation(start_h_m=(0.045, 0.0, l + 0.001)))
    down = PoseIncrement(np.array([0.0, 0.0, -4e-6, 0.0, 0.0, 0.0]))  # 2 mm/s
    while not sim.done and obs.t_s < 3.0:
        obs = sim.step(down)
    assert sim.outcome.kind is OutcomeKind.UNSTABLE, sim.outcome
    assert "below the top face outside every hole" in sim.outcome.message
    assert obs.t_s < 1.5  # 1 mm of gap + 1 mm below the face at 2 mm/s, plus the stop
