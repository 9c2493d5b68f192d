"""Episode files: record, save, load, and refuse truncated or foreign files."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from multipih.exceptions import DataFormatError
from multipih.experiment.episode import Episode, EpisodeRecorder, episode_files
from multipih.sim import InitialDeviation, PoseIncrement, Sim


@pytest.fixture(scope="module")
def episode(tiny_wrist_sim: Sim, tiny_set) -> Episode:
    sim = tiny_wrist_sim
    obs = sim.reset(0, InitialDeviation(start_h_m=(0.0, 0.0, tiny_set.peg_length_m + 0.0005)))
    rec = EpisodeRecorder(sim, seed=0, controller={"kind": "scripted"})
    k = 0
    while not sim.done:
        stage = "approach" if k < 50 else "insert"
        cmd = np.array([0.0, 0.0, -1e-5, 0.0, 0.0, 0.0])
        obs = sim.step(PoseIncrement(cmd))
        rec.record(obs, cmd, stage=stage, substate="down")
        if k == 10:
            rec.event(obs.t_s, "tilt_estimate", theta_rad=0.01)
        k += 1
    return rec.finish(sim.outcome)


def test_round_trip_keeps_everything(episode: Episode, tmp_path: Path) -> None:
    path = episode.save(tmp_path / "e.npz")
    back = Episode.load(path)
    assert back.success and back.n_steps == episode.n_steps > 50
    for k, v in episode.arrays.items():
        np.testing.assert_array_equal(back[k], v)
    assert [s["name"] for s in back.meta["stages"]] == ["approach", "insert"]
    assert back.meta["events"][0]["kind"] == "tilt_estimate"
    assert back.meta["set"]["name"] == "tiny3"
    assert back.meta["mjcf"].startswith("<mujoco")
    assert episode_files(tmp_path) == [path]


def test_truncated_foreign_and_malformed_files_are_refused(
    episode: Episode, tmp_path: Path
) -> None:
    path = episode.save(tmp_path / "e.npz")
    cut = tmp_path / "cut.npz"
    cut.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    with pytest.raises(DataFormatError, match="truncated or not an episode file"):
        Episode.load(cut)
    foreign = tmp_path / "foreign.npz"
    np.savez(foreign, x=np.zeros(3))
    with pytest.raises(DataFormatError, match="not a multipih episode"):
        Episode.load(foreign)
    other = tmp_path / "other.npz"
    np.savez(other, meta=np.array(json.dumps({"format": "something.else"})))
    with pytest.raises(DataFormatError, match=r"expected format 'multipih\.episode'"):
        Episode.load(other)
    arrays = dict(episode.arrays)
    arrays["wrench_pbar"] = arrays["wrench_pbar"][:, :3]
    bad = tmp_path / "bad.npz"
    np.savez(bad, meta=np.array(json.dumps(episode.meta)), **arrays)
    with pytest.raises(DataFormatError, match=r"array 'wrench_pbar': expected shape \(\d+, 6\)"):
        Episode.load(bad)
    with pytest.raises(DataFormatError, match=r"expected an existing \.npz file"):
        Episode.load(tmp_path / "missing.npz")
    with pytest.raises(DataFormatError, match="expected an episode file or a folder"):
        episode_files(tmp_path / "nowhere")


def test_a_monitor_track_round_trips_and_version_1_files_still_load(
    episode: Episode, tmp_path: Path
) -> None:
    n = episode.n_steps
    names = ["free", "tilted", "seated"]
    states = np.where(np.arange(n) < n // 2, 0, 2)
    states[0] = -1  # no reading yet
    proba = np.zeros((n, 3))
    proba[np.arange(n), np.maximum(states, 0)] = 1.0
    ep2 = episode.with_monitor(states, proba, names, source="packaged", monitor_agreement=0.9)
    assert ep2.has_monitor and not episode.has_monitor and ep2.meta["version"] == 2
    back = Episode.load(ep2.save(tmp_path / "m.npz"))
    np.testing.assert_array_equal(back["monitor_state"], states)
    assert back["monitor_proba"].dtype == np.float32 and back["monitor_proba"].shape == (n, 3)
    assert back.meta["monitor"]["states"] == names
    assert back.meta["monitor"]["monitor_agreement"] == 0.9
    # a version-1 file (before the monitor track) still loads
    v1 = Episode({**episode.meta, "version": 1}, dict(episode.arrays))
    old = Episode.load(v1.save(tmp_path / "v1.npz"))
    assert old.meta["version"] == 1 and not old.has_monitor
    # a track of the wrong length, bad indices, or half a track are refused
    with pytest.raises(DataFormatError, match="monitor_state"):
        episode.with_monitor(states[:-1], proba[:-1], names)
    with pytest.raises(DataFormatError, match="indices"):
        episode.with_monitor(np.full(n, 5), proba, names)
    half = Episode({**episode.meta, "monitor": {"states": names}}, {**episode.arrays})
    half.arrays["monitor_state"] = states.astype(np.int8)
    with pytest.raises(DataFormatError, match="monitor track needs"):
        half.validate()
    v3 = Episode({**episode.meta, "version": 3}, dict(episode.arrays))
    with pytest.raises(DataFormatError, match="expected version 1 or 2"):
        Episode.load(v3.save(tmp_path / "v3.npz"))


def test_the_meta_is_valid_json_with_nan_as_null(episode: Episode, tmp_path: Path) -> None:
    meta = {**episode.meta, "outcome": {**episode.meta["outcome"], "full_depth_t_s": float("nan")}}
    p = Episode(meta, dict(episode.arrays)).save(tmp_path / "nan.npz")
    with np.load(p) as z:
        text = str(z["meta"])
    assert "NaN" not in text
    json.loads(text, parse_constant=lambda c: pytest.fail(f"non-JSON token {c}"))
    assert math.isnan(Episode.load(p).outcome["full_depth_t_s"])  # read back exactly
