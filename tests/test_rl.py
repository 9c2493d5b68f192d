"""Seed 004's RL environment and SAC training (multipih.rl): the task's rules, reproducible
resets, gymnasium's checker, and training that runs end to end and resumes (not learning)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("gymnasium")
pytest.importorskip("stable_baselines3")

from gymnasium.utils.env_checker import check_env

from multipih.cli import main
from multipih.exceptions import ConfigError
from multipih.rl import InsertionEnv, InsertionEnvConfig
from multipih.rl.train import SACSettings, read_monitor, train
from multipih.sim import InitialDeviation


@pytest.fixture(scope="module")
def env() -> InsertionEnv:
    return InsertionEnv(InsertionEnvConfig())


def test_gymnasium_checker_passes_for_both_observations() -> None:
    check_env(InsertionEnv(InsertionEnvConfig()), skip_render_check=True)
    stereo = InsertionEnv(InsertionEnvConfig(observation="stereo", image_size=48))
    check_env(stereo, skip_render_check=True)
    obs, _ = stereo.reset(seed=1)
    assert set(obs) == {"cam0", "cam1"} and obs["cam0"].shape == (3, 48, 48)
    # the images show the scene (not one flat colour) and the two views differ
    assert obs["cam0"].std() > 5.0 and not np.array_equal(obs["cam0"], obs["cam1"])
    stereo.close()


def _rollout(env: InsertionEnv, seed: int, actions: list[np.ndarray]) -> list[tuple]:
    obs, info = env.reset(seed=seed)
    out = [(obs.copy(), 0.0, info["outcome"])]
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        out.append((obs.copy(), r, info["outcome"]))
        if term or trunc:
            break
    return out


def test_seeded_resets_are_reproducible(env: InsertionEnv) -> None:
    acts = [np.array([0.3, -0.2, -0.5, 0.1])] * 4
    a, b = _rollout(env, 7, acts), _rollout(env, 7, acts)
    for (oa, ra, ka), (ob, rb, kb) in zip(a, b, strict=True):
        assert np.array_equal(oa, ob) and ra == rb and ka == kb
    c = _rollout(env, 8, acts)
    assert not all(np.array_equal(x[0], y[0]) for x, y in zip(a, c, strict=True))


def test_the_start_is_2_mm_above_with_the_training_noise(env: InsertionEnv) -> None:
    c = env.config
    seen = []
    for seed in range(6):
        env.reset(seed=seed)
        p = env._p_h(env._obs)
        seen.append(p)
        assert abs(p[0]) <= c.start_noise_m + 1e-4 and abs(p[1]) <= c.start_noise_m + 1e-4
        assert p[2] == pytest.approx(env.peg_set.peg_length_m + c.start_gap_m, abs=2e-4)
    assert np.ptp(np.array(seen)[:, 0]) > 1e-3  # the noise moves the start
    # an evaluation: the hole plate's truth given, no start noise
    hole = InitialDeviation(hole_offset_h_m=(0.001, 0.0, 0.0))
    env.reset(seed=3, options={"hole_pose": hole})
    p = env._p_h(env._obs)
    assert abs(p[0]) < 1e-4 and abs(p[1]) < 1e-4
    assert env._T_goal_h[0, 3] == pytest.approx(0.001)
    with pytest.raises(ConfigError, match="options"):
        env.reset(seed=0, options={"bogus": 1})


def test_step_reward_is_minus_tanh_of_the_distance(env: InsertionEnv) -> None:
    env.reset(seed=0, options={"hole_pose": InitialDeviation(hole_offset_h_m=(0.003, 0.0, 0.0))})
    _, r, term, trunc, info = env.step(np.zeros(4))
    assert not term and not trunc and info["outcome"] == "running"
    assert r == pytest.approx(-math.tanh(env.config.reward_alpha_per_m * info["distance_m"]))
    assert info["distance_m"] > 0.003  # 3 mm off in x, 2 mm + l up


def test_leaving_the_workspace_ends_with_the_step_reward(env: InsertionEnv) -> None:
    env.reset(seed=0, options={"hole_pose": InitialDeviation()})
    for _ in range(30):
        _, r, term, trunc, info = env.step(np.array([1.0, 0.0, 0.0, 0.0]))
        if term or trunc:
            break
    assert term and info["outcome"] == "workspace"
    assert r == pytest.approx(-math.tanh(env.config.reward_alpha_per_m * info["distance_m"]))
    assert env._radius_m(env._obs) > env.config.workspace_radius_m


def test_early_ends_can_cost_a_force_stop_s_penalty() -> None:
    env = InsertionEnv(InsertionEnvConfig(exit_rule="penalty"))
    env.reset(seed=0, options={"hole_pose": InitialDeviation()})
    for _ in range(30):
        _, r, term, trunc, info = env.step(np.array([1.0, 0.0, 0.0, 0.0]))
        if term or trunc:
            break
    assert term and info["outcome"] == "workspace"
    assert r == pytest.approx(-2.0 - (50 - info["steps"]))
    rot = InsertionEnv(
        InsertionEnvConfig(
            exit_rule="penalty", rotation_limit_rad=math.radians(2.0), start_noise_rad=0.0
        )
    )
    rot.reset(seed=0, options={"hole_pose": InitialDeviation()})
    for _ in range(30):
        _, r, term, _, info = rot.step(np.array([0.0, 0.0, 0.0, 1.0]))
        if term:
            break
    assert info["outcome"] == "rotation_limit" and r == pytest.approx(-2.0 - (50 - info["steps"]))
    with pytest.raises(ConfigError, match="exit_rule"):
        InsertionEnvConfig(exit_rule="free")
    assert SACSettings(exit_rule="penalty").hash != SACSettings().hash


def test_the_rotation_limit_ends_with_minus_2() -> None:
    cfg = InsertionEnvConfig(rotation_limit_rad=math.radians(2.0), start_noise_rad=0.0)
    env = InsertionEnv(cfg)
    env.reset(seed=0, options={"hole_pose": InitialDeviation()})
    for _ in range(30):
        _, r, term, _, info = env.step(np.array([0.0, 0.0, 0.0, 1.0]))
        if term:
            break
    assert term and info["outcome"] == "rotation_limit" and r == -2.0


def test_a_force_stop_costs_more_than_any_continuation(env: InsertionEnv) -> None:
    # the start offset puts the pins on the board: pushing straight down trips the 50 N stop;
    # its reward is -2 and -1 for each step left (a flat -2 paid better than trying)
    env.reset(seed=1)
    rewards, info = [], {}
    for _ in range(50):
        _, r, term, trunc, info = env.step(np.array([0.0, 0.0, -1.0, 0.0]))
        rewards.append(r)
        if term or trunc:
            break
    n = len(rewards)
    assert info["outcome"] == "force_limit" and n < 50, info
    assert rewards[-1] == pytest.approx(-2.0 - (50 - n))
    assert all(-1.0 <= r < 0.0 for r in rewards[:-1])
    assert env.fault_reward(50) == -2.0


def test_an_episode_is_at_most_50_steps(env: InsertionEnv) -> None:
    env.reset(seed=0, options={"hole_pose": InitialDeviation()})
    n = 0
    while True:
        n += 1
        _, _, term, trunc, info = env.step(np.array([0.0, 0.0, 0.1, 0.0]))  # up: nothing happens
        if term or trunc:
            break
    assert n == 50 and trunc and not term and info["outcome"] == "time_limit"


def test_inserted_is_plus_10_when_the_policy_goes_straight_in(env: InsertionEnv) -> None:
    # no noise anywhere: straight down, gently (0.3 mm per step), is a full insertion
    env.reset(seed=0, options={"hole_pose": InitialDeviation()})
    rewards, info = [], {}
    for _ in range(50):
        _, r, term, trunc, info = env.step(np.array([0.0, 0.0, -0.3, 0.0]))
        rewards.append(r)
        if term or trunc:
            break
    assert info["outcome"] == "success" and rewards[-1] == 10.0, info


def test_config_errors_name_the_field() -> None:
    with pytest.raises(ConfigError, match="observation"):
        InsertionEnvConfig(observation="lidar")
    with pytest.raises(ConfigError, match="step_s"):
        InsertionEnvConfig(step_s=0.0031)
    with pytest.raises(ConfigError, match="start_noise_m"):
        InsertionEnvConfig(start_noise_m=0.01)
    with pytest.raises(ConfigError, match="action"):
        e = InsertionEnv(InsertionEnvConfig())
        e.reset(seed=0)
        e.step(np.array([np.nan, 0, 0, 0]))
    with pytest.raises(ConfigError, match="batch_size"):
        SACSettings(batch_size=0)


def _small(**kw: object) -> SACSettings:
    base = {"steps": 120, "learning_starts": 60, "batch_size": 32, "checkpoint_every": 60}
    base.update(kw)
    return SACSettings(**base)  # type: ignore[arg-type]


def test_training_runs_checkpoints_and_resumes(tmp_path: Path) -> None:
    out = tmp_path / "sac"
    logs: list[str] = []
    train(_small(), out, log=logs.append)
    assert (out / "policy.zip").is_file() and (out / "checkpoint.zip").is_file()
    rows = read_monitor(out / "monitor.csv")
    assert rows and all(int(r["step"]) <= 120 for r in rows)
    assert (out / "training_curve.png").is_file()
    # a larger --steps extends the finished run from its checkpoint
    train(_small(steps=180), out, log=logs.append)
    assert any("resuming" in ln and "step 120" in ln for ln in logs)
    rows2 = read_monitor(out / "monitor.csv")
    assert rows2[: len(rows)] == rows and int(rows2[-1]["step"]) <= 180
    # other settings are refused, naming them
    with pytest.raises(ConfigError, match="seed"):
        train(_small(seed=5), out)
    # and so is other code (the package's fingerprint)
    import json

    meta = json.loads((out / "settings.json").read_text())
    assert meta["code"] and "revision" in meta
    meta["code"] = "0000"
    (out / "settings.json").write_text(json.dumps(meta))
    with pytest.raises(ConfigError, match="other code"):
        train(_small(steps=200), out)


def test_episodes_past_a_lost_checkpoint_are_dropped(tmp_path: Path) -> None:
    from multipih.rl.train import _append_monitor, _trim_monitor

    p = tmp_path / "monitor.csv"
    _append_monitor(p, [{"step": s, "r": -1.0, "l": 50, "outcome": "x"} for s in (50, 100, 150)])
    _trim_monitor(p, 100)
    assert [int(r["step"]) for r in read_monitor(p)] == [50, 100]


def test_two_environments_in_subprocesses(tmp_path: Path) -> None:
    train(_small(n_envs=2, steps=80, learning_starts=40, checkpoint_every=40), tmp_path / "v")
    assert (tmp_path / "v" / "policy.zip").is_file()


def test_sac_sv_trains_a_few_steps(tmp_path: Path) -> None:
    import json

    from multipih.rl.train import load_buffer

    s = _small(
        observation="stereo",
        steps=70,
        learning_starts=60,
        batch_size=8,
        buffer_size=200,
        checkpoint_every=35,
    )
    train(s, tmp_path / "sv")
    # the image buffer is saved in chunks appended at each checkpoint, not one big pickle
    prog = json.loads((tmp_path / "sv" / "progress.json").read_text())
    assert prog["buffer"]["kind"] == "chunks"
    assert [(c["start"], c["end"]) for c in prog["buffer"]["chunks"]] == [(0, 35), (35, 70)]
    assert not (tmp_path / "sv" / "replay_buffer.pkl").exists()
    s2 = _small(
        observation="stereo",
        steps=90,
        learning_starts=60,
        batch_size=8,
        buffer_size=200,
        checkpoint_every=35,
    )
    train(s2, tmp_path / "sv")
    prog = json.loads((tmp_path / "sv" / "progress.json").read_text())
    assert prog["steps"] == 90 and prog["buffer"]["chunks"][-1]["end"] == 90
    from stable_baselines3 import SAC

    from multipih.rl.train import make_model_kwargs

    model = SAC.load(
        tmp_path / "sv" / "policy.zip", custom_objects={"policy_kwargs": make_model_kwargs(s)}
    )
    enc = model.policy.critic.features_extractor.enc
    assert sorted(enc) == ["cam0", "cam1"]  # two separate encoders
    assert model.policy.actor.features_extractor is model.policy.critic.features_extractor
    # the chunks restore the buffer: 90 transitions of real images
    from stable_baselines3.common.buffers import DictReplayBuffer

    model.replay_buffer = DictReplayBuffer(
        200, model.observation_space, model.action_space, device="cpu"
    )
    load_buffer(model, tmp_path / "sv", prog["buffer"])
    buf = model.replay_buffer
    assert buf.pos == 90 and buf.observations["cam0"][:90].std() > 5.0
    assert not buf.observations["cam0"][90:].any()


def test_cli_errors_are_clean(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rc = main(["rl", "train", "--observation", "force", "--steps", "0", "--out", str(tmp_path)])
    assert rc == 2 and "steps" in capsys.readouterr().err
    f = tmp_path / "file"
    f.write_text("x")
    rc = main(["rl", "train", "--observation", "force", "--steps", "5", "--out", str(f)])
    assert rc == 2 and "folder" in capsys.readouterr().err


def test_a_trained_policy_runs_in_the_robustness_table(tmp_path: Path) -> None:
    import json

    from multipih.rl.evaluate import why_not

    pol = tmp_path / "policies"
    train(_small(steps=70, learning_starts=60, checkpoint_every=70), pol / "sac_force")
    thk = __import__("multipih.geometry", fromlist=["load_set"]).load_set("THT4")
    assert why_not(pol, "sac_force", thk) == ""
    assert "trained on THT4" in why_not(pol, "sac_force", thk.replace(name="other"))
    assert "sac_sv" in why_not(pol, "sac_sv", thk)
    out = tmp_path / "rob"
    argv = ["experiment", "robustness", "--sets", "THT4", "--methods", "sac_force", "sac_sv"]
    argv += ["--scenarios", "none", "pos2", "--trials", "1", "--processes", "1"]
    argv += ["--policies", str(pol), "--out", str(out)]
    assert main(argv) == 0
    rows = [json.loads(ln) for ln in (out / "results.jsonl").read_text().splitlines()]
    assert {r["method"] for r in rows} == {"sac_force"} and len(rows) == 2
    assert all("success" in r and r["steps"] >= 1 for r in rows)
    summary = json.loads((out / "summary.json").read_text())
    assert "THT4/sac_sv" in summary["not_applicable"]
    assert "SAC-Force" in (out / "robustness.md").read_text()
    # another policy in the same folder is refused (its weights are a setting)
    train(_small(steps=140, learning_starts=60, checkpoint_every=70), pol / "sac_force")
    assert main(argv) == 2
