"""Nothing silent: bad files and bad arguments end as one typed MultipihError, never a traceback.

Each test here failed before its fix (a raw UnicodeDecodeError, FileExistsError,
NotADirectoryError, JSONDecodeError, TypeError, numpy ValueError, zlib.error, or a run that
started anyway). Nothing here runs a trial or an episode: the experiment and demo entry points
are patched to fail the test if they get that far.
"""

from __future__ import annotations

import json
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from multipih import cli
from multipih.control.admittance import AdmittanceConfig, AdmittanceController
from multipih.exceptions import (
    ConfigError,
    DataFormatError,
    MultipihError,
    SensorError,
    SpecError,
)
from multipih.experiment import runner
from multipih.experiment.episode import ARRAYS, FORMAT, VERSION, Episode
from multipih.geometry import load_set

BINARY = bytes(range(256)) * 4 + b"\xff\xfe\x80"  # not UTF-8 anywhere near the start


def _cli_error(argv: list[str], capsys: pytest.CaptureFixture[str]) -> str:
    """Run the CLI; assert exit 2, one ``multipih: error:`` line, no traceback; the message."""
    code = cli.main(argv)
    err = capsys.readouterr().err
    assert code == 2, err
    assert "Traceback" not in err, err
    assert err.startswith("multipih: error: "), err
    return err


@pytest.fixture
def no_trials(monkeypatch: pytest.MonkeyPatch) -> None:
    """Fail if stage 1 gets as far as running trials (the refusal must come first)."""
    from multipih.experiment import stage1

    def boom(*a: Any, **k: Any) -> None:
        raise AssertionError("trials started: the bad argument was not refused up front")

    monkeypatch.setattr(stage1, "run_trials", boom)


@pytest.fixture
def no_episode(monkeypatch: pytest.MonkeyPatch) -> None:
    """Fail if ``multipih demo`` gets as far as building the simulator or running the episode."""
    from multipih import demo_cli

    def boom(*a: Any, **k: Any) -> None:
        raise AssertionError("the episode started: the bad argument was not refused up front")

    monkeypatch.setattr(demo_cli, "Sim", boom)
    monkeypatch.setattr(demo_cli, "run_episode", boom)


def _stage1(tmp_path: Path, *extra: str) -> list[str]:
    return ["experiment", "stage1", "--trials", "1", "--out", str(tmp_path / "s1"), *extra]


# -- 1. a binary --set file ------------------------------------------------------------------


def test_binary_spec_file_is_a_spec_error_naming_the_file(tmp_path: Path) -> None:
    bad = tmp_path / "random.toml"
    bad.write_bytes(BINARY)
    with pytest.raises(SpecError, match=r"random\.toml: expected a UTF-8 TOML text file"):
        load_set(bad)
    other = tmp_path / "latin1.toml"
    other.write_bytes('name = "Qé"\n'.encode("latin-1"))
    with pytest.raises(SpecError, match=r"latin1\.toml: expected a UTF-8 TOML text file"):
        load_set(other)


def test_binary_spec_file_through_the_cli(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], no_trials: None
) -> None:
    bad = tmp_path / "random.toml"
    bad.write_bytes(BINARY)
    err = _cli_error(_stage1(tmp_path, "--set", str(bad)), capsys)
    assert "random.toml: expected a UTF-8 TOML text file" in err


# -- 2. output folders that cannot be made ---------------------------------------------------


def test_generate_models_out_a_file_or_under_a_file(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from multipih.model.generate import generate_models

    afile = tmp_path / "a_file"
    afile.write_text("x")
    err = _cli_error(["generate-models", "--out", str(afile)], capsys)
    assert "--out: expected a folder, got the file" in err and "a_file" in err
    err = _cli_error(["generate-models", "--out", str(afile / "models")], capsys)
    assert "--out: expected a folder that can be created" in err
    with pytest.raises(ConfigError, match="out_dir: expected a folder, got the file"):
        generate_models(afile)
    with pytest.raises(ConfigError, match="out_dir: expected a folder that can be created"):
        generate_models(afile / "sub")
    assert afile.read_text() == "x"


def test_demo_refuses_a_bad_out_before_running_the_episode(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], no_episode: None
) -> None:
    afile = tmp_path / "a_file"
    afile.write_text("x")
    err = _cli_error(["demo", "--out", str(afile)], capsys)
    assert "--out: expected a folder, got the file" in err
    err = _cli_error(["demo", "--out", str(afile / "out")], capsys)
    assert "--out: expected a folder that can be created" in err


