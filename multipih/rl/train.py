"""Soft Actor-Critic on seed 004's task (Stable-Baselines3): SAC-Force and SAC-SV.

Seed 004's Table 1: replay buffer 50 000, batch 256, γ = 0.95, Adam, learning rates 3·10⁻⁴
(actor, critic, temperature), initial temperature 0.1 (learned), τ = 0.005; actor and critic two
fully connected layers of 256 with LeakyReLU; 50 000 steps. SAC-SV encodes each of the two
128×128 images with its own 5-layer CNN (32 filters), the features concatenated and shared by
actor and critic, the encoders trained by the critic's loss only (Yarats et al.; SB3's
``share_features_extractor=True`` does exactly this: the actor's optimiser leaves the shared
extractor out). SAC-Force feeds the six averaged F/T values straight to the same heads.

:func:`train` writes into one folder and **resumes** it: ``settings.json`` (refused on resume
with other settings or other code: the package's fingerprint, as the experiments' runner),
``checkpoint.zip`` and ``replay_buffer.pkl`` every ``checkpoint_every``
steps (with ``progress.json``: the steps done, wall time) and, at the same moments, the episodes
finished since in ``monitor.csv`` (step at the episode's end, return, length, outcome — so a
stopped run loses only the steps after its last checkpoint, which a resume runs again); at the
end ``policy.zip`` and ``training_curve.png``.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from multipih._validate import check_int_min, check_seed
from multipih.exceptions import ConfigError
from multipih.rl.env import InsertionEnv, InsertionEnvConfig

CHECKPOINT = "checkpoint.zip"
REPLAY = "replay_buffer.pkl"
PROGRESS = "progress.json"
SETTINGS = "settings.json"
MONITOR = "monitor.csv"
POLICY = "policy.zip"
CURVE = "training_curve.png"


@dataclass(frozen=True)
class SACSettings:
    """Seed 004's Table 1 (the defaults) and the run's size.

    Attributes:
        observation: ``"force"`` (SAC-Force) or ``"stereo"`` (SAC-SV).
        exit_rule: what the environment's early ends cost (``"paper"``: seed 004's;
            ``"penalty"``: ours, :class:`~multipih.rl.env.InsertionEnvConfig`).
        set_name: the part (seed 004's: a THT part; ours THT4).
        drive: the robot drive.
        steps: environment steps to train (seed 004: 50 000).
        seed: seeds the environments' resets and the networks.
        n_envs: environments stepped in parallel (``SubprocVecEnv`` when > 1).
        buffer_size, batch_size, gamma, learning_rate, initial_temperature, tau: Table 1.
        net_arch: the actor's and critic's hidden layers (seed 004: 256, 256).
        learning_starts: steps of random actions before the first update (SB3's default 100).
        checkpoint_every: steps between checkpoints.
    """

    observation: str = "force"
    exit_rule: str = "paper"
    set_name: str = "THT4"
    drive: str = "ur5e"
    steps: int = 50_000
    seed: int = 0
    n_envs: int = 1
    buffer_size: int = 50_000
    batch_size: int = 256
    gamma: float = 0.95
    learning_rate: float = 3e-4
    initial_temperature: float = 0.1
    tau: float = 0.005
    net_arch: tuple[int, ...] = (256, 256)
    learning_starts: int = 100
    checkpoint_every: int = 2_000

    def __post_init__(self) -> None:
        InsertionEnvConfig(
            set_name=self.set_name,
            observation=self.observation,
            drive=self.drive,
            exit_rule=self.exit_rule,
        )
        check_int_min("steps", self.steps, 1)
        check_seed("seed", self.seed)
        check_int_min("n_envs", self.n_envs, 1)
        check_int_min("buffer_size", self.buffer_size, 1)
        check_int_min("batch_size", self.batch_size, 1)
        check_int_min("learning_starts", self.learning_starts, 0)
        check_int_min("checkpoint_every", self.checkpoint_every, 1)
        for name in ("gamma", "tau"):
            v = float(getattr(self, name))
            if not 0.0 < v <= 1.0:
                raise ConfigError(f"{name}: expected a value in (0, 1], got {v!r}")
        for name in ("learning_rate", "initial_temperature"):
            v = float(getattr(self, name))
            if not (np.isfinite(v) and v > 0.0):
                raise ConfigError(f"{name}: expected a value > 0, got {v!r}")
        arch = tuple(self.net_arch)
        if not arch or any(not isinstance(n, int) or n < 1 for n in arch):
            raise ConfigError(f"net_arch: expected layer sizes >= 1, got {self.net_arch!r}")
        object.__setattr__(self, "net_arch", arch)

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["net_arch"] = list(self.net_arch)
        return d

    @property
    def hash(self) -> str:
        """What results depend on (not ``steps``: a longer run extends a shorter one)."""
        d = self.as_dict()
        d.pop("steps")
        d.pop("checkpoint_every")
        return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:16]


def env_factory(settings: SACSettings, rank: int) -> Callable[[], gym.Env]:
    """A picklable constructor of environment ``rank`` (for ``SubprocVecEnv``)."""
    return _EnvFactory(settings.set_name, settings.observation, settings.drive, settings.exit_rule)


@dataclass(frozen=True)
class _EnvFactory:
    set_name: str
    observation: str
    drive: str
    exit_rule: str = "paper"

    def __call__(self) -> gym.Env:
        os.environ.setdefault("MUJOCO_GL", "egl")
        cfg = InsertionEnvConfig(
            set_name=self.set_name,
            observation=self.observation,
            drive=self.drive,
            exit_rule=self.exit_rule,
        )
        return InsertionEnv(cfg)


def stereo_extractor() -> type:
    """SAC-SV's encoder: two separate 5-layer CNNs (32 filters each), features concatenated
    (a class built on first use: torch is imported only here)."""
    import torch
    from stable_baselines3.common.torch_layers import BaseFeaturesExtractor

    class StereoCNN(BaseFeaturesExtractor):  # type: ignore[misc]
        def __init__(self, observation_space: gym.spaces.Dict, features_per_view: int = 64):
            super().__init__(observation_space, features_dim=2 * features_per_view)
            self.keys = sorted(observation_space.spaces)
            if self.keys != ["cam0", "cam1"]:
                raise ConfigError(f"observation_space: expected cam0, cam1, got {self.keys}")
            shape = observation_space.spaces["cam0"].shape
            if shape is None or len(shape) != 3:
                raise ConfigError(f"cam0: expected a (3, n, n) image space, got {shape}")
            n_ch, side = int(shape[0]), int(shape[1])

            def encoder() -> torch.nn.Module:
                layers: list[torch.nn.Module] = []
                ch = n_ch
                for i in range(5):
                    layers += [
                        torch.nn.Conv2d(ch, 32, 3, stride=2 if i < 4 else 1, padding=1),
                        torch.nn.LeakyReLU(),
                    ]
                    ch = 32
                layers.append(torch.nn.Flatten())
                conv = torch.nn.Sequential(*layers)
                with torch.no_grad():
                    n = conv(torch.zeros(1, n_ch, side, side)).shape[1]
                return torch.nn.Sequential(
                    conv, torch.nn.Linear(n, features_per_view), torch.nn.LeakyReLU()
                )

            self.enc = torch.nn.ModuleDict({k: encoder() for k in self.keys})

        def forward(self, obs: dict[str, Any]) -> Any:
            # SB3 scales image observations to [0, 1] before the extractor
            return torch.cat([self.enc[k](obs[k]) for k in self.keys], dim=1)

    return StereoCNN


def make_model(settings: SACSettings, env: Any) -> Any:
    """An untrained SAC with seed 004's hyperparameters for ``env``."""
    import torch
    from stable_baselines3 import SAC

    torch.set_num_threads(1)  # one thread per process, as the BLAS (the cores are shared)
    policy_kwargs: dict[str, Any] = {
        "net_arch": list(settings.net_arch),
        "activation_fn": torch.nn.LeakyReLU,
    }
    if settings.observation == "stereo":
        policy_kwargs["features_extractor_class"] = stereo_extractor()
        policy_kwargs["share_features_extractor"] = True
        policy = "MultiInputPolicy"
    else:
        policy = "MlpPolicy"
    return SAC(
        policy,
        env,
        learning_rate=settings.learning_rate,
        buffer_size=settings.buffer_size,
        batch_size=settings.batch_size,
        gamma=settings.gamma,
        tau=settings.tau,
        ent_coef=f"auto_{settings.initial_temperature}",
        learning_starts=settings.learning_starts,
        policy_kwargs=policy_kwargs,
        seed=settings.seed,
        device="cpu",
        verbose=0,
    )


def _make_vec_env(settings: SACSettings) -> Any:
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecMonitor

    fns = [env_factory(settings, i) for i in range(settings.n_envs)]
    vec = SubprocVecEnv(fns) if settings.n_envs > 1 else DummyVecEnv(fns)
    vec.seed(settings.seed)
    return VecMonitor(vec, info_keywords=("outcome",))


def _read_json(path: Path) -> dict[str, Any] | None:
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ConfigError(f"{path}: expected a JSON file written by training, got {e}") from None
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a JSON object, got {type(data).__name__}")
    return data


def _write_json(path: Path, data: dict[str, Any]) -> None:
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=1, sort_keys=True), encoding="utf-8")
    tmp.replace(path)


