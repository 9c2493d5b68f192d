"""`multipih validate-sim`: every check passes on Q1–Q3 with both drives; the JSON line."""

from __future__ import annotations

import json

import pytest

from multipih.cli import main
from multipih.geometry import load_set
from multipih.sim import SimConfig

KEYS = {
    "passed",
    "aligned_depth_mm",
    "tilt3_depth_mm",
    "tilt10_depth_mm",
    "max_penetration_um",
    "clearance_um",
    "apparent_mu",
    "spec_mu",
    "press_force_error_pct",
    "press_moment_error_pct",
    "press_moment_error_nm",
    "kinematics_error_m",
    "steps_per_s",
}


@pytest.mark.parametrize("drive", ["ur5e", "wrist"])
@pytest.mark.parametrize("name", ["Q1", "Q2", "Q3"])
def test_validate_sim_passes(name: str, drive: str, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["validate-sim", "--set", name, "--drive", drive])
    out = capsys.readouterr().out
    result = json.loads(out.strip().splitlines()[-1])
    assert KEYS <= set(result)
    assert result["passed"] is True and code == 0, out
    # check 1: the aligned insertion reaches full depth (the simulator's success criterion)
    full_depth_mm = load_set(name).peg_length_mm - SimConfig().success_tolerance_m * 1e3
    assert result["aligned_depth_mm"] >= full_depth_mm - 1e-9
    assert result["max_penetration_um"] <= result["clearance_um"] / 3
    assert abs(result["apparent_mu"] - result["spec_mu"]) <= 0.05 * result["spec_mu"]
    assert result["tilt3_depth_mm"] < 5.0 and result["tilt10_depth_mm"] < 5.0
    assert result["press_force_error_pct"] <= 1.0
    # the moment (stage 2 lives on m_y) agrees too: measured ~1e-4 % and ~1e-6 N·m
    assert result["press_moment_error_pct"] <= 0.1
    assert result["press_moment_error_nm"] <= 1e-4
    assert result["kinematics_error_m"] <= 1e-9


def test_validate_sim_refuses_a_bad_spec_path(tmp_path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\n')
    assert main(["validate-sim", "--set", str(bad)]) == 2
    assert "missing required key(s)" in capsys.readouterr().err