# -- 3. --controller JSON --------------------------------------------------------------------


def test_stage1_controller_not_json(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], no_trials: None
) -> None:
    err = _cli_error(_stage1(tmp_path, "--controller", "{bad json"), capsys)
    assert (
        "--controller: expected a JSON object of ContactAdjustmentConfig fields, got '{bad json'"
        in err
    )
    err = _cli_error(_stage1(tmp_path, "--controller", "[1, 2]"), capsys)
    assert "expected a JSON object of ContactAdjustmentConfig fields, got a JSON list" in err


def test_stage1_controller_unknown_fields_are_named_with_the_valid_ones(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], no_trials: None
) -> None:
    err = _cli_error(_stage1(tmp_path, "--controller", '{"bogus": 1, "press_down_n": 3}'), capsys)
    assert "--controller: unknown ContactAdjustmentConfig field(s) ['bogus']" in err
    assert "valid fields: [" in err and "'press_down_n'" in err and "'dt_s'" in err


# -- 4. seeds, budgets, trial counts ---------------------------------------------------------


def test_stage1_negative_seed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], no_trials: None
) -> None:
    err = _cli_error(_stage1(tmp_path, "--seed", "-1"), capsys)
    assert "--seed: expected an int >= 0, got -1" in err


def test_demo_negative_seed(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], no_episode: None
) -> None:
    err = _cli_error(["demo", "--seed", "-1", "--out", str(tmp_path / "o")], capsys)
    assert "--seed: expected an int >= 0, got -1" in err


@pytest.mark.parametrize(
    ("value", "match"),
    [
        ("nan", "--budget: expected a finite number, got nan"),
        ("inf", "--budget: expected a finite number, got inf"),
        ("-5", "--budget: expected a value > 0, got -5.0"),
        ("0", "--budget: expected a value > 0, got 0.0"),
    ],
)
def test_stage1_bad_budget_is_refused_up_front(
    value: str,
    match: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    no_trials: None,
) -> None:
    err = _cli_error(_stage1(tmp_path, "--budget", value), capsys)
    assert match in err
    assert not (tmp_path / "s1").exists()  # nothing written either


def test_stage1_zero_trials(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], no_trials: None
) -> None:
    argv = ["experiment", "stage1", "--trials", "0", "--out", str(tmp_path / "s1")]
    err = _cli_error(argv, capsys)
    assert "--trials: expected an int >= 1, got 0" in err


# -- 5. damaged episode files ----------------------------------------------------------------


def _episode(n: int = 400) -> Episode:
    """A small, valid episode without a simulator (what Episode.validate checks)."""
    dims = {"N": n, "nq": 6, "n_pegs": 3}
    arrays = {}
    for k, shape in ARRAYS.items():
        sh = tuple(dims[s] if isinstance(s, str) else s for s in shape)
        arrays[k] = np.sin(0.01 * np.arange(int(np.prod(sh)))).reshape(sh).round(3)
    arrays["t_s"] = 0.002 * np.arange(n)
    meta = {
        "format": FORMAT,
        "version": VERSION,
        "seed": 0,
        "outcome": {"kind": "success", "t_s": 0.8, "message": "test"},
        "stages": [],
        "events": [],
        "stage_names": ["s"],
        "substate_names": ["a"],
        "joint_names": [f"j{i}" for i in range(6)],
        "n_pegs": 3,
        "mjcf": "<mujoco>" + "<body/>" * 500 + "</mujoco>",
    }
    ep = Episode(meta, arrays)
    ep.validate()
    return ep


def _damage(path: Path, member: str, at: float = 0.0, junk: bytes = b"\xff" * 16) -> None:
    """Overwrite bytes of one member's compressed data (``at`` = fraction into it). 0xFF as the
    first byte of a deflate stream is a reserved block type: ``zlib.error`` on any zlib."""
    data = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as z:
        info = z.getinfo(member)
    off = info.header_offset
    n_name = int.from_bytes(data[off + 26 : off + 28], "little")
    n_extra = int.from_bytes(data[off + 28 : off + 30], "little")
    start = off + 30 + n_name + n_extra + int(at * info.compress_size)
    data[start : start + len(junk)] = junk
    path.write_bytes(bytes(data))


