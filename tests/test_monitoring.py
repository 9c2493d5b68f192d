"""Contact-state monitoring: the true labeller and the monitors' API and persistence."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from multipih.exceptions import ConfigError, DataFormatError
from multipih.geometry import hull_pair, load_set
from multipih.geometry.transforms import make_T, roty
from multipih.monitoring import (
    N_SIGNALS,
    BoostingClassifier,
    ContactState,
    FuzzyClassifier,
    GMMMonitor,
    LabelRules,
    label_state,
)
from multipih.sim.types import Contact, GroundTruth, InitialDeviation

Q1 = load_set("Q1")


def _gt(depth, lateral, tilt_deg=0.0, contacts=()) -> GroundTruth:
    T = make_T(roty(math.radians(tilt_deg)), np.zeros(3))
    return GroundTruth(
        t_s=0.0,
        deviation=InitialDeviation(),
        T_world_p=T,
        T_world_h=np.eye(4),
        T_h_p=T,
        peg_depth_m=np.asarray(depth, dtype=float),
        peg_lateral_m=np.asarray(lateral, dtype=float),
        max_penetration_m=0.0,
        wrench_true_pbar=np.zeros(6),
        contacts=tuple(contacts),
    )


def _contact(a: str = "peg9", b: str = "hole_top_surface") -> Contact:
    return Contact(a, b, np.zeros(3), np.array([1.0, 0, 0]), np.zeros(3), 0.0)


def test_labels_follow_the_documented_rules() -> None:
    n, l = Q1.n_pegs, Q1.peg_length_m
    i, j = hull_pair(Q1)
    out = np.full(n, -0.02)  # every tip 20 mm above the face
    zero = np.zeros(n)
    assert label_state(_gt(out, zero), Q1) is ContactState.FREE
    # touching the top face (the peg plate's peg on the hole plate's surface)
    assert label_state(_gt(out, zero, 40, [_contact("peg4", "hole_top_surface")]), Q1) is (
        ContactState.TOUCH
    )
    # both hull tips 2 mm in their holes at 40°: the constrained state
    d = out.copy()
    d[[i, j]] = 0.002
    assert label_state(_gt(d, zero, 40, [_contact()]), Q1) is ContactState.CONSTRAINED
    # ... and as stage 1 leaves it: the tip centres still above the face, each hull peg
    # touching its own hole's ring
    rims = [_contact(f"peg{i}", f"hole{i}_seg2"), _contact(f"hole{j}_seg9", f"peg{j}")]
    assert label_state(_gt(out, zero, 40, rims), Q1) is ContactState.CONSTRAINED
    # one of them touching another hole's ring: not in
    wrong = [_contact(f"peg{i}", f"hole{i}_seg2"), _contact(f"peg{j}", f"hole{i}_seg9")]
    assert label_state(_gt(out, zero, 40, wrong), Q1) is ContactState.TOUCH
    # only one hull tip in: touching
    d1 = out.copy()
    d1[i] = 0.002
    assert label_state(_gt(d1, zero, 40, [_contact()]), Q1) is ContactState.TOUCH
    # a hull tip "deep" but 10 mm beside its hole (on the face): not in
    far = zero.copy()
    far[j] = 0.01
    assert label_state(_gt(d, far, 40, [_contact()]), Q1) is ContactState.TOUCH
    # in the holes at 5°: tilted insertion; upright with every peg in: aligned
    all_in = np.full(n, 0.01)
    assert label_state(_gt(all_in, zero, 5, [_contact()]), Q1) is ContactState.TILTED
    assert label_state(_gt(all_in, zero, 0.3, [_contact()]), Q1) is ContactState.ALIGNED
    # loose pegs sliding without a contact are still in the holes
    assert label_state(_gt(all_in, zero, 0.3), Q1) is ContactState.ALIGNED
    # seated: every tip within 0.2 mm of full depth
    assert label_state(_gt(np.full(n, l - 1e-4), zero), Q1) is ContactState.SEATED


def test_label_rules_are_checked() -> None:
    with pytest.raises(ConfigError, match="constrained_min_tilt_deg"):
        LabelRules(aligned_max_tilt_deg=5.0, constrained_min_tilt_deg=3.0)
    with pytest.raises(ConfigError, match="gt: expected 7 pegs"):
        label_state(_gt(np.zeros(3), np.zeros(3)), Q1)


def _blobs(n_per: int = 300, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Three states, correlated 12-D Gaussians with different means (a toy stand-in)."""
    par = np.random.default_rng(100)  # the states' distributions: the same for every draw
    rng = np.random.default_rng(seed)
    X, y = [], []
    for s in range(3):
        A = par.normal(size=(N_SIGNALS, N_SIGNALS)) * 0.3 + np.eye(N_SIGNALS)
        mu = 3.0 * s * par.normal(size=N_SIGNALS)
        X.append(rng.normal(size=(n_per, N_SIGNALS)) @ A + mu)
        y.append(np.full(n_per, s * 2))  # labels need not be 0..k-1
    return np.concatenate(X), np.concatenate(y)


