"""Grasp tilt θ̂ from a window of contact wrenches (paper 002, Eq. 8) and the offset (Eq. 9)."""

from __future__ import annotations

import math
from collections.abc import Generator
from dataclasses import dataclass
from typing import Any

import numpy as np

from multipih.estimation._common import (
    FloatArray,
    Loss,
    as_wrench_window,
    check_in_contact,
    check_loss,
    loss_values,
)
from multipih.estimation.statics import PegHoleGeometry, _kernel, root_offset_m
from multipih.exceptions import EstimationError

__all__ = ["TiltEstimate", "TiltGrid", "estimate_tilt", "estimate_tilt_steps", "tilt_grid"]

MIN_TILT_SAMPLES = 5
_N_COARSE = 97
_N_FINE = 17
_N_LEVELS = 2


@dataclass(frozen=True)
class TiltEstimate:
    """Result of :func:`estimate_tilt`.

    Attributes:
        theta_rad: θ̂ [rad] (check ``success``).
        theta_std_rad: 1-σ uncertainty of θ̂ [rad]: from the residual curvature (white noise),
            plus the share of a declared moment bias (``moment_bias_std_nm``).
        delta_d_m: Eq. 9, R − r cos θ̂: the tip centre lies this far inward of the hole axis [m].
        root_offset_m: x of O_p from the hole axis, l sin θ̂ − (R − r cos θ̂) [m]; the
            translation that centres the peg after rotating by −θ̂ about O_p is −root_offset_m.
        moment_bias_nm: fitted moment offset [N·m] (0 unless ``fit_moment_bias``).
        residual_rms_nm: RMS of the moment residuals at θ̂ [N·m].
        alternatives_rad: other local minima that fit about as well (empty if θ̂ is unique).
        success: False when θ̂ sits on a bound or the press is outside the contact cone.
        message: why, in words.
        n_samples: samples used.
    """

    theta_rad: float
    theta_std_rad: float
    delta_d_m: float
    root_offset_m: float
    moment_bias_nm: float
    residual_rms_nm: float
    alternatives_rad: tuple[float, ...]
    success: bool
    message: str
    n_samples: int


@dataclass(frozen=True, eq=False)
class TiltGrid:
    """The estimator's nested θ grids and the model's coefficients on them, precomputed.

    :func:`estimate_tilt` scores its window on a coarse grid over the bounds, then on two nested
    fine grids around the best point; the grids and the model's A(θ), B(θ) on them depend on
    μ, the geometry, the bounds, the sense and the wedge option only, not on the window. Built
    once (:func:`tilt_grid`) and passed as ``grid=``, they spare an estimate in a control loop
    evaluating the model on ~130 θ; the numbers are the same (the model is evaluated
    elementwise in θ: a batch gives each θ what a call on it alone gives).

    Attributes:
        mu, geometry, bounds_rad, sense, wedge: what the grid was computed for.
        coarse_rad, coarse_a, coarse_b: (N_c,) grid and A, B on it.
        fine1_rad, fine1_a, fine1_b: (N_c, N_f): the first fine grid around each coarse point.
        fine2_rad, fine2_a, fine2_b: (N_c, N_f, N_f): the second around each first-fine point.
    """

    mu: float
    geometry: PegHoleGeometry
    bounds_rad: tuple[float, float]
    sense: float
    wedge: bool
    coarse_rad: FloatArray
    coarse_a: FloatArray
    coarse_b: FloatArray
    fine1_rad: FloatArray
    fine1_a: FloatArray
    fine1_b: FloatArray
    fine2_rad: FloatArray
    fine2_a: FloatArray
    fine2_b: FloatArray


def _refine(t_grid: FloatArray, k: int) -> FloatArray:
    """The next fine grid around point k of a grid."""
    a_lo = t_grid[max(k - 1, 0)]
    a_hi = t_grid[min(k + 1, t_grid.size - 1)]
    return np.linspace(a_lo, a_hi, _N_FINE)


