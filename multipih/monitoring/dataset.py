"""A labelled data set for contact-state monitors: whole-strategy episodes, per step the twelve
signals (measurements only) and the true contact state (the simulator's truth).

One episode is one honest pipeline episode (recorded by
:func:`multipih.experiment.monitoring.record_episode`: the truth drawn around the cell's belief,
the three-stage strategy, sensor noise on). Every ``every``-th control step (default 5: 100 Hz)
it records :func:`multipih.monitoring.signals` — the measured wrench
and the measured pose through the nominal grasp in the nominal hole frame — and
:func:`multipih.monitoring.label_state` of the ground truth with its contacts, plus the
strategy's stage. The arrays of an episode go to one ``.npz`` (plain arrays with provenance).

Splits are **by episode** (:func:`split_by_episode`): the test episodes are never seen in
training. A split by sample (:func:`split_by_sample`) leaks through the signals'
autocorrelation — 10 ms apart, two samples are nearly the same — and is reported beside it only
to show the difference.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from multipih.exceptions import ConfigError, DataFormatError
from multipih.monitoring._npz import load_arrays, save_arrays
from multipih.monitoring.features import N_SIGNALS, POSE_FRAMES, in_believed_frame

_FORMAT = "multipih-monitoring-episode"
#: version 2 adds ``theta_belief_rad``; version 1 files (without it) still load
_VERSION = 2
_READ_VERSIONS = (1, 2)


@dataclass(frozen=True)
class LabelledEpisode:
    """One episode's samples.

    Attributes:
        X: the twelve signals per recorded step, shape (N, 12).
        y: the true contact state per step (``ContactState`` values), shape (N,).
        t_s: simulated time per step [s].
        stage: the strategy's stage per step (0 stage 1, 1 stage 2, 2 stage 3, 3 other).
        set_name, seed, success: the episode's set, seed and outcome.
        theta_belief_rad: per step the grasp tilt the cell believed (θ₀, then stage 2's θ̂)
            [rad], for the believed-frame signals (:meth:`in_frame`); None in episodes
            recorded before it was kept (format version 1).
    """

    X: np.ndarray
    y: np.ndarray
    t_s: np.ndarray
    stage: np.ndarray
    set_name: str
    seed: int
    success: bool
    theta_belief_rad: np.ndarray | None = None

    def in_frame(self, frame: str) -> np.ndarray:
        """The signals with the tilts in ``frame`` (:data:`~multipih.monitoring.features.
        POSE_FRAMES`): ``"pbar"`` as recorded, ``"believed"`` from ``theta_belief_rad``."""
        if frame == "pbar":
            return self.X
        if frame != "believed":
            raise ConfigError(f"frame: expected one of {list(POSE_FRAMES)}, got {frame!r}")
        if self.theta_belief_rad is None:
            raise DataFormatError(
                f"episode {self.set_name} seed {self.seed}: recorded without the believed grasp "
                "tilt (format version 1): record it again for the believed frame"
            )
        return in_believed_frame(self.X, self.theta_belief_rad)

    def save(self, path: str | os.PathLike[str]) -> Path:
        arrays = {
            "X": self.X.astype(np.float32),
            "y": self.y.astype(np.int8),
            "t_s": self.t_s,
            "stage": self.stage.astype(np.int8),
            "set_name": np.array(self.set_name),
            "seed": np.array(self.seed),
            "success": np.array(self.success),
        }
        if self.theta_belief_rad is not None:
            arrays["theta_belief_rad"] = np.asarray(self.theta_belief_rad, dtype=float)
        return save_arrays(path, _FORMAT, _VERSION, arrays)

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> LabelledEpisode:
        p = Path(path)
        d = load_arrays(p, _FORMAT, _READ_VERSIONS, "a monitoring episode")
        try:
            ep = cls(
                X=d["X"].astype(float),
                y=d["y"].astype(np.int64),
                t_s=d["t_s"].astype(float),
                stage=d["stage"].astype(np.int64),
                set_name=str(d["set_name"][()]),
                seed=int(d["seed"][()]),
                success=bool(d["success"][()]),
                theta_belief_rad=(
                    d["theta_belief_rad"].astype(float) if "theta_belief_rad" in d else None
                ),
            )
        except KeyError as exc:
            raise DataFormatError(f"{p}: missing array {exc}") from None
        if ep.X.ndim != 2 or ep.X.shape[1] != N_SIGNALS or ep.y.shape != (ep.X.shape[0],):
            raise DataFormatError(f"{p}: X {ep.X.shape} and y {ep.y.shape} do not match")
        if ep.theta_belief_rad is not None and ep.theta_belief_rad.shape != ep.y.shape:
            raise DataFormatError(
                f"{p}: theta_belief_rad {ep.theta_belief_rad.shape} and y {ep.y.shape} do not match"
            )
        return ep


def split_by_episode(
    n_episodes: int, test_fraction: float, seed: int
) -> tuple[np.ndarray, np.ndarray]:
    """Episode indices for training and testing (disjoint, seeded)."""
    if not 0.0 < test_fraction < 1.0:
        raise ConfigError(f"test_fraction: expected a value in (0, 1), got {test_fraction!r}")
    if n_episodes < 2:
        raise ConfigError(f"n_episodes: expected at least 2 episodes to split, got {n_episodes}")
    order = np.random.default_rng(seed).permutation(n_episodes)
    n_test = min(n_episodes - 1, max(1, round(test_fraction * n_episodes)))
    return np.sort(order[n_test:]), np.sort(order[:n_test])


def split_by_sample(
    n_samples: int, test_fraction: float, seed: int
) -> tuple[np.ndarray, np.ndarray]:
    """Sample indices for training and testing, ignoring episodes (leaks; for comparison)."""
    if not 0.0 < test_fraction < 1.0:
        raise ConfigError(f"test_fraction: expected a value in (0, 1), got {test_fraction!r}")
    order = np.random.default_rng(seed).permutation(n_samples)
    n_test = max(1, round(test_fraction * n_samples))
    return np.sort(order[n_test:]), np.sort(order[:n_test])


def per_state_sample(y: np.ndarray, n_per_state: int, seed: int) -> np.ndarray:
    """Indices of up to ``n_per_state`` samples of every state present (seed 000's protocol:
    250 test samples per state), seeded."""
    rng = np.random.default_rng(seed)
    idx = []
    for s in np.unique(y):
        where = np.flatnonzero(y == s)
        idx.append(rng.choice(where, size=min(n_per_state, where.size), replace=False))
    return np.sort(np.concatenate(idx)) if idx else np.zeros(0, dtype=np.int64)
