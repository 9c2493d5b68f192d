"""The estimation experiment's ``outcome`` column: the press trial's real outcome, not the
simulator's ``running`` (a press never ends the simulator's episode: the trial stops it)."""

from __future__ import annotations

import math

from multipih.experiment.estimation import WINDOW_COMPLETE, press_outcome, trial_row
from multipih.sim import Outcome, OutcomeKind

N_WIN = 150


def _record(**over: object) -> dict[str, object]:
    rec: dict[str, object] = {
        "id": "est0007",
        "kind": "est",
        "theta_true_rad": math.radians(40.0),
        "peg_diameter_mm": 13.95,
        "hole_diameter_mm": 14.01,
        "beta_mean_rad": math.radians(2.0),
        "plate_tilt_mean_rad": math.radians(42.0),
    }
    rec.update(over)
    return rec


def test_a_press_that_sampled_its_whole_window_is_window_complete() -> None:
    still_running = Outcome(OutcomeKind.RUNNING, 1.1)
    kind, message = press_outcome(still_running, N_WIN, N_WIN)
    assert kind == WINDOW_COMPLETE == "window_complete" and str(N_WIN) in message


def test_a_press_the_simulator_ended_keeps_the_simulator_typed_outcome() -> None:
    ended = Outcome(OutcomeKind.FORCE_LIMIT, 0.7, "|f| = 61.0 N > 50.0 N")
    assert press_outcome(ended, 12, N_WIN) == ("force_limit", "|f| = 61.0 N > 50.0 N")
    unstable = Outcome(OutcomeKind.UNSTABLE, 0.3, "nan qacc")
    assert press_outcome(unstable, 0, N_WIN)[0] == "unstable"
    assert press_outcome(Outcome(OutcomeKind.RUNNING, 0.2), 3, N_WIN)[0] == "window_short"


def test_the_row_carries_the_trial_outcome() -> None:
    row = trial_row(_record(outcome=WINDOW_COMPLETE))
    assert row["outcome"] == "window_complete"
    assert row["id"] == "est0007"
    assert math.isclose(row["theta_true_deg"], 40.0) and math.isclose(row["beta_mean_deg"], 2.0)
    assert row["peg_diameter_mm"] == 13.95 and row["hole_diameter_mm"] == 14.01


def test_a_record_written_before_the_fix_reads_running_as_window_complete() -> None:
    # results.jsonl of the committed runs say "running" for every finished press
    assert trial_row(_record(outcome="running"))["outcome"] == "window_complete"
    # a typed end stays as it is
    assert trial_row(_record(outcome="force_limit"))["outcome"] == "force_limit"
