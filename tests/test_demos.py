"""Tests for the scripted demonstrations and their file format."""

from __future__ import annotations

import dataclasses
import math
import zipfile
from pathlib import Path

import numpy as np
import pytest

from multipih.exceptions import ConfigError, DataFormatError
from multipih.experiment.demonstrations import (
    COLUMNS,
    DemoSet,
    TeacherConfig,
    concat_demos,
    fit_mask,
    load_demos,
    record_demos,
    save_demos,
    stage3_start,
)
from multipih.geometry import load_set

DEMOS = Path(__file__).resolve().parents[1] / "demos"


def _synthetic(n_demos: int = 3, steps: int = 20) -> DemoSet:
    rng = np.random.default_rng(0)
    n = n_demos * steps
    w = rng.normal(size=(n, 6))
    om = rng.normal(size=n) * 0.01
    return DemoSet(
        set_name="Q1",
        drive="wrist",
        chamfer_mm=0.5,
        n_segments=16,
        pivot_pbar_m=(-0.02, 0.0, -0.04),
        xi=np.column_stack([w[:, 0], w[:, 2], w[:, 4], om]),
        t_s=np.tile(np.arange(steps) * 0.01, n_demos),
        demo=np.repeat(np.arange(n_demos), steps),
        wrench_pbar=w,
        theta_true_rad=rng.normal(size=n),
        depth_min_m=np.zeros(n),
        pattern=np.array(["large_pos", "large_neg", "small"][:n_demos]),
        theta0_rad=np.array([0.1, -0.1, 0.0][:n_demos]),
        offset_x_m=np.zeros(n_demos),
        seed=np.arange(n_demos),
        success=np.ones(n_demos, dtype=bool),
        duration_s=np.full(n_demos, 1.0),
        omega_exec=om.copy(),
        driver=np.full(n_demos, "teacher"),
        outcome=np.full(n_demos, "success"),
    )


def test_round_trip_keeps_every_array(tmp_path):
    d = _synthetic()
    p = save_demos(d, tmp_path / "d.npz")
    e = load_demos(p)
    for f in dataclasses.fields(DemoSet):
        a, b = getattr(d, f.name), getattr(e, f.name)
        if isinstance(a, np.ndarray):
            np.testing.assert_array_equal(a, b)
        else:
            assert a == b or tuple(a) == tuple(b)
    assert e.columns == COLUMNS