def tilt_grid(
    mu: float,
    geometry: PegHoleGeometry,
    *,
    theta_bounds_rad: tuple[float, float] | None = None,
    sense: int = 1,
    wedge: bool = True,
) -> TiltGrid:
    """The grids of :func:`estimate_tilt` for these settings, with the model on them (a few ms
    once; pass the result as ``estimate_tilt(..., grid=...)``).

    Raises:
        EstimationError: bad μ, bounds or sense (as :func:`estimate_tilt`).
    """
    if not (math.isfinite(mu) and mu >= 0.0):
        raise EstimationError(f"mu: expected a friction coefficient >= 0, got {mu!r}")
    if sense not in (1, -1):
        raise EstimationError(f"sense: expected +1 or -1, got {sense!r}")
    lo, hi = _bounds(theta_bounds_rad, geometry)
    coarse = np.linspace(lo, hi, _N_COARSE)
    fine1 = np.stack([_refine(coarse, k) for k in range(_N_COARSE)])
    fine2 = np.stack([[_refine(row, j) for j in range(_N_FINE)] for row in fine1])
    # one evaluation of the model on every θ (elementwise: the numbers of separate calls)
    every = np.concatenate([coarse, fine1.ravel(), fine2.ravel()])
    a, b, *_ = _kernel(every, float(mu), geometry, float(sense), bool(wedge))
    n0, n1 = coarse.size, fine1.size
    return TiltGrid(
        mu=float(mu),
        geometry=geometry,
        bounds_rad=(lo, hi),
        sense=float(sense),
        wedge=bool(wedge),
        coarse_rad=coarse,
        coarse_a=a[:n0],
        coarse_b=b[:n0],
        fine1_rad=fine1,
        fine1_a=a[n0 : n0 + n1].reshape(fine1.shape),
        fine1_b=b[n0 : n0 + n1].reshape(fine1.shape),
        fine2_rad=fine2,
        fine2_a=a[n0 + n1 :].reshape(fine2.shape),
        fine2_b=b[n0 + n1 :].reshape(fine2.shape),
    )


def estimate_tilt(
    wrench_window_pbar: Any,
    mu: float,
    geometry: PegHoleGeometry,
    *,
    theta_bounds_rad: tuple[float, float] | None = None,
    loss: Loss = "l1",
    sense: int = 1,
    wedge: bool = True,
    fit_moment_bias: bool = False,
    min_force_N: float = 0.5,
    f_scale_nm: float = 0.005,
    moment_bias_std_nm: float = 0.0,
    diameter_tolerance_m: float = 0.0,
    grid: TiltGrid | None = None,
) -> TiltEstimate:
    """θ̂ = argmin_θ Σ loss(m̂_y(μ, f_x, f_z, θ) − m_y,i) over a window (Eq. 8).

    The model is linear in the force, m̂_y = A(θ) f_x + B(θ) f_z, so a coarse grid of (A, B)
    over the bounds is scored against the whole window at once, then refined on nested grids and
    a parabola through the last three points.

    Args:
        wrench_window_pbar: (n, 6) contact wrenches (environment on the peg plate) at O_p in {p̄}.
        mu: friction coefficient (from :func:`estimate_friction`).
        geometry: peg-hole geometry.
        theta_bounds_rad: search interval; default (max(0.5°, model minimum), 80°).
        loss: "l1" (Eq. 8), "l2" or "soft_l1".
        sense: impending rotation sense of the statics (see ``statics``).
        wedge: 3-D N2 edge friction (μ/ρ); False for the paper's planar model.
        fit_moment_bias: also fit a constant moment offset (sensor bias drift); needs a window
            whose press varies (e.g. two press levels), otherwise a bias cannot be told from θ.
        min_force_N: samples with |(f_x, f_z)| below this are refused as not in contact.
        f_scale_nm: residual scale of "soft_l1" [N·m].
        moment_bias_std_nm: 1-σ of a constant moment offset the window may carry (the sensor's
            bias drift since its tare) [N·m]; its effect on θ̂, σ_b/|mean ∂m̂/∂θ|, is added in
            quadrature to ``theta_std_rad``. The residual alone sees white noise only, and a
            bias moves θ̂ without raising the residual. Ignored with ``fit_moment_bias``.
        diameter_tolerance_m: ± machining tolerance of d and D [m] (uniform, independent);
            the θ̂ error it can cause, from the model's sensitivity to r and R, is added in
            quadrature to ``theta_std_rad``. The estimate itself uses the nominal geometry.
        grid: the grids and the model on them for these μ, geometry, bounds, sense and wedge
            (:func:`tilt_grid`), to skip evaluating the model on them; the same result.

    Raises:
        EstimationError: wrong shape, too few samples, NaN/inf, not in contact, bad bounds, a
            ``grid`` computed for other settings.
    """
    steps = estimate_tilt_steps(
        wrench_window_pbar,
        mu,
        geometry,
        theta_bounds_rad=theta_bounds_rad,
        loss=loss,
        sense=sense,
        wedge=wedge,
        fit_moment_bias=fit_moment_bias,
        min_force_N=min_force_N,
        f_scale_nm=f_scale_nm,
        moment_bias_std_nm=moment_bias_std_nm,
        diameter_tolerance_m=diameter_tolerance_m,
        grid=grid,
    )
    while True:
        try:
            next(steps)
        except StopIteration as done:
            est: TiltEstimate = done.value
            return est


