"""Issue #15, any part: no μ* leak, valid JSON, random valid sets, physics that follows the part."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from multipih import cli
from multipih.exceptions import ConfigError, DataFormatError, SpecError
from multipih.experiment import pipeline
from multipih.experiment.stage1 import check_tilt_range
from multipih.geometry import PegHoleSet, load_set
from multipih.geometry.generate import SetRanges, random_set, supported_tilt_range_deg
from multipih.model import PhysicsOptions, SceneConfig
from multipih.model.physics import REFERENCE_CLEARANCE_MM
from multipih.scenario import cell_friction


def _part(tmp_path: Path, **changes: Any) -> Path:
    """Q1 under another name (no packaged skill), optionally changed, as a TOML file."""
    ps = load_set("Q1").replace(name="MYPART", **changes)
    path = tmp_path / "part.toml"
    ps.save(path)
    return path


def _boom(*a: Any, **k: Any) -> None:
    raise AssertionError("the run started: the part without μ* was not refused up front")


# -- the μ* leak -----------------------------------------------------------------------------


def test_the_demo_refuses_a_part_without_a_calibrated_mu_and_names_commission(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    from multipih import demo_cli

    monkeypatch.setattr(demo_cli, "Sim", _boom)
    code = cli.main(["demo", "--set", str(_part(tmp_path)), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err
    assert "no calibrated friction μ*" in err and "multipih commission" in err
    assert "--skill DIR" in err


def test_the_pipeline_refuses_a_part_without_a_calibrated_mu_before_any_trial(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(pipeline, "run_trials", _boom)
    argv = ["experiment", "pipeline", "--sets", str(_part(tmp_path)), "--out", str(tmp_path / "o")]
    assert cli.main(argv) == 2
    assert "multipih commission" in capsys.readouterr().err


def test_the_strategy_never_takes_the_spec_friction_as_mu_star() -> None:
    from types import SimpleNamespace

    other = load_set("Q1").replace(name="MYPART", friction=0.5)
    with pytest.raises(ConfigError, match="does not take the spec's nominal friction"):
        pipeline.make_strategy(SimpleNamespace(peg_set=other))  # type: ignore[arg-type]
    # an explicit μ* runs method A (by hand: the user's calibration)
    assert pipeline.resolve_skill(other, None, mu=0.42) is None


def _bundle(tmp_path: Path) -> tuple[PegHoleSet, Path]:
    """A bundle for MYPART (Q1's part under another name) with Q1's GMM."""
    from multipih.experiment.skills import load_skill, save_skill

    q1 = load_skill("Q1")
    part = load_set("Q1").replace(name="MYPART")
    bundle = tmp_path / "bundle"
    save_skill(
        part.name,
        q1.regressor.model,
        mu=0.4,
        S=q1.S,
        insertion=q1.insertion_config,
        provenance={"test": True},
        root=bundle,
        spec=part.to_dict(),
        theta_range_deg=(22.0, 58.0),
        theta0_deg=40.0,
    )
    return part, bundle


def test_a_bundle_is_refused_for_another_part_and_a_missing_bundle_is_a_clear_error(
    tmp_path: Path,
) -> None:
    from multipih.experiment.skills import load_bundle

    part, bundle = _bundle(tmp_path)
    sk = load_bundle(bundle)
    assert sk.mu == 0.4 and sk.theta0_deg == 40.0 and sk.theta_range_deg == (22.0, 58.0)
    assert pipeline.resolve_skill(part, sk) is sk
    assert pipeline.cell_belief(part, sk).grasp_tilt_deg == 40.0
    with pytest.raises(ConfigError, match="differs from it in peg_length_mm"):
        pipeline.resolve_skill(part.replace(peg_length_mm=30.0), sk)
    with pytest.raises(DataFormatError, match="expected a skill bundle folder"):
        load_bundle(tmp_path / "nope")
    with pytest.raises(DataFormatError, match="expected one skill"):
        load_bundle(tmp_path)
    text = (bundle / "MYPART.json").read_text()
    json.loads(text, parse_constant=lambda c: pytest.fail(f"invalid JSON {c}"))


def test_the_pipeline_runs_a_spec_file_with_its_bundle_and_keys_the_summary_by_name(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    part, bundle = _bundle(tmp_path)
    path = tmp_path / "part.toml"
    part.save(path)
    seen: list[dict[str, Any]] = []

    def fake(fn: Any, specs: list[dict[str, Any]], out: Any, **kw: Any) -> list[dict[str, Any]]:
        seen.extend(specs)
        assert "skill" in kw["settings"] and "MYPART.npz" in kw["settings"]["skill"]
        return [
            {
                "id": s["id"],
                "set": "MYPART",
                "success": True,
                "total_time_s": 30.0,
                "theta_err_deg": 0.5,
            }
            for s in specs
        ]

    monkeypatch.setattr(pipeline, "run_trials", fake)
    argv = ["experiment", "pipeline", "--sets", str(path), "--skill", str(bundle), "--trials", "2"]
    assert cli.main([*argv, "--out", str(tmp_path / "o")]) == 0
    summary = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert summary["MYPART"]["successes"] == 2
    assert all(s["skill"] == str(bundle.resolve()) for s in seen)
    # a bundle for one set only
    two = ["experiment", "pipeline", "--skill", str(bundle), "--out", str(tmp_path / "p")]
    assert cli.main([*two, "--sets", str(path), "Q1"]) == 2
    assert "--skill: expected one set" in capsys.readouterr().err


def test_the_packaged_sets_keep_their_packaged_skill_and_belief() -> None:
    from multipih.scenario import CellBelief

    for name in ("Q1", "Q2", "Q3"):
        ps = load_set(name)
        sk = pipeline.resolve_skill(ps)
        assert sk is not None and sk.theta0_deg is None and sk.spec is None
        assert pipeline.cell_belief(ps, sk) == CellBelief.for_set(ps)


def test_cell_friction_is_off_by_default_and_drawn_within_its_spread() -> None:
    ps = load_set("Q1")
    assert cell_friction(ps, 3, 0.0) is None
    mus = [cell_friction(ps, s, 0.2) for s in range(50)]
    assert all(0.8 * ps.friction <= m <= 1.2 * ps.friction for m in mus)  # type: ignore[operator]
    assert cell_friction(ps, 3, 0.2) == cell_friction(ps, 3, 0.2) and len(set(mus)) == 50


# -- random valid sets -----------------------------------------------------------------------


@settings(max_examples=25, deadline=None)
@given(st.integers(min_value=0, max_value=10**6))
def test_random_sets_are_valid_within_their_ranges_and_deterministic(seed: int) -> None:
    ps = random_set(seed)
    rg = SetRanges()
    assert rg.n_pegs[0] <= ps.n_pegs <= rg.n_pegs[1]
    assert rg.peg_diameter_mm[0] - 0.01 <= ps.peg_diameter_mm <= rg.peg_diameter_mm[1] + 0.01
    assert rg.peg_length_mm[0] - 0.1 <= ps.peg_length_mm <= rg.peg_length_mm[1] + 0.1
    assert rg.clearance_mm[0] - 1e-3 <= ps.radial_clearance_mm <= rg.clearance_mm[1] + 1e-3
    assert rg.friction[0] - 1e-3 <= ps.friction <= rg.friction[1] + 1e-3
    # the spec's own checks: it reads back from its TOML to an equal spec
    assert PegHoleSet.from_dict(ps.to_dict()) == ps
    lo, hi = supported_tilt_range_deg(ps)  # type: ignore[misc]
    assert hi - lo >= 2 * rg.tilt_tol_deg
    th0 = 0.5 * (lo + hi)
    check_tilt_range(ps, (th0 - rg.tilt_tol_deg, th0 + rg.tilt_tol_deg))
    assert random_set(seed) == ps


def test_random_layouts_are_irregular() -> None:
    """No grid, no ring: the pairwise distances of a set are not a few repeated values."""
    for seed in range(10):
        ps = random_set(seed)
        if ps.n_pegs < 4:
            continue
        xy = np.asarray(ps.layout_mm)
        dist = np.linalg.norm(xy[:, None] - xy[None], axis=-1)[np.triu_indices(ps.n_pegs, 1)]
        assert len(np.unique(np.round(dist, 1))) > 0.8 * dist.size
        radii = np.linalg.norm(xy - xy.mean(axis=0), axis=1)
        assert np.ptp(radii) > 1.0


def test_random_set_refuses_bad_input() -> None:
    with pytest.raises(ConfigError, match="seed: expected an int >= 0"):
        random_set(-1)
    with pytest.raises(ConfigError, match="n_pegs"):
        SetRanges(n_pegs=(1, 3))
    with pytest.raises(SpecError, match="no valid part"):
        random_set(
            0,
            SetRanges(peg_length_mm=(15.0, 15.0), peg_diameter_mm=(25.0, 25.0), n_pegs=(9, 9)),
            max_tries=3,
        )


# -- physics that follows the part -----------------------------------------------------------


@pytest.mark.parametrize("name", ["Q1", "Q2", "Q3", "THT4"])
def test_the_packaged_sets_get_todays_physics_exactly(name: str) -> None:
    ps = load_set(name)
    assert PhysicsOptions.for_set(ps) == PhysicsOptions()
    assert SceneConfig().resolved(ps).physics == PhysicsOptions()


def test_finer_clearance_gets_stiffer_contact_and_a_step_that_divides_the_period() -> None:
    prev = PhysicsOptions()
    for c in (0.029, 0.025, 0.02, 0.015, 0.01):
        po = PhysicsOptions.for_clearance_mm(c)
        assert po.solref_timeconst_s < PhysicsOptions().solref_timeconst_s
        assert po.solref_timeconst_s >= 2 * po.timestep_s - 1e-15
        n = 0.002 / po.timestep_s
        assert abs(n - round(n)) < 1e-9
        assert po.solref_timeconst_s <= prev.solref_timeconst_s
        prev = po
    assert PhysicsOptions.for_clearance_mm(REFERENCE_CLEARANCE_MM) == PhysicsOptions()
    assert PhysicsOptions.for_clearance_mm(0.1) == PhysicsOptions()
    # an explicit choice is kept
    mine = PhysicsOptions(iterations=50)
    assert SceneConfig(physics=mine).resolved(random_set(0)).physics is mine
    assert math.isfinite(PhysicsOptions.for_clearance_mm(0.01).solimp_width_m)


# -- the strategy's fixed lengths against the part -------------------------------------------


def _strategy_for(ps: PegHoleSet, **changes: Any) -> Any:
    from dataclasses import replace

    from multipih.model.scene import scene_info
    from multipih.strategy import StrategyConfig, ThreeStageStrategy

    cfg = StrategyConfig(**changes)
    cfg = replace(cfg, stage3=replace(cfg.stage3, method="A"))
    return ThreeStageStrategy(cfg, ps, scene_info(ps, SceneConfig(drive="wrist")))


@pytest.mark.parametrize("name", ["Q1", "Q2", "Q3"])
def test_the_packaged_sets_pass_the_strategys_part_checks(name: str) -> None:
    _strategy_for(load_set(name))


def test_generated_sets_pass_the_strategys_part_checks() -> None:
    for seed in range(15):
        _strategy_for(random_set(seed))


def test_a_part_the_fixed_lengths_do_not_fit_is_refused_naming_the_constant() -> None:
    small = random_set(4)  # d = 4.95 mm: R ≈ 2.5 mm
    with pytest.raises(ConfigError, match=r"entry_offset_m: expected \|value\| <= half the hole"):
        _strategy_for(small, entry_offset_m=-0.002)
    with pytest.raises(ConfigError, match="lift_clearance_m: expected >= the entry tilt's drop"):
        _strategy_for(load_set("Q1"), lift_clearance_m=0.0005)
    with pytest.raises(ConfigError, match="contact window"):
        _strategy_for(load_set("Q2"), return_gap_m=0.02)
