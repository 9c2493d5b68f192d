"""``multipih commission`` and ``experiment generalise``: steps in order, resumable, a report in
valid JSON, a refusal with other settings. The steps' physics are replaced by fakes here (each is
tested where it lives; one real commissioning is in docs/commission.md)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from multipih import cli
from multipih.experiment import commission
from multipih.geometry.generate import random_set


def _strict(text: str) -> Any:
    return json.loads(text, parse_constant=lambda c: pytest.fail(f"invalid JSON {c}"))


@pytest.fixture
def fake_steps(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    calls: list[str] = []

    def fake(name: str, result: dict[str, Any]) -> Any:
        def f(*a: Any, **k: Any) -> dict[str, Any]:
            calls.append(name)
            return {**result, "summary": f"{name} ok"}

        return f

    monkeypatch.setattr(
        commission, "_validate", fake("validate", {"passed": True, "figures": {"x": float("nan")}})
    )
    monkeypatch.setattr(
        commission,
        "_calibrate",
        fake("calibration", {"mu_star": 0.33, "theta_mae_deg": 0.5, "failed_presses_deg": []}),
    )
    monkeypatch.setattr(commission, "_demonstrate", fake("demonstrations", {"n_demos": 12}))
    monkeypatch.setattr(commission, "_fit", fake("fit", {"K": 5, "S": [0, 2]}))
    monkeypatch.setattr(
        commission,
        "_validate_episodes",
        fake(
            "validation",
            {
                "trials": 2,
                "successes": 2,
                "success_rate": 1.0,
                "cycle_time_mean_s": 30.0,
                "theta_mae_deg": 0.4,
                "failures": {},
                "wall_s_sum": 1.0,
            },
        ),
    )
    return calls


def test_commission_runs_every_step_once_and_resumes_without_repeating(
    tmp_path: Path, fake_steps: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    part = tmp_path / "part.toml"
    random_set(2).save(part)
    out = tmp_path / "bundle"
    argv = ["commission", "--set", str(part), "--out", str(out), "--validation", "2"]
    assert cli.main(argv) == 0
    cap = capsys.readouterr()
    assert fake_steps == ["validate", "calibration", "demonstrations", "fit", "validation"]
    assert "commission [1/6] physics self-check" in cap.err and "[6/6] validation" in cap.err
    report = _strict(cap.out.strip().splitlines()[-1])
    assert report["passed"] and report["tilt"]["theta0_deg"] == 40.0
    assert report["provenance"]["package_version"] and report["validate"]["figures"]["x"] is None
    _strict((out / "commission.json").read_text())
    assert "| validation | validation ok |" in (out / "commission.md").read_text()
    # resumed: only the validation (resumable per episode) runs again
    assert cli.main(argv) == 0
    assert fake_steps[5:] == ["validation"]
    assert "done before (resumed)" in capsys.readouterr().err
    # other settings: refused, nothing runs
    assert cli.main([*argv, "--seed", "5"]) == 2
    assert "made with other settings" in capsys.readouterr().err and len(fake_steps) == 6


def test_a_failed_physics_check_stops_the_commissioning(
    tmp_path: Path, fake_steps: list[str], monkeypatch: pytest.MonkeyPatch, capsys: Any
) -> None:
    monkeypatch.setattr(
        commission,
        "_validate",
        lambda *a, **k: {"passed": False, "failed_checks": ["max penetration"], "summary": "x"},
    )
    part = tmp_path / "part.toml"
    random_set(2).save(part)
    assert cli.main(["commission", "--set", str(part), "--out", str(tmp_path / "b")]) == 1
    assert fake_steps == []
    assert "FAILED at validate" in (tmp_path / "b" / "commission.md").read_text()


def test_the_calibration_narrows_the_tilt_range_to_the_presses_that_held() -> None:
    presses = [(20.0, False), (25.0, True), (40.0, True), (55.0, True), (60.0, False)]
    assert commission.measured_range_deg(presses, (20.0, 60.0)) == (25.0, 55.0)
    assert commission.measured_range_deg([(30.0, True)], (20.0, 60.0)) == (30.0, 30.0)
    assert commission.measured_range_deg([], (20.0, 60.0)) == (20.0, 60.0)


def test_generalise_commissions_each_random_set_and_tabulates_it(
    tmp_path: Path, fake_steps: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "gen"
    argv = ["experiment", "generalise", "--sets", "2", "--episodes", "2", "--out", str(out)]
    assert cli.main(argv) == 0
    summary = _strict(capsys.readouterr().out.strip().splitlines()[-1])
    assert set(summary) == {"R0000", "R0001", "_run"}
    assert summary["R0000"]["success_rate"] == 1.0
    md = (out / "generalise.md").read_text()
    assert "| R0001 |" in md and "Overall: 4/4 episodes inserted." in md
    assert (out / "sets" / "R0000.toml").is_file()
    n = len(fake_steps)
    assert cli.main(argv) == 0  # resumed: the validations only
    assert fake_steps[n:] == ["validation", "validation"]
