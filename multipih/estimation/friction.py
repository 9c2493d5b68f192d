"""Friction coefficient μ* from calibration samples at known tilt (paper 002, Eq. 7)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import minimize_scalar

from multipih.estimation._common import (
    FloatArray,
    Loss,
    as_wrench_window,
    check_in_contact,
    check_loss,
    loss_values,
)
from multipih.estimation.statics import PegHoleGeometry, _check_theta, _kernel
from multipih.exceptions import EstimationError

__all__ = ["CalibrationSamples", "FrictionEstimate", "estimate_friction"]

MIN_FRICTION_SAMPLES = 3


@dataclass(frozen=True)
class CalibrationSamples:
    """Contact wrench samples in {p̄} (environment on the peg plate, at O_p) at known tilts.

    Attributes:
        f_x_pbar_N, f_z_pbar_N: in-plane contact force [N], shape (n,).
        m_y_Nm: contact moment about Y at O_p [N·m], shape (n,).
        theta_rad: the known tilt of each sample [rad], shape (n,).
    """

    f_x_pbar_N: FloatArray
    f_z_pbar_N: FloatArray
    m_y_Nm: FloatArray
    theta_rad: FloatArray

    def __post_init__(self) -> None:
        n = None
        for name in ("f_x_pbar_N", "f_z_pbar_N", "m_y_Nm", "theta_rad"):
            try:
                arr = np.array(getattr(self, name), dtype=float)
            except (TypeError, ValueError):
                raise EstimationError(f"{name}: expected a 1-D array of numbers") from None
            if arr.ndim != 1:
                raise EstimationError(f"{name}: expected a 1-D array, got shape {arr.shape}")
            if not np.all(np.isfinite(arr)):
                raise EstimationError(f"{name}: expected finite values, got NaN/inf")
            if n is None:
                n = arr.size
            elif arr.size != n:
                raise EstimationError(
                    f"{name}: expected {n} samples like f_x_pbar_N, got {arr.size}"
                )
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @classmethod
    def from_wrenches(cls, wrench_pbar: Any, theta_rad: Any) -> CalibrationSamples:
        """From an (n, 6) wrench array in {p̄} and n known tilts [rad]."""
        w = as_wrench_window("wrench_pbar", wrench_pbar, 1)
        th = np.asarray(theta_rad, dtype=float)
        if th.shape != (w.shape[0],):
            raise EstimationError(
                f"theta_rad: expected shape ({w.shape[0]},) like wrench_pbar, got {th.shape}"
            )
        return cls(w[:, 0], w[:, 2], w[:, 4], th)

    @property
    def n_samples(self) -> int:
        return int(self.m_y_Nm.size)


@dataclass(frozen=True)
class FrictionEstimate:
    """Result of :func:`estimate_friction`.

    Attributes:
        value: μ* (check ``success``: on failure it is the best point found, e.g. a bound).
        residual_rms_nm: RMS of m̂_y − m_y at μ* [N·m].
        residual_max_nm: largest |m̂_y − m_y| at μ* [N·m].
        r2: 1 − SS_res/SS_tot of the moment fit.
        success: False when the optimum sits on a bound or the solver failed.
        message: why, in words.
        n_samples: samples used.
        loss: the loss minimised.
    """

    value: float
    residual_rms_nm: float
    residual_max_nm: float
    r2: float
    success: bool
    message: str
    n_samples: int
    loss: str


def estimate_friction(
    samples: CalibrationSamples,
    geometry: PegHoleGeometry,
    *,
    mu0: float = 0.4,
    loss: Loss = "l1",
    mu_bounds: tuple[float, float] = (0.0, 1.5),
    sense: int = 1,
    wedge: bool = True,
    min_force_N: float = 0.5,
    f_scale_nm: float = 0.005,
) -> FrictionEstimate:
    """μ* = argmin_μ Σ loss(m̂_y(μ, f_x, f_z, θ_i) − m_y,i) (Eq. 7).

    A 1-D problem: a grid over ``mu_bounds`` (which includes ``mu0``) brackets the minimum, then
    bounded Brent refines it inside the bracket.

    Args:
        samples: calibration samples in {p̄} at known θ.
        geometry: peg-hole geometry.
        mu0: initial guess, always on the search grid; ties resolve toward it.
        loss: "l1" (the paper's sum of absolute errors), "l2" or "soft_l1".
        mu_bounds: search interval for μ.
        sense: impending rotation sense of the statics (see ``statics``).
        wedge: 3-D N2 edge friction (μ/ρ); False for the paper's planar model.
        min_force_N: samples with |(f_x, f_z)| below this are refused as not in contact.
        f_scale_nm: residual scale of "soft_l1" [N·m].

    Raises:
        EstimationError: too few samples, NaN, not in contact, bad bounds or loss.
    """
    check_loss(loss)
    lo, hi = float(mu_bounds[0]), float(mu_bounds[1])
    if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 <= lo < hi):
        raise EstimationError(f"mu_bounds: expected 0 <= lo < hi, got {mu_bounds!r}")
    if not (math.isfinite(mu0) and lo <= mu0 <= hi):
        raise EstimationError(f"mu0: expected a value in [{lo}, {hi}], got {mu0!r}")
    n = samples.n_samples
    if n < MIN_FRICTION_SAMPLES:
        raise EstimationError(f"samples: expected at least {MIN_FRICTION_SAMPLES} samples, got {n}")
    fx, fz, my, th = samples.f_x_pbar_N, samples.f_z_pbar_N, samples.m_y_Nm, samples.theta_rad
    check_in_contact("samples", fx, fz, min_force_N)
    _check_theta(th, geometry)
    if sense not in (1, -1):
        raise EstimationError(f"sense: expected +1 or -1, got {sense!r}")
    sg = float(sense)

    def residuals(mu_grid: FloatArray) -> FloatArray:
        a, b, *_ = _kernel(th[None, :], mu_grid[:, None], geometry, sg, wedge)
        return np.asarray(a * fx + b * fz - my)

    def cost(mu: float) -> float:
        return float(loss_values(residuals(np.array([mu])), loss, f_scale_nm)[0])

    grid = np.union1d(np.linspace(lo, hi, 61), [mu0])
    with np.errstate(divide="ignore", invalid="ignore"):
        costs = loss_values(residuals(grid), loss, f_scale_nm)
    costs = np.where(np.isfinite(costs), costs, np.inf)
    if not np.any(np.isfinite(costs)):
        return _failed(n, loss, "the model is singular for every μ in mu_bounds")
    best = np.flatnonzero(costs <= costs.min() * (1.0 + 1e-12) + 1e-300)
    k = int(best[np.argmin(np.abs(grid[best] - mu0))])
    a_lo, a_hi = grid[max(k - 1, 0)], grid[min(k + 1, grid.size - 1)]
    res = minimize_scalar(cost, bounds=(a_lo, a_hi), method="bounded", options={"xatol": 1e-7})
    mu_hat = float(res.x) if res.success and res.fun <= costs[k] else float(grid[k])
    r = residuals(np.array([mu_hat]))[0]
    ss_tot = float(np.sum((my - my.mean()) ** 2))
    r2 = 1.0 - float(np.sum(r * r)) / ss_tot if ss_tot > 0.0 else float("nan")
    on_bound = min(mu_hat - lo, hi - mu_hat) <= 1e-6 * max(1.0, hi - lo)
    success = bool(res.success) and not on_bound
    if on_bound:
        message = f"optimum on the bound of mu_bounds {mu_bounds!r}: μ not determined inside it"
    elif not res.success:
        message = f"refinement failed: {res.message}"
    else:
        message = "converged"
    return FrictionEstimate(
        value=mu_hat,
        residual_rms_nm=float(np.sqrt(np.mean(r * r))),
        residual_max_nm=float(np.max(np.abs(r))),
        r2=r2,
        success=success,
        message=message,
        n_samples=n,
        loss=loss,
    )


def _failed(n: int, loss: str, message: str) -> FrictionEstimate:
    nan = float("nan")
    return FrictionEstimate(nan, nan, nan, nan, False, message, n, loss)
