"""Small validation helpers shared by the frozen config dataclasses."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from multipih.exceptions import ConfigError, MultipihError


def check_finite(name: str, value: float, err: type[MultipihError] = ConfigError) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise err(f"{name}: expected a number, got {value!r}") from None
    if not math.isfinite(v):
        raise err(f"{name}: expected a finite number, got {value!r}")
    return v


def check_positive(name: str, value: float, err: type[MultipihError] = ConfigError) -> float:
    v = check_finite(name, value, err)
    if v <= 0.0:
        raise err(f"{name}: expected a value > 0, got {value!r}")
    return v


def check_nonneg(name: str, value: float, err: type[MultipihError] = ConfigError) -> float:
    v = check_finite(name, value, err)
    if v < 0.0:
        raise err(f"{name}: expected a value >= 0, got {value!r}")
    return v


def check_range(
    name: str,
    value: float,
    lo: float,
    hi: float,
    *,
    lo_open: bool = False,
    hi_open: bool = False,
    err: type[MultipihError] = ConfigError,
) -> float:
    v = check_finite(name, value, err)
    bad_lo = v <= lo if lo_open else v < lo
    bad_hi = v >= hi if hi_open else v > hi
    if bad_lo or bad_hi:
        lb = "(" if lo_open else "["
        rb = ")" if hi_open else "]"
        raise err(f"{name}: expected a value in {lb}{lo}, {hi}{rb}, got {value!r}")
    return v


def as_vector(
    name: str, value: Any, size: int, err: type[MultipihError] = ConfigError
) -> np.ndarray:
    """A finite float vector of the given size; a scalar is broadcast."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise err(
            f"{name}: expected a number or a sequence of {size} numbers, got {value!r}"
        ) from None
    if arr.ndim == 0:
        arr = np.full(size, float(arr))
    if arr.shape != (size,):
        raise err(f"{name}: expected shape ({size},) or a scalar, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise err(f"{name}: expected finite values, got {arr.tolist()}")
    return arr
