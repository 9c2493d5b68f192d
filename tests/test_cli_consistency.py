"""A consistent command line: every flag has a help line naming its default, every subcommand a
description; ``--sets`` everywhere (``--set`` a deprecated alias on stage1 and estimation, one
folder per set); ``multipih demo --json``; the experiments' closing report. Nothing here runs a
trial or an episode: the entry points that would are patched."""

from __future__ import annotations

import argparse
import json
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from multipih import cli, demo_cli
from multipih.exceptions import ConfigError
from multipih.experiment import estimation, options, pipeline, stage1, table3
from multipih.experiment.runner import settings_from_args


def _walk(
    parser: argparse.ArgumentParser, path: tuple[str, ...] = ("multipih",)
) -> Iterator[tuple[str, argparse.ArgumentParser]]:
    yield " ".join(path), parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from _walk(sub, (*path, name))


PARSERS = dict(_walk(cli.build_parser()))


def _renderings(default: Any) -> list[str]:
    """How a help line may spell a default: 45.0 as 45, a list as its items."""
    if isinstance(default, (list, tuple)):
        return [" ".join(str(v) for v in default)]
    out = [str(default)]
    if isinstance(default, float):
        out.append(f"{default:g}")
    return out


def test_the_tree_has_every_subcommand() -> None:
    names = set(PARSERS)
    for want in ("validate-sim", "generate-models", "demo", "view", "teach", "experiment"):
        assert f"multipih {want}" in names
    for exp in cli.EXPERIMENTS:
        assert f"multipih experiment {exp}" in names


@pytest.mark.parametrize("name", sorted(PARSERS))
def test_every_subcommand_has_a_description_and_its_help_renders(name: str) -> None:
    parser = PARSERS[name]
    assert parser.description and parser.description.strip(), f"{name}: no description"
    assert parser.format_help()  # a bad % in a help line would raise here


@pytest.mark.parametrize("name", sorted(PARSERS))
def test_every_option_has_a_help_line_that_names_its_default(name: str) -> None:
    parser = PARSERS[name]
    bad = []
    for action in parser._actions:
        if not action.option_strings or isinstance(action, argparse._HelpAction):
            continue
        flag = "/".join(action.option_strings)
        if not (action.help and action.help.strip()) or action.help == argparse.SUPPRESS:
            bad.append(f"{flag}: no help")
            continue
        default = action.default
        if default is None or default is False or default == argparse.SUPPRESS:
            continue
        text = action.help % {**vars(action), "prog": parser.prog}  # as argparse expands it
        if "default" not in text or not any(r in text for r in _renderings(default)):
            bad.append(f"{flag}: default {default!r} not in its help {text!r}")
    assert not bad, f"{name}: {bad}"


# -- --sets / --set --------------------------------------------------------------------------


@pytest.mark.parametrize("exp", ["stage1", "estimation", "pipeline", "table3"])
def test_every_experiment_takes_one_or_several_sets(exp: str) -> None:
    parser = PARSERS[f"multipih experiment {exp}"]
    one = parser.parse_args(["--sets", "Q2", "--out", "x"])
    several = parser.parse_args(["--sets", "Q1", "Q3", "--out", "x"])
    assert one.sets == ["Q2"] and several.sets == ["Q1", "Q3"]


@pytest.mark.parametrize("exp", ["stage1", "estimation"])
def test_set_is_a_deprecated_alias_of_sets(exp: str, capsys: pytest.CaptureFixture[str]) -> None:
    parser = PARSERS[f"multipih experiment {exp}"]
    args = parser.parse_args(["--set", "Q3", "--out", "x"])
    assert args.sets == ["Q3"] and not hasattr(args, "set")
    helps = {a.option_strings[0]: a.help for a in parser._actions if a.option_strings}
    assert "alias of --sets" in str(helps["--set"]) and "deprecated" in str(helps["--set"])
    with pytest.raises(SystemExit):  # one or the other
        parser.parse_args(["--set", "Q3", "--sets", "Q1", "--out", "x"])
    assert "not allowed with argument" in capsys.readouterr().err


