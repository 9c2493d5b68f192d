"""``experiment robustness``: seed 004's scenarios, paired truths, tables, resume, bad input."""

from __future__ import annotations

import csv
import itertools
import json
import math
import sys
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from multipih.cli import main
from multipih.control.baseline import BaselineConfig
from multipih.control.upright import UprightConfig
from multipih.exceptions import ConfigError
from multipih.experiment import baselines, robustness
from multipih.experiment.seed004_tables import paper_cell, paper_cells
from multipih.geometry import load_set
from multipih.scenario import (
    SEED004_LABELS,
    SEED004_SAC_SV_SR,
    SEED004_SCENARIOS,
    TruthSpread,
    draw_scenario,
    seed004_spread,
)

ROOT = Path(__file__).resolve().parent.parent


def test_the_scenario_table_is_seed_004s_seven() -> None:
    # Section 3.2: none; ±2 mm, ±5 mm; ±3°, ±7°; ±2 mm ±3°, ±5 mm ±7° (a [mm], b [deg])
    assert SEED004_SCENARIOS == {
        "none": (0.0, 0.0),
        "pos2": (2.0, 0.0),
        "pos5": (5.0, 0.0),
        "rot3": (0.0, 3.0),
        "rot7": (0.0, 7.0),
        "pos2rot3": (2.0, 3.0),
        "pos5rot7": (5.0, 7.0),
    }
    assert list(SEED004_LABELS) == list(SEED004_SCENARIOS)
    # seed004.py reads the one table (its labels and SAC-SV's times, as it had them)
    sys.path.insert(0, str(ROOT / "experiments"))
    try:
        import seed004
    finally:
        sys.path.remove(str(ROOT / "experiments"))
    assert seed004.LABELS is SEED004_LABELS
    assert seed004.SAC_SV_TIME == {
        "none": (1.90, 0.19),
        "pos2": (1.79, 0.22),
        "pos5": (3.45, 1.44),
        "rot3": (1.95, 0.21),
        "rot7": (2.52, 0.78),
        "pos2rot3": (2.07, 0.32),
        "pos5rot7": (4.16, 1.49),
    }


def test_the_transcribed_tables_match_the_paper_where_checked_by_hand() -> None:
    assert len(paper_cells()) == 4 * 8 * 7
    assert {k: paper_cell("1a", "SAC-SV", k).success_rate_pct for k in SEED004_SCENARIOS} == (
        SEED004_SAC_SV_SR
    )
    # Table 2, straight down: 69 % without noise in 2.44 ± 0.96 s, "—" at ±2 mm
    c = paper_cell("1a", "straight_down", "none")
    assert (c.table, c.success_rate_pct, c.time_mean_s, c.time_std_s) == ("Table 2", 69, 2.44, 0.96)
    assert paper_cell("1a", "straight_down", "pos2").time_mean_s is None
    # Table 4 (type 1b), spiral at ±5 mm: 1 % in 3.71 ± 0.0 s; Table 6 (type 3), random ±7°: 17 %
    c = paper_cell("1b", "spiral", "pos5")
    assert (c.success_rate_pct, c.time_mean_s, c.time_std_s) == (1, 3.71, 0.0)
    assert paper_cell("3", "random", "rot7").success_rate_pct == 17
    assert paper_cell("2", "SAC-EV", "pos5rot7").time_mean_s == 3.31
    with pytest.raises(ConfigError, match="component: expected one of"):
        paper_cell("4", "spiral", "none")


def test_every_method_meets_the_hole_plate_the_pipeline_draws_for_the_seed() -> None:
    q1, tht = load_set("Q1"), load_set("THT4")
    for scn in ("pos5rot7", "pos2"):
        for seed in (4000, 4007):
            spread = seed004_spread(scn, tilt_deg=10.0)
            want = draw_scenario(q1, np.random.default_rng(seed), spread).truth
            for peg_set in (q1, tht):
                got = robustness.paired_hole_pose(peg_set, scn, seed, 10.0)
                assert got.hole_offset_h_m == want.hole_offset_h_m
                assert got.hole_rot_h_rad == want.hole_rot_h_rad
                assert got.grasp_tilt_rad == 0.0
    a = robustness.paired_hole_pose(q1, "pos5rot7", 4000)
    b = robustness.paired_hole_pose(q1, "pos5rot7", 4001)
    assert a.hole_offset_h_m != b.hole_offset_h_m