MONITOR_FIELDS = ("step", "r", "l", "outcome")


def _append_monitor(path: Path, rows: list[dict[str, Any]]) -> None:
    new = not path.is_file()
    with path.open("a", encoding="utf-8", newline="") as f:
        w = csv.DictWriter(f, fieldnames=MONITOR_FIELDS)
        if new:
            w.writeheader()
        w.writerows(rows)


def _trim_monitor(path: Path, steps: int) -> None:
    """Drop episodes that end past ``steps`` (written before a checkpoint that was lost)."""
    rows = [r for r in read_monitor(path) if int(r["step"]) <= steps]
    path.unlink(missing_ok=True)
    if rows:
        _append_monitor(path, rows)


#: the replay buffer of an image run, in chunks appended at each checkpoint (a whole pickle of
#: SAC-SV's 50 000 image pairs is ~10 GB, rewritten every checkpoint)
CHUNKS = "replay_chunks"
_BUFFER_FIELDS = ("actions", "rewards", "dones", "timeouts")


def _buffer_pos(buf: Any) -> int:
    return int(buf.buffer_size if buf.full else buf.pos)


def save_buffer(model: Any, out: Path, chunked: bool, state: dict[str, Any]) -> dict[str, Any]:
    """Save the replay buffer: a pickle (SB3's), or for ``chunked`` the transitions since the
    last save as one more compressed chunk (``state`` says what is saved; returned updated).
    A buffer that wrapped around is saved whole (its old chunks would be stale)."""
    buf = model.replay_buffer
    if not chunked or buf.full:
        tmp = out / (REPLAY + ".tmp")
        model.save_replay_buffer(tmp)
        tmp.replace(out / REPLAY)
        return {"kind": "pickle"}
    folder = out / CHUNKS
    folder.mkdir(exist_ok=True)
    chunks = list(state.get("chunks", [])) if state.get("kind") == "chunks" else []
    start = chunks[-1]["end"] if chunks else 0
    pos = _buffer_pos(buf)
    if pos > start:
        arrays: dict[str, np.ndarray] = {}
        for k, v in buf.observations.items():
            arrays[f"obs.{k}"] = v[start:pos]
            arrays[f"next.{k}"] = buf.next_observations[k][start:pos]
        for name in _BUFFER_FIELDS:
            arrays[name] = getattr(buf, name)[start:pos]
        name = f"{len(chunks):04d}.npz"
        np.savez_compressed(folder / name, **arrays)  # type: ignore[arg-type]
        chunks.append({"file": name, "start": start, "end": pos})
    return {"kind": "chunks", "chunks": chunks}


