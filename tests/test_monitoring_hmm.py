"""Seed 003's recogniser: DFT features, the LBG codebook, per-state discrete HMMs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from multipih.exceptions import ConfigError, DataFormatError
from multipih.monitoring.hmm import (
    HMMRecogniser,
    LBGCodebook,
    dft_features,
    state_sequences,
    window_labels,
)


def test_dft_features_see_the_frequency_of_a_signal() -> None:
    t = np.arange(256)
    W = np.zeros((256, 6))
    W[:, 0] = np.sin(2 * np.pi * t * 4 / 32)  # 4 cycles per 32-sample window
    F, ends = dft_features(W, window=32, hop=8, n_freq=8)
    assert F.shape == (len(ends), 48) and ends[0] == 31 and np.all(np.diff(ends) == 8)
    first = F[:, :8]  # signal 0's eight bins
    assert np.all(np.argmax(first, axis=1) == 4)
    assert np.allclose(F[:, 8:], 0.0)  # the silent signals
    with pytest.raises(ConfigError, match="n_freq"):
        dft_features(W, window=8, n_freq=9)


def test_window_labels_drop_windows_across_a_change() -> None:
    y = np.array([0] * 40 + [2] * 40)
    ends = np.arange(31, 80, 8)
    lab = window_labels(y, ends, 32)
    assert lab[0] == 0 and lab[-1] == 2 and -1 in lab
    seqs, labels = state_sequences(lab, np.arange(len(lab)), seq_len=1)
    assert -1 not in labels and len(seqs) == np.count_nonzero(lab >= 0)


def test_lbg_codebook_has_its_size_and_encodes_to_the_nearest_codeword() -> None:
    rng = np.random.default_rng(0)
    centres = rng.normal(size=(8, 4)) * 5
    F = np.concatenate([c + 0.1 * rng.normal(size=(50, 4)) for c in centres])
    cb = LBGCodebook(8, seed=0).fit(F)
    assert cb.codewords_ is not None and cb.codewords_.shape == (8, 4)
    codes = cb.encode(F)
    # the nearest codeword (in the standardised space the codebook works in)
    Z = (F - cb.mean_) / cb.scale_
    d = ((Z[:, None, :] - cb.codewords_[None]) ** 2).sum(axis=2)
    np.testing.assert_array_equal(codes, np.argmin(d, axis=1))

    # splitting lowers the distortion: 8 codewords quantise far better than 2
    def distortion(c: LBGCodebook) -> float:
        z = (F - c.mean_) / c.scale_
        return float(((z - c.codewords_[c.encode(F)]) ** 2).sum(axis=1).mean())

    assert distortion(cb) < 0.2 * distortion(LBGCodebook(2, seed=0).fit(F))
    assert len(set(codes)) >= 6  # most of the 8 separated clusters have a codeword of their own
    with pytest.raises(ConfigError, match="power of two"):
        LBGCodebook(12)
    with pytest.raises(ConfigError, match="not fitted"):
        LBGCodebook(4).encode(F)


def _toy_sequences(rng: np.random.Generator, n: int) -> dict[int, list[np.ndarray]]:
    """Two 'states': one emits low symbols, one alternates between two high symbols."""
    out: dict[int, list[np.ndarray]] = {0: [], 3: []}
    for _ in range(n):
        out[0].append(rng.integers(0, 4, size=12))
        out[3].append(np.where(np.arange(12) % 2 == 0, 6, 7) ^ (rng.random(12) < 0.1))
    return out


@pytest.mark.parametrize("init", ["ed", "lr"])
def test_hmm_recogniser_classifies_and_round_trips(init: str, tmp_path: Path) -> None:
    rng = np.random.default_rng(1)
    rec = HMMRecogniser(8, init=init, seed=0).fit(_toy_sequences(rng, 20))
    test = _toy_sequences(rng, 10)
    seqs = test[0] + test[3]
    truth = np.array([0] * 10 + [3] * 10)
    assert np.mean(rec.predict(seqs) == truth) >= 0.95
    back = HMMRecogniser.load(rec.save(tmp_path / "h.npz"))
    np.testing.assert_array_equal(back.predict(seqs), rec.predict(seqs))
    np.load(tmp_path / "h.npz", allow_pickle=False)
    with pytest.raises(ConfigError, match="symbols outside"):
        rec.scores(np.array([0, 9]))
    (tmp_path / "x.npz").write_bytes(b"junk")
    with pytest.raises(DataFormatError, match="damaged or not an HMM recogniser"):
        HMMRecogniser.load(tmp_path / "x.npz")
    with pytest.raises(ConfigError, match="init"):
        HMMRecogniser(8, init="random")


def _fake_episodes(n: int = 6, theta: bool = False) -> list:
    """Episodes of three phases whose wrench differs in level and in its oscillation (with
    ``theta``: a believed grasp tilt per step, 0.7 rad then 0.6 rad from the middle on)."""
    from multipih.monitoring import N_SIGNALS
    from multipih.monitoring.dataset import LabelledEpisode

    rng = np.random.default_rng(5)
    eps = []
    for e in range(n):
        parts_X, parts_y = [], []
        for state, (level, freq) in enumerate([(0.0, 0.0), (3.0, 0.1), (8.0, 0.3)]):
            m = 200
            t = np.arange(m)
            X = rng.normal(scale=0.3, size=(m, N_SIGNALS))
            X[:, :6] += level + 2.0 * np.sin(2 * np.pi * freq * t)[:, None]
            parts_X.append(X)
            parts_y.append(np.full(m, state * 2))
        X = np.concatenate(parts_X)
        eps.append(
            LabelledEpisode(
                X=X,
                y=np.concatenate(parts_y),
                t_s=np.arange(len(X)) * 0.01,
                stage=np.zeros(len(X), dtype=np.int64),
                set_name="fake",
                seed=e,
                success=True,
                theta_belief_rad=(
                    np.where(np.arange(len(X)) < len(X) // 2, 0.7, 0.6) if theta else None
                ),
            )
        )
    return eps


def test_the_experiment_scores_every_monitor_on_held_out_episodes(tmp_path) -> None:
    from multipih.experiment.monitoring import METHODS, evaluate_hmm, evaluate_set
    from multipih.monitoring import GMMMonitor

    eps = _fake_episodes()
    r = evaluate_set(
        eps,
        test_fraction=0.34,
        train_per_state=150,
        test_per_state=50,
        seed=0,
        save_monitor=tmp_path / "m.npz",
    )
    assert set(r["train_episodes"]).isdisjoint(r["test_episodes"])
    # the in-loop monitor over every step of the held-out episodes (600 steps each)
    on = r["online"]
    assert on["steps"] == 600 * len(r["test_episodes"]) and on["dt_s"] == 0.01
    assert on["raw"]["agreement"] > 0.9 and on["filtered"]["agreement"] > 0.9
    assert set(on["filtered"]["per_state"]) == {"free", "constrained", "aligned"}
    assert on["monitor"] == "gmm_joint_hole"
    # episodes without the believed grasp tilt (format 1): the believed-frame monitor is not
    # scored, and says why
    assert set(r["online_by_method"]) == {"gmm_joint_hole", "gmm_joint"}
    assert "format version 1" in r["skipped"]["gmm_joint_believed"]
    saved = GMMMonitor.load(tmp_path / "m.npz")  # the in-loop one: without x, y, r_z
    assert list(saved.states_) == [0, 2, 4]
    assert saved.signals is not None and "x_mm" not in saved.signals
    assert set(r["methods"]) == set(METHODS) - {"gmm_joint_believed"}
    assert r["methods"]["gmm_joint"]["csr_episode"] > 0.9
    assert sum(map(sum, r["methods"]["gmm_joint"]["confusion"])) == 150  # 50 per state
    h = evaluate_hmm(eps, test_fraction=0.34, seed=0, sizes=(8, 4096), seq_len=3)
    assert h["8"]["ed"]["csr"] > 0.8 and h["8"]["lr"]["test_sequences"] > 0
    assert "error" in h["4096"]  # more codewords than training windows: said, not crashed


def test_the_believed_frame_monitor_is_scored_on_episodes_with_the_grasp_tilt() -> None:
    from multipih.experiment.monitoring import METHODS, evaluate_set

    r = evaluate_set(
        _fake_episodes(theta=True),
        test_fraction=0.34,
        train_per_state=150,
        test_per_state=50,
        seed=0,
    )
    assert set(r["methods"]) == set(METHODS) and "skipped" not in r
    assert set(r["online_by_method"]) == {"gmm_joint_hole", "gmm_joint_believed", "gmm_joint"}
    assert r["online"]["monitor"] == "gmm_joint_believed"  # the in-loop one when it is scored
    assert r["methods"]["gmm_joint_believed"]["csr_episode"] > 0.9
    # the other monitors see the same arrays as without the tilt
    r0 = evaluate_set(
        _fake_episodes(), test_fraction=0.34, train_per_state=150, test_per_state=50, seed=0
    )
    for m in r0["methods"]:
        assert r["methods"][m]["csr_episode"] == r0["methods"][m]["csr_episode"], m


def test_the_monitoring_cli_refuses_bad_arguments(capsys) -> None:
    from multipih.cli import main

    assert main(["experiment", "monitoring", "--out", "/tmp/x", "--episodes", "1"]) == 2
    assert "--episodes" in capsys.readouterr().err
    assert main(["experiment", "monitoring", "--out", "/tmp/x", "--test-fraction", "1.5"]) == 2
    assert "--test-fraction" in capsys.readouterr().err


def test_evaluate_only_needs_the_recorded_episodes_with_the_same_settings(tmp_path, capsys) -> None:
    import json

    from multipih.cli import main

    out = tmp_path / "mon"
    args = ["experiment", "monitoring", "--out", str(out), "--sets", "Q1", "--episodes", "2"]
    assert main([*args, "--evaluate-only"]) == 2
    assert "expected episodes recorded in" in capsys.readouterr().err
    out.mkdir()
    settings = {"experiment": "monitoring", "seed": 3000, "every": 5, "code": "x"}
    (out / "settings.json").write_text(json.dumps({"settings": settings, "revision": "abc"}))
    (out / "results.jsonl").write_text(json.dumps({"id": "Q1_000", "set": "Q1"}) + "\n")
    assert main([*args, "--evaluate-only"]) == 2
    err = capsys.readouterr().err
    assert "expected 2 recorded episodes" in err and "1 missing (Q1_001)" in err
    assert main([*args, "--evaluate-only", "--every", "2"]) == 2
    assert "other settings (every: stored 5, now 2)" in capsys.readouterr().err
