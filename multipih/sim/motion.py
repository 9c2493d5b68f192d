"""Jerk-limited free-space moves of the nominal peg frame, planned with ruckig.

A move from ``T_start`` to ``T_goal`` is one synchronised 6-DoF ruckig trajectory over the
position (3) and the rotation vector of ``R_start^T R_goal`` (3), so the orientation turns about
one fixed axis. ``CartesianMove.targets(dt)`` yields one :class:`PoseTarget` per control period,
ready for ``Sim.step``.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import ruckig

from multipih._validate import check_positive
from multipih.exceptions import ConfigError, MultipihError
from multipih.geometry.transforms import make_T, so3_exp, so3_log
from multipih.sim.types import PoseTarget


@dataclass(frozen=True)
class MotionLimits:
    """Per-axis limits of a free-space move (linear [m/s, m/s², m/s³], angular [rad/s, ...])."""

    v_lin: float = 0.05
    a_lin: float = 0.5
    j_lin: float = 5.0
    v_rot: float = 0.5
    a_rot: float = 5.0
    j_rot: float = 50.0

    def __post_init__(self) -> None:
        for f in ("v_lin", "a_lin", "j_lin", "v_rot", "a_rot", "j_rot"):
            check_positive(f, getattr(self, f))


class CartesianMove:
    """A planned move; sample it with :meth:`pose_at` or iterate :meth:`targets`."""

    def __init__(
        self, T_start: np.ndarray, T_goal: np.ndarray, limits: MotionLimits | None = None
    ) -> None:
        lim = limits or MotionLimits()
        self.T_start = np.array(T_start, dtype=float)
        self.T_goal = np.array(T_goal, dtype=float)
        for name, T in (("T_start", self.T_start), ("T_goal", self.T_goal)):
            if T.shape != (4, 4) or not np.all(np.isfinite(T)):
                raise ConfigError(f"{name}: expected a finite 4x4 pose, got shape {T.shape}")
        rotvec = so3_log(self.T_start[:3, :3].T @ self.T_goal[:3, :3])
        inp = ruckig.InputParameter(6)
        inp.current_position = [*self.T_start[:3, 3].tolist(), 0.0, 0.0, 0.0]
        inp.current_velocity = [0.0] * 6
        inp.current_acceleration = [0.0] * 6
        inp.target_position = [*self.T_goal[:3, 3].tolist(), *rotvec.tolist()]
        inp.target_velocity = [0.0] * 6
        inp.target_acceleration = [0.0] * 6
        inp.max_velocity = [lim.v_lin] * 3 + [lim.v_rot] * 3
        inp.max_acceleration = [lim.a_lin] * 3 + [lim.a_rot] * 3
        inp.max_jerk = [lim.j_lin] * 3 + [lim.j_rot] * 3
        self._traj = ruckig.Trajectory(6)
        result = ruckig.Ruckig(6).calculate(inp, self._traj)
        if result not in (ruckig.Result.Working, ruckig.Result.Finished):
            raise MultipihError(f"ruckig could not plan the move: {result}")
        self.duration_s = float(self._traj.duration)

    def pose_at(self, t_s: float) -> np.ndarray:
        t = min(max(t_s, 0.0), self.duration_s)
        pos, _, _ = self._traj.at_time(t)
        p = np.asarray(pos, dtype=float)
        return make_T(self.T_start[:3, :3] @ so3_exp(p[3:]), p[:3])

    def targets(self, dt_s: float) -> Iterator[PoseTarget]:
        """One target per control period, ending exactly at the goal."""
        n = int(np.ceil(self.duration_s / dt_s - 1e-9))
        for k in range(1, n + 1):
            yield PoseTarget(self.pose_at(k * dt_s))