def load_buffer(model: Any, out: Path, state: dict[str, Any]) -> None:
    """Fill the model's replay buffer from what :func:`save_buffer` wrote (``state``: the last
    checkpoint's; chunks written after it are ignored)."""
    if state.get("kind") != "chunks":
        model.load_replay_buffer(out / REPLAY)
        return
    buf = model.replay_buffer
    end = 0
    for c in state["chunks"]:
        path = out / CHUNKS / c["file"]
        if c["start"] != end or not path.is_file():
            raise ConfigError(f"replay buffer: chunk {path} missing or out of order")
        with np.load(path) as z:
            a, b = int(c["start"]), int(c["end"])
            for k in buf.observations:
                buf.observations[k][a:b] = z[f"obs.{k}"]
                buf.next_observations[k][a:b] = z[f"next.{k}"]
            for name in _BUFFER_FIELDS:
                getattr(buf, name)[a:b] = z[name]
        end = int(c["end"])
    buf.pos = end
    buf.full = False


def train(settings: SACSettings, folder: Path | str, *, log: Callable[[str], None] = print) -> Path:
    """Train (or resume training) into ``folder``; returns the final policy's path."""
    from stable_baselines3 import SAC
    from stable_baselines3.common.callbacks import BaseCallback

    out = Path(folder)
    if out.exists() and not out.is_dir():
        raise ConfigError(f"out: expected a folder, got a file {out}")
    out.mkdir(parents=True, exist_ok=True)
    from multipih.experiment.episode import git_revision
    from multipih.experiment.runner import code_fingerprint

    mine = settings.as_dict()
    code = code_fingerprint()
    want: dict[str, Any] = {
        "hash": settings.hash,
        "settings": mine,
        "code": code,
        "revision": git_revision(),
    }
    have = _read_json(out / SETTINGS)
    if have is not None and have.get("hash") == settings.hash and have.get("code") != code:
        raise ConfigError(
            f"out: {out} holds a training made with other code (the multipih package's "
            f"fingerprint {have.get('code')!r} at revision {have.get('revision')!r}, now "
            f"{code!r}): its checkpoint came from the old code; resume it with that code (a "
            "worktree of its revision) or use another folder"
        )
    if have is not None and have.get("hash") != settings.hash:
        old = have.get("settings", {})
        free = ("steps", "checkpoint_every")
        diff = sorted(k for k, v in mine.items() if k not in free and old.get(k) != v)
        raise ConfigError(
            f"out: {out} holds a training with other settings ({', '.join(diff) or 'unknown'}); "
            "use another folder"
        )
    _write_json(out / SETTINGS, want)
    progress = _read_json(out / PROGRESS) or {"steps": 0, "wall_s": 0.0}
    done = int(progress["steps"])
    monitor = out / MONITOR
    if done == 0 or not (out / CHECKPOINT).is_file():
        done = 0
        monitor.unlink(missing_ok=True)
    else:
        _trim_monitor(monitor, done)
    env = _make_vec_env(settings)
    if done:
        import torch

        torch.set_num_threads(1)
        custom = {}
        if settings.observation == "stereo":
            custom["policy_kwargs"] = make_model_kwargs(settings)
        model = SAC.load(out / CHECKPOINT, env=env, device="cpu", custom_objects=custom)
        load_buffer(model, out, dict(progress.get("buffer", {})))
        log(f"rl: resuming {out} at step {done} of {settings.steps}")
    else:
        model = make_model(settings, env)
    t_start = time.perf_counter()
    wall0 = float(progress.get("wall_s", 0.0))

    episodes: list[dict[str, Any]] = []
    chunked = settings.observation == "stereo"
    buffer = [dict(progress.get("buffer", {})) if done else {}]

    class Checkpoint(BaseCallback):  # type: ignore[misc]
        def _on_step(self) -> bool:
            n = int(self.model.num_timesteps)
            for info in self.locals.get("infos", ()):
                ep = info.get("episode")
                if ep is not None:
                    row = {"step": n, "r": ep["r"], "l": ep["l"], "outcome": info.get("outcome")}
                    episodes.append(row)
            return True

        def _on_rollout_end(self) -> None:
            # here, not in _on_step: SB3 stores a step's transition after _on_step, so the
            # buffer and the step count agree only once the rollout (one step for SAC) ended
            n = int(self.model.num_timesteps)
            if n % settings.checkpoint_every < settings.n_envs or n >= settings.steps:
                _append_monitor(monitor, episodes)
                episodes.clear()
                model: Any = self.model
                # the buffer, then the model (written aside and moved), then the progress that
                # names both: a stop in between resumes from the previous checkpoint
                buffer[0] = save_buffer(model, out, chunked, buffer[0])
                model.save(out / (CHECKPOINT + ".tmp.zip"))
                (out / (CHECKPOINT + ".tmp.zip")).replace(out / CHECKPOINT)
                wall = wall0 + time.perf_counter() - t_start
                _write_json(out / PROGRESS, {"steps": n, "wall_s": wall, "buffer": buffer[0]})
                log(f"rl: {n}/{settings.steps} steps, {wall:.0f} s wall")

    remaining = settings.steps - done
    if remaining > 0:
        model.learn(
            total_timesteps=remaining,
            callback=Checkpoint(),
            reset_num_timesteps=done == 0,
            progress_bar=False,
        )
    model.save(out / POLICY)
    env.close()
    plot_curve(monitor, out / CURVE, title=f"SAC-{settings.observation} on {settings.set_name}")
    return out / POLICY


