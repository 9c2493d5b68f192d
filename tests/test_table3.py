"""Tests for the Table III experiment: paired specs, the summary, resuming an interrupted run."""

from __future__ import annotations

import argparse
import json
import math

import numpy as np
import pytest

from multipih.experiment import table3
from multipih.experiment.runner import RESULTS, load_results, run_trials
from multipih.learning import GaussianMixtureModel

_CALLS: list[str] = []
_INTERRUPT_AFTER = [0]


def _args(**kw) -> argparse.Namespace:
    base = dict(
        seed=11,
        tilt_max_deg=10.0,
        offset_max_mm=0.5,
        drive="wrist",
        time_limit=0.3,
        chamfer_mm=0.5,
        segments=16,
    )
    base.update(kw)
    return argparse.Namespace(**base)


def _model(tmp_path) -> str:
    rng = np.random.default_rng(0)
    means = np.array([[0.0, 5.0, 0.05, 0.0], [2.0, 4.0, 0.1, -0.02], [-2.0, 4.0, 0.0, 0.02]])
    covs = np.array([np.diag([0.5, 0.5, 0.01, 1e-4]) for _ in range(3)])
    del rng
    path = tmp_path / "gmm.npz"
    GaussianMixtureModel(np.array([0.4, 0.3, 0.3]), means, covs).save(path)
    return str(path)


def counted_trial(spec):
    """A table3 trial that records its id, and raises KeyboardInterrupt after N calls."""
    if _INTERRUPT_AFTER[0] and len(_CALLS) >= _INTERRUPT_AFTER[0]:
        raise KeyboardInterrupt
    _CALLS.append(spec["id"])
    return table3.trial(spec)


def test_specs_are_paired_across_methods(tmp_path):
    specs = table3.trial_specs("Q1", ["A", "E"], 5, "m.npz", [0], _args())
    assert len(specs) == 10 and len({s["id"] for s in specs}) == 10
    by = {(s["method"], s["trial"]): s for s in specs}
    for i in range(5):
        a, e = by[("A", i)], by[("E", i)]
        for k in ("tilt_rad", "offset_x_m", "sim_seed", "ctrl_seed"):
            assert a[k] == e[k]
    tilts = np.array([by[("A", i)]["tilt_rad"] for i in range(5)])
    assert np.all(np.abs(tilts) <= math.radians(10.0))
    again = table3.trial_specs("Q1", ["A", "E"], 5, "m.npz", [0], _args())
    assert again == specs


def test_summary_counts_successes_and_times():
    res = [
        {"set": "Q1", "method": "E", "success": True, "t_s": 10.0, "outcome": "success"},
        {"set": "Q1", "method": "E", "success": True, "t_s": 14.0, "outcome": "success"},
        {"set": "Q1", "method": "E", "success": False, "t_s": 45.0, "outcome": "timeout"},
        {"id": "x", "error": "boom"},
    ]
    (row,) = table3.summarise(res)
    assert row["successes"] == 2 and row["trials"] == 3
    assert row["atc_s"] == pytest.approx(12.0)
    assert row["sdtc_s"] == pytest.approx(np.std([10.0, 14.0], ddof=1))
    assert row["mtc_s"] == 10.0
    assert row["paper_atc_s"] == 19.52 and row["paper_successes"] == 40


def test_interrupted_run_resumes_without_losing_or_repeating_a_trial(tmp_path):
    model = _model(tmp_path)
    specs = table3.trial_specs("Q2", ["A", "E"], 3, model, [0], _args())
    out = tmp_path / "run"
    _CALLS.clear()
    _INTERRUPT_AFTER[0] = 4
    with pytest.raises(KeyboardInterrupt):
        run_trials(counted_trial, specs, out, processes=1)
    first = list(_CALLS)
    assert len(first) == 4
    done = load_results(out)
    assert sorted(done) == sorted(first)
    kept = {k: v["wall_s"] for k, v in done.items()}
    _INTERRUPT_AFTER[0] = 0
    _CALLS.clear()
    results = run_trials(counted_trial, specs, out, processes=1)
    assert sorted(_CALLS) == sorted(s["id"] for s in specs if s["id"] not in first)
    lines = (out / RESULTS).read_text().splitlines()
    ids = [json.loads(x)["id"] for x in lines]
    assert sorted(ids) == sorted(s["id"] for s in specs)  # none lost, none repeated
    assert all(load_results(out)[k]["wall_s"] == v for k, v in kept.items())
    assert [r["id"] for r in results] == [s["id"] for s in specs]
    assert all("outcome" in r for r in results)


