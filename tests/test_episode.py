"""Episode files: record, save, load, and refuse truncated or foreign files."""

from __future__ import annotations

import json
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
