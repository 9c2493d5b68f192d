"""Stage 3's own completion rule: when the robot says the pegs are in, from measurements only.

A cell cannot ask the simulator whether the pegs reached full depth. It knows the hole plate's
top face (its nominal pose), where the peg roots are (its encoders: O_p̄ is the peg plate's
underside between the roots, so it meets the top face at full depth) and the F/T reading. The
peg plate bottoms out on the hole plate's top face at the end of the stroke (the holes are at
least ``l`` deep), so the insertion is complete when, for ``window_s`` without a break,

1. **depth**: O_p̄ is at most ``depth_tol_m`` above the top face (nominal hole frame {h}: its
   origin is on the top face, its Z the hole axis);
2. **pressing**: the axial reading f_z (pushing, in the controller's frame), averaged over the
   window, is at least ``min_force_n`` — the plate is pressed against something, not hanging in
   free space (the average: a force loop pressing a stiff plate on a plate chatters, the
   reading swings between 0 and 3× the wanted force from one 0.1 s to the next);
3. **still**: O_p̄ moved along Z_h by less than ``still_m`` and the flange turned by less than
   ``still_rad`` over the window — the stroke has stopped at the bottom (a plate still sliding
   in is not done) and the plate lies flat (a plate that lands with a residual tilt touches the
   top face with one edge first, O_p̄ already within the tolerance, and rotates flat at ~1°/s
   under the impedance: on Q2, 0.45° of tilt left the far pegs 0.3 mm short while O_p̄ was
   0.1 mm above the face).

The depth tolerance is the cell's full-depth tolerance plus the tolerance of the hole plate's
height in the belief (0 in the packaged scenarios: they draw no height error); the default,
0.2 mm, is the scoring's full-depth tolerance (``SimConfig.success_tolerance_m``). The episode
then scores the claim against the truth (:meth:`multipih.sim.Sim.declare_inserted`): a claim
with a peg short of full depth is a failure, ``false_completion``.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from multipih._validate import check_positive
from multipih.geometry.transforms import inv_T
from multipih.sim.types import Observation


@dataclass(frozen=True)
class CompletionConfig:
    """When stage 3 declares the insertion complete (see the module docstring).

    Attributes:
        depth_tol_m: O_p̄ at most this above the hole plate's top face [m].
        min_force_n: the window's mean axial reading at least this [N] (stage 3 presses with
            5 N).
        window_s: all three conditions held this long without a break [s].
        still_m: O_p̄ moved along the hole axis by less than this over the window [m].
        still_rad: the flange turned by less than this over the window [rad] (flat on the
            face, the force loop's chatter turns it back and forth by ~0.01°).
    """

    depth_tol_m: float = 2e-4
    min_force_n: float = 3.0
    window_s: float = 0.2
    still_m: float = 5e-5
    still_rad: float = 1e-3

    def __post_init__(self) -> None:
        for name in ("depth_tol_m", "min_force_n", "window_s", "still_m", "still_rad"):
            check_positive(name, getattr(self, name))


class CompletionDetector:
    """Watches stage 3's measurements and says when the insertion is complete.

    Args:
        config: the rule's thresholds.
        T_world_h: the nominal hole frame (origin on the top face, Z the hole axis).
        dt_s: the control period [s].
    """

    def __init__(self, config: CompletionConfig, T_world_h: np.ndarray, dt_s: float) -> None:
        self.config = config
        self._T_h_world = inv_T(np.asarray(T_world_h, dtype=float))
        self._n = max(1, round(config.window_s / check_positive("dt_s", dt_s)))
        self.reset()

    def reset(self) -> None:
        self._heights: deque[float] = deque(maxlen=self._n + 1)
        self._forces: deque[float] = deque(maxlen=self._n + 1)
        # the window's flange orientations, a ring of flattened 3x3s (the oldest at _i_rot when
        # full): the "still" test compares them all with the oldest in one product per step
        self._rot = np.empty((self._n + 1, 9))
        self._n_rot = 0
        self._i_rot = 0
        self.complete = False
        self.height_m = float("nan")

    def _clear(self) -> None:
        self._heights.clear()
        self._forces.clear()
        self._n_rot = 0
        self._i_rot = 0

    def update(self, obs: Observation, f_axial_n: float) -> bool:
        """Feed one period (the measured pose and the axial reading, > 0 pushing); True once
        the rule has held for the whole window (and from then on)."""
        if self.complete:
            return True
        c = self.config
        p = obs.T_world_pbar[:3, 3]
        h = float(self._T_h_world[2, :3] @ p + self._T_h_world[2, 3])
        self.height_m = h
        if h > c.depth_tol_m:
            self._clear()
            return False
        self._heights.append(h)
        self._forces.append(float(f_axial_n))
        cap = self._rot.shape[0]
        self._rot[self._i_rot] = obs.T_world_pbar[:3, :3].ravel()
        self._i_rot = (self._i_rot + 1) % cap
        self._n_rot = min(self._n_rot + 1, cap)
        if len(self._heights) <= self._n:
            return False
        still = max(self._heights) - min(self._heights) < c.still_m
        if still:
            # the largest turn from the window's first orientation: cos from the trace (each
            # row's sum is np.sum of that 3x3's products, the same nine-element reduction)
            R0 = self._rot[self._i_rot if self._n_rot == cap else 0]
            traces = (self._rot[: self._n_rot] * R0).sum(axis=1)
            cos_min = float((0.5 * (traces - 1.0)).min())
            still = cos_min > math.cos(c.still_rad)
        pressing = sum(self._forces) / len(self._forces) >= c.min_force_n
        self.complete = still and pressing
        return self.complete