@pytest.mark.parametrize("member", ["wrench_pbar.npy", "meta.npy", "contact_pos.npy"])
def test_damaged_episode_is_a_data_format_error_naming_the_file(
    member: str, tmp_path: Path
) -> None:
    path = _episode().save(tmp_path / "ep.npz")
    assert Episode.load(path).n_steps == 400
    _damage(path, member)  # the deflate data of a member in the middle of the file
    with pytest.raises(DataFormatError, match=r"ep\.npz: damaged, truncated or not an episode"):
        Episode.load(path)


def test_episode_damaged_anywhere_in_the_middle_is_a_data_format_error(tmp_path: Path) -> None:
    """Whatever zlib makes of the damage (a bad CRC or a zlib.error), it is one typed error."""
    good = _episode().save(tmp_path / "good.npz").read_bytes()
    for at in (0.25, 0.5, 0.75):
        path = tmp_path / f"ep{int(at * 100)}.npz"
        path.write_bytes(good)
        _damage(path, "q.npy", at=at, junk=bytes(range(40)))
        with pytest.raises(DataFormatError, match=rf"{path.name}: .*not an episode file"):
            Episode.load(path)


def test_viewer_folder_skips_a_damaged_meta_and_lists_the_good_one(tmp_path: Path) -> None:
    from multipih.viewer.app import find_episodes

    good = _episode().save(tmp_path / "b_good.npz")
    bad = _episode().save(tmp_path / "a_bad.npz")
    _damage(bad, "meta.npy")
    entries, skipped = find_episodes(tmp_path)
    assert [e.path for e in entries] == [good]
    assert len(skipped) == 1 and "a_bad.npz" in skipped[0]


def test_viewer_folder_skips_damaged_arrays_when_loading_the_first(tmp_path: Path) -> None:
    """Damaged arrays leave the meta readable, so the picker lists the file; the viewer's first
    load skips it (with a message) instead of failing."""
    from multipih.viewer.app import find_episodes, load_first

    good = _episode().save(tmp_path / "b_good.npz")
    bad = _episode().save(tmp_path / "a_bad.npz")
    _damage(bad, "wrench_pbar.npy")
    entries, skipped = find_episodes(tmp_path)
    assert [e.path for e in entries] == [bad, good] and not skipped
    kept, ep, skipped = load_first(entries)
    assert [e.path for e in kept] == [good] and ep.n_steps == 400
    assert len(skipped) == 1 and "a_bad.npz" in skipped[0]
    with pytest.raises(DataFormatError, match=r"a_bad\.npz"):
        load_first(entries[:1])


# -- 6. results.jsonl of random bytes (runner.py: the other engineer's file) ------------------


def _never(spec: dict[str, Any]) -> dict[str, Any]:
    raise AssertionError("no trial may run on a damaged results file")


def test_load_results_of_random_bytes_is_a_data_format_error(tmp_path: Path) -> None:
    (tmp_path / runner.RESULTS).write_bytes(np.random.default_rng(0).bytes(4096) + b"\xff")
    with pytest.raises(DataFormatError, match=r"results\.jsonl"):
        runner.load_results(tmp_path)


def test_run_trials_on_random_bytes_refuses_before_cutting_the_file(tmp_path: Path) -> None:
    path = tmp_path / runner.RESULTS
    junk = np.random.default_rng(0).bytes(4096) + b"\xff"  # has b"\n" inside, not at the end
    assert b"\n" in junk
    path.write_bytes(junk)
    with pytest.raises(DataFormatError, match=r"results\.jsonl"):
        runner.run_trials(_never, [{"id": "t0"}], tmp_path, processes=1)
    assert path.read_bytes() == junk  # the repair step must not have cut anything


# -- 8. a bad measurement is not a bad config; admittance bounds -----------------------------


