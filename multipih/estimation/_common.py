"""Input checks and losses shared by the friction and tilt estimators."""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from multipih.exceptions import EstimationError

FloatArray = npt.NDArray[np.float64]
Loss = Literal["l1", "l2", "soft_l1"]
LOSSES: tuple[str, ...] = ("l1", "l2", "soft_l1")


def check_loss(loss: str) -> None:
    if loss not in LOSSES:
        raise EstimationError(f"loss: expected one of {list(LOSSES)}, got {loss!r}")


def loss_values(residual: FloatArray, loss: str, f_scale: float) -> FloatArray:
    """Sum over the last axis of the loss of the residuals [N·m or (N·m)²]."""
    if loss == "l1":
        return np.asarray(np.abs(residual).sum(axis=-1))
    if loss == "l2":
        return np.asarray((residual * residual).sum(axis=-1))
    z = residual / f_scale
    return np.asarray((2.0 * (np.sqrt(1.0 + z * z) - 1.0)).sum(axis=-1))


def as_wrench_window(name: str, value: Any, min_samples: int) -> FloatArray:
    """An (n, 6) finite wrench array (f_x, f_y, f_z, m_x, m_y, m_z) with n ≥ min_samples."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise EstimationError(
            f"{name}: expected an (n, 6) array of numbers, got {value!r}"
        ) from None
    if arr.ndim == 1 and arr.shape == (6,):
        arr = arr[None, :]
    if arr.ndim != 2 or arr.shape[1] != 6:
        raise EstimationError(
            f"{name}: expected shape (n, 6) (f_x, f_y, f_z, m_x, m_y, m_z), got shape {arr.shape}"
        )
    if arr.shape[0] < min_samples:
        raise EstimationError(
            f"{name}: expected at least {min_samples} samples, got {arr.shape[0]}"
        )
    bad = ~np.all(np.isfinite(arr), axis=1)
    if np.any(bad):
        raise EstimationError(
            f"{name}: expected finite values, got NaN/inf in {int(bad.sum())} of "
            f"{arr.shape[0]} samples (first at row {int(np.argmax(bad))})"
        )
    return arr


def check_in_contact(name: str, f_x: FloatArray, f_z: FloatArray, min_force_N: float) -> None:
    """Refuse samples whose in-plane force is below ``min_force_N`` (not in contact)."""
    mag = np.hypot(f_x, f_z)
    low = mag < min_force_N
    if np.any(low):
        raise EstimationError(
            f"{name}: {int(low.sum())} of {mag.size} samples have |(f_x, f_z)| < "
            f"{min_force_N} N (smallest {float(mag.min()):.3g} N): not in contact"
        )
