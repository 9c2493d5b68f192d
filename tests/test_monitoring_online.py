"""The in-loop contact-state monitor: signals from an observation, the posterior, the forward
filter, faulty readings, bad configuration."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from multipih.exceptions import ConfigError, DataFormatError
from multipih.geometry import load_set
from multipih.monitoring import N_SIGNALS, ContactState, GMMMonitor, signals
from multipih.monitoring.online import OnlineMonitor, OnlineMonitorConfig
from multipih.sim.types import Observation
from tests.test_monitoring import _blobs


def _obs(x: np.ndarray, t_s: float = 0.0) -> Observation:
    """An observation whose twelve signals (nominal hole frame = world) are ``x``."""
    T = np.eye(4)
    T[:3, :3] = Rotation.from_rotvec(np.radians(x[9:])).as_matrix()
    T[:3, 3] = x[6:9] * 1e-3
    return Observation(t_s, np.array(x[:6], dtype=float), T.copy(), T, np.zeros(6), np.zeros(6))


@pytest.fixture(scope="module")
def model() -> GMMMonitor:
    X, y = _blobs()  # states 0, 2, 4 (FREE, CONSTRAINED, ALIGNED)
    return GMMMonitor("joint", k_range=range(1, 3)).fit(X, y)


def test_the_observation_gives_the_signals_it_was_made_from() -> None:
    x = np.linspace(-5.0, 5.0, N_SIGNALS)
    assert np.allclose(signals(_obs(x), np.eye(4)), x, atol=1e-9)


def test_unfiltered_monitor_is_the_per_sample_classifier(model: GMMMonitor) -> None:
    Xt, _ = _blobs(50, seed=3)
    mon = OnlineMonitor(model, np.eye(4), OnlineMonitorConfig(dwell_s=None))
    for i, x in enumerate(Xt):
        r = mon.update(_obs(x, 0.002 * i))
        assert int(r.state) == int(model.predict(x[None, :])[0])
        assert r.proba.shape == (len(ContactState),)
        assert r.proba.sum() == pytest.approx(1.0)
        assert r.proba[[1, 3, 5]].sum() == 0.0  # not fitted on TOUCH, TILTED, SEATED
        assert r.t_s == pytest.approx(0.002 * i)


def test_the_forward_filter_ignores_a_one_step_outlier_and_follows_a_real_change(
    model: GMMMonitor,
) -> None:
    X, y = _blobs(60, seed=4)
    a, b = X[y == 0], X[y == 2]
    # an ambiguous step: between a state-0 and a state-2 sample, where state 2 is more likely
    # by a little (a log-likelihood gap of 1-3, well under the filter's log(stay/move) = 5.3)
    line = [a[30] + u * (b[0] - a[30]) for u in np.linspace(0.0, 1.0, 401)]
    gaps = [float(np.diff(model.log_likelihood(x[None, :])[0][[0, 1]])[0]) for x in line]
    odd = line[next(i for i, g in enumerate(gaps) if 1.0 < g < 3.0)]
    # 30 steps of state 0, the ambiguous step, 30 more of 0, then 30 of state 2
    stream = [*a[:30], odd, *a[30:60], *b[1:31]]
    filt = OnlineMonitor(model, np.eye(4), OnlineMonitorConfig(dt_s=0.002, dwell_s=0.2))
    raw = OnlineMonitor(model, np.eye(4), OnlineMonitorConfig(dwell_s=None))
    s_f = [int(filt.update(_obs(x)).state) for x in stream]
    s_r = [int(raw.update(_obs(x)).state) for x in stream]
    assert s_r[30] == 2 and s_f[30] == 0  # the per-sample classifier flips, the filter holds
    assert all(s == 0 for s in s_f[:61])
    k = next(i for i in range(61, len(stream)) if s_f[i] == 2)
    assert k - 61 <= 3  # a change that lasts is followed within a few steps
    assert all(s == 2 for s in s_f[k:])
    filt.reset()
    assert filt.readings == 0


def test_a_faulty_reading_keeps_the_state(model: GMMMonitor) -> None:
    X, y = _blobs(10, seed=5)
    mon = OnlineMonitor(model, np.eye(4))
    r0 = mon.update(_obs(X[y == 4][0]))
    bad = X[0].copy()
    bad[2] = np.nan
    r1 = mon.update(_obs(bad, 0.002))
    assert r1.state == r0.state == ContactState.ALIGNED and np.array_equal(r1.proba, r0.proba)
    assert mon.readings == 1


def test_load_and_bad_configuration(model: GMMMonitor, tmp_path: Path) -> None:
    path = model.save(tmp_path / "m.npz")
    mon = OnlineMonitor.load(path, np.eye(4))
    X, _ = _blobs(5, seed=6)
    assert mon.update(_obs(X[0])).state in ContactState
    with pytest.raises(ConfigError, match="dwell_s: expected more than dt_s"):
        OnlineMonitorConfig(dt_s=0.01, dwell_s=0.005)
    with pytest.raises(ConfigError, match="dt_s"):
        OnlineMonitorConfig(dt_s=0.0)
    with pytest.raises(ConfigError, match="T_world_h: expected a finite 4x4"):
        OnlineMonitor(model, np.eye(3))
    with pytest.raises(ConfigError, match="not fitted"):
        OnlineMonitor(GMMMonitor("joint"), np.eye(4))


def test_in_loop_score_counts_agreement_stage_conflicts_and_cost(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from types import SimpleNamespace

    import multipih.experiment.monitoring as em
    from multipih.monitoring.online import MonitorReading

    truth = iter([ContactState.FREE, ContactState.CONSTRAINED, ContactState.SEATED])
    monkeypatch.setattr(em, "label_state", lambda gt, ps: next(truth))
    F, Ti, C = ContactState.FREE, ContactState.TILTED, ContactState.CONSTRAINED
    said = iter([F, Ti, F, Ti, F, C])  # steps 1-6; every 2nd is scored: TILTED, TILTED, CONSTR.
    mon = SimpleNamespace(update=lambda obs: MonitorReading(0.0, next(said), np.zeros(6)))
    sim = SimpleNamespace(ground_truth=lambda with_contacts: None, peg_set=None)
    score = em.InLoopScore(sim, mon, every=2)
    stages = ["stage1", "stage1", "stage2", "stage2", "stage3", "stage3"]
    for st in stages:
        score(None, SimpleNamespace(stage=SimpleNamespace(value=st)))
    row = score.row()
    # scored: stage1 TILTED vs FREE (wrong, and not a stage-1 state), stage2 TILTED vs
    # CONSTRAINED (wrong, allowed), stage3 CONSTRAINED vs SEATED (wrong, not a stage-3 state)
    assert row["monitor_scored_steps"] == 3 and row["monitor_agreement"] == 0.0
    assert row["monitor_stage_conflict"] == pytest.approx(2 / 3)
    assert row["monitor_conflicts"] == "stage1:tilted=1;stage3:constrained=1"
    assert row["monitor_us_max"] >= row["monitor_us_median"] > 0.0
    # the track goes into the episode file: one reading per step
    assert score.states == [int(x) for x in (F, Ti, F, Ti, F, C)]
    ep = SimpleNamespace(n_steps=6, with_monitor=lambda s, p, names, **info: (s, p, names, info))
    s, p, names, info = score.attach(ep, source="packaged")
    assert list(s) == score.states and p.shape == (6, 6) and "free" in names
    assert info["source"] == "packaged" and info["monitor_scored_steps"] == 3
    with pytest.raises(DataFormatError, match="one reading per recorded step"):
        score.attach(SimpleNamespace(n_steps=7), source="x")


def test_the_pipeline_refuses_a_missing_monitor(tmp_path: Path, capsys) -> None:
    from multipih.cli import main
    from multipih.monitoring.online import packaged_monitor

    with pytest.raises(ConfigError, match="expected a packaged monitor for set 'Q9'"):
        packaged_monitor("Q9", root=tmp_path)
    code = main(
        [
            "experiment",
            "pipeline",
            "--sets",
            "Q1",
            "--out",
            str(tmp_path / "p"),
            "--monitor",
            str(tmp_path / "none.npz"),
        ]
    )
    assert code == 2
    assert "--monitor: expected a monitor file (.npz) or 'packaged'" in capsys.readouterr().err


def test_the_believed_frame_turns_the_tilts_by_the_believed_grasp() -> None:
    """T_p̄ R_y(θ_b): from an observation, and the same from recorded signals; the wrench and
    the position are unchanged, and θ_b = 0 is {p̄} itself."""
    from multipih.monitoring import in_believed_frame

    rng = np.random.default_rng(2)
    X = rng.normal(size=(5, N_SIGNALS))
    X[:, 9:] = rng.uniform(-30.0, 30.0, size=(5, 3))
    th = np.radians([-40.0, -10.0, 0.0, 12.0, 35.0])
    B = in_believed_frame(X, th)
    for x, b, t in zip(X, B, th, strict=True):
        np.testing.assert_allclose(signals(_obs(x), np.eye(4), float(t)), b, atol=1e-9)
        R = Rotation.from_rotvec(np.radians(x[9:])) * Rotation.from_rotvec([0.0, t, 0.0])
        np.testing.assert_allclose(np.radians(b[9:]), R.as_rotvec(), atol=1e-9)
    np.testing.assert_array_equal(B[:, :9], X[:, :9])
    np.testing.assert_allclose(in_believed_frame(X, np.zeros(5)), X, atol=1e-9)
    with pytest.raises(ConfigError, match="theta_belief_rad"):
        in_believed_frame(X, th[:3])


def test_a_believed_frame_monitor_needs_the_grasp_tilt(tmp_path: Path) -> None:
    X, y = _blobs()
    m = GMMMonitor("joint", k_range=range(1, 3), frame="believed").fit(X, y)
    back = GMMMonitor.load(m.save(tmp_path / "b.npz"))
    assert back.frame == "believed"
    mon = OnlineMonitor(back, np.eye(4), OnlineMonitorConfig(dwell_s=None))
    assert mon.needs_grasp_tilt
    x = X[0]
    with pytest.raises(ConfigError, match="set_grasp_tilt"):
        mon.update(_obs(x))
    mon.set_grasp_tilt(0.0)
    assert int(mon.update(_obs(x)).state) == int(back.predict(x[None, :])[0])
    mon.reset()  # a new episode: the tilt is asked for again
    with pytest.raises(ConfigError, match="set_grasp_tilt"):
        mon.update(_obs(x))
    with pytest.raises(ConfigError, match="frame"):
        GMMMonitor("joint", frame="tool")
    with pytest.raises(ConfigError, match="theta_rad"):
        mon.set_grasp_tilt(float("nan"))
    # a file written before the frame was kept is the {p̄} frame
    assert (
        GMMMonitor.load(
            GMMMonitor("joint", k_range=range(1, 3)).fit(X, y).save(tmp_path / "p.npz")
        ).frame
        == "pbar"
    )


def test_a_recorded_episode_keeps_the_grasp_tilt_the_cell_believed() -> None:
    """``record_episode``: θ₀ until stage 2's estimate, θ̂ after it (one honest Q1 episode)."""
    import math

    from multipih.experiment.monitoring import record_episode
    from multipih.scenario import draw_scenario

    ep = record_episode("Q1", 3000, every=25)
    scn = draw_scenario(load_set("Q1"), np.random.default_rng(3000))
    th = ep.theta_belief_rad
    assert th is not None and th.shape == ep.y.shape
    theta0 = math.radians(scn.belief.grasp_tilt_deg)
    assert th[0] == theta0 and np.all(th[ep.stage == 0] == theta0)
    after = th[ep.stage == 2]  # stage 3: the estimate's
    assert after.size and np.all(after == after[0]) and after[0] != theta0
    assert abs(after[0] - scn.truth.grasp_tilt_rad) < math.radians(2.0)