def test_stage1_defaults_to_q1_and_estimation_requires_a_set() -> None:
    assert PARSERS["multipih experiment stage1"].parse_args(["--out", "x"]).sets == ["Q1"]
    with pytest.raises(SystemExit):
        PARSERS["multipih experiment estimation"].parse_args(["--out", "x"])


def test_demo_keeps_one_set() -> None:
    assert PARSERS["multipih demo"].parse_args(["--set", "Q2"]).set == "Q2"


def test_set_folders_one_set_is_out_itself_several_are_subfolders(tmp_path: Path) -> None:
    assert options.set_folders("--sets", ["Q1"], tmp_path) == [("Q1", tmp_path)]
    assert options.set_folders("--sets", ["Q2", "Q1"], tmp_path) == [
        ("Q2", tmp_path / "Q2"),
        ("Q1", tmp_path / "Q1"),
    ]
    with pytest.raises(ConfigError, match=r"--sets: expected distinct values, got \['Q1'\]"):
        options.set_folders("--sets", ["Q1", "Q2", "Q1"], tmp_path)
    with pytest.raises(ConfigError, match="--sets: expected one or more sets"):
        options.set_folders("--sets", [], tmp_path)
    assert not list(tmp_path.iterdir())  # creates nothing


def _fake_stage1_trials(calls: list[dict[str, Any]]) -> Any:
    def fake(fn: Any, specs: list[dict[str, Any]], out: Path, **kw: Any) -> list[dict[str, Any]]:
        out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        (out / "results.jsonl").write_text("")
        calls.append({"out": out, "n": len(specs), **kw})
        return [{"id": s["id"], "reason": "not_declared", "declared": False} for s in specs]

    return fake


