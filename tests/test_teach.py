"""multipih teach without a browser: the settings, the cell a person drives, the file it writes,
the paced stepping thread, and the command line's bad input."""

from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np
import pytest

from multipih import cli
from multipih.exceptions import ConfigError, DataFormatError
from multipih.experiment.demonstrations import COLUMNS, load_demos
from multipih.viewer.teach import TeachConfig, TeachSession, _y_angle_rad, _y_quat
from tests.conftest import small_set

FAST = {"drive": "wrist", "sensor_noise": False, "time_limit_s": 20.0}


@pytest.fixture(scope="module")
def session() -> TeachSession:
    return TeachSession(small_set(), TeachConfig(**FAST), seed=3)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        ({"pattern": "sideways"}, "--pattern: expected one of"),
        ({"drive": "arm"}, "--drive: expected one of"),
        ({"realtime": 0.0}, "--realtime: expected a finite number > 0"),
        ({"max_rate_deg_s": float("nan")}, "--max-rate-deg-s"),
        ({"theta0_deg": 45.0}, "--theta0-deg: expected a tilt within"),
        ({"chamfer_mm": -1.0}, "--chamfer-mm"),
        ({"record_every": 0}, "record_every"),
    ],
)
def test_bad_settings_are_refused_by_name(changes: dict[str, object], match: str) -> None:
    with pytest.raises(ConfigError, match=match):
        TeachConfig(**changes)  # type: ignore[arg-type]


def test_the_handle_angle_round_trips() -> None:
    for a in (-0.3, 0.0, 0.01, 0.25):
        assert _y_angle_rad(_y_quat(a)) == pytest.approx(a, abs=1e-12)


def test_the_handle_turns_the_plate_towards_its_target_at_most_at_the_max_rate(
    session: TeachSession,
) -> None:
    obs = session.start("large_pos")
    assert obs.t_s == 0.0 and session.running
    assert 6.0 <= math.degrees(session.current.theta0_rad) <= 10.0  # type: ignore[union-attr]
    assert session.command_rad_s() == 0.0
    session.set_target_deg(-2.0)
    lim = math.radians(session.config.max_rate_deg_s)
    assert session.command_rad_s() == pytest.approx(-lim)  # 2/s · 2° = 4°/s, clipped to 3°/s
    session.step(1500)  # 3 s
    st = session.status()
    assert st["turned_deg"] == pytest.approx(-2.0, abs=0.05)
    assert st["target_deg"] == pytest.approx(-2.0)
    assert session.set_target_deg(99.0) == pytest.approx(session.config.max_target_deg)  # the limit
    session.nudge_deg(+1.0)
    assert session.target_rad == pytest.approx(session.turned_rad + math.radians(1.0))
    with pytest.raises(ConfigError, match="finite angle"):
        session.set_target_deg(float("nan"))


def test_a_stopped_demonstration_is_kept_and_saved_in_the_demonstrations_format(
    session: TeachSession, tmp_path: Path
) -> None:
    if not session.running:
        session.start()
    session.step(300)
    demo = session.stop()
    assert demo is not None and demo.outcome == "stopped" and not session.running
    assert session.kept[-1] is demo
    path = session.save(tmp_path / "tiny3_teach.npz")
    d = load_demos(path)
    assert d.columns == COLUMNS and d.set_name == "tiny3" and d.drive == "wrist"
    assert d.n_demos == len(session.kept)
    assert list(d.driver) == ["teacher"] * d.n_demos
    assert d.outcome[-1] == "stopped" and not d.success[-1]
    rows = np.flatnonzero(d.demo == d.n_demos - 1)
    assert rows.size == len(demo.rows)
    np.testing.assert_allclose(d.xi[rows, 3], [r[2] for r in demo.rows])  # the person's ω_y
    np.testing.assert_allclose(d.xi[rows, :3], d.wrench_pbar[rows][:, [0, 2, 4]])
    assert np.all(np.diff(d.t_s[rows]) > 0)
    assert d.chamfer_mm == pytest.approx(0.5)  # as the committed demonstrations


def test_a_later_save_keeps_what_the_file_held_before(tmp_path: Path) -> None:
    path = tmp_path / "tiny3_teach.npz"
    first = TeachSession(small_set(), TeachConfig(**FAST))  # type: ignore[arg-type]
    first.start("small")
    first.step(100)
    first.stop()
    first.save(path)
    second = TeachSession(small_set(), TeachConfig(**FAST), seed=10)  # type: ignore[arg-type]
    with pytest.raises(ConfigError, match="no demonstration recorded yet"):
        second.save(path)
    for _ in range(2):
        second.start("large_neg")
        second.step(100)
        second.stop()
        second.save(path)  # saved twice: the earlier file's demonstration stays once
    d = load_demos(path)
    assert d.n_demos == 3
    assert list(d.pattern) == ["small", "large_neg", "large_neg"]
    assert list(d.seed) == [0, 10, 11]
    assert second.discard_last() and len(second.kept) == 1


def test_a_foreign_file_at_the_path_is_not_overwritten(tmp_path: Path) -> None:
    path = tmp_path / "other.npz"
    np.savez(path, x=np.zeros(3))
    s = TeachSession(small_set(), TeachConfig(**FAST))  # type: ignore[arg-type]
    s.start()
    s.step(20)
    s.stop()
    with pytest.raises(DataFormatError, match="not a multipih demonstrations file"):
        s.save(path)
    assert set(np.load(path).files) == {"x"}


def test_the_app_steps_the_cell_at_real_time_and_saves(tmp_path: Path) -> None:
    from multipih.viewer.teach import TeachApp

    s = TeachSession(small_set(), TeachConfig(**FAST, realtime=0.5))  # type: ignore[arg-type]
    app = TeachApp(s, tmp_path / "t.npz", port=0)
    try:
        app.start()
        t0 = time.perf_counter()
        time.sleep(1.5)
        wall = time.perf_counter() - t0
        t_sim = s.status()["t_s"]
        assert 0.0 < t_sim <= 0.5 * wall + 0.15, (t_sim, wall)  # never ahead of half real time
        app.nudge(-1.0)
        assert app.handle.wxyz == pytest.approx(_y_quat(s.target_rad))
        app.stop()
        assert app.save() == tmp_path / "t.npz"
        assert load_demos(tmp_path / "t.npz").n_demos == 1
        assert "Saved 1 demonstration" in app.files.content
        assert "t = " in app.readout.content
    finally:
        app.close()


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--set", "Q9"], "set: expected one of"),
        (["--realtime", "0"], "--realtime: expected a finite number > 0"),
        (["--theta0-deg", "40"], "--theta0-deg: expected a tilt within"),
        (["--out", "FILE"], "--out: expected a folder"),
    ],
)
def test_bad_input_is_a_clean_error(
    argv: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "FILE").write_text("x")
    argv = [str(tmp_path / a) if a == "FILE" else a for a in argv]
    assert cli.main(["teach", *argv, "--port", "0"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("multipih teach: error: ") and message in err
    assert "Traceback" not in err
