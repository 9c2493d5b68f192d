"""The in-loop contact-state monitor: signals from an observation, the posterior, the forward
filter, faulty readings, bad configuration."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from multipih.exceptions import ConfigError, DataFormatError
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