def test_truncated_file_raises_data_format_error(tmp_path):
    p = save_demos(_synthetic(), tmp_path / "d.npz")
    data = p.read_bytes()
    p.write_bytes(data[: len(data) // 2])
    with pytest.raises(DataFormatError, match="truncated"):
        load_demos(p)


def test_missing_field_raises_data_format_error(tmp_path):
    p = save_demos(_synthetic(), tmp_path / "d.npz")
    with np.load(p) as z:
        arrays = {k: z[k] for k in z.files if k != "theta0_rad"}
    np.savez(tmp_path / "m.npz", **arrays)
    with pytest.raises(DataFormatError, match=r"missing key.*theta0_rad"):
        load_demos(tmp_path / "m.npz")


def test_wrong_shape_raises_data_format_error(tmp_path):
    p = save_demos(_synthetic(), tmp_path / "d.npz")
    with np.load(p) as z:
        arrays = {k: z[k] for k in z.files}
    arrays["xi"] = arrays["xi"][:, :3]
    np.savez(tmp_path / "s.npz", **arrays)
    with pytest.raises(DataFormatError, match=r"xi: expected shape \(n, 4\)"):
        load_demos(tmp_path / "s.npz")
    arrays2 = {k: z for k, z in arrays.items()}
    arrays2["xi"] = np.zeros((60, 4))
    arrays2["t_s"] = np.zeros(59)
    np.savez(tmp_path / "t.npz", **arrays2)
    with pytest.raises(DataFormatError, match="t_s: expected shape"):
        load_demos(tmp_path / "t.npz")


def test_foreign_or_absent_file_raises_data_format_error(tmp_path):
    np.savez(tmp_path / "f.npz", a=np.zeros(3))
    with pytest.raises(DataFormatError, match="not a multipih demonstrations file"):
        load_demos(tmp_path / "f.npz")
    with pytest.raises(DataFormatError, match="no such file"):
        load_demos(tmp_path / "absent.npz")
    with zipfile.ZipFile(tmp_path / "z.npz", "w") as z:
        z.writestr("junk.txt", "x")
    with pytest.raises(DataFormatError):
        load_demos(tmp_path / "z.npz")


@pytest.mark.parametrize("name", ["Q1", "Q2", "Q3"])
def test_committed_demonstrations_load_and_mostly_succeeded(name):
    d = load_demos(DEMOS / f"{name}.npz")
    assert d.set_name == name
    assert set(d.pattern.tolist()) == {"large_pos", "large_neg", "small"}
    teacher = d.driver == "teacher"
    assert teacher.sum() == 12 and (~teacher).sum() == 12  # demonstrations, then corrections
    assert d.success[teacher].sum() >= 10  # the teacher fails now and then on the ur5e
    # the corrections were driven by the skill: its executed rate is not the teacher's label
    corr = ~teacher[d.demo]
    assert np.mean(np.abs(d.omega_exec[corr] - d.xi[corr, 3])) > 1e-4
    np.testing.assert_array_equal(d.omega_exec[~corr], d.xi[~corr, 3])
    # once in contact (ω_y ≠ 0) the teacher turns against the tilt while it is large
    big = (np.abs(d.theta_true_rad) > math.radians(2)) & (d.xi[:, 3] != 0.0)
    assert np.mean(np.sign(d.xi[big, 3]) == -np.sign(d.theta_true_rad[big])) > 0.95


def test_start_state_puts_the_lowest_point_just_above_the_plate():
    ps = load_set("Q1")
    for tilt in (-0.15, 0.0, 0.1):
        dev = stage3_start(ps, tilt, 2e-4, gap_m=5e-4)
        assert dev.grasp_tilt_rad == tilt
        assert dev.start_h_m is not None and dev.start_h_m[2] > 0


def test_recorded_demonstration_is_seeded_and_inserts():
    ps = dataclasses.replace(load_set("Q2"), chamfer_mm=0.5)
    tc = TeacherConfig(n_per_pattern=1, large_deg=(3.0, 3.5), time_limit_s=12.0, record_every=10)
    a = record_demos(ps, tc, seed=4)
    assert a.n_demos == 3 and a.success.all()
    assert a.xi.shape[1] == 4
    np.testing.assert_array_equal(a.xi[:, 0], a.wrench_pbar[:, 0])
    np.testing.assert_array_equal(a.xi[:, 2], a.wrench_pbar[:, 4])
    assert a.theta0_rad[0] > 0 > a.theta0_rad[1]


def test_demonstrations_in_worker_processes_are_the_same_set():
    ps = dataclasses.replace(load_set("Q2"), chamfer_mm=0.5)
    tc = TeacherConfig(n_per_pattern=1, large_deg=(3.0, 3.5), time_limit_s=3.0, record_every=10)
    one = record_demos(ps, tc, seed=4)
    two = record_demos(ps, tc, seed=4, processes=2)
    for f in dataclasses.fields(one):
        a, b = getattr(one, f.name), getattr(two, f.name)
        if isinstance(a, np.ndarray):
            np.testing.assert_array_equal(a, b, err_msg=f.name)
        else:
            assert a == b, f.name
    with pytest.raises(ConfigError, match="processes"):
        record_demos(ps, tc, seed=4, processes=0)


def test_version_1_file_loads_as_the_teachers(tmp_path):
    p = save_demos(_synthetic(), tmp_path / "d.npz")
    with np.load(p) as z:
        arrays = {k: z[k] for k in z.files if k not in ("omega_exec", "driver", "outcome")}
    arrays["version"] = np.array(1)
    np.savez(tmp_path / "v1.npz", **arrays)
    d = load_demos(tmp_path / "v1.npz")
    assert (d.driver == "teacher").all()
    np.testing.assert_array_equal(d.omega_exec, d.xi[:, 3])
    arrays["version"] = np.array(3)
    np.savez(tmp_path / "v3.npz", **arrays)
    with pytest.raises(DataFormatError, match="unsupported demonstrations version 3"):
        load_demos(tmp_path / "v3.npz")


def test_unknown_driver_raises_data_format_error(tmp_path):
    p = save_demos(_synthetic(), tmp_path / "d.npz")
    with np.load(p) as z:
        arrays = {k: z[k] for k in z.files}
    arrays["driver"] = np.array(["teacher", "robot", "teacher"])
    np.savez(tmp_path / "b.npz", **arrays)
    with pytest.raises(DataFormatError, match=r"driver: expected entries in .*'robot'"):
        load_demos(tmp_path / "b.npz")


def test_concat_shifts_indices_and_fit_mask_keeps_stalled_corrections():
    a = _synthetic(3)
    b = dataclasses.replace(
        _synthetic(2),
        driver=np.array(["learner", "learner"]),
        outcome=np.array(["timeout", "force_limit"]),
        success=np.array([False, False]),
    )
    a = dataclasses.replace(a, success=np.array([True, False, True]))
    c = concat_demos(a, b)
    assert c.n_demos == 5 and c.xi.shape[0] == a.xi.shape[0] + b.xi.shape[0]
    np.testing.assert_array_equal(np.unique(c.demo), np.arange(5))
    keep = fit_mask(c)
    # teacher: the failed one is dropped; corrections: the one stopped for force is dropped
    np.testing.assert_array_equal(
        [bool(keep[c.demo == j].all()) for j in range(5)], [True, False, True, True, False]
    )
    other = dataclasses.replace(_synthetic(1), chamfer_mm=0.0)
    with pytest.raises(ConfigError, match="one scene"):
        concat_demos(a, other)


def test_correction_is_driven_by_the_skill_and_labelled_by_the_teacher():
    ps = dataclasses.replace(load_set("Q2"), chamfer_mm=0.5)
    tc = TeacherConfig(n_per_pattern=1, large_deg=(3.0, 3.5), time_limit_s=4.0, record_every=10)

    class Still:  # a "skill" that never turns, with S empty: the GMR branch runs every step
        def predict(self, x):
            return np.zeros(1), np.ones(1)

    d = record_demos(ps, tc, seed=4, learner=(Still(), []))
    assert (d.driver == "learner").all()
    assert np.all(d.omega_exec == 0.0)
    # the teacher's labels still turn against the tilt once in contact
    big = d.xi[:, 3] != 0.0
    assert big.any()
    assert np.mean(np.sign(d.xi[big, 3]) == -np.sign(d.theta_true_rad[big])) > 0.9