@pytest.mark.parametrize(
    "make",
    [
        lambda: GMMMonitor("joint", k_range=range(1, 3)),
        lambda: GMMMonitor("per_signal"),
        FuzzyClassifier,
        lambda: BoostingClassifier(n_estimators=30),
    ],
)
def test_monitors_classify_separable_states(make) -> None:
    X, y = _blobs()
    Xt, yt = _blobs(100, seed=1)
    mon = make().fit(X, y)
    pred = mon.predict(Xt)
    assert set(np.unique(pred)) <= {0, 2, 4}
    assert np.mean(pred == yt) > 0.9
    p = mon.predict_proba(Xt[:5])
    assert p.shape == (5, 3) and np.allclose(p.sum(axis=1), 1.0)


@pytest.mark.parametrize("cls", [GMMMonitor, FuzzyClassifier])
def test_monitors_save_and_load_as_plain_arrays(cls, tmp_path: Path) -> None:
    X, y = _blobs(150)
    mon = (cls("per_signal") if cls is GMMMonitor else cls()).fit(X, y)
    path = mon.save(tmp_path / "m.npz")
    np.load(path, allow_pickle=False)  # plain arrays, no pickle
    back = cls.load(path)
    np.testing.assert_array_equal(back.predict(X), mon.predict(X))
    np.testing.assert_allclose(back.log_likelihood(X), mon.log_likelihood(X))
    other = FuzzyClassifier if cls is GMMMonitor else GMMMonitor
    with pytest.raises(DataFormatError, match="monitor, not a"):
        other.load(path)


def test_bad_input_is_a_clear_error(tmp_path: Path) -> None:
    X, y = _blobs(60)
    with pytest.raises(ConfigError, match="not fitted"):
        GMMMonitor().predict(X)
    mon = GMMMonitor(k_range=[1]).fit(X, y)
    with pytest.raises(ConfigError, match=r"X: expected shape \(N, 12\), got \(180, 11\)"):
        mon.predict(X[:, :11])
    bad = X.copy()
    bad[7, 3] = np.nan
    with pytest.raises(ConfigError, match="row 7 has NaN"):
        mon.predict(bad)
    with pytest.raises(ConfigError, match="y: expected 180 labels"):
        GMMMonitor().fit(X, y[:10])
    with pytest.raises(ConfigError, match="variant"):
        GMMMonitor("mixture")
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(DataFormatError, match=r"junk\.npz: damaged or not a monitor file"):
        GMMMonitor.load(tmp_path / "junk.npz")


def test_labels_of_placed_scenes_in_the_simulator() -> None:
    from multipih.model import SceneConfig
    from multipih.sim import Sim

    sim = Sim(Q1, SceneConfig(drive="wrist"))
    l = Q1.peg_length_m
    sim.reset(0)  # tips 20 mm above the plate
    assert label_state(sim.ground_truth(with_contacts=True), Q1) is ContactState.FREE
    # placed upright with the tips 5 mm down their holes
    sim.reset(0, InitialDeviation(start_h_m=(0.0, 0.0, l - 0.005)))
    assert label_state(sim.ground_truth(with_contacts=True), Q1) is ContactState.ALIGNED
    # placed at full depth
    sim.reset(0, InitialDeviation(start_h_m=(0.0, 0.0, 0.00005)))
    assert label_state(sim.ground_truth(with_contacts=True), Q1) is ContactState.SEATED


def test_splits_by_episode_are_disjoint_and_seeded() -> None:
    from multipih.monitoring.dataset import per_state_sample, split_by_episode, split_by_sample

    tr, te = split_by_episode(10, 0.3, seed=4)
    assert len(te) == 3 and len(tr) == 7 and not set(tr) & set(te)
    assert set(tr) | set(te) == set(range(10))
    np.testing.assert_array_equal(split_by_episode(10, 0.3, seed=4)[1], te)
    a, b = split_by_sample(100, 0.25, seed=1)
    assert len(b) == 25 and not set(a) & set(b)
    y = np.array([0] * 50 + [3] * 5)
    idx = per_state_sample(y, 10, seed=0)
    assert np.count_nonzero(y[idx] == 0) == 10 and np.count_nonzero(y[idx] == 3) == 5
    with pytest.raises(ConfigError, match="n_episodes"):
        split_by_episode(1, 0.3, seed=0)


