"""Trained SAC policies as methods of ``multipih experiment robustness``: ``sac_force`` and
``sac_sv`` (seed 004's SAC-Force and SAC-SV rows).

A policy folder is what ``multipih rl train --out DIR`` wrote (``settings.json``,
``policy.zip``); ``experiment robustness --policies ROOT`` looks for ``ROOT/sac_force`` and
``ROOT/sac_sv``. A trial: the paired hole plate of the scenario and seed
(:func:`multipih.experiment.robustness.paired_hole_pose`, the plate every method meets), the
start 2 mm above the nominal assembly pose without noise, the policy's deterministic action each
10 Hz step until the episode ends; ``success`` is the simulator's truth (every pin at full
depth), ``assembly_time_s`` the simulated time then.
"""

from __future__ import annotations

import hashlib
import json
import math
import time
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import ConfigError
from multipih.geometry import PegHoleSet, load_set
from multipih.rl.env import InsertionEnv, InsertionEnvConfig
from multipih.rl.train import POLICY, SETTINGS, SACSettings

#: method name -> the observation it was trained on
RL_METHODS = {"sac_force": "force", "sac_sv": "stereo"}

_CACHE: dict[tuple[str, str], tuple[Any, InsertionEnv]] = {}


def policy_folder(root: Path | str, method: str) -> Path:
    if method not in RL_METHODS:
        raise ConfigError(f"method: expected one of {list(RL_METHODS)}, got {method!r}")
    return Path(root) / method


def policy_settings(folder: Path) -> SACSettings:
    """The training settings of a policy folder (a clear error when it is not one)."""
    path = folder / SETTINGS
    if not (folder / POLICY).is_file() or not path.is_file():
        raise ConfigError(
            f"policies: expected a finished training in {folder} ({POLICY} and {SETTINGS}, "
            "from multipih rl train), got none"
        )
    try:
        data = json.loads(path.read_text(encoding="utf-8"))["settings"]
        data["net_arch"] = tuple(data["net_arch"])
        return SACSettings(**data)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, KeyError, TypeError) as e:
        raise ConfigError(f"policies: {path} is not a training's settings file ({e})") from None


def why_not(root: Path | str | None, method: str, peg_set: PegHoleSet) -> str:
    """ "" when ``root`` holds a policy of ``method`` trained on ``peg_set``, else why not."""
    if root is None:
        return "no --policies given"
    folder = policy_folder(root, method)
    try:
        s = policy_settings(folder)
    except ConfigError as e:
        return str(e)
    if s.observation != RL_METHODS[method]:
        return f"{folder} was trained on {s.observation!r} observations"
    trained = load_set(s.set_name).name
    if trained != peg_set.name:
        return f"the policy in {folder} was trained on {trained}, not {peg_set.name}"
    return ""


def fingerprint(root: Path | str, method: str) -> str:
    """A short hash of a policy's weights file (stored with the robustness folder's settings:
    a resume with another policy is refused)."""
    data = (policy_folder(root, method) / POLICY).read_bytes()
    return hashlib.sha256(data).hexdigest()[:16]


def _model_and_env(root: str, method: str, drive: str) -> tuple[Any, InsertionEnv]:
    key = (str(Path(root).resolve()), method)
    if key not in _CACHE:
        import torch
        from stable_baselines3 import SAC

        torch.set_num_threads(1)
        folder = policy_folder(root, method)
        s = policy_settings(folder)
        custom: dict[str, Any] = {}
        if s.observation == "stereo":
            from multipih.rl.train import make_model_kwargs

            custom["policy_kwargs"] = make_model_kwargs(s)
        model = SAC.load(folder / POLICY, device="cpu", custom_objects=custom)
        env = InsertionEnv(
            InsertionEnvConfig(set_name=s.set_name, observation=s.observation, drive=drive)
        )
        _CACHE.clear()
        _CACHE[key] = (model, env)
    return _CACHE[key]


def rl_trial(spec: dict[str, Any]) -> dict[str, Any]:
    """One robustness trial of a trained policy (``spec["policies"]`` its root folder)."""
    from multipih.experiment.robustness import paired_hole_pose

    model, env = _model_and_env(spec["policies"], spec["method"], spec["drive"])
    peg_set = env.peg_set
    hole = paired_hole_pose(peg_set, spec["scenario"], spec["seed"], spec["tilt_spread_deg"])
    t0 = time.perf_counter()
    obs, info = env.reset(seed=int(spec["seed"]), options={"hole_pose": hole})
    ret, steps = 0.0, 0
    while True:
        action, _ = model.predict(obs, deterministic=True)
        obs, r, term, trunc, info = env.step(np.asarray(action))
        ret += float(r)
        steps += 1
        if term or trunc:
            break
    success = info["outcome"] == "success"
    return {
        "success": success,
        "assembly_time_s": float(info["t_s"]) if success else math.nan,
        "failure_reason": "" if success else str(info["outcome"]),
        "steps": steps,
        "return": ret,
        "wall_s": time.perf_counter() - t0,
    }
