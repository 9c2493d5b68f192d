"""The trial runner on a Dask LocalCluster (loopback): the same results as the process pool,
resumable the same way, worker losses recorded."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from multipih.exceptions import ConfigError
from multipih.experiment.runner import RESULTS, check_scheduler, run_trials
from multipih.experiment.stage1 import draw_specs, stage1_trial
from multipih.scenario import TruthSpread

pytest.importorskip("distributed")


def _specs() -> list[dict]:
    # a slice of the stage-1 experiment: 4 honest trials with a short budget (each ends in its
    # approach or search: the point is equality of the results, not success)
    return draw_specs("Q1", 4, 11, "ur5e", TruthSpread(), noise=True, budget_s=1.5)


def _strip(rows: list[dict]) -> list[str]:
    """The rows without their wall times, as JSON text (NaN compares equal as text)."""
    return [
        json.dumps({k: v for k, v in r.items() if not k.endswith("wall_s")}, sort_keys=True)
        for r in rows
    ]


def test_a_local_cluster_gives_the_pool_results_and_resumes(tmp_path: Path) -> None:
    pool = run_trials(stage1_trial, _specs(), tmp_path / "pool", processes=2)
    assert not any("error" in r for r in pool), pool
    out = tmp_path / "dask"
    # an interrupted cluster run: two trials finished before the stop
    first = run_trials(stage1_trial, _specs()[:2], out, processes=2, scheduler="local")
    assert _strip(first) == _strip(pool[:2])
    lines_before = (out / RESULTS).read_text().splitlines()
    rest = run_trials(stage1_trial, _specs(), out, processes=2, scheduler="local")
    lines = (out / RESULTS).read_text().splitlines()
    seen = [json.loads(line)["id"] for line in lines]
    assert lines[:2] == lines_before and len(lines) == 4 and len(set(seen)) == 4
    assert _strip(rest) == _strip(pool)


def test_scheduler_values_are_checked() -> None:
    assert check_scheduler("--scheduler", None) is None
    assert check_scheduler("--scheduler", "local") == "local"
    assert check_scheduler("--scheduler", "tcp://10.0.0.2:8786") == "tcp://10.0.0.2:8786"
    with pytest.raises(ConfigError, match=r"--scheduler: expected 'local' or a scheduler"):
        check_scheduler("--scheduler", "10.0.0.2")


def test_an_unreachable_scheduler_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="scheduler: cannot reach"):
        run_trials(stage1_trial, _specs()[:1], tmp_path / "x", scheduler="tcp://127.0.0.1:1")