def test_the_strategy_trial_is_the_seed004_pipeline_trial(monkeypatch: pytest.MonkeyPatch) -> None:
    """For a tilted set the multipih method runs ``pipeline_trial`` with seed004.py's spec."""
    from multipih.experiment import pipeline

    seen: list[dict[str, Any]] = []

    def fake(spec: dict[str, Any]) -> dict[str, Any]:
        seen.append(spec)
        return {"success": True, "total_time_s": 30.0, "failed_stage": "", "outcome": "inserted"}

    monkeypatch.setattr(pipeline, "pipeline_trial", fake)
    spec = {
        "id": "Q1-multipih-pos2-0003",
        "set": "Q1",
        "method": "multipih",
        "scenario": "pos2",
        "trial": 3,
        "seed": 4003,
        "drive": "ur5e",
        "tilt_spread_deg": 10.0,
        "search": "directed",
        "out": "x",
    }
    row = robustness.robustness_trial(spec)
    (got,) = seen
    assert got["spread"] == asdict(seed004_spread("pos2", tilt_deg=10.0))
    assert (got["seed"], got["scenario"], got["search"], got["episodes"]) == (
        4003,
        "pos2",
        "directed",
        False,
    )
    truth = draw_scenario(load_set("Q1"), np.random.default_rng(4003), TruthSpread(**got["spread"]))
    assert (
        truth.truth.hole_offset_h_m
        == robustness.paired_hole_pose(load_set("Q1"), "pos2", 4003).hole_offset_h_m
    )
    assert row["variant"] == "three_stage"
    assert row["assembly_time_s"] == 30.0
    assert robustness.variant_of(load_set("THT4")) == "upright"  # its body meets the board at 40°


def test_the_upright_strategy_searches_with_the_spiral_only() -> None:
    with pytest.raises(ConfigError, match=r"search\.method: expected 'spiral'"):
        UprightConfig(search=BaselineConfig(method="random"))
    with pytest.raises(ConfigError, match="yaw_offsets_rad"):
        UprightConfig(yaw_offsets_rad=())
    with pytest.raises(ConfigError, match="yaw_offsets_rad"):
        UprightConfig(yaw_offsets_rad=(0.0, math.nan))
    with pytest.raises(ConfigError, match="retreat_m"):
        UprightConfig(retreat_m=0.0)


def test_the_yaw_candidates_cover_the_tolerance_at_the_clearance_s_spacing() -> None:
    from multipih.control.upright import yaw_offsets_rad, yaw_step_rad

    ps = load_set("THT4")
    cfg = BaselineConfig(method="spiral")
    step = yaw_step_rad(ps, cfg)
    # the farthest lead (4.60 mm out) moves by what the pitch leaves of the 0.15 mm clearance
    c, pitch = 0.15e-3, cfg.pitch_fraction * 2 * 0.15e-3
    r_max = math.hypot(3.8e-3, 2.6e-3)
    assert math.tan(step / 2) * r_max == pytest.approx(c - pitch / 2)
    assert yaw_offsets_rad(ps, cfg, 0.0) == (0.0,)
    assert yaw_offsets_rad(ps, cfg, 0.4 * step) == (0.0,)  # the straight search covers it
    for tol_deg in (3.0, 7.0):
        tol = math.radians(tol_deg)
        offsets = yaw_offsets_rad(ps, cfg, tol)
        assert offsets[0] == 0.0
        assert all(abs(b) >= abs(a) for a, b in itertools.pairwise(offsets))
        grid = np.linspace(-tol, tol, 2001)  # every yaw of the tolerance has a candidate near
        nearest = np.min(np.abs(grid[:, None] - np.asarray(offsets)[None]), axis=1)
        assert nearest.max() <= step / 2 + 1e-12
        assert len(offsets) == 2 * math.ceil((tol - step / 2) / step) + 1  # no more than needed
    with pytest.raises(ConfigError, match="yaw_tol_rad"):
        yaw_offsets_rad(ps, cfg, -0.1)
    with pytest.raises(ConfigError, match="pitch"):
        yaw_step_rad(ps, BaselineConfig(method="spiral", pitch_fraction=1.0))


def test_the_upright_strategy_turns_to_the_next_yaw_when_a_spiral_finds_nothing() -> None:
    # THT4, seed 004's ±3° (trial 0: the plate turned −1.28°, no offset): one straight spiral
    # sweeps its ±1 mm without a drop; with the yaw candidates of the ±3° tolerance it turns
    # to −1.49° (the third candidate) and inserts
    sim = baselines.baseline_sim("THT4", "ur5e")
    hole = robustness.paired_hole_pose(load_set("THT4"), "rot3", 4000, 10.0)
    truth = baselines.start_above(sim.peg_set, hole)
    assert math.degrees(hole.hole_rot_h_rad[2]) == pytest.approx(-1.28, abs=0.01)
    straight = robustness.make_upright(sim, position_tol_mm=0.0)
    row = baselines.run_baseline(sim, straight, truth, 4000)
    assert not row["success"] and row["status"] == "exhausted"
    turning = robustness.make_upright(sim, position_tol_mm=0.0, yaw_tol_deg=3.0)
    assert len(turning.config.yaw_offsets_rad) == 5
    row = baselines.run_baseline(sim, turning, truth, 4000)
    assert row["success"], row["failure_reason"]
    assert turning.candidate == 2 and turning.config.yaw_offsets_rad[2] < 0
    assert row["search_time_s"] > 2 * 7.0  # the two sweeps before count