def make_model_kwargs(settings: SACSettings) -> dict[str, Any]:
    """The policy kwargs a saved SAC-SV needs to load (its extractor class is built here)."""
    import torch

    return {
        "net_arch": list(settings.net_arch),
        "activation_fn": torch.nn.LeakyReLU,
        "features_extractor_class": stereo_extractor(),
        "share_features_extractor": True,
    }


def read_monitor(path: Path) -> list[dict[str, Any]]:
    """The monitor's episodes: ``step`` (at its end), return ``r``, length ``l``, ``outcome``."""
    if not path.is_file():
        return []
    with path.open(encoding="utf-8", newline="") as f:
        return [dict(row) for row in csv.DictReader(f)]


def plot_curve(monitor: Path, png: Path, *, title: str, window: int = 50) -> Path | None:
    """Episode return and success rate against training steps (rolling means)."""
    rows = read_monitor(monitor)
    if not rows:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = np.array([int(r["step"]) for r in rows])
    ret = np.array([float(r["r"]) for r in rows])
    ok = np.array([r.get("outcome") == "success" for r in rows], dtype=float)
    w = max(1, min(window, len(rows)))
    kern = np.ones(w) / w
    ret_m = np.convolve(ret, kern, mode="valid")
    ok_m = np.convolve(ok, kern, mode="valid")
    x = steps[w - 1 :]
    fig, ax = plt.subplots(figsize=(7.0, 3.6), constrained_layout=True)
    ax.plot(x, ret_m, color="tab:blue", label=f"return (mean of {w} episodes)")
    ax.set_xlabel("training steps")
    ax.set_ylabel("episode return", color="tab:blue")
    ax2 = ax.twinx()
    ax2.plot(x, 100.0 * ok_m, color="tab:green", label="success rate")
    ax2.set_ylabel("success rate [%]", color="tab:green")
    ax2.set_ylim(-2, 102)
    ax.set_title(title)
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png