def estimate_tilt_steps(
    wrench_window_pbar: Any,
    mu: float,
    geometry: PegHoleGeometry,
    *,
    theta_bounds_rad: tuple[float, float] | None = None,
    loss: Loss = "l1",
    sense: int = 1,
    wedge: bool = True,
    fit_moment_bias: bool = False,
    min_force_N: float = 0.5,
    f_scale_nm: float = 0.005,
    moment_bias_std_nm: float = 0.0,
    diameter_tolerance_m: float = 0.0,
    grid: TiltGrid | None = None,
) -> Generator[None, None, TiltEstimate]:
    """:func:`estimate_tilt` in chunks of a few hundred µs, for a control loop that must not
    spend a whole estimate in one period: each ``next()`` runs one chunk (the checks and the
    coarse grid, each refinement level, θ̂ and its σ, the contact-cone check), the estimate is
    the ``StopIteration`` value; the same numbers as :func:`estimate_tilt`, which runs it through.
    The arguments' errors are raised by the first ``next()``.
    """
    check_loss(loss)
    if not (math.isfinite(moment_bias_std_nm) and moment_bias_std_nm >= 0.0):
        raise EstimationError(
            f"moment_bias_std_nm: expected a finite value >= 0 [N·m], got {moment_bias_std_nm!r}"
        )
    if not (math.isfinite(diameter_tolerance_m) and 0.0 <= diameter_tolerance_m):
        raise EstimationError(
            f"diameter_tolerance_m: expected a finite value >= 0 [m], got {diameter_tolerance_m!r}"
        )
    w = as_wrench_window("wrench_window_pbar", wrench_window_pbar, MIN_TILT_SAMPLES)
    if not (math.isfinite(mu) and mu >= 0.0):
        raise EstimationError(f"mu: expected a friction coefficient >= 0, got {mu!r}")
    lo, hi = _bounds(theta_bounds_rad, geometry)
    fx, fz, my = w[:, 0], w[:, 2], w[:, 4]
    n = fx.size
    check_in_contact("wrench_window_pbar", fx, fz, min_force_N)
    if fit_moment_bias:
        spread = float(np.sqrt(np.var(fx) + np.var(fz)))
        if spread < 0.5:
            raise EstimationError(
                f"fit_moment_bias: the press does not vary within the window (force spread "
                f"{spread:.3g} N < 0.5 N), so a moment bias cannot be told from θ; "
                f"use a window with at least two press levels"
            )

    if sense not in (1, -1):
        raise EstimationError(f"sense: expected +1 or -1, got {sense!r}")
    sg, mu_f = float(sense), float(mu)

    if grid is not None and (
        grid.mu != mu_f
        or grid.geometry != geometry
        or grid.bounds_rad != (lo, hi)
        or grid.sense != sg
        or grid.wedge != bool(wedge)
    ):
        raise EstimationError(
            f"grid: computed for mu={grid.mu!r}, {grid.geometry}, bounds {grid.bounds_rad}, "
            f"sense {grid.sense:+.0f}, wedge={grid.wedge}; the estimate asks for mu={mu_f!r}, "
            f"{geometry}, bounds {(lo, hi)}, sense {sg:+.0f}, wedge={bool(wedge)}"
        )

    def residual_matrix(
        theta: FloatArray, ab: tuple[FloatArray, FloatArray] | None = None
    ) -> tuple[FloatArray, FloatArray]:
        a, b = _kernel(theta, mu_f, geometry, sg, wedge)[:2] if ab is None else ab
        r = a[:, None] * fx + b[:, None] * fz - my
        if fit_moment_bias:
            bias = np.median(r, axis=1) if loss == "l1" else r.mean(axis=1)
            r = r - bias[:, None]
        else:
            bias = np.zeros(theta.size)
        return r, bias

    if grid is None:
        coarse = np.linspace(lo, hi, _N_COARSE)
        r_coarse, _ = residual_matrix(coarse)
    else:
        coarse = grid.coarse_rad
        r_coarse, _ = residual_matrix(coarse, (grid.coarse_a, grid.coarse_b))
    costs = loss_values(r_coarse, loss, f_scale_nm)
    k = int(np.argmin(costs))
    alternatives = _alternatives(coarse, loss_values(r_coarse, "l2", f_scale_nm), k, n)
    yield
    t_grid, c_grid = coarse, costs
    path: list[int] = [k]  # the indices chosen so far, coarse first
    for level in range(_N_LEVELS):
        if grid is None:
            t_grid = _refine(t_grid, k)
            r_fine, _ = residual_matrix(t_grid)
        else:
            at = tuple(path)
            tables = (
                (grid.fine1_rad, grid.fine1_a, grid.fine1_b),
                (grid.fine2_rad, grid.fine2_a, grid.fine2_b),
            )[level]
            t_grid = tables[0][at]
            r_fine, _ = residual_matrix(t_grid, (tables[1][at], tables[2][at]))
        c_grid = loss_values(r_fine, loss, f_scale_nm)
        k = int(np.argmin(c_grid))
        path.append(k)
        yield
    theta_hat = float(t_grid[k])
    if 0 < k < t_grid.size - 1:
        c0, c1, c2 = c_grid[k - 1], c_grid[k], c_grid[k + 1]
        den = c0 - 2.0 * c1 + c2
        if den > 0.0:
            step = t_grid[1] - t_grid[0]
            theta_hat = float(t_grid[k] + 0.5 * step * (c0 - c2) / den)

    # the model at θ̂ and at θ̂ ± h (for σ_θ) in one evaluation (elementwise: the same numbers)
    h = 1e-5 * max(1.0, theta_hat)
    t_std = np.clip(np.array([theta_hat - h, theta_hat + h]), lo, hi)
    at_hat = _kernel(np.concatenate([[theta_hat], t_std]), mu_f, geometry, sg, wedge)
    r_hat, bias_arr = residual_matrix(np.array([theta_hat]), (at_hat[0][:1], at_hat[1][:1]))
    bias = -float(bias_arr[0])  # measured = model + bias
    r = r_hat[0]
    rms = float(np.sqrt(np.mean(r * r)))
    std, slope = _theta_std(
        theta_hat,
        r,
        fx,
        fz,
        mu_f,
        geometry,
        sg,
        wedge,
        fit_moment_bias,
        lo,
        hi,
        ab=(at_hat[0][1:], at_hat[1][1:]),
    )
    if moment_bias_std_nm > 0.0 and not fit_moment_bias:
        std_bias = moment_bias_std_nm / slope if slope > 0.0 else math.inf
        std = math.hypot(std, std_bias)
    yield
    if diameter_tolerance_m > 0.0:
        std = math.hypot(
            std,
            _geometry_std(
                theta_hat, fx, fz, mu_f, geometry, sg, wedge, diameter_tolerance_m, slope
            ),
        )

    d1x, d1z, d2x, d2z = (v[:1] for v in at_hat[2:])
    det = d1x * d2z - d2x * d1z
    t1 = (d2z * fx - d2x * fz) / det
    t2 = (-d1z * fx + d1x * fz) / det
    frac_out = float(np.mean((t1 < 0.0) | (t2 < 0.0)))
    span = hi - lo
    on_bound = min(theta_hat - lo, hi - theta_hat) <= 1e-4 * span
    success = not on_bound and frac_out <= 0.5
    notes = []
    if on_bound:
        notes.append(
            f"θ̂ = {math.degrees(theta_hat):.3f}° is on a bound of theta_bounds_rad "
            f"({math.degrees(lo):.3f}°, {math.degrees(hi):.3f}°): not determined inside them"
        )
    if frac_out > 0.5:
        notes.append(
            f"at θ̂ the press is outside the model's contact cone for {100 * frac_out:.0f} % of "
            f"samples (a solved normal force < 0): wrong sense, regime or not a constrained state"
        )
    if alternatives:
        alt = ", ".join(f"{math.degrees(t):.2f}°" for t in alternatives)
        notes.append(f"ambiguous: other minima fit about as well at {alt}")
    message = "; ".join(notes) if notes else "converged"
    return TiltEstimate(
        theta_rad=theta_hat,
        theta_std_rad=std,
        delta_d_m=float(geometry.hole_radius_m - geometry.peg_radius_m * math.cos(theta_hat)),
        root_offset_m=float(root_offset_m(theta_hat, geometry)),
        moment_bias_nm=bias,
        residual_rms_nm=rms,
        alternatives_rad=alternatives,
        success=success,
        message=message,
        n_samples=n,
    )


