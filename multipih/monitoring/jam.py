"""Jam detection for stage 3: a plate that presses without going down, short of the bottom.

Stage 3's force loop holds the axial reading near its 5 N press. A plate wedged in its holes (a
tilted plate on two-point contacts, a far peg on a rim) keeps that press and stops: the stroke
ends there until the time limit. :class:`JamDetector` watches what the cell measures — the
height of O_p̄ above the nominal top face (encoders and the nominal hole frame) and the axial
reading — and, when given, the contact-state monitor's state; it says *jammed* when, over a
whole ``window_s`` without a break,

1. **pressing**: the window's mean axial reading is at least ``min_force_n``;
2. **stalled**: O_p̄ moved along the hole axis by less than ``max_progress_m``;
3. **short of the bottom**: O_p̄ is at least ``min_height_m`` above the top face (at the bottom
   the same press and stall are the completion rule's, :mod:`multipih.control.completion`);
4. and, with a monitor, its state is one of ``states`` (by default ``touch`` and ``tilted``:
   a peg on a rim, the tilted partial insertion; not ``aligned`` sliding or ``seated``).

The strategy (``StrategyConfig.jam``, off by default) then backs off — lifts the plate by
``backoff_m`` at the approach speed and comes down guarded again
(:meth:`~multipih.control.insertion.InsertionController.back_off`) — at most ``max_retries``
times an episode.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from multipih._validate import check_positive
from multipih.exceptions import ConfigError
from multipih.geometry.transforms import inv_T
from multipih.monitoring.labels import STATE_NAMES
from multipih.sim.types import Observation


@dataclass(frozen=True)
class JamConfig:
    """When stage 3 counts as jammed, and how it backs off (module docstring).

    Attributes:
        window_s: the conditions held this long without a break [s].
        min_force_n: the window's mean axial reading at least this [N].
        max_progress_m: O_p̄ moved along the hole axis by less than this over the window [m].
        min_height_m: O_p̄ at least this above the hole plate's top face [m].
        states: the monitor's states that count (names of ``ContactState``); ignored without
            a monitor.
        backoff_m: how far the plate is lifted along the hole axis [m].
        max_retries: back-offs per episode at most.
    """

    window_s: float = 1.0
    min_force_n: float = 3.0
    max_progress_m: float = 5e-5
    min_height_m: float = 1e-3
    states: tuple[str, ...] = ("touch", "tilted")
    backoff_m: float = 1e-3
    max_retries: int = 2

    def __post_init__(self) -> None:
        for name in ("window_s", "min_force_n", "max_progress_m", "min_height_m", "backoff_m"):
            check_positive(name, getattr(self, name))
        if not isinstance(self.max_retries, int) or isinstance(self.max_retries, bool):
            raise ConfigError(f"max_retries: expected an int >= 0, got {self.max_retries!r}")
        if self.max_retries < 0:
            raise ConfigError(f"max_retries: expected an int >= 0, got {self.max_retries!r}")
        states = tuple(self.states)
        bad = [s for s in states if s not in STATE_NAMES]
        if not states or bad:
            raise ConfigError(
                f"states: expected one or more of {list(STATE_NAMES)}, got {list(self.states)!r}"
            )
        object.__setattr__(self, "states", states)


class JamDetector:
    """Watches stage 3's measurements and says when the plate is jammed.

    Args:
        config: the thresholds.
        T_world_h: the nominal hole frame (origin on the top face, Z the hole axis).
        dt_s: the control period [s].
    """

    def __init__(self, config: JamConfig, T_world_h: np.ndarray, dt_s: float) -> None:
        self.config = config
        self._T_h_world = inv_T(np.asarray(T_world_h, dtype=float))
        self._n = max(1, round(config.window_s / check_positive("dt_s", dt_s)))
        self.reset()

    def reset(self) -> None:
        """Forget the window (after a back-off, or a new episode)."""
        self._heights: deque[float] = deque(maxlen=self._n)
        self._forces: deque[float] = deque(maxlen=self._n)
        self.height_m = math.nan

    def update(self, obs: Observation, f_axial_n: float, state: str | None = None) -> bool:
        """Feed one period (the measured pose, the axial reading > 0 pushing, the monitor's
        state name or None); True when the window says jammed."""
        c = self.config
        p = obs.T_world_pbar[:3, 3]
        h = float(self._T_h_world[2, :3] @ p + self._T_h_world[2, 3])
        self.height_m = h
        if h < c.min_height_m or (state is not None and state not in c.states):
            self._heights.clear()
            self._forces.clear()
            return False
        self._heights.append(h)
        self._forces.append(float(f_axial_n))
        if len(self._heights) < self._n:
            return False
        stalled = max(self._heights) - min(self._heights) < c.max_progress_m
        pressing = sum(self._forces) / len(self._forces) >= c.min_force_n
        return stalled and pressing
