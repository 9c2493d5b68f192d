"""Jam detection for stage 3: a plate that presses without going down, short of the bottom.

Stage 3's force loop holds the axial reading near its 5 N press. A plate wedged in its holes (a
tilted plate on two-point contacts, a far peg on a rim) keeps that press and stops: the stroke
ends there until the time limit. :class:`JamDetector` watches what the cell measures — the
height of O_p̄ above the nominal top face (encoders and the nominal hole frame) and the axial
reading — and, when given, the contact-state monitor's state; it says *jammed* when, over a
whole ``window_s`` without a break,

1. **pressing**: the window's mean axial reading is at least ``min_force_n``;
2. **stalled**: O_p̄ moved along the hole axis by less than ``max_progress_m``, and the flange
   turned by less than ``max_turn_rad`` from the window's first orientation (a plate that
   presses at the entry while the impedance turns it upright is working, not jammed);
3. **in the holes, short of the bottom**: O_p̄ is at least ``min_depth_m`` below the start of
   the stroke (the pegs' length above the top face) and at least ``min_height_m`` above the top
   face (at the bottom the same press and stall are the completion rule's,
   :mod:`multipih.control.completion`);
4. and, with a monitor, its state is one of ``states`` (by default ``touch`` and ``tilted``:
   a peg on a rim, the tilted partial insertion; not ``aligned`` sliding or ``seated``).

(Measured with the first rule, without 2's turn and 3's depth: on Q3's pipeline seed 1013 it
fired 4 s into stage 3 with the tips on the top face — the tilted entry, pressing while it
turns — backed off twice and the episode timed out; without jam detection it inserts in
13.6 s. The entry is not a jam.)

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
        max_turn_rad: the flange turned by less than this over the window [rad].
        min_depth_m: O_p̄ at least this far below the stroke's start (the peg length above the
            top face) [m]: the pegs are that far in their holes.
        min_height_m: O_p̄ at least this above the hole plate's top face [m].
        states: the monitor's states that count (names of ``ContactState``); ignored without
            a monitor.
        backoff_m: how far the plate is lifted along the hole axis [m].
        max_retries: back-offs per episode at most.
    """

    window_s: float = 1.0
    min_force_n: float = 3.0
    max_progress_m: float = 5e-5
    max_turn_rad: float = 1e-3
    min_depth_m: float = 3e-3
    min_height_m: float = 1e-3
    states: tuple[str, ...] = ("touch", "tilted")
    backoff_m: float = 1e-3
    max_retries: int = 2

    def __post_init__(self) -> None:
        for name in (
            "window_s",
            "min_force_n",
            "max_progress_m",
            "max_turn_rad",
            "min_depth_m",
            "min_height_m",
            "backoff_m",
        ):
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
        stroke_m: the pegs' length: O_p̄'s height above the top face when the tips reach it [m].
    """

    def __init__(
        self, config: JamConfig, T_world_h: np.ndarray, dt_s: float, stroke_m: float
    ) -> None:
        self.config = config
        self._T_h_world = inv_T(np.asarray(T_world_h, dtype=float))
        self._n = max(1, round(config.window_s / check_positive("dt_s", dt_s)))
        self._max_height_m = check_positive("stroke_m", stroke_m) - config.min_depth_m
        self._cos_turn = math.cos(config.max_turn_rad)
        self.reset()

    def reset(self) -> None:
        """Forget the window (after a back-off, or a new episode)."""
        self._heights: deque[float] = deque(maxlen=self._n)
        self._forces: deque[float] = deque(maxlen=self._n)
        self._rotations: deque[np.ndarray] = deque(maxlen=self._n)
        self.height_m = math.nan

    def _clear(self) -> None:
        self._heights.clear()
        self._forces.clear()
        self._rotations.clear()

    def update(self, obs: Observation, f_axial_n: float, state: str | None = None) -> bool:
        """Feed one period (the measured pose, the axial reading > 0 pushing, the monitor's
        state name or None); True when the window says jammed."""
        c = self.config
        p = obs.T_world_pbar[:3, 3]
        h = float(self._T_h_world[2, :3] @ p + self._T_h_world[2, 3])
        self.height_m = h
        if (
            h < c.min_height_m
            or h > self._max_height_m
            or (state is not None and state not in c.states)
        ):
            self._clear()
            return False
        self._heights.append(h)
        self._forces.append(float(f_axial_n))
        self._rotations.append(obs.T_world_pbar[:3, :3].copy())
        if len(self._heights) < self._n:
            return False
        stalled = max(self._heights) - min(self._heights) < c.max_progress_m
        if stalled:  # and not turning: the newest orientation against the window's first
            cos_turn = 0.5 * (float(np.sum(self._rotations[0] * self._rotations[-1])) - 1.0)
            stalled = cos_turn > self._cos_turn
        pressing = sum(self._forces) / len(self._forces) >= c.min_force_n
        return stalled and pressing