def _bounds(
    theta_bounds_rad: tuple[float, float] | None, geometry: PegHoleGeometry
) -> tuple[float, float]:
    lo_model, hi_model = geometry.min_tilt_rad, geometry.max_tilt_rad
    if theta_bounds_rad is None:
        return max(math.radians(0.5), lo_model * 1.001), math.radians(80.0)
    try:
        lo, hi = (float(v) for v in theta_bounds_rad)
    except (TypeError, ValueError):
        raise EstimationError(
            f"theta_bounds_rad: expected (lo, hi) in rad, got {theta_bounds_rad!r}"
        ) from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise EstimationError(
            f"theta_bounds_rad: expected finite lo < hi, got {theta_bounds_rad!r}"
        )
    if lo < lo_model or hi >= hi_model:
        raise EstimationError(
            f"theta_bounds_rad: the model covers [{lo_model:.6g}, {hi_model:.6g}) rad, "
            f"got ({lo!r}, {hi!r})"
        )
    return lo, hi


def _alternatives(grid: FloatArray, costs_l2: FloatArray, k_best: int, n: int) -> tuple[float, ...]:
    """Other local minima of the L2 cost within Δχ² = 4 of the best (σ² from the best fit)."""
    best = float(costs_l2[k_best])
    sigma2 = max(best / max(n - 1, 1), 1e-18)
    inner = (costs_l2[1:-1] <= costs_l2[:-2]) & (costs_l2[1:-1] <= costs_l2[2:])
    idx = np.flatnonzero(inner) + 1
    sep = 4 * (grid[1] - grid[0])
    out = [
        float(grid[i])
        for i in idx
        if abs(grid[i] - grid[k_best]) > sep and costs_l2[i] - best <= 4.0 * sigma2
    ]
    return tuple(out)


