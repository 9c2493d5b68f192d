"""Seed 004's reinforcement-learning baselines (the optional extra ``multipih[rl]``).

- :class:`InsertionEnv` / :class:`InsertionEnvConfig`: seed 004's task as a gymnasium
  environment over the simulator (F/T or two tool-camera observations);
- :mod:`multipih.rl.train`: Soft Actor-Critic (Stable-Baselines3) with seed 004's Table 1
  hyperparameters, SAC-Force and SAC-SV (two CNN encoders), resumable;
- :mod:`multipih.rl.evaluate`: trained policies as methods of ``multipih experiment
  robustness``.

Needs ``pip install -e ".[rl]"`` (gymnasium, stable-baselines3, torch 2.13.0 CPU).
"""

from __future__ import annotations

try:
    import gymnasium as _gym  # noqa: F401
except ImportError as e:  # pragma: no cover - the extra is not installed
    from multipih.exceptions import ConfigError

    raise ConfigError(
        'multipih.rl: expected the optional extra (pip install -e ".[rl]"), '
        f"got an import error: {e}"
    ) from None

from multipih.rl.env import OBSERVATIONS, InsertionEnv, InsertionEnvConfig

__all__ = ["OBSERVATIONS", "InsertionEnv", "InsertionEnvConfig"]