def test_tables_have_the_required_columns(tmp_path):
    rows = table3.summarise(
        [{"set": "Q2", "method": "A", "success": True, "t_s": 5.0, "outcome": "success"}]
    )
    meta = dict(
        drive="wrist", tilt_max_deg=10.0, offset_max_mm=0.5, time_limit_s=45.0, chamfer_mm=0.5
    )
    table3._write_tables(tmp_path, rows, meta)
    head = (tmp_path / "table3.csv").read_text().splitlines()[0].split(",")
    for col in ("set", "method", "successes", "trials", "atc_s", "sdtc_s", "mtc_s", "paper_atc_s"):
        assert col in head
    md = (tmp_path / "table3.md").read_text()
    assert "1/1 / 22/40" in md and "20.24" in md


def test_a_tip_that_dips_into_its_chamfer_is_not_taken_for_fallen_in():
    # Table III's trial 0 on Q1 (seed 2026: 9.64° residual tilt, the start clearing 10°): the
    # low tip dipped ~1.5 mm into its chamfered hole before it touched, past the old contact
    # window (gap + spread + 1 mm = 10.5 mm); the controller took the pegs for fallen in, drove
    # on at the slide speed and saturated the sensor 10.54 s in, in every method. With the
    # tip's dip in the window it inserts (the whole trial: ~28 s simulated).
    from multipih.experiment.demonstrations import contact_window_m
    from multipih.experiment.skills import SKILLS
    from multipih.geometry.derived import tip_entry_dip_m

    args = _args(seed=2026, drive="ur5e", time_limit=30.0)
    skill = json.loads((SKILLS / "Q1.json").read_text())
    spec = table3.trial_specs("Q1", ["A"], 1, str(SKILLS / "Q1.npz"), skill["S"], args)[0]
    assert math.degrees(spec["tilt_rad"]) == pytest.approx(9.64, abs=0.01)
    ps = table3.peg_set_for("Q1", 0.5)
    dip = tip_entry_dip_m(ps, spec["clear_tilt_rad"])
    assert contact_window_m(ps, spec["clear_tilt_rad"]) == pytest.approx(0.0105 + dip, abs=1e-4)
    row = table3.trial(spec)
    assert row["outcome"] == "success", row


def test_jam_detection_is_a_setting_and_a_count_only_when_asked(tmp_path):
    model = _model(tmp_path)
    plain = table3.trial_specs("Q2", ["A"], 1, model, [0], _args())[0]
    jam = table3.trial_specs("Q2", ["A"], 1, model, [0], _args(jam=True))[0]
    assert "jam" not in plain and jam == {**plain, "jam": True}
    assert "jam_backoffs" not in table3.trial(plain)
    assert table3.trial(jam)["jam_backoffs"] == 0  # 0.3 s: no window of a jam yet
    ap = argparse.ArgumentParser()
    table3.add_arguments(ap)
    assert ap.parse_args(["--out", "x", "--jam"]).jam is True
    assert ap.parse_args(["--out", "x"]).jam is False
    rows = table3.summarise(
        [
            {"set": "Q2", "method": "C", "success": True, "t_s": 5.0, "outcome": "success"},
            {"set": "Q2", "method": "C", "success": False, "t_s": 30.0, "outcome": "timeout"},
        ]
    )
    assert "jam_backoffs" not in rows[0]
    rows = table3.summarise(
        [
            {
                "set": "Q2",
                "method": "C",
                "success": True,
                "t_s": 25.0,
                "outcome": "success",
                "jam_backoffs": 1,
            },
            {
                "set": "Q2",
                "method": "C",
                "success": False,
                "t_s": 30.0,
                "outcome": "timeout",
                "jam_backoffs": 2,
            },
            {
                "set": "Q2",
                "method": "C",
                "success": True,
                "t_s": 9.0,
                "outcome": "success",
                "jam_backoffs": 0,
            },
        ]
    )
    assert (rows[0]["jam_backoffs"], rows[0]["jam_trials"], rows[0]["jam_trials_inserted"]) == (
        3,
        2,
        1,
    )
    meta = dict(
        drive="wrist", tilt_max_deg=10.0, offset_max_mm=0.5, time_limit_s=30.0, chamfer_mm=0.5
    )
    table3._write_tables(tmp_path, rows, meta)
    assert "Jam detection (`--jam`)" in (tmp_path / "table3.md").read_text()
