"""Task-space admittance in the nominal peg frame {p̄}, per axis.

The virtual dynamics, per axis i of (x, y, z, α, β, γ):

    M_i a_i + D_i v_i + K_i (x_i − x_d,i) = e_i,     e = clip(w - w_des, ±max_wrench_error)

where ``w`` is the F/T reading (the environment's push on the pegs) and ``w_des`` the wanted
reading: pressing down with 5 N means ``w_des = (0, 0, +5, 0, 0, 0)``. Moving along the error
nulls it: too little push from the environment (e < 0) moves the pegs towards it. ``x`` is the
offset from the pose at reset, in the commanded frame, and ``x_d`` the spring's rest offset
(:meth:`AdmittanceController.set_rest`; zero unless set: seed 004's eq. (6) moves it along a
trajectory); the command is the increment ``v Δt``
(rotations about {p̄}'s axes through O_p̄; a controller that wants another pivot maps the
velocity itself, see :mod:`multipih.control.contact_adjustment`).

Integration is semi-implicit Euler (velocity first, then position with the new velocity):

    v⁺ = v + Δt (e − D v − K (x − x_d)) / M,    x⁺ = x + Δt v⁺.

Per axis it is stable exactly when ``0 < (D/M) Δt < 2`` and ``(K/M) Δt² < 4 − 2 (D/M) Δt``
(Jury's test on its 2×2 update matrix, whose determinant is 1 − (D/M) Δt);
:meth:`AdmittanceConfig.check_stable` refuses anything outside with a margin. In contact the
environment's stiffness adds to K — a stiff contact needs a large D (force tracking: K = 0,
v ≈ e / D; the loop gain k_env Δt / D must stay below 1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from multipih._validate import as_vector, check_positive
from multipih.control.base import Controller
from multipih.exceptions import ConfigError, SensorError
from multipih.sim.types import Observation, PoseIncrement

#: stability margin of :meth:`AdmittanceConfig.check_stable` (fraction of the exact bounds)
STABILITY_MARGIN = 0.9
#: the largest velocity limit accepted: translations [m/s], rotations [rad/s] (a peg-in-hole
#: cell moves at mm/s; above these a limit is a typo, not a limit)
MAX_VEL_LIN_M_S = 1.0
MAX_VEL_ROT_RAD_S = 10.0
AXES = ("x", "y", "z", "α", "β", "γ")


@dataclass(frozen=True)
class AdmittanceConfig:
    """Per-axis admittance parameters (a scalar is broadcast to all six axes).

    Every gain goes through one path: a scalar or a 6-sequence becomes a read-only 6-vector.
    The defaults are seed 004's K = diag(1000, 1000, 1000, 20, 20, 20),
    M = diag(3, 3, 3, 0.04, 0.04, 0.04), ζ = 2.8.

    Attributes:
        mass: virtual inertia M [kg, kg·m²].
        stiffness: virtual stiffness K [N/m, N·m/rad]; 0 for pure force tracking.
        damping: virtual damping D [N·s/m, N·m·s/rad], >= 0, and > 0 where the stiffness is 0
            (force tracking settles at v = e / D); if ``None``, from ``damping_ratio``.
        damping_ratio: ζ, used where ``damping`` is ``None``: D = 2ζ√(MK) (needs K > 0).
        wrench_des: the wanted F/T reading [N, N·m].
        max_vel: velocity limit per axis [m/s, rad/s]; at most ``MAX_VEL_LIN_M_S`` = 1 m/s on
            the translations and ``MAX_VEL_ROT_RAD_S`` = 10 rad/s on the rotations.
        max_wrench_error: the force error is clipped to this per axis [N, N·m].
        dt_s: control period [s].
    """

    mass: object = (3.0, 3.0, 3.0, 0.04, 0.04, 0.04)
    stiffness: object = (1000.0, 1000.0, 1000.0, 20.0, 20.0, 20.0)
    damping: object | None = None
    damping_ratio: float = 2.8
    wrench_des: object = 0.0
    max_vel: object = (0.02, 0.02, 0.02, 0.2, 0.2, 0.2)
    max_wrench_error: object = (30.0, 30.0, 30.0, 3.0, 3.0, 3.0)
    dt_s: float = 0.002

    def __post_init__(self) -> None:
        M = as_vector("mass", self.mass, 6)
        K = as_vector("stiffness", self.stiffness, 6)
        if np.any(M <= 0):
            raise ConfigError(f"mass: expected values > 0, got {M.tolist()}")
        if np.any(K < 0):
            raise ConfigError(f"stiffness: expected values >= 0, got {K.tolist()}")
        if self.damping is None:
            check_positive("damping_ratio", self.damping_ratio)
            if np.any(K == 0):
                raise ConfigError(
                    "damping: expected explicit values where stiffness is 0 "
                    f"(damping_ratio needs K > 0), got stiffness {K.tolist()}"
                )
            D = 2.0 * self.damping_ratio * np.sqrt(M * K)
        else:
            D = as_vector("damping", self.damping, 6)
            if np.any(D < 0):
                raise ConfigError(f"damping: expected values >= 0, got {D.tolist()}")
            free = (K == 0) & (D <= 0)
            if np.any(free):
                axes = [a for a, b in zip(AXES, free, strict=True) if b]
                raise ConfigError(
                    f"damping: expected values > 0 where stiffness is 0 (force tracking moves at "
                    f"v = e / D), got damping {D.tolist()} on axes {axes} with stiffness 0"
                )
        vmax = as_vector("max_vel", self.max_vel, 6)
        emax = as_vector("max_wrench_error", self.max_wrench_error, 6)
        if np.any(vmax <= 0):
            raise ConfigError(f"max_vel: expected values > 0, got {vmax.tolist()}")
        for axes_idx, bound, unit in (
            (slice(0, 3), MAX_VEL_LIN_M_S, "m/s"),
            (slice(3, 6), MAX_VEL_ROT_RAD_S, "rad/s"),
        ):
            too_fast = [
                f"{a} = {float(v)!r}"
                for a, v in zip(AXES[axes_idx], vmax[axes_idx], strict=True)
                if v > bound
            ]
            if too_fast:
                raise ConfigError(
                    f"max_vel: expected values <= {bound:g} {unit} on the "
                    f"{'translations' if unit == 'm/s' else 'rotations'}, got {', '.join(too_fast)}"
                )
        if np.any(emax <= 0):
            raise ConfigError(f"max_wrench_error: expected values > 0, got {emax.tolist()}")
        check_positive("dt_s", self.dt_s)
        for name, v in (
            ("mass", M),
            ("stiffness", K),
            ("damping", D),
            ("max_vel", vmax),
            ("max_wrench_error", emax),
        ):
            v.setflags(write=False)
            object.__setattr__(self, name, v)
        wd = as_vector("wrench_des", self.wrench_des, 6)
        wd.setflags(write=False)
        object.__setattr__(self, "wrench_des", wd)
        object.__setattr__(self, "damping_ratio", float(self.damping_ratio))
        object.__setattr__(self, "dt_s", float(self.dt_s))

    def natural_frequency(self) -> np.ndarray:
        """ω_n = √(K/M) per axis [rad/s]."""
        return np.sqrt(np.asarray(self.stiffness) / np.asarray(self.mass))

    def effective_damping_ratio(self) -> np.ndarray:
        """ζ = D / (2√(MK)) per axis (inf where K = 0)."""
        M, K, D = (np.asarray(x) for x in (self.mass, self.stiffness, self.damping))
        with np.errstate(divide="ignore"):
            return np.where(K > 0, D / (2.0 * np.sqrt(M * np.maximum(K, 1e-300))), np.inf)

    def check_stable(self) -> None:
        """Refuse parameters the semi-implicit Euler update cannot run stably at ``dt_s``.

        Exact per-axis bounds (module docstring) with a margin of ``STABILITY_MARGIN``:
        (D/M)Δt < 2·margin and (K/M)Δt² < (4 − 2(D/M)Δt)·margin.

        Raises:
            ConfigError: naming the axes, the bounds and the values.
        """
        M, K, D = (np.asarray(x) for x in (self.mass, self.stiffness, self.damping))
        c_dt = D / M * self.dt_s
        w2_dt2 = K / M * self.dt_s**2
        bad = (c_dt >= 2.0 * STABILITY_MARGIN) | (w2_dt2 >= (4.0 - 2.0 * c_dt) * STABILITY_MARGIN)
        if np.any(bad):
            axes = [a for a, b in zip(AXES, bad, strict=True) if b]
            raise ConfigError(
                f"admittance: expected (D/M)·dt < {2 * STABILITY_MARGIN:.2f} and "
                f"(K/M)·dt² < {STABILITY_MARGIN:.2f}·(4 − 2·(D/M)·dt) for a stable discrete "
                f"update at dt = {self.dt_s} s; axes {axes} got (D/M)·dt = "
                f"{c_dt.round(4).tolist()} and (K/M)·dt² = {w2_dt2.round(4).tolist()}"
            )


def force_tracking_config(
    wrench_des: object, *, damping_lin: float, max_vel_lin: float, dt_s: float
) -> AdmittanceConfig:
    """Force tracking on the translations (K = 0, damping ``damping_lin``, speed limit
    ``max_vel_lin``) with the rotations on a soft spring (K = 20 N·m/rad, D = 5 N·m·s/rad,
    0.1 rad/s): the press used by validate-sim, the stage-2 protocol and the strategy."""
    return AdmittanceConfig(
        mass=(3.0, 3.0, 3.0, 0.04, 0.04, 0.04),
        stiffness=(0.0, 0.0, 0.0, 20.0, 20.0, 20.0),
        damping=(damping_lin,) * 3 + (5.0, 5.0, 5.0),
        wrench_des=wrench_des,
        max_vel=(max_vel_lin,) * 3 + (0.1, 0.1, 0.1),
        dt_s=dt_s,
    )


class AdmittanceController(Controller):
    """Moves the pegs along the wrench error through a virtual mass-spring-damper."""

    def __init__(self, config: AdmittanceConfig | None = None) -> None:
        self.config = config or AdmittanceConfig()
        if not isinstance(self.config, AdmittanceConfig):
            raise ConfigError(
                f"config: expected AdmittanceConfig, got {type(self.config).__name__}"
            )
        self.config.check_stable()
        c = self.config
        self._M = np.asarray(c.mass, dtype=float)
        self._D = np.asarray(c.damping, dtype=float)
        self._K = np.asarray(c.stiffness, dtype=float)
        self._vmax = np.asarray(c.max_vel, dtype=float)
        self._emax = np.asarray(c.max_wrench_error, dtype=float)
        # the same as floats, for the per-period update
        self._MDK_emax_vmax = tuple(
            a.tolist() for a in (self._M, self._D, self._K, self._emax, self._vmax)
        )
        self.wrench_des = np.array(c.wrench_des, dtype=float)
        self.x = np.zeros(6)
        self.v = np.zeros(6)
        self.x_rest = np.zeros(6)

    def reset(self, obs: Observation | None = None) -> None:
        """Zero the virtual state (the pose now is the spring's rest pose); keeps wrench_des."""
        self.x = np.zeros(6)
        self.v = np.zeros(6)
        self.x_rest = np.zeros(6)

    def set_rest(self, x_rest: np.ndarray) -> None:
        """Move the spring's rest offset x_d (from the pose at reset, in the commanded frame)
        [m, rad] (a scalar or 6 values): the desired motion of seed 004's eq. (6)."""
        self.x_rest = as_vector("x_rest", x_rest, 6).copy()

    def set_wrench_des(self, wrench_des: np.ndarray) -> None:
        """Change the wanted reading [N, N·m] (a scalar or 6 values)."""
        self.wrench_des = as_vector("wrench_des", wrench_des, 6).copy()

    def set_velocity(self, v: np.ndarray) -> None:
        """Start the virtual dynamics from this velocity (bumpless switch from another law)."""
        self.v = np.clip(as_vector("v", v, 6), -self._vmax, self._vmax)

    def velocity(self, wrench: np.ndarray) -> np.ndarray:
        """Advance the virtual dynamics one period with a reading; returns the new velocity.

        Args:
            wrench: the reading (f_x, f_y, f_z [N], m_x, m_y, m_z [N·m]), shape (6,).

        Returns:
            the velocity (v [m/s], ω [rad/s]) after the update (a copy).

        Raises:
            SensorError: the reading is not 6 finite numbers (a measurement fault, not a
                configuration error; the state is left unchanged).
        """
        try:
            w = np.asarray(wrench, dtype=float)
        except (TypeError, ValueError):
            raise SensorError(f"wrench: expected 6 numbers, got {wrench!r}") from None
        if w.shape != (6,):
            raise SensorError(f"wrench: expected shape (6,), got {w.shape}")
        wl = w.tolist()
        if not all(math.isfinite(f) for f in wl):
            raise SensorError(f"wrench: expected finite values, got {wl}")
        # per axis in floats: numpy's elementwise arithmetic in its order, and np.clip's
        # max-then-min, bit for bit, without a dozen small-array calls per period
        dt = self.config.dt_s
        wd = self.wrench_des.tolist()
        v0, x0, xr = self.v.tolist(), self.x.tolist(), self.x_rest.tolist()
        M, D, K, emax, vmax = self._MDK_emax_vmax
        v1 = [0.0] * 6
        x1 = [0.0] * 6
        for i in range(6):
            e = wl[i] - wd[i]
            lo = -emax[i]
            e = e if e > lo else lo
            e = e if e < emax[i] else emax[i]
            a = (e - D[i] * v0[i] - K[i] * (x0[i] - xr[i])) / M[i]
            vi = v0[i] + dt * a
            lo = -vmax[i]
            vi = vi if vi > lo else lo
            vi = vi if vi < vmax[i] else vmax[i]
            v1[i] = vi
            x1[i] = x0[i] + dt * vi
        self.v = np.array(v1)
        self.x = np.array(x1)
        return self.v.copy()

    def step(self, obs: Observation) -> PoseIncrement:
        return PoseIncrement(self.velocity(obs.wrench_pbar) * self.config.dt_s)