def test_nan_or_misshaped_wrench_is_a_sensor_error_not_a_config_error() -> None:
    ctl = AdmittanceController()
    for bad in (
        np.array([0.0, 0.0, np.nan, 0.0, 0.0, 0.0]),
        np.array([0.0, np.inf, 0.0, 0.0, 0.0, 0.0]),
        np.zeros(3),
        "six",
    ):
        with pytest.raises(SensorError, match="wrench: expected") as info:
            ctl.velocity(bad)  # type: ignore[arg-type]
        assert not isinstance(info.value, ConfigError)
        assert isinstance(info.value, ValueError) and isinstance(info.value, MultipihError)
    assert np.all(ctl.v == 0.0) and np.all(ctl.x == 0.0)  # the state was not touched
    assert not issubclass(SensorError, ConfigError) and not issubclass(ConfigError, SensorError)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"max_vel": 1e9},
            r"max_vel: expected values <= 1 m/s on the translations, got x = 1000000000\.0",
        ),
        (
            {"max_vel": (0.01, 0.01, 2.0, 0.1, 0.1, 0.1)},
            r"max_vel: expected values <= 1 m/s on the translations, got z = 2\.0$",
        ),
        (
            {"max_vel": (0.01, 0.01, 0.01, 0.1, 50.0, 0.1)},
            r"max_vel: expected values <= 10 rad/s on the rotations, got β = 50\.0$",
        ),
        (
            {"stiffness": 0.0, "damping": 0.0},
            r"damping: expected values > 0 where stiffness is 0 .* on axes "
            r"\['x', 'y', 'z', 'α', 'β', 'γ'\]",
        ),
        (
            {"stiffness": (0.0, 0.0, 0.0, 20.0, 20.0, 20.0), "damping": (1.0, 0.0, 1.0, 0, 0, 0)},
            r"damping: expected values > 0 where stiffness is 0 .* on axes \['y'\]",
        ),
    ],
)
def test_admittance_refuses_absurd_speed_limits_and_missing_damping(
    kwargs: dict[str, Any], match: str
) -> None:
    with pytest.raises(ConfigError, match=match):
        AdmittanceConfig(**kwargs)


def test_admittance_speed_bounds_are_inclusive_and_an_undamped_spring_is_allowed() -> None:
    AdmittanceConfig(max_vel=(1.0, 1.0, 1.0, 10.0, 10.0, 10.0))  # the bounds themselves
    with pytest.raises(ConfigError, match=r"max_vel: .* on the translations, got y = 1\.000001"):
        AdmittanceConfig(max_vel=(1.0, 1.000001, 1.0, 10.0, 10.0, 10.0))
    with pytest.raises(ConfigError, match=r"max_vel: .* on the rotations, got γ = 10\.00001"):
        AdmittanceConfig(max_vel=(1.0, 1.0, 1.0, 10.0, 10.0, 10.00001))
    AdmittanceConfig(stiffness=100.0, damping=0.0)  # a spring without a damper: K > 0
    with pytest.raises(ConfigError, match="damping: expected values >= 0"):
        AdmittanceConfig(stiffness=100.0, damping=(1.0, 1.0, 1.0, 1.0, -0.5, 1.0))


def test_config_overrides_names_the_argument_and_the_refused_value() -> None:
    from multipih._validate import config_overrides
    from multipih.control.contact_adjustment import ContactAdjustmentConfig

    with pytest.raises(ConfigError, match=r"not JSON: Expecting property name"):
        config_overrides("--controller", "{bad json", ContactAdjustmentConfig)
    with pytest.raises(
        ConfigError, match=r"--controller: press_down_n: expected a value in \(0\.0, 30\.0\]"
    ):
        config_overrides("--controller", json.dumps({"press_down_n": -3}), ContactAdjustmentConfig)
    assert config_overrides("--controller", "{}", ContactAdjustmentConfig) == {}


def test_damaged_demonstrations_file_is_a_data_format_error(tmp_path: Path) -> None:
    """A demonstrations file whose compressed data is damaged: a typed error naming the file,
    not zlib.error (found by the issue's adversarial pass)."""
    import shutil

    from multipih.experiment.demonstrations import load_demos

    src = Path(__file__).resolve().parent.parent / "demos" / "Q1.npz"
    path = tmp_path / "Q1.npz"
    shutil.copy(src, path)
    _damage(path, "wrench_pbar.npy")
    with pytest.raises(DataFormatError, match=r"Q1\.npz: damaged, truncated or not an \.npz"):
        load_demos(path)
