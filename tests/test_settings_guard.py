"""A folder made with some settings is never resumed with others (issue: silent wrong data)."""

from __future__ import annotations

import json

import pytest

from multipih.cli import main
from multipih.exceptions import ConfigError
from multipih.experiment.runner import SETTINGS, check_settings, code_fingerprint, run_trials


def _trial(spec: dict) -> dict:
    return {"value": spec["x"] * 2}


def _specs(n: int = 3) -> list[dict]:
    return [{"id": f"t{i}", "x": i} for i in range(n)]


def test_a_resume_with_other_settings_is_refused_naming_them(tmp_path) -> None:
    out = tmp_path / "run"
    run_trials(_trial, _specs(), out, processes=1, settings={"seed": 0, "budget_s": 45.0})
    stored = json.loads((out / SETTINGS).read_text())
    assert stored["settings"] == {"budget_s": 45.0, "seed": 0, "code": code_fingerprint()}
    assert len(stored["hash"]) == 16 and stored["revision"]
    # the same settings resume (and more trials extend the run)
    res = run_trials(_trial, _specs(5), out, processes=1, settings={"seed": 0, "budget_s": 45.0})
    assert [r["value"] for r in res] == [0, 2, 4, 6, 8]
    with pytest.raises(ConfigError, match=r"seed: stored 0, now 7.*--force-new"):
        run_trials(_trial, _specs(), out, processes=1, settings={"seed": 7, "budget_s": 45.0})


def test_a_folder_started_with_other_code_is_not_resumed(tmp_path) -> None:
    """The package's code is a setting: a resume after it changed would mix two versions."""
    out = tmp_path / "run"
    run_trials(_trial, _specs(), out, processes=1, settings={"seed": 0})
    f = out / SETTINGS
    stored = json.loads(f.read_text())
    assert len(code_fingerprint()) == 16 and code_fingerprint() == code_fingerprint()
    stored["settings"]["code"] = "0123456789abcdef"  # as if started with another version
    f.write_text(json.dumps(stored))
    with pytest.raises(ConfigError, match=r"code: stored '0123456789abcdef'.*package changed"):
        run_trials(_trial, _specs(), out, processes=1, settings={"seed": 0})


def test_force_new_starts_over_and_keeps_the_old_files(tmp_path) -> None:
    out = tmp_path / "run"
    run_trials(_trial, _specs(), out, processes=1, settings={"seed": 0})
    res = run_trials(
        lambda s: {"value": -1}, _specs(), out, processes=1, settings={"seed": 1}, force_new=True
    )
    assert [r["value"] for r in res] == [-1, -1, -1]
    kept = sorted(p.name for p in out.iterdir())
    assert any(n.startswith("results.") and n != "results.jsonl" for n in kept)
    assert any(n.startswith("settings.") and n != SETTINGS for n in kept)


def test_a_folder_without_settings_is_refused(tmp_path) -> None:
    out = tmp_path / "old"
    run_trials(_trial, _specs(), out, processes=1)  # as an older version wrote it
    with pytest.raises(ConfigError, match=r"no settings\.json"):
        check_settings(out, {"seed": 0})


def test_bad_output_folders_and_process_counts_are_clear_errors(tmp_path) -> None:
    f = tmp_path / "a_file"
    f.write_text("x")
    with pytest.raises(ConfigError, match="expected a folder"):
        run_trials(_trial, _specs(), f, processes=1)
    with pytest.raises(ConfigError, match="cannot create"):
        run_trials(_trial, _specs(), f / "sub", processes=1)
    for bad in (0, -4):
        with pytest.raises(ConfigError, match="processes"):
            run_trials(_trial, _specs(), tmp_path / "p", processes=bad)


def test_the_stage1_cli_refuses_a_resume_with_other_settings(tmp_path, capsys) -> None:
    out = tmp_path / "s1"
    base = ["experiment", "stage1", "--set", "Q3", "--trials", "1", "--out", str(out)]
    # a tiny budget keeps this short: the trial ends (not declared) after 0.3 s
    assert main([*base, "--budget", "0.3"]) == 0
    assert main([*base, "--budget", "0.3", "--seed", "7"]) == 2
    err = capsys.readouterr().err
    assert "seed: stored 0, now 7" in err and "Traceback" not in err
    assert main([*base, "--budget", "0.3", "--seed", "7", "--force-new"]) == 0


def test_paths_inside_the_checkout_are_settings_relative_to_it(tmp_path) -> None:
    """table3's --demos default is <checkout>/demos: two clones must store the same setting."""
    import argparse
    from pathlib import Path

    from multipih.experiment.runner import settings_from_args

    root = Path(__file__).resolve().parents[1]
    ns = argparse.Namespace(demos=root / "demos", other=tmp_path, out="x", seed=3)
    s = settings_from_args(ns)
    assert s == {"demos": "demos", "other": str(tmp_path.resolve()), "seed": 3}