def _geometry_std(
    theta: float,
    fx: FloatArray,
    fz: FloatArray,
    mu: float,
    geometry: PegHoleGeometry,
    sense: float,
    wedge: bool,
    tolerance_m: float,
    slope: float,
) -> float:
    """σ_θ from d and D uniform within ±tolerance: Σ (σ_g ∂m̄/∂g)² / (∂m̄/∂θ)², g = r, R."""
    if slope <= 0.0:
        return math.inf
    th = np.array([theta])
    a0, b0, *_ = _kernel(th, mu, geometry, sense, wedge)
    m0 = float(np.mean(a0[0] * fx + b0[0] * fz))
    sigma_radius = 0.5 * tolerance_m / math.sqrt(3.0)
    h = 0.5 * tolerance_m
    total = 0.0
    for dr, dR in ((h, 0.0), (0.0, h)):
        r, R = geometry.peg_radius_m + dr, geometry.hole_radius_m + dR
        if R <= r:
            return math.inf
        g = PegHoleGeometry(r, R, geometry.peg_length_m)
        a, b, *_ = _kernel(th, mu, g, sense, wedge)
        dm = (float(np.mean(a[0] * fx + b[0] * fz)) - m0) / h
        total += (sigma_radius * dm / slope) ** 2
    return math.sqrt(total)


def _theta_std(
    theta: float,
    r: FloatArray,
    fx: FloatArray,
    fz: FloatArray,
    mu: float,
    geometry: PegHoleGeometry,
    sense: float,
    wedge: bool,
    fit_bias: bool,
    lo: float,
    hi: float,
    ab: tuple[FloatArray, FloatArray] | None = None,
) -> tuple[float, float]:
    """Gauss–Newton σ_θ = σ_res / ||∂m̂/∂θ|| (bias column projected out), and |mean ∂m̂/∂θ|.

    ``ab``: the model's A, B at the two points θ ± h (clipped to the bounds), if computed."""
    h = 1e-5 * max(1.0, theta)
    t = np.clip(np.array([theta - h, theta + h]), lo, hi)
    a, b = _kernel(t, mu, geometry, sense, wedge)[:2] if ab is None else ab
    jac = ((a[1] - a[0]) * fx + (b[1] - b[0]) * fz) / (t[1] - t[0])
    dof = r.size - 1 - int(fit_bias)
    slope = abs(float(jac.mean()))
    if fit_bias:
        jac = jac - jac.mean()
    norm2 = float(np.sum(jac * jac))
    if dof <= 0 or norm2 <= 0.0:
        return float("inf"), slope
    return float(math.sqrt(float(np.sum(r * r)) / dof / norm2)), slope
