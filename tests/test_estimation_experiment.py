"""``multipih experiment estimation`` end to end on a few short wrist-drive trials."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from multipih.exceptions import ConfigError
from multipih.experiment import estimation
from multipih.experiment.runner import RESULTS

KEYS = (
    "n_trials",
    "mu_true",
    "mu_estimate",
    "theta_mae_deg",
    "theta_max_deg",
    "delta_d_mae_mm",
    "frac_below_arccos",
    "r2_moment_model",
)


def _args(out: Path, **over: object) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    estimation.add_arguments(parser)
    argv = [
        "--set",
        "Q1",
        "--trials",
        "3",
        "--calibration",
        "5",
        "--out",
        str(out),
        "--drive",
        "wrist",
    ]
    for k, v in over.items():
        argv += [f"--{k}", str(v)]
    return parser.parse_args(argv)


def test_run_writes_summary_csv_table_and_plot_and_resumes(tmp_path: Path) -> None:
    out = tmp_path / "q1"
    assert estimation.run(_args(out)) == 0
    summary = json.loads((out / "summary.json").read_text())
    for key in KEYS:
        assert key in summary
    assert summary["n_trials"] == 3
    assert summary["n_calibration"] == 5
    assert abs(summary["mu_estimate"] - 0.39) < 0.1
    assert summary["theta_mae_deg"] < 5.0
    assert (out / "trials.csv").read_text().count("\n") == 4
    assert (out / "theta_estimates.png").stat().st_size > 10_000
    assert "2.25" in (out / "table.md").read_text()
    lines = (out / RESULTS).read_text().splitlines()
    assert len(lines) == 8
    # resumable: a second run repeats no trial
    assert estimation.run(_args(out)) == 0
    assert len((out / RESULTS).read_text().splitlines()) == 8


def test_specs_are_seeded_and_perturb_the_geometry_within_tolerance() -> None:
    proto = estimation.PressProtocol()
    a = estimation.make_specs(
        "Q1", 20, drive="wrist", noise=True, friction=None, protocol=proto, seed=3
    )
    b = estimation.make_specs(
        "Q1", 20, drive="wrist", noise=True, friction=None, protocol=proto, seed=3
    )
    assert a == b
    assert sum(s["kind"] == "cal" for s in a) == estimation.N_CALIBRATION
    d = [abs(s["peg_diameter_mm"] - 13.95) for s in a]
    assert max(d) <= 0.01 + 1e-9 and max(d) > 0.0
    clean = estimation.make_specs(
        "Q1", 5, drive="wrist", noise=False, friction=None, protocol=proto
    )
    assert all(s["hole_diameter_mm"] == 14.01 for s in clean)


def test_protocol_refuses_bad_values_naming_the_field() -> None:
    with pytest.raises(ConfigError, match="window_s"):
        estimation.PressProtocol(window_s=1.0, rock_s=0.5)
    with pytest.raises(ConfigError, match="rock_rate_rad_s"):
        estimation.PressProtocol(rock_rate_rad_s=2.0)
    with pytest.raises(ConfigError, match="press_N"):
        estimation.PressProtocol(press_N=-1.0)


def test_bad_trial_count_is_refused(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="--trials"):
        estimation.run(_args(tmp_path, trials=0))


def test_a_drawn_instance_is_simulated_with_the_nominal_parts_physics() -> None:
    # ±0.01 mm on Q1's diameters puts half the instances under 0.03 mm of radial clearance,
    # where PhysicsOptions.for_set picks stiffer options and a 1 ms step: the instance is the
    # same cell's part, so its contact numerics must be the nominal part's (at 21e7e47 they
    # were not, and the noisy θ MAE went from 0.26° to 0.59°)
    from multipih.geometry import load_set
    from multipih.model.physics import PhysicsOptions

    specs = estimation.make_specs(
        "Q1",
        40,
        drive="wrist",
        noise=True,
        friction=None,
        protocol=estimation.PressProtocol(),
        seed=0,
    )
    tight = [s for s in specs if s["hole_diameter_mm"] - s["peg_diameter_mm"] < 0.059]
    assert tight, "no instance under 0.03 mm drawn"
    s = tight[0]
    assert PhysicsOptions.for_clearance_mm((s["hole_diameter_mm"] - s["peg_diameter_mm"]) / 2) != (
        PhysicsOptions.for_set(load_set("Q1"))
    )
    sim = estimation._sim_for(s)
    assert sim.peg_set.peg_diameter_mm == s["peg_diameter_mm"]  # the drawn part ...
    assert sim.setup.scene.physics == PhysicsOptions.for_set(load_set("Q1"))  # ... nominal physics
    assert sim.model.opt.timestep == pytest.approx(0.002)