def test_labelled_episode_round_trip_and_damage(tmp_path: Path) -> None:
    from multipih.monitoring.dataset import LabelledEpisode

    rng = np.random.default_rng(0)
    ep = LabelledEpisode(
        X=rng.normal(size=(40, N_SIGNALS)),
        y=rng.integers(0, 6, size=40),
        t_s=np.arange(40) * 0.01,
        stage=np.zeros(40, dtype=np.int64),
        set_name="Q1",
        seed=7,
        success=True,
    )
    back = LabelledEpisode.load(ep.save(tmp_path / "e.npz"))
    np.testing.assert_allclose(back.X, ep.X, atol=1e-5)  # float32 on disk
    np.testing.assert_array_equal(back.y, ep.y)
    assert back.seed == 7 and back.success and back.set_name == "Q1"
    (tmp_path / "bad.npz").write_bytes(b"\x00" * 10)
    with pytest.raises(DataFormatError, match=r"bad\.npz: damaged or not a monitoring episode"):
        LabelledEpisode.load(tmp_path / "bad.npz")
    assert back.theta_belief_rad is None
    with pytest.raises(DataFormatError, match="format version 1"):
        back.in_frame("believed")
    # format 2: the believed grasp tilt per step, and the tilts in the believed frame
    th = np.linspace(0.6, 0.7, 40)
    ep2 = LabelledEpisode(**{**ep.__dict__, "theta_belief_rad": th})
    back2 = LabelledEpisode.load(ep2.save(tmp_path / "e2.npz"))
    np.testing.assert_allclose(back2.theta_belief_rad, th)
    np.testing.assert_allclose(back2.in_frame("believed")[:, :9], back2.X[:, :9])
    assert not np.allclose(back2.in_frame("believed")[:, 10], back2.X[:, 10])
    with pytest.raises(ConfigError, match="frame"):
        back2.in_frame("tool")
    # a version 1 file (written before θ_b was kept) still loads, without it; version 3 does not
    from multipih.monitoring._npz import save_arrays

    arrays = {
        "X": ep.X.astype(np.float32),
        "y": ep.y.astype(np.int8),
        "t_s": ep.t_s,
        "stage": ep.stage.astype(np.int8),
        "set_name": np.array("Q1"),
        "seed": np.array(7),
        "success": np.array(True),
    }
    v1 = LabelledEpisode.load(
        save_arrays(tmp_path / "v1.npz", "multipih-monitoring-episode", 1, arrays)
    )
    assert v1.theta_belief_rad is None and v1.X.shape == ep.X.shape
    save_arrays(tmp_path / "v3.npz", "multipih-monitoring-episode", 3, arrays)
    with pytest.raises(DataFormatError, match=r"unsupported version 3 \(expected 1 or 2\)"):
        LabelledEpisode.load(tmp_path / "v3.npz")


@pytest.mark.parametrize("variant", ["joint", "per_signal"])
def test_stacked_scoring_equals_one_mixture_at_a_time(variant: str) -> None:
    X, y = _blobs(200)
    mon = GMMMonitor(variant, k_range=range(1, 4)).fit(X, y)
    np.testing.assert_allclose(
        mon.log_likelihood(X[:50]), mon.log_likelihood_reference(X[:50]), rtol=1e-9, atol=1e-8
    )


@pytest.mark.parametrize("variant", ["joint", "per_signal"])
def test_a_monitor_of_a_signal_subset_reads_only_those_columns(variant, tmp_path) -> None:
    from multipih.monitoring import HOLE_INVARIANT_SIGNALS, SIGNALS, OnlineMonitor

    X, y = _blobs(200)
    cols = [SIGNALS.index(s) for s in HOLE_INVARIANT_SIGNALS]
    assert [SIGNALS[c] for c in cols] == list(HOLE_INVARIANT_SIGNALS)
    assert {"x_mm", "y_mm", "r_z_deg"}.isdisjoint(HOLE_INVARIANT_SIGNALS)
    sub = GMMMonitor(variant, k_range=range(1, 3), signals=HOLE_INVARIANT_SIGNALS).fit(X, y)
    alone = GMMMonitor(variant, k_range=range(1, 3)).fit(X[:, cols], y)
    assert sub.n_inputs == N_SIGNALS and alone.n_inputs == len(cols)
    np.testing.assert_array_equal(sub.log_likelihood(X[:40]), alone.log_likelihood(X[:40, cols]))
    shuffled = X.copy()  # what it does not read does not matter
    others = [i for i in range(N_SIGNALS) if i not in cols]
    shuffled[:, others] = np.random.default_rng(5).normal(size=(X.shape[0], len(others))) * 1e3
    np.testing.assert_array_equal(sub.predict(shuffled), sub.predict(X))
    back = GMMMonitor.load(sub.save(tmp_path / "sub.npz"))
    assert back.signals == HOLE_INVARIANT_SIGNALS
    np.testing.assert_array_equal(back.log_likelihood(X[:40]), sub.log_likelihood(X[:40]))
    OnlineMonitor(back, np.eye(4))  # takes the twelve signals of a step
    with pytest.raises(ConfigError, match=r"X: expected shape \(N, 12\), got \(200, 9\)"):
        sub.fit(X[:200, cols], y[:200])
    with pytest.raises(ConfigError, match="model: expected a monitor of the 12 signals"):
        OnlineMonitor(alone, np.eye(4))
    with pytest.raises(ConfigError, match=r"signals: expected distinct names .*'z'"):
        GMMMonitor(signals=("f_x_n", "z"))
    with pytest.raises(ConfigError, match="signals: expected distinct names"):
        GMMMonitor(signals=("f_x_n", "f_x_n"))