def test_stage1_several_sets_one_folder_each_and_the_closing_report(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[dict[str, Any]] = []
    monkeypatch.setattr(stage1, "run_trials", _fake_stage1_trials(calls))
    out = tmp_path / "s1"
    argv = ["experiment", "stage1", "--sets", "Q3", "Q1", "--trials", "2", "--out", str(out)]
    assert cli.main(argv) == 0
    assert [c["out"] for c in calls] == [out / "Q3", out / "Q1"]
    assert [c["settings"]["set"] for c in calls] == ["Q3", "Q1"]
    assert [c["n"] for c in calls] == [2, 2]
    text = capsys.readouterr().out
    assert "# Stage 1 — Q3 (ur5e)" in text and "# Stage 1 — Q1 (ur5e)" in text
    for s in ("Q3", "Q1"):
        for f in ("summary.json", "summary.md", "trials.csv", "results.jsonl"):
            assert (out / s / f).is_file()
            assert f"  {out / s / f}\n" in text
    assert "files written (8):" in text
    last = json.loads(text.strip().splitlines()[-1])
    assert sorted(last) == ["Q1", "Q3"] and last["Q1"]["n_trials"] == 2


def test_stage1_one_set_writes_into_out_itself_with_the_old_json_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[dict[str, Any]] = []
    monkeypatch.setattr(stage1, "run_trials", _fake_stage1_trials(calls))
    out = tmp_path / "s1"
    assert (
        cli.main(["experiment", "stage1", "--set", "Q2", "--trials", "1", "--out", str(out)]) == 0
    )
    assert [c["out"] for c in calls] == [out] and (out / "summary.md").is_file()
    assert calls[0]["label"] == "stage1 Q2"
    last = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert sorted(last) == sorted(stage1.HEADLINE) and last["n_trials"] == 1


def test_stage1_refuses_a_bad_later_set_before_the_first_runs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    calls: list[dict[str, Any]] = []
    monkeypatch.setattr(stage1, "run_trials", _fake_stage1_trials(calls))
    argv = ["experiment", "stage1", "--sets", "Q1", "nope", "--out", str(tmp_path / "s1")]
    assert cli.main(argv) == 2
    assert "multipih: error: set: expected one of" in capsys.readouterr().err
    argv = ["experiment", "stage1", "--sets", "Q1", "Q1", "--out", str(tmp_path / "s1")]
    assert cli.main(argv) == 2
    assert "--sets: expected distinct values" in capsys.readouterr().err
    assert not calls and not (tmp_path / "s1").exists()


def _estimation_args(*argv: str) -> argparse.Namespace:
    return PARSERS["multipih experiment estimation"].parse_args(list(argv))


def test_estimation_one_set_keeps_its_settings_and_several_get_subfolders(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    seen: list[argparse.Namespace] = []

    def fake_run_set(args: argparse.Namespace) -> dict[str, Any]:
        seen.append(args)
        Path(args.out).mkdir(parents=True, exist_ok=True)
        (Path(args.out) / "table.md").write_text(f"# table of {args.set}\n")
        return {k: 0.0 for k in estimation.HEADLINE}

    monkeypatch.setattr(estimation, "_run_set", fake_run_set)
    out = tmp_path / "est"
    assert estimation.run(_estimation_args("--set", "Q1", "--out", str(out))) == 0
    # the settings a one-set run records are those of the old --set command
    assert seen[0].out == str(out) and seen[0].set == "Q1" and not hasattr(seen[0], "sets")
    assert sorted(settings_from_args(seen[0])) == [
        "calibration",
        "drive",
        "friction",
        "noise",
        "press",
        "rock_rate",
        "seed",
        "segments",
        "set",
        "theta_range",
    ]
    text = capsys.readouterr().out
    assert "# table of Q1" in text and f"  {out / 'table.md'}" in text
    assert estimation.run(_estimation_args("--sets", "Q2", "Q3", "--out", str(out))) == 0
    assert [(a.set, a.out) for a in seen[1:]] == [("Q2", str(out / "Q2")), ("Q3", str(out / "Q3"))]
    text = capsys.readouterr().out
    assert "# table of Q2" in text and "# table of Q3" in text
    assert sorted(json.loads(text[text.index("{") :])) == ["Q2", "Q3"]


def test_estimation_progress_label_counts_both_kinds_of_trial(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    got: dict[str, Any] = {}

    class Stop(Exception):
        pass

    def fake(fn: Any, specs: list[dict[str, Any]], out: Path, **kw: Any) -> None:
        got.update(kw, n=len(specs))
        raise Stop

    monkeypatch.setattr(estimation, "run_trials", fake)
    args = _estimation_args("--set", "Q2", "--trials", "7", "--calibration", "4", "--out", "x")
    with pytest.raises(Stop):
        estimation.run(args)
    assert got["label"] == "estimation Q2 (4 calibration + 7 trials)" and got["n"] == 11


@pytest.mark.parametrize(
    ("extra", "match"),
    [
        (["--calibration", "2"], "--calibration: expected an int >= 3, got 2"),
        (["--processes", "0"], "--processes: expected an int >= 1, got 0"),
        (["--seed", "-3"], "--seed: expected an int >= 0, got -3"),
        (["--segments", "4"], "--segments: expected an int >= 8, got 4"),
        (["--rock-rate", "2"], "--rock-rate: expected |value| <= 0.5 rad/s, got 2.0"),
        (["--theta-range", "50", "20"], "--theta-range: expected 0 < LO < HI < 80 deg"),
    ],
)
def test_estimation_bad_arguments_are_refused_up_front(
    extra: list[str], match: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(estimation, "_run_set", lambda a: pytest.fail("the run started"))
    with pytest.raises(ConfigError, match=match.replace("|", r"\|")):
        estimation.run(_estimation_args("--sets", "Q1", "Q2", "--out", str(tmp_path), *extra))


@pytest.mark.parametrize(
    ("exp", "extra", "match"),
    [
        ("pipeline", ["--sets", "Q1", "Q1"], "--sets: expected distinct values"),
        ("pipeline", ["--trials", "0"], "--trials: expected an int >= 1, got 0"),
        ("pipeline", ["--sets", "nope"], "set: expected one of"),
        ("table3", ["--methods", "A", "A"], "--methods: expected distinct values"),
        ("table3", ["--seed", "-1"], "--seed: expected an int >= 0, got -1"),
        ("table3", ["--time-limit", "0"], "--time-limit: expected a value > 0"),
    ],
)
def test_pipeline_and_table3_refuse_bad_arguments_up_front(
    exp: str,
    extra: list[str],
    match: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    def boom(*a: Any, **k: Any) -> None:
        raise AssertionError("the run started: the bad argument was not refused up front")

    monkeypatch.setattr(pipeline, "run_trials", boom)
    monkeypatch.setattr(table3, "fit_set", boom)
    out = tmp_path / "o"
    assert cli.main(["experiment", exp, "--out", str(out), *extra]) == 2
    err = capsys.readouterr().err
    assert err.startswith("multipih: error: ") and match in err, err
    assert not out.exists()


def test_pipeline_prints_its_table_and_the_files_it_wrote(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    def fake(fn: Any, specs: list[dict[str, Any]], out: Path, **kw: Any) -> list[dict[str, Any]]:
        Path(out).mkdir(parents=True, exist_ok=True)
        (Path(out) / "results.jsonl").write_text("")
        assert kw["label"] == "pipeline (2 sets × 1 episodes)"
        return [
            {"id": s["id"], "set": s["set"], "success": False, "outcome": "timeout"} for s in specs
        ]

    monkeypatch.setattr(pipeline, "run_trials", fake)
    out = tmp_path / "p"
    argv = ["experiment", "pipeline", "--sets", "Q1", "Q2", "--trials", "1", "--out", str(out)]
    assert cli.main([*argv, "--no-episodes"]) == 0
    text = capsys.readouterr().out
    assert "| Q1 | 0/1 |" in text and "| Q2 | 0/1 |" in text
    for f in ("summary.json", "pipeline.csv", "pipeline.md", "results.jsonl"):
        assert f"  {out / f}\n" in text
    assert sorted(json.loads(text.strip().splitlines()[-1])) == ["Q1", "Q2", "_run"]


# -- multipih demo --json ----------------------------------------------------------------------


def _fake_episode(monkeypatch: pytest.MonkeyPatch) -> None:
    row = {
        "success": False,
        "outcome": "timeout",
        "message": "test",
        "stage1_time_s": 1.0,
        "search_time_s": 0.5,
        "stage2_time_s": float("nan"),  # a stage that never ran
        "stage3_time_s": float("nan"),
        "theta_est_deg": float("nan"),
        "theta_true_deg": 40.0,
        "theta_err_deg": float("nan"),
        "total_time_s": 9.0,
        "declared_inserted": False,
        "full_depth_t_s": float("nan"),
    }
    monkeypatch.setattr(demo_cli, "Sim", lambda *a, **k: object())
    monkeypatch.setattr(demo_cli, "make_strategy", lambda *a, **k: object())
    monkeypatch.setattr(demo_cli, "run_episode", lambda *a, **k: (dict(row), None))


def test_demo_prints_json_only_with_the_json_flag(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    _fake_episode(monkeypatch)
    assert cli.main(["demo", "--out", str(tmp_path)]) == 1
    text = capsys.readouterr().out
    assert "outcome: timeout" in text
    assert not any(line.lstrip().startswith("{") for line in text.splitlines())
    assert cli.main(["demo", "--out", str(tmp_path), "--json"]) == 1
    last = capsys.readouterr().out.strip().splitlines()[-1]
    result = json.loads(last, parse_constant=lambda c: pytest.fail(f"invalid JSON {c}"))
    assert result["success"] is False and result["outcome"] == "timeout"
    assert result["stage_times_s"] == {"stage1": 1.0, "stage2": None, "stage3": None}
    assert result["theta_est_deg"] is None and np.isclose(result["theta_true_deg"], 40.0)
    assert result["declared_inserted"] is False and result["full_depth_t_s"] is None


def test_json_outputs_are_valid_json_without_nan_tokens() -> None:
    """NaN and infinities become null (the issue: 'Valid JSON everywhere')."""
    import math

    from multipih.experiment.options import json_safe, json_text

    obj = {"a": float("nan"), "b": [1.0, float("inf"), np.float64(2.5)], "c": (np.int64(3),)}
    text = json_text(obj, sort_keys=True)
    assert "NaN" not in text and "Infinity" not in text
    assert json.loads(text) == {"a": None, "b": [1.0, None, 2.5], "c": [3]}
    assert json_safe({"x": np.array([1.0, math.nan])}) == {"x": [1.0, None]}
