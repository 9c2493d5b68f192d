"""The contact-state monitor in the control loop: one measurement in, the state and its
probabilities out, every control step.

:class:`OnlineMonitor` wraps a fitted per-step monitor (the joint EM-GMM of
:mod:`multipih.monitoring.gmm`, loaded from its plain-array file) and the cell's *nominal* hole
frame (the pose signals are the part's measured pose in it: what the cell knows). Per step it
computes seed 000's twelve signals (:func:`multipih.monitoring.features.signals`), the
log-likelihood of each fitted state and the posterior.

**The forward filter** (``dwell_s``): a per-sample classifier forgets everything between steps;
contact states of an insertion last tenths of a second, not 2 ms. With ``dwell_s`` set the
posterior is propagated through a sticky Markov chain before each step's likelihood is applied
(an HMM's forward recursion): stay with probability ``1 − dt/dwell_s``, move to any other fitted
state with the rest shared equally. ``dwell_s`` is the expected time in one state that the prior
assumes — not the shortest state the monitor can see: a state whose likelihood dominates for a
few steps still takes over (the filter delays a change by about ``log(ratio)/log-likelihood
gap`` steps). ``dwell_s=None`` is the per-sample classifier of the paper.

**The believed frame.** A monitor fitted with its tilts in the believed peg frame
(``GMMMonitor(frame="believed")``, :mod:`multipih.monitoring.features`) needs the grasp tilt the
cell believes at each step: :meth:`OnlineMonitor.set_grasp_tilt` (θ₀ from the start, stage 2's
θ̂ once it has one); stepping it without one is a ConfigError.

The monitor never drives the strategy unless the strategy is given it (jam detection); it only
reads the observation.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from multipih._validate import check_positive
from multipih.exceptions import ConfigError
from multipih.geometry.transforms import inv_T
from multipih.monitoring.features import N_SIGNALS, signals_in
from multipih.monitoring.gmm import GMMMonitor
from multipih.monitoring.labels import STATE_NAMES, ContactState
from multipih.sim.types import Observation

N_STATES = len(STATE_NAMES)
#: the packaged monitors (``<set>.npz``, from ``multipih experiment monitoring``)
MONITORS = Path(__file__).resolve().parent.parent / "data" / "monitors"


def packaged_monitor(set_name: str, root: Path = MONITORS) -> Path:
    """The packaged monitor file of a set, or a ConfigError saying there is none."""
    path = Path(root) / f"{set_name}.npz"
    if not path.is_file():
        have = sorted(p.stem for p in Path(root).glob("*.npz")) if Path(root).is_dir() else []
        raise ConfigError(
            f"monitor: expected a packaged monitor for set {set_name!r} (one of "
            f"{', '.join(have) or 'none'}), got none; train one with `multipih experiment "
            "monitoring` and pass its monitor_<set>.npz"
        )
    return path


@dataclass(frozen=True)
class MonitorReading:
    """One step's output: the most probable state and the posterior over every
    :class:`ContactState` (zeros for states the monitor was not fitted on)."""

    t_s: float
    state: ContactState
    proba: np.ndarray = field(repr=False)


@dataclass(frozen=True)
class OnlineMonitorConfig:
    """``dt_s``: the control period the monitor is stepped at [s]; ``dwell_s``: the forward
    filter's expected time in a state [s] (None: no filter, the per-sample classifier)."""

    dt_s: float = 0.002
    dwell_s: float | None = 0.2

    def __post_init__(self) -> None:
        check_positive("dt_s", self.dt_s)
        if self.dwell_s is not None:
            check_positive("dwell_s", self.dwell_s)
            if self.dwell_s <= self.dt_s:
                raise ConfigError(
                    f"dwell_s: expected more than dt_s = {self.dt_s} s (a state lasts at least "
                    f"one step), got {self.dwell_s}"
                )

    @property
    def stay_probability(self) -> float | None:
        return None if self.dwell_s is None else 1.0 - self.dt_s / self.dwell_s


