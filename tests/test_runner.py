"""The resumable trial runner: nothing lost, nothing repeated, failures recorded."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import pytest

from multipih.exceptions import ConfigError
from multipih.experiment.runner import RESULTS, load_results, run_trials

CALLS = Path("calls.log")


def _trial(spec: dict[str, Any]) -> dict[str, Any]:
    with Path(spec["log"]).open("a") as fh:
        fh.write(spec["id"] + "\n")
    if spec.get("boom"):
        raise ValueError("boom")
    return {"square": spec["x"] ** 2}


def _specs(tmp_path: Path, n: int) -> list[dict[str, Any]]:
    return [{"id": f"t{i}", "x": i, "log": str(tmp_path / "calls.log")} for i in range(n)]


@pytest.mark.parametrize("processes", [1, 2])
def test_rerun_after_interruption_loses_nothing_and_repeats_nothing(
    tmp_path: Path, processes: int
) -> None:
    out = tmp_path / "out"
    specs = _specs(tmp_path, 8)
    run_trials(_trial, specs[:3], out, processes=processes)  # "interrupted" after 3
    # an interruption mid-write leaves a cut line: it is dropped and that trial reruns
    with (out / RESULTS).open("a") as fh:
        fh.write('{"id": "t3", "squ')
    results = run_trials(_trial, specs, out, processes=processes)
    assert [r["square"] for r in results] == [i * i for i in range(8)]
    calls = (tmp_path / "calls.log").read_text().split()
    assert sorted(calls) == sorted(f"t{i}" for i in range(8))  # each trial ran exactly once
    run_trials(_trial, specs, out, processes=processes)  # a third run does nothing
    assert len((tmp_path / "calls.log").read_text().split()) == 8
    lines = (out / RESULTS).read_text().splitlines()
    assert len(lines) == 8 and all(json.loads(line)["id"] for line in lines)


def test_a_failing_trial_is_recorded_not_raised(tmp_path: Path) -> None:
    specs = _specs(tmp_path, 3)
    specs[1]["boom"] = True
    res = run_trials(_trial, specs, tmp_path / "out", processes=1)
    assert res[1]["error"] == "ValueError: boom"
    assert "square" in res[0] and "square" in res[2]
    assert set(load_results(tmp_path / "out")) == {"t0", "t1", "t2"}


def test_trial_ids_must_be_unique(tmp_path: Path) -> None:
    specs = _specs(tmp_path, 2)
    specs[1]["id"] = "t0"
    with pytest.raises(ConfigError, match="trial ids must be unique"):
        run_trials(_trial, specs, tmp_path / "out")


def test_progress_redraws_between_trials_on_a_terminal(monkeypatch) -> None:
    """The elapsed time moves while a long trial runs (the pool loop ticks once a second)."""
    import io

    from multipih.experiment import runner

    class Tty(io.StringIO):
        def isatty(self) -> bool:
            return True

    err = Tty()
    monkeypatch.setattr(runner.sys, "stderr", err)
    prog = runner._Progress(4, 1, "x")
    before = err.getvalue().count("\r")
    prog.tick()
    assert err.getvalue().count("\r") == before + 1 and "1/4 (1 resumed)" in err.getvalue()
    assert "eta      ?" in err.getvalue()  # no estimate before a trial of this call finished
    prog.close()


def _nan_trial(spec: dict[str, Any]) -> dict[str, Any]:
    import numpy as np

    return {
        "t_s": float("nan"),
        "peak": np.float32("inf"),
        "depths": np.array([1.0, np.nan]),
        "at_declaration": None,
        "nested": {"theta": [-np.inf]},
    }


def test_results_are_valid_json_and_a_resume_reads_nan_back(tmp_path: Path) -> None:
    out = tmp_path / "out"
    specs = [{"id": "a"}, {"id": "b"}]
    fresh = run_trials(_nan_trial, specs[:1], out, processes=1)
    resumed = run_trials(_nan_trial, specs, out, processes=1)
    text = (out / RESULTS).read_text()
    assert "NaN" not in text and "Infinity" not in text
    for line in text.splitlines():
        json.loads(line, parse_constant=lambda c: pytest.fail(f"non-JSON token {c}"))
    for rec in (fresh[0], resumed[0], resumed[1], load_results(out)["a"]):
        assert math.isnan(rec["t_s"]) and rec["peak"] == math.inf and math.isnan(rec["depths"][1])
        assert rec["depths"][0] == 1.0 and rec["nested"]["theta"] == [-math.inf]
        assert rec["at_declaration"] is None and "_nonfinite" not in rec  # None stays None


def test_files_with_the_old_nan_tokens_still_load(tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    (out / RESULTS).write_text('{"id": "a", "t_s": NaN}\n')
    assert math.isnan(load_results(out)["a"]["t_s"])
