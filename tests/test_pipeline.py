"""The whole strategy: the demo command, episode files, determinism."""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np
import pytest

from multipih.cli import main
from multipih.experiment.episode import Episode
from multipih.experiment.pipeline import draw_deviation, make_strategy, run_episode
from multipih.geometry import load_set
from multipih.model import SceneConfig
from multipih.sim import SensorConfig, Sim, SimConfig


def test_demo_runs_a_full_three_stage_episode(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code = main(["demo", "--seed", "0", "--out", str(tmp_path), "--json"])
    out = capsys.readouterr().out
    result = json.loads(out.strip().splitlines()[-1])
    for key in ("success", "theta_true_deg", "theta_est_deg", "total_time_s", "episode_path"):
        assert key in result
    assert result["success"] is True and code == 0, out
    assert abs(result["theta_est_deg"] - result["theta_true_deg"]) < 3.0
    ep = Episode.load(result["episode_path"])
    names = [s["name"] for s in ep.meta["stages"]]
    assert names[:3] == ["stage1", "stage2", "stage3"]
    kinds = {e["kind"] for e in ep.meta["events"]}
    assert {"stage", "constrained_state", "tare", "tilt_estimate", "compensation"} <= kinds
    # the episode ended on the strategy's own claim, which the truth confirmed
    assert "inserted" in kinds and result["declared_inserted"] is True
    assert result["outcome"] == "success" and "declared" in result["message"]
    assert result["full_depth_t_s"] <= result["total_time_s"] < result["full_depth_t_s"] + 2.0
    assert ep.meta["seed"] == 0 and ep.meta["set"]["name"] == "Q1"
    assert ep.meta["deviation"]["grasp_tilt_rad"] == pytest.approx(
        math.radians(result["theta_true_deg"])
    )
    s3 = ep["stage"] == ep.meta["stage_names"].index("stage3")
    # stage 3 holds in free space until the first contact (branch 4, no s_p), then switches
    # between impedance (0) and GMR (1) with s_p every step
    branch, s_p = ep["branch"][s3][1:], ep["s_p"][s3][1:]
    hold = branch == 4
    assert hold[0] and not hold[-1] and np.all(np.diff(hold.astype(int)) <= 0)  # once, first
    assert np.isfinite(s_p[~hold]).all() and np.isnan(s_p[hold]).all()
    assert set(np.unique(branch[~hold])) <= {0, 1}


def test_same_seed_same_episode() -> None:
    peg_set = load_set("Q1")
    runs = []
    for _ in range(2):
        sim = Sim(peg_set, SceneConfig(drive="wrist"), SimConfig(time_limit_s=12.0), SensorConfig())
        dev = draw_deviation(peg_set, np.random.default_rng(5))
        row, ep = run_episode(sim, make_strategy(sim, seed=5), seed=5, deviation=dev)
        assert ep is not None
        runs.append((row, ep))
    (r0, e0), (r1, e1) = runs
    assert r0["outcome"] == r1["outcome"] and r0["total_time_s"] == r1["total_time_s"]
    for key in ("wrench_pbar", "q", "command", "stage", "gt_depth_m"):
        np.testing.assert_array_equal(e0[key], e1[key])
    assert e0.meta["events"] == e1.meta["events"]


def test_interrupted_pipeline_resumes_without_losing_or_repeating(tmp_path: Path) -> None:
    out = tmp_path / "pipe"
    base = ["experiment", "pipeline", "--sets", "Q1", "--out", str(out), "--drive", "wrist"]
    base += ["--no-episodes", "--processes", "1"]
    main([*base, "--trials", "1"])  # "interrupted" after the first trial
    first = (out / "results.jsonl").read_text().splitlines()
    assert len(first) == 1
    main([*base, "--trials", "2"])
    lines = (out / "results.jsonl").read_text().splitlines()
    ids = [json.loads(x)["id"] for x in lines]
    assert lines[0] == first[0] and len(ids) == 2 and len(set(ids)) == 2
    summary = json.loads((out / "summary.json").read_text())
    assert summary["Q1"]["trials"] == 2


def test_a_packaged_skill_is_refused_for_a_spec_that_only_shares_its_name() -> None:
    """A user's part named "Q1" must not silently get Q1's learned GMM and μ*."""
    from types import SimpleNamespace

    from multipih.exceptions import ConfigError

    q1 = load_set("Q1")
    other = q1.replace(peg_length_mm=q1.peg_length_mm - 5.0)
    with pytest.raises(ConfigError, match=r"set 'Q1': the packaged skill .* peg_length_mm"):
        make_strategy(SimpleNamespace(peg_set=other))  # type: ignore[arg-type]
    # the chamfer is the experiment's choice (--chamfer-mm): the same part
    from multipih.experiment.pipeline import _check_skill_part

    _check_skill_part(q1.replace(chamfer_mm=0.5))


def test_jam_detection_reaches_the_strategy_only_when_asked() -> None:
    from multipih.experiment import pipeline
    from multipih.monitoring.jam import JamConfig

    sim = Sim(load_set("Q1"), SceneConfig(drive="wrist"))
    assert make_strategy(sim).config.jam is None
    st = make_strategy(sim, jam=JamConfig(window_s=0.5))
    assert st.config.jam == JamConfig(window_s=0.5) and st.monitor is None
    ap = argparse.ArgumentParser()
    pipeline.add_arguments(ap)
    assert ap.parse_args(["--out", "x", "--jam"]).jam is True
    assert ap.parse_args(["--out", "x"]).jam is False


def test_the_summary_counts_jam_back_offs_only_with_jam_detection(tmp_path: Path) -> None:
    from multipih.experiment import pipeline

    base = {
        "set": "Q2",
        "success": True,
        "outcome": "success",
        "total_time_s": 30.0,
        "theta_err_deg": 0.2,
        "declared_inserted": True,
        "full_depth_t_s": 29.7,
        "stage1_time_s": 15.0,
        "stage2_time_s": 5.0,
        "stage3_time_s": 10.0,
    }
    rows = [{**base, "id": f"r{i}"} for i in range(3)]
    plain = pipeline.summarise(rows, ["Q2"])
    assert "jam_backoffs" not in plain["Q2"]
    jam_rows = [
        {**rows[0], "jam_backoffs": 0},
        {**rows[1], "jam_backoffs": 2},
        {**rows[2], "jam_backoffs": 1, "success": False, "outcome": "timeout"},
    ]
    s = pipeline.summarise(jam_rows, ["Q2"])["Q2"]
    assert (s["jam_backoffs"], s["jam_episodes"], s["jam_episodes_inserted"]) == (3, 2, 1)
    pipeline.write_tables(tmp_path, jam_rows, pipeline.summarise(jam_rows, ["Q2"]))
    assert "| Q2 | 3 | 2 | 1 |" in (tmp_path / "pipeline.md").read_text()