class OnlineMonitor:
    """A fitted monitor stepped once per control step (see the module docstring)."""

    def __init__(
        self,
        model: GMMMonitor,
        T_world_h: np.ndarray,
        config: OnlineMonitorConfig | None = None,
    ) -> None:
        states = model._need_fit()
        if model.n_inputs != N_SIGNALS:
            raise ConfigError(
                f"model: expected a monitor of the {N_SIGNALS} signals, got one of {model.n_inputs}"
            )
        T = np.asarray(T_world_h, dtype=float)
        if T.shape != (4, 4) or not np.all(np.isfinite(T)):
            raise ConfigError(f"T_world_h: expected a finite 4x4 pose, got shape {T.shape}")
        self.model = model
        self.config = config or OnlineMonitorConfig()
        self.T_world_h = T
        self._T_h_world = inv_T(T)
        self.states = np.asarray(states, dtype=np.int64)
        n = len(self.states)
        p = self.config.stay_probability
        if p is None or n == 1:
            self._A: np.ndarray | None = None
        else:
            A = np.full((n, n), (1.0 - p) / (n - 1))
            np.fill_diagonal(A, p)
            self._A = A
        self._alpha = np.full(n, 1.0 / n)
        self._x = np.empty(N_SIGNALS)
        self.readings = 0
        self._theta_b: float | None = None

    @classmethod
    def load(
        cls,
        path: str | os.PathLike[str],
        T_world_h: np.ndarray,
        config: OnlineMonitorConfig | None = None,
    ) -> OnlineMonitor:
        return cls(GMMMonitor.load(Path(path)), T_world_h, config)

    def reset(self) -> None:
        """A new episode: the uniform prior, and no grasp tilt until one is set."""
        n = len(self.states)
        self._alpha = np.full(n, 1.0 / n)
        self.readings = 0
        self._theta_b = None

    @property
    def needs_grasp_tilt(self) -> bool:
        """The model reads the believed peg frame's tilts (:meth:`set_grasp_tilt`)."""
        return self.model.frame == "believed"

    def set_grasp_tilt(self, theta_rad: float) -> None:
        """The grasp tilt the cell believes now, θ_b [rad] (θ₀, then stage 2's θ̂)."""
        t = float(theta_rad)
        if not math.isfinite(t):
            raise ConfigError(f"theta_rad: expected a finite angle [rad], got {theta_rad!r}")
        self._theta_b = t

    def signals(self, obs: Observation) -> np.ndarray:
        """Seed 000's twelve signals of ``obs`` (as :func:`multipih.monitoring.signals`), the
        tilts in the model's frame."""
        if not self.needs_grasp_tilt:
            return signals_in(obs, self._T_h_world, self._x)
        if self._theta_b is None:
            raise ConfigError(
                "grasp tilt: this monitor reads the believed peg frame; call "
                "set_grasp_tilt(θ_b) first (θ₀, then stage 2's θ̂)"
            )
        return signals_in(obs, self._T_h_world, self._x, self._theta_b)

    def update(self, obs: Observation) -> MonitorReading:
        """Read one observation; the state after it."""
        return self.update_signals(self.signals(obs), obs.t_s)

    def update_signals(self, x: np.ndarray, t_s: float) -> MonitorReading:
        """The same from the twelve signals of one step (recorded data)."""
        if not np.isfinite(x).all():
            # a faulty reading says nothing about the state: keep the belief, do not update
            return self._reading(t_s)
        ll = self.model.log_likelihood(x[None, :])[0]
        # the forward recursion in probabilities (6 states: no underflow once normalised)
        w = np.exp(ll - ll.max())
        if self._A is not None and self.readings:
            w *= self._alpha @ self._A
        total = float(w.sum())
        if total > 0.0:
            self._alpha = w / total
        else:  # the prior and this step disagree beyond float range: this step decides
            self._alpha = np.exp(ll - ll.max())
            self._alpha /= self._alpha.sum()
        self.readings += 1
        return self._reading(t_s)

    def _reading(self, t_s: float) -> MonitorReading:
        post = self._alpha
        proba = np.zeros(N_STATES)
        proba[self.states] = post
        return MonitorReading(float(t_s), ContactState(int(self.states[int(post.argmax())])), proba)