@pytest.fixture(scope="module")
def tiny(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """THT4, straight down and spiral, no noise and ±5 mm, 2 trials (the searches' budget cut
    to 0.5 s so that the ±5 mm spiral gives up quickly)."""
    out = tmp_path_factory.mktemp("robustness")
    mp = pytest.MonkeyPatch()
    mp.setattr(baselines, "search_budget_s", lambda peg_set, cfg: 0.5)
    try:
        rc = main(_args(out))
    finally:
        mp.undo()
    assert rc == 0
    return out


def _args(out: Path, *extra: str) -> list[str]:
    return [
        "experiment",
        "robustness",
        "--sets",
        "THT4",
        "--methods",
        "straight_down",
        "spiral",
        "--scenarios",
        "none",
        "pos5",
        "--trials",
        "2",
        "--processes",
        "1",
        "--out",
        str(out),
        *extra,
    ]


def test_a_tiny_run_writes_the_tables_the_csv_and_the_plot(tiny: Path) -> None:
    for name in robustness.OUTPUTS:
        assert (tiny / name).is_file(), name
    assert (tiny / "success_rate_THT4.png").stat().st_size > 10_000
    lines = (tiny / "results.jsonl").read_text().splitlines()
    rows = [json.loads(x) for x in lines]
    ids = sorted(r["id"] for r in rows)
    assert ids == sorted(
        f"THT4-{m}-{s}-{i:04d}" for m in ("straight_down", "spiral") for s in ("none", "pos5")
        for i in range(2)
    )  # fmt: skip
    # paired: trial i of a scenario meets the same hole plate whatever the method
    for s in ("none", "pos5"):
        for i in range(2):
            poses = {
                (r["offset_x_mm"], r["offset_y_mm"], r["yaw_deg"])
                for r in rows
                if r["scenario"] == s and r["trial"] == i
            }
            assert len(poses) == 1
    with (tiny / "robustness.csv").open() as fh:
        cells = list(csv.DictReader(fh))
    assert len(cells) == 4
    none_sd = next(c for c in cells if c["method"] == "straight_down" and c["scenario"] == "none")
    assert none_sd["trials"] == "2"
    assert math.isfinite(float(none_sd["success_rate"]))
    md = (tiny / "robustness.md").read_text()
    assert "| straight down |" in md and "seed 004: spiral search, 1a / 1b / 2 / 3" in md
    # both of seed 004's RL rows, beside which ours go (SAC-Force's was missing)
    assert "| *seed 004: SAC-SV, 1a / 1b / 2 / 3* | 100 / 100 / 100 / 100 %" in md
    assert "| *seed 004: SAC-Force, 1a / 1b / 2 / 3* | 60 / 0 / 0 / 0 %" in md
    assert "77 / 98 / 90 / 16 %" in md  # the spiral's no-noise rates, Tables 2, 4, 5, 6
    assert "Table 6: component type 3" in (tiny / "seed004_tables.md").read_text()


def test_a_rerun_resumes_without_running_a_trial_again(
    tiny: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    def refuse(spec: dict[str, Any]) -> dict[str, Any]:
        raise AssertionError(f"ran {spec['id']} again")

    monkeypatch.setattr(robustness, "robustness_trial", refuse)
    before = (tiny / "results.jsonl").read_text()
    assert main(_args(tiny)) == 0
    assert (tiny / "results.jsonl").read_text() == before
    out = capsys.readouterr().out
    assert "files written" in out and "robustness.md" in out


def test_a_resume_with_other_settings_is_refused(
    tiny: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(_args(tiny, "--seed", "7")) == 2
    err = capsys.readouterr().err
    assert "made with other settings" in err and "seed: stored 4000, now 7" in err


@pytest.mark.parametrize(
    ("extra", "match"),
    [
        (["--methods", "spiral", "sac"], r"--methods: expected names of \['straight_down'"),
        (["--scenarios", "pos3"], r"--scenarios: expected names of \['none', 'pos2'"),
        (["--sets", "NOPE"], r"--sets: set: expected one of"),
        (["--trials", "0"], r"--trials: expected an int >= 1, got 0"),
        (["--seed", "-3"], r"--seed: expected an int >= 0, got -3"),
        (["--processes", "0"], r"--processes: expected an int >= 1"),
        (["--tilt-spread", "45"], r"--tilt-spread: expected a value in"),
    ],
)
def test_bad_arguments_exit_2_naming_the_flag(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], extra: list[str], match: str
) -> None:
    import re

    args = ["experiment", "robustness", "--out", str(tmp_path / "o"), *extra]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert re.search(match, err), err
    assert "Traceback" not in err
    assert not (tmp_path / "o").exists()  # refused before anything was written


def test_a_method_registers_once_and_names_its_paper_row() -> None:
    with pytest.raises(ConfigError, match="registered already"):
        robustness.register_method(
            robustness.RobustnessMethod("spiral", "spiral", robustness.robustness_trial)
        )
    with pytest.raises(ConfigError, match="paper: expected one of"):
        robustness.RobustnessMethod("sac_sv", "SAC-SV", robustness.robustness_trial, "SAC")


def test_stage3_on_trial_at_a_catch_takes_a_wedging_plate_in() -> None:
    # THT4 pos2rot3 trial 5 (the plate turned −1.02°, off by (0.95, 1.24) mm): the leads line up
    # well enough to start in at a catch and wedge; the search, compliant in the plane only,
    # swings between the walls onto the 15 N limit. Stage 3 on trial from the catch (compliant
    # in γ) takes them in at the same yaw candidate.
    import dataclasses

    from multipih.control.upright import UprightStrategy

    sim = baselines.baseline_sim("THT4", "ur5e")
    hole = robustness.paired_hole_pose(load_set("THT4"), "pos2rot3", 4005, 10.0)
    truth = baselines.start_above(sim.peg_set, hole)
    ctrl = robustness.make_upright(sim, position_tol_mm=2.0, yaw_tol_deg=3.0)
    assert ctrl.config.catch_trial_s == pytest.approx(3 * 3e-4 / 1e-3)
    row = baselines.run_baseline(sim, ctrl, truth, 4005)
    assert row["success"] and ctrl.candidate == 0, row["failure_reason"]
    without = UprightStrategy(
        dataclasses.replace(ctrl.config, catch_trial_s=None, start_in_m=None), ctrl.prior
    )
    row = baselines.run_baseline(sim, without, truth, 4005)
    assert row["status"] == "force_limit"
    with pytest.raises(ConfigError, match="catch_trial_s"):
        UprightConfig(catch_trial_s=0.0)


def test_a_catch_stage3_cannot_take_in_goes_back_and_the_search_goes_on() -> None:
    # pos2rot3 trial 2 (the plate turned −1.63°): a catch at a yaw candidate that cannot go in;
    # stage 3's trial ends without the drop, the part returns to the catch and the search goes
    # on — here through the turns to the third candidate (−1.49°), which inserts
    sim = baselines.baseline_sim("THT4", "ur5e")
    hole = robustness.paired_hole_pose(load_set("THT4"), "pos2rot3", 4002, 10.0)
    truth = baselines.start_above(sim.peg_set, hole)
    ctrl = robustness.make_upright(sim, position_tol_mm=2.0, yaw_tol_deg=3.0)
    row = baselines.run_baseline(sim, ctrl, truth, 4002)
    assert row["success"], row["failure_reason"]
    assert ctrl.catch_trials >= 1 and ctrl.candidate == 2
    assert row["catches_missed"] >= ctrl.catch_trials  # the search resumed after each


def test_pegs_starting_in_at_contact_are_a_catch_for_stage3() -> None:
    # THT4 rot7 trial 10 (the plate turned 3.44°): at the second yaw candidate (+1.49°) the
    # leads start in as they touch, before the search sees a catch or a drop, and the search's
    # in-plane admittance swings between the walls onto the simulator's 50 N limit in 0.12 s.
    # 0.03 mm below the first contact is a catch (start_in_m): stage 3 takes them in.
    import dataclasses

    from multipih.control.upright import UprightStrategy

    sim = baselines.baseline_sim("THT4", "ur5e")
    hole = robustness.paired_hole_pose(load_set("THT4"), "rot7", 4010, 10.0)
    truth = baselines.start_above(sim.peg_set, hole)
    ctrl = robustness.make_upright(sim, position_tol_mm=0.0, yaw_tol_deg=7.0)
    assert ctrl.config.start_in_m == pytest.approx(0.1 * ctrl.config.search.drop_m)
    row = baselines.run_baseline(sim, ctrl, truth, 4010)
    assert row["success"] and ctrl.candidate == 1, row["failure_reason"]
    without = UprightStrategy(dataclasses.replace(ctrl.config, start_in_m=None), ctrl.prior)
    row = baselines.run_baseline(sim, without, truth, 4010)
    assert not row["success"] and without.candidate == 1
    with pytest.raises(ConfigError, match="start_in_m"):
        UprightConfig(start_in_m=1e-3)  # deeper than the drop
    with pytest.raises(ConfigError, match="needs catch_trial_s"):
        UprightConfig(start_in_m=1e-5)
